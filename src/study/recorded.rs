//! `pgame replay`: the ego of a CommonRoad planning problem driven through recorded traffic
//! that does not react, by the planner or by the IDM/MOBIL baseline, judged as the highway
//! study judges ([`super::highway::Blame`], RSS) and against the problem's goal.
//!
//! The ego is driven by its commands, as on a vehicle: the planner's plan tracked by pure
//! pursuit at 20 Hz through the default actuator (50 ms latency, clamps, rate limits) on the
//! kinematic bicycle (`pgame simulate --ego-plant command`); the baseline's accelerations go
//! through the same plant. The recorded vehicles replay their trajectories
//! ([`crate::sim::recorded`]). A log row is the state at the start of its step.

use super::highway::{scenario_episode, HighwayMethod, HighwayOutcome};
use super::StudyError;
use crate::map::commonroad::{self, Goal};
use crate::planner::control::{ActuatorParams, PurePursuitParams};
use crate::road::geometry::{wrap_angle as wrap, Point2};
use crate::sim::recorded::{from_commonroad, EgoDriver, Recorded};
use crate::sim::world::CommandPlant;
use crate::sim::StepRecord;
use serde::Serialize;
use std::collections::BTreeMap;
use std::fmt::Write as _;

/// Delay from a command to its effect, s (as `pgame simulate --command-latency` and the
/// real-traffic tests).
const COMMAND_LATENCY: f64 = 0.05;
/// Period of the ego's commands, s (20 Hz).
const CONTROL_PERIOD: f64 = 0.05;

/// An obstacle the replay left out, for `result.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LeftOutRow {
    pub id: i64,
    pub kind: String,
    pub reason: &'static str,
}

/// The ego's first collision.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CollisionRow {
    pub time: f64,
    pub other: u32,
    /// RSS blame: `rear_end`, `unsafe_cut_in` (the ego's), `cut_in_by_other`,
    /// `hit_from_behind` (the other's).
    pub blame: &'static str,
    pub ego_at_fault: bool,
    pub relative_speed: f64,
}

/// `result.json` of `pgame replay`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReplayResult {
    pub scenario: String,
    pub commonroad_version: String,
    pub planning_problem: i64,
    /// `planner` or `idm_mobil`.
    pub ego: &'static str,
    /// s
    pub duration: f64,
    pub route: Vec<i64>,
    pub corridor_lanes: usize,
    /// m
    pub corridor_lane_width: f64,
    /// Largest distance between the map's carriageway edge and the planner's road edge, m.
    pub corridor_fit_error: f64,
    /// The route's first lanelet beyond the corridor, where its carriageway's edge breaks (a
    /// junction); the ego's road continues straight past it.
    pub corridor_truncated_at: Option<i64>,
    /// m/s
    pub ego_desired_speed: f64,
    pub ego_desired_speed_source: &'static str,
    pub replayed_vehicles: usize,
    pub left_out: Vec<LeftOutRow>,
    pub collision_count: usize,
    pub collision: Option<CollisionRow>,
    pub ego_at_fault_collisions: usize,
    /// Contacts between two replayed vehicles (the recording's own overlaps).
    pub traffic_collisions: usize,
    pub off_road: bool,
    pub goal_reached: bool,
    /// When the ego first satisfied a goal (position, time window, speed, heading), s.
    pub goal_time: Option<f64>,
    /// m/s
    pub ego_mean_speed: f64,
    pub decisions: usize,
    /// Decisions braking harder than 3 m/s^2; of them, the envelope's minimal-risk actions,
    /// and the count per nearest cause.
    pub hard_brakes: usize,
    pub hard_brakes_minimal_risk: usize,
    pub hard_brake_causes: BTreeMap<String, usize>,
}

/// A replay's outcome with its steps.
#[derive(Debug, Clone)]
pub struct Replay {
    pub result: ReplayResult,
    pub steps: Vec<StepRecord>,
    pub recorded: Recorded,
}

/// Whether the ego satisfies `goal` at time step `step` in pose `(p, v, heading)`.
fn satisfies(
    goal: &Goal,
    graph: &crate::map::LaneGraph,
    step: i64,
    p: Point2<f64>,
    v: f64,
    heading: f64,
) -> bool {
    let (first, last) = goal.time_steps;
    (first..=last).contains(&step)
        && goal.contains(graph, p)
        && goal.velocity.is_none_or(|(lo, hi)| (lo..=hi).contains(&v))
        && goal.orientation.is_none_or(|(lo, hi)| {
            // An interval of headings, possibly given beyond (-pi, pi].
            let mid = (lo + hi) / 2.0;
            wrap(heading - mid).abs() <= (hi - lo).abs() / 2.0
        })
}

