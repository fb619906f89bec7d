//! Recorded traffic on a map: a CommonRoad scenario (its lane graph, its planning problem, its
//! obstacles' recorded trajectories) as a simulator [`Scenario`].
//!
//! The planning problem's initial state is the ego; its goal gives the route (the shortest
//! lanelet sequence from the ego's lanelet to the goal's), and the route's carriageway is the
//! road ([`Corridor`]), in the map's own coordinates. Every dynamic obstacle present at the
//! start and driving on that carriageway replays its recorded trajectory and reacts to nothing
//! (the recordings' vehicles did not see the ego). What does not fit is listed with its reason
//! in [`Recorded::left_out`], never dropped silently:
//! - obstacles elsewhere on the map (another carriageway, a crossing road, a pedestrian);
//! - obstacles that enter the recording after the start: the simulator holds every vehicle
//!   from `t = 0`, and a vehicle placed where it was not would be a phantom.
//!
//! After its last recorded state a replayed vehicle keeps its lateral offset and speed.

use super::replay::{ReplaySample, ReplaySpec};
use super::scenario::{BehaviourSpec, HighwaySpec, RoadSpec, Scenario, SolverKind, VehicleSpec};
use super::traffic::IdmMobilParams;
use crate::game::{BoxDims, Weights};
use crate::map::commonroad::{Goal, GoalArea, Obstacle, PlanningProblem, Shape};
use crate::map::{commonroad, Corridor, CorridorError, LaneGraph, LaneletId};
use crate::planner::PlannerConfig;
use crate::road::geometry::{wrap_angle as wrap, Point2};
use crate::road::Highway;
use thiserror::Error;

/// How far from its lanelet a recorded position may be and still be matched, m.
const MATCH_TOLERANCE: f64 = 1.0;
/// A lane change into the neighbour costs this much on top of the lanelet lengths in the
/// route search, m: the route changes lanes where it must.
const LANE_CHANGE_COST: f64 = 50.0;
/// How far the route continues past the goal along successors, m, so that the ego has road
/// to drive on when it gets there.
const BEYOND_GOAL: f64 = 300.0;
/// Vehicles whose centre is further than this outside the carriageway are elsewhere, m.
const OUTSIDE_MARGIN: f64 = 1.0;
/// Heading difference from the road beyond which a vehicle is not driving along it, rad.
const MAX_HEADING_ERROR: f64 = 1.0;
/// The ego's id in the simulator (the obstacles keep their file ids, which are positive and
/// never 0 in CommonRoad).
pub const EGO_ID: u32 = 0;
/// Longest replay, s.
pub const MAX_DURATION: f64 = 600.0;
/// Speed the ego wants where the map gives no speed limit and the recording has no traffic:
/// 50 km/h.
const FALLBACK_DESIRED_SPEED: f64 = 13.9;

/// Who drives the ego.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EgoDriver {
    /// The planner: the game with the safety envelope, every recorded vehicle predicted at
    /// constant speed (they do not play).
    Planner,
    /// The IDM/MOBIL driver (Treiber et al. 2000, Kesting et al. 2007): the baseline.
    IdmMobil,
}

/// Why a CommonRoad scenario gives no simulator scenario.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum RecordedError {
    #[error("the scenario has no planning problem (no ego to drive)")]
    NoProblem,
    #[error(
        "the ego's initial position ({x:.2}, {y:.2}) lies on no lanelet within {MATCH_TOLERANCE} m \
         driving its heading"
    )]
    EgoOffMap { x: f64, y: f64 },
    #[error("the ego's route: {0}")]
    Corridor(#[from] CorridorError),
    #[error("the planning problem's initial state has no velocity")]
    NoInitialVelocity,
}

/// An obstacle the simulation does not hold, and why.
#[derive(Debug, Clone, PartialEq)]
pub struct LeftOut {
    pub id: i64,
    pub kind: String,
    pub reason: &'static str,
}

/// A recorded scenario ready to run.
#[derive(Debug, Clone)]
pub struct Recorded {
    pub scenario: Scenario,
    pub corridor: Corridor,
    /// The planning problem driven.
    pub problem: PlanningProblem,
    /// The route from the ego's lanelet (to the goal's, then on along successors).
    pub route: Vec<LaneletId>,
    /// Simulator id of each replayed obstacle: its CommonRoad id.
    pub replayed: Vec<u32>,
    pub left_out: Vec<LeftOut>,
    /// The ego's desired speed, m/s, and where it comes from.
    pub desired_speed: f64,
    pub desired_speed_source: &'static str,
}

/// Where a goal is, as a point to route to.
fn goal_point(graph: &LaneGraph, goal: &Goal) -> Option<(Option<LaneletId>, Point2<f64>)> {
    goal.areas.iter().find_map(|a| match a {
        GoalArea::Rectangle { centre, .. } | GoalArea::Circle { centre, .. } => {
            Some((None, *centre))
        }
        GoalArea::Polygon(ring) => {
            let n = ring.len().max(1) as f64;
            let c = ring
                .iter()
                .fold(Point2::origin(), |acc, p| acc + p.coords / n);
            Some((None, c))
        }
        GoalArea::Lanelets(ids) => ids
            .iter()
            .find_map(|id| graph.get(*id))
            .map(|l| (Some(l.id), l.centre.at(l.length() / 2.0).0)),
    })
}

/// The route: to the goal's lanelet if one can be reached, then on along first successors.
fn route(graph: &LaneGraph, start: LaneletId, problem: &PlanningProblem) -> Vec<LaneletId> {
    let target = problem.goals.iter().find_map(|g| {
        let (id, p) = goal_point(graph, g)?;
        id.or_else(|| graph.locate(p, None, MATCH_TOLERANCE).map(|m| m.lanelet))
    });
    let mut route = target
        .and_then(|t| graph.shortest_route(start, t, LANE_CHANGE_COST))
        .unwrap_or_else(|| vec![start]);
    let mut beyond = 0.0;
    while beyond < BEYOND_GOAL {
        let Some(next) = route
            .last()
            .and_then(|id| graph.get(*id))
            .and_then(|l| l.successors.first().copied())
        else {
            break;
        };
        if route.contains(&next) {
            break;
        }
        beyond += graph.get(next).map_or(0.0, |l| l.length());
        route.push(next);
    }
    route
}

fn dims_of(shape: &Shape) -> BoxDims {
    match shape {
        Shape::Rectangle { length, width, .. } => BoxDims {
            length: *length,
            width: *width,
        },
        Shape::Circle { radius, .. } => BoxDims {
            length: 2.0 * radius,
            width: 2.0 * radius,
        },
        Shape::Polygon(points) => {
            let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
            for p in points {
                lo = [lo[0].min(p.x), lo[1].min(p.y)];
                hi = [hi[0].max(p.x), hi[1].max(p.y)];
            }
            BoxDims {
                length: (hi[0] - lo[0]).max(0.1),
                width: (hi[1] - lo[1]).max(0.1),
            }
        }
    }
}

/// Whether a recorded pose drives along the road, on its carriageway.
fn on_carriageway(road: &Highway, p: Point2<f64>, heading: f64) -> bool {
    let f = road.to_frenet(p.x, p.y);
    f.d >= -OUTSIDE_MARGIN
        && f.d <= road.width() + OUTSIDE_MARGIN
        && wrap(heading - f.road_heading).abs() <= MAX_HEADING_ERROR
}

/// The replayed samples of an obstacle, from the start step on, in the road frame.
fn samples(road: &Highway, o: &Obstacle, start_step: i64, dt: f64) -> Vec<ReplaySample> {
    o.states
        .iter()
        .filter(|s| s.time_step >= start_step)
        .map(|s| {
            let f = road.to_frenet(s.position.x, s.position.y);
            ReplaySample {
                t: (s.time_step - start_step) as f64 * dt,
                s: f.s,
                d: Some(f.d),
                v: s.velocity.unwrap_or(0.0).max(0.0),
            }
        })
        .collect()
}

/// The 85th percentile of `speeds` (how speed limits are set where none is posted).
fn percentile_85(mut speeds: Vec<f64>) -> Option<f64> {
    if speeds.is_empty() {
        return None;
    }
    speeds.sort_by(f64::total_cmp);
    let k = ((speeds.len() as f64 * 0.85).ceil() as usize).clamp(1, speeds.len()) - 1;
    speeds.get(k).copied()
}