/// Drives `cr`'s first planning problem with `driver`.
pub fn replay(cr: &commonroad::Scenario, driver: EgoDriver) -> Result<Replay, StudyError> {
    let method = match driver {
        EgoDriver::Planner => HighwayMethod::Pfo,
        EgoDriver::IdmMobil => HighwayMethod::IdmMobil,
    };
    let planner = super::highway::our_planner();
    let recorded = from_commonroad(cr, driver, &planner).map_err(|e| StudyError::BadConfig {
        field: "scenario",
        reason: e.to_string(),
    })?;
    let sc = &recorded.scenario;
    let kinds: Vec<&'static str> = sc.vehicles.iter().map(|_| "recorded").collect();
    let mut steps = Vec::new();
    let plant = CommandPlant::tracking(
        sc.game.bicycle,
        ActuatorParams {
            latency: COMMAND_LATENCY,
            ..ActuatorParams::default()
        },
        PurePursuitParams::default(),
        (CONTROL_PERIOD / sc.sim_dt).round().max(1.0) as u64,
    );
    let out: HighwayOutcome =
        scenario_episode(sc, method, 0, &kinds, Some(plant), Some(&mut steps))?;
    let ego = sc.ego;
    let start = recorded.problem.initial.time_step;
    let goal_time = steps.iter().find_map(|rec| {
        let row = rec.vehicles.iter().find(|r| r.id.0 == ego)?;
        let t = rec.time;
        let step = start + (t / cr.time_step).round() as i64;
        let p = Point2::new(row.x, row.y);
        recorded
            .problem
            .goals
            .iter()
            .any(|g| satisfies(g, &cr.graph, step, p, row.v, row.heading))
            .then_some(t)
    });
    let mut causes = BTreeMap::new();
    for h in &out.hard_brakes {
        let nearest = h.cause.split(';').next().unwrap_or("").to_string();
        *causes.entry(nearest).or_insert(0) += 1;
    }
    let result = ReplayResult {
        scenario: cr.benchmark_id.clone(),
        commonroad_version: cr.version.clone(),
        planning_problem: recorded.problem.id,
        ego: match driver {
            EgoDriver::Planner => "planner",
            EgoDriver::IdmMobil => "idm_mobil",
        },
        duration: sc.duration,
        route: recorded.route.iter().map(|id| id.0).collect(),
        corridor_lanes: recorded.corridor.lanes,
        corridor_lane_width: recorded.corridor.lane_width,
        corridor_fit_error: recorded.corridor.fit_error,
        corridor_truncated_at: recorded.corridor.truncated_at.map(|id| id.0),
        ego_desired_speed: recorded.desired_speed,
        ego_desired_speed_source: recorded.desired_speed_source,
        replayed_vehicles: recorded.replayed.len(),
        left_out: recorded
            .left_out
            .iter()
            .map(|l| LeftOutRow {
                id: l.id,
                kind: l.kind.clone(),
                reason: l.reason,
            })
            .collect(),
        collision_count: usize::from(out.collision.is_some()),
        collision: out.collision.map(|c| CollisionRow {
            time: c.time,
            other: c.other,
            blame: c.blame.name(),
            ego_at_fault: c.blame.ego_at_fault(),
            relative_speed: c.relative_speed,
        }),
        ego_at_fault_collisions: usize::from(out.collision.is_some_and(|c| c.blame.ego_at_fault())),
        traffic_collisions: out.traffic_collisions,
        off_road: out.off_road,
        goal_reached: goal_time.is_some(),
        goal_time,
        ego_mean_speed: out.ego_mean_speed,
        decisions: out.decisions,
        hard_brakes: out.hard_brakes.len(),
        hard_brakes_minimal_risk: out.hard_brakes.iter().filter(|h| h.minimal_risk).count(),
        hard_brake_causes: causes,
    };
    Ok(Replay {
        result,
        steps,
        recorded,
    })
}

/// The ego's trajectory as a CommonRoad solution file (kinematic single-track states `KS`,
/// vehicle type 2, cost function `SM1`), one state per scenario time step.
pub fn solution_xml(cr: &commonroad::Scenario, replay: &Replay) -> String {
    let ego = replay.recorded.scenario.ego;
    let problem = &replay.recorded.problem;
    let mut s = String::from("<?xml version=\"1.0\" ?>\n");
    let _ = writeln!(
        s,
        "<CommonRoadSolution benchmark_id=\"KS2:SM1:{}:{}\">",
        cr.benchmark_id, cr.version
    );
    let _ = writeln!(s, "  <ksTrajectory planningProblem=\"{}\">", problem.id);
    let state = |s: &mut String, x: f64, y: f64, steer: f64, v: f64, h: f64, step: i64| {
        let _ = writeln!(
            s,
            "    <ksState>\n      <x>{x}</x>\n      <y>{y}</y>\n      <steeringAngle>{steer}</steeringAngle>\n      \
             <velocity>{v}</velocity>\n      <orientation>{h}</orientation>\n      <time>{step}</time>\n    </ksState>"
        );
    };
    let init = &problem.initial;
    state(
        &mut s,
        init.position.x,
        init.position.y,
        0.0,
        init.velocity.unwrap_or(0.0),
        init.orientation,
        init.time_step,
    );
    let mut last = init.time_step;
    for rec in &replay.steps {
        let t = rec.time;
        let step = init.time_step + (t / cr.time_step).round() as i64;
        let on_step = ((t / cr.time_step) - (t / cr.time_step).round()).abs() < 1e-6;
        if step <= last || !on_step {
            continue;
        }
        if let Some(r) = rec.vehicles.iter().find(|r| r.id.0 == ego) {
            state(&mut s, r.x, r.y, r.steer, r.v, r.heading, step);
            last = step;
        }
    }
    s.push_str("  </ksTrajectory>\n</CommonRoadSolution>\n");
    s
}