/// The simulator scenario of CommonRoad scenario `cr`'s first planning problem, its ego driven
/// by `driver` with the planner settings `planner` (e.g. [`PlannerConfig::highway_safe`]).
pub fn from_commonroad(
    cr: &commonroad::Scenario,
    driver: EgoDriver,
    planner: &PlannerConfig,
) -> Result<Recorded, RecordedError> {
    let problem = cr.problems.first().ok_or(RecordedError::NoProblem)?.clone();
    let init = &problem.initial;
    let speed = init.velocity.ok_or(RecordedError::NoInitialVelocity)?;
    let graph = &cr.graph;
    let start = graph
        .locate(init.position, Some(init.orientation), MATCH_TOLERANCE)
        .ok_or(RecordedError::EgoOffMap {
            x: init.position.x,
            y: init.position.y,
        })?;
    let route = route(graph, start.lanelet, &problem);
    let corridor = Corridor::along(graph, &route)?;
    let road = corridor.highway().map_err(CorridorError::from)?;
    let dt = cr.time_step;
    let start_step = init.time_step;
    let mut replayed = Vec::new();
    let mut left_out = Vec::new();
    let mut vehicles = Vec::new();
    let mut traffic_speeds = Vec::new();
    for o in &cr.obstacles {
        let leave = |reason| LeftOut {
            id: o.id,
            kind: o.kind.clone(),
            reason,
        };
        let Some(first) = o.states.iter().find(|s| s.time_step >= start_step) else {
            left_out.push(leave("no state from the start on"));
            continue;
        };
        if !o.dynamic {
            left_out.push(leave("static: not a vehicle on the route"));
            continue;
        }
        if o.states.first().is_some_and(|s| s.time_step > start_step) {
            left_out.push(leave("enters the recording after the start"));
            continue;
        }
        if !on_carriageway(&road, first.position, first.orientation) {
            left_out.push(leave("not on the route's carriageway"));
            continue;
        }
        let Ok(id) = u32::try_from(o.id) else {
            left_out.push(leave("id outside the simulator's range"));
            continue;
        };
        if id == EGO_ID {
            left_out.push(leave("id 0 is the ego's"));
            continue;
        }
        let samples = samples(&road, o, start_step, dt);
        let Some(s0) = samples.first().copied() else {
            left_out.push(leave("no state from the start on"));
            continue;
        };
        traffic_speeds.extend(samples.iter().map(|s| s.v));
        let lane = road
            .lane_of(s0.d.unwrap_or(0.0))
            .clamp(0, corridor.lanes as i64 - 1)
            + 1;
        vehicles.push(VehicleSpec {
            id,
            lane: Some(lane),
            route: None,
            s: s0.s,
            speed: s0.v,
            desired_speed: s0.v.max(1.0),
            weights: None,
            behaviour: BehaviourSpec::Replay(ReplaySpec::from_samples(samples)),
            size: Some(dims_of(&o.shape)),
            assumed_others_speed_weight: None,
            envelope: None,
            intentions: false,
            idm_mobil: None,
        });
        replayed.push(id);
    }
    let f = road.to_frenet(init.position.x, init.position.y);
    let limit = graph.get(start.lanelet).and_then(|l| l.speed_limit);
    let (cruise, cruise_source) = match (limit, percentile_85(traffic_speeds)) {
        (Some(v), _) => (v, "speed limit of the ego's lanelet"),
        (None, Some(v)) if v > 1.0 => (v, "85th percentile of the recorded traffic's speeds"),
        _ => (FALLBACK_DESIRED_SPEED, "fallback (50 km/h)"),
    };
    // A goal with a place and a time window is met by arriving in the window: the speed that
    // covers the distance to the goal by the window's middle, if below the cruising speed.
    let arrival = problem.goals.iter().find_map(|g| {
        let (_, p) = goal_point(graph, g)?;
        let distance = road.to_frenet(p.x, p.y).s - f.s;
        let mid = ((g.time_steps.0 + g.time_steps.1) as f64 / 2.0 - start_step as f64) * dt;
        (distance > 0.0 && mid > 0.0).then_some(distance / mid)
    });
    let (desired_speed, desired_speed_source) = match arrival {
        Some(v) if v < cruise => (
            v.max(1.0),
            "arrival at the goal in the middle of its time window",
        ),
        _ => (cruise, cruise_source),
    };
    let ego_lane = road.lane_of(f.d).clamp(0, corridor.lanes as i64 - 1) + 1;
    let ego = VehicleSpec {
        id: EGO_ID,
        lane: Some(ego_lane),
        route: None,
        s: f.s,
        speed: speed.max(0.0),
        desired_speed,
        weights: None,
        behaviour: match driver {
            EgoDriver::Planner => BehaviourSpec::Ne,
            EgoDriver::IdmMobil => BehaviourSpec::IdmMobil,
        },
        size: None,
        assumed_others_speed_weight: None,
        envelope: match driver {
            EgoDriver::Planner => planner.envelope,
            EgoDriver::IdmMobil => None,
        },
        intentions: false,
        idm_mobil: None,
    };
    vehicles.insert(0, ego);
    // Until the last goal's window closes (else the recording's end), at most
    // MAX_DURATION: a file's time steps bound the work a replay does.
    let recording_end = cr
        .obstacles
        .iter()
        .filter_map(|o| o.states.last().map(|s| s.time_step))
        .max();
    let duration = problem
        .goals
        .iter()
        .map(|g| g.time_steps.1)
        .max()
        .or(recording_end)
        .map_or(0.0, |end| end.saturating_sub(start_step).max(0) as f64 * dt)
        .min(MAX_DURATION);
    let scenario = Scenario {
        name: cr.benchmark_id.clone(),
        description: format!(
            "CommonRoad {} ({}), planning problem {}: recorded traffic replayed",
            cr.benchmark_id, cr.version, problem.id
        ),
        duration,
        sim_dt: 0.05,
        decision_period: 0.5,
        seed: 0,
        ego: EGO_ID,
        solver: SolverKind::Pfo,
        game: planner.game,
        tanh_box: planner.tanh_box,
        inverse_distance: planner.inverse_distance,
        actions: planner.actions.clone(),
        idm: Default::default(),
        idm_mobil: IdmMobilParams::car(),
        weights: Weights::default(),
        vehicle_size: BoxDims::default(),
        planning_range: planner.range,
        max_players: planner.max_players,
        non_strategic: match driver {
            EgoDriver::Planner => replayed.clone(),
            EgoDriver::IdmMobil => Vec::new(),
        },
        road: RoadSpec::Highway(HighwaySpec::from_corridor(&corridor)),
        vehicles,
    };
    Ok(Recorded {
        scenario,
        corridor,
        problem,
        route,
        replayed,
        left_out,
        desired_speed,
        desired_speed_source,
    })
}
