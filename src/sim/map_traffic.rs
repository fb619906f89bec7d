//! Traffic on a map: the ego on a route of a lane graph, IDM/MOBIL vehicles along the route's
//! carriageway, as a simulator [`Scenario`] in the map's own coordinates.
//!
//! The route is given (the shortest lanelet sequence between two points) or drawn from the
//! seed: a lanelet, then successors chosen at random at every fork, long enough for the
//! episode. The route's carriageway is the road ([`Corridor`]); where the carriageway's edge
//! breaks (a junction whose lanes turn apart) the corridor ends, so a drawn route is the
//! longest corridor among a few draws. Traffic fills the carriageway at a density in vehicles
//! per kilometre and lane, with gaps drawn from an exponential law (a Poisson stream of
//! vehicles, the usual model of free traffic) but never closer than an IDM driver's safe gap,
//! and only where the map has the lane (a vehicle is placed where a lanelet of the carriageway
//! lies under its centre, driving its direction).
//!
//! The planner's road follows the map's edge to `MAX_FIT_ERROR`, so a route ends where the
//! carriageway bends more tightly than that; lanes that start or end along it (an on-ramp's
//! acceleration lane, a lane drop on the right) are the road's lane extents, which the
//! planner, the envelope and the IDM/MOBIL drivers treat as the end of the lane.
//! What this does not hold yet: traffic on other carriageways (crossing or oncoming roads),
//! right of way at junctions (the junction study's), a lane drop on the left (the edge
//! breaks there and the corridor ends).
//! The run's map check ([`on_lanelet`]) measures how far the vehicles keep to the map's
//! lanelets.

use super::recorded::EgoDriver;
use super::scenario::{BehaviourSpec, HighwaySpec, RoadSpec, Scenario, SolverKind, VehicleSpec};
use super::traffic::IdmMobilParams;
use crate::game::{BoxDims, Weights};
use crate::map::{Corridor, CorridorError, LaneGraph, LaneletId};
use crate::planner::PlannerConfig;
use crate::road::geometry::Point2;
use crate::road::Highway;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use thiserror::Error;

/// The ego's id.
pub const EGO_ID: u32 = 0;
/// How far from a lanelet a point may be and still be on it, m.
const MATCH_TOLERANCE: f64 = 1.0;
/// Route search: a lane change costs this much on top of the lanelet lengths, m.
const LANE_CHANGE_COST: f64 = 50.0;
/// Random routes drawn; the one with the longest corridor ahead of the ego is kept.
const ROUTE_DRAWS: usize = 24;
/// Speed where the map posts none: 50 km/h, m/s.
pub const FALLBACK_SPEED: f64 = 13.9;
/// Empty road kept ahead of and behind the ego at the start, m (bumper to bumper).
const EGO_CLEARANCE: f64 = 15.0;
/// Traffic's desired speeds: the speed limit times a factor drawn in this range.
const DESIRED_SPEED_SPREAD: (f64, f64) = (0.85, 1.1);
/// IDM's standstill gap and time headway (Treiber et al. 2000, car): the closest a vehicle is
/// placed behind another is `S0 + v * T_HEADWAY` between bumpers.
const S0: f64 = 2.0;
const T_HEADWAY: f64 = 1.5;
/// A corridor further than this from the map's carriageway edge is cut short, m: about a
/// tenth of a lane, so that the planner's lanes are the map's.
const MAX_FIT_ERROR: f64 = 0.4;
/// A drawn route stops before it comes back this close to itself, m (a road frame that passes
/// a place twice would give a vehicle there two stations).
const SELF_CLEARANCE: f64 = 40.0;
/// A vehicle is placed in a lane that ends (an acceleration lane) only this long before its
/// end at its speed, s: time to find a gap and change out.
const MIN_TIME_TO_LANE_END: f64 = 8.0;
/// Longest episode, s.
pub const MAX_DURATION: f64 = 3600.0;
/// Highest density, vehicles per km and lane (jam density is about 130).
pub const MAX_DENSITY: f64 = 120.0;

/// Where the ego drives.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RouteChoice {
    /// A route drawn from the seed.
    Random,
    /// The shortest route from the lanelet under `start` to the one under `goal`.
    Between {
        start: Point2<f64>,
        goal: Point2<f64>,
    },
}

/// What to simulate on a map.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapTraffic {
    pub route: RouteChoice,
    /// Vehicles per km and lane.
    pub density: f64,
    /// s
    pub duration: f64,
    pub seed: u64,
    pub driver: EgoDriver,
}

/// Why a map gives no simulation.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum MapTrafficError {
    #[error("the map has no lanelets")]
    EmptyMap,
    #[error("{what} ({x:.2}, {y:.2}) lies on no lanelet within {MATCH_TOLERANCE} m")]
    OffMap { what: &'static str, x: f64, y: f64 },
    #[error("no route leads from lanelet {from} to lanelet {to}")]
    NoRoute { from: LaneletId, to: LaneletId },
    #[error("the route's carriageway: {0}")]
    Corridor(#[from] CorridorError),
    #[error("{field}: {reason}")]
    Invalid { field: &'static str, reason: String },
}

/// A fork on the route: where the route entered one of several successors.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fork {
    pub lanelet: LaneletId,
    /// Station of its start on the planner's road, m.
    pub s: f64,
}

/// A simulation on a map, ready to run.
#[derive(Debug, Clone)]
pub struct MapRun {
    pub scenario: Scenario,
    pub corridor: Corridor,
    /// The route's lanelets, in driving order, within the corridor.
    pub route: Vec<LaneletId>,
    /// Station where the route ends on the planner's road (the corridor's last lanelet), m.
    pub route_end: f64,
    /// Forks the route passes ahead of the ego.
    pub forks: Vec<Fork>,
    /// The ego's desired speed, m/s.
    pub desired_speed: f64,
    /// Traffic vehicles placed.
    pub traffic: usize,
}

fn check(spec: &MapTraffic) -> Result<(), MapTrafficError> {
    let invalid = |field, reason: String| Err(MapTrafficError::Invalid { field, reason });
    if !(spec.density.is_finite() && (0.0..=MAX_DENSITY).contains(&spec.density)) {
        return invalid(
            "traffic density",
            format!(
                "must be in [0, {MAX_DENSITY}] vehicles/km/lane, got {}",
                spec.density
            ),
        );
    }
    if !(spec.duration.is_finite() && spec.duration > 0.0 && spec.duration <= MAX_DURATION) {
        return invalid(
            "duration",
            format!("must be in (0, {MAX_DURATION}] s, got {}", spec.duration),
        );
    }
    if let RouteChoice::Between { start, goal } = spec.route {
        for (what, p) in [("start", start), ("goal", goal)] {
            if !(p.x.is_finite() && p.y.is_finite()) {
                return invalid(what, format!("must be finite, got ({}, {})", p.x, p.y));
            }
        }
    }
    Ok(())
}

/// Lanelet under `p`, or the error naming it.
fn lanelet_at(
    graph: &LaneGraph,
    what: &'static str,
    p: Point2<f64>,
) -> Result<LaneletId, MapTrafficError> {
    graph
        .locate(p, None, MATCH_TOLERANCE)
        .map(|m| m.lanelet)
        .ok_or(MapTrafficError::OffMap {
            what,
            x: p.x,
            y: p.y,
        })
}

/// Successors from `start`, chosen at random at forks, until `length` m or a loop.
fn random_walk(
    graph: &LaneGraph,
    start: LaneletId,
    length: f64,
    rng: &mut ChaCha8Rng,
) -> Vec<LaneletId> {
    let mut route = vec![start];
    let mut total = graph.get(start).map_or(0.0, |l| l.length());
    while total < length {
        let Some(l) = route.last().and_then(|id| graph.get(*id)) else {
            break;
        };
        let options: Vec<LaneletId> = l
            .successors
            .iter()
            .copied()
            .filter(|s| !route.contains(s) && graph.get(*s).is_some())
            .collect();
        if options.is_empty() {
            break;
        }
        let next = options[rng.gen_range(0..options.len())];
        if comes_back(graph, &route, next) {
            break;
        }
        total += graph.get(next).map_or(0.0, |l| l.length());
        route.push(next);
    }
    route
}

/// Whether lanelet `next` passes within [`SELF_CLEARANCE`] of a lanelet of the route that lies
/// more than three times that far back along it (a loop, not the road it continues).
fn comes_back(graph: &LaneGraph, route: &[LaneletId], next: LaneletId) -> bool {
    let Some(n) = graph.get(next) else {
        return false;
    };
    let samples: Vec<Point2<f64>> = n.centre.resample(8);
    let mut behind = 0.0;
    route
        .iter()
        .rev()
        .filter_map(|id| graph.get(*id))
        .skip_while(|l| {
            behind += l.length();
            behind < 3.0 * SELF_CLEARANCE
        })
        .any(|l| {
            samples
                .iter()
                .any(|p| l.centre.project(p).offset.abs() <= SELF_CLEARANCE)
        })
}

/// The corridor of `route` and the route cut to it: at the corridor's end, and then to the
/// longest first part whose corridor follows the map's carriageway within [`MAX_FIT_ERROR`]
/// (a bend tighter than the planner's road can follow ends the route before it).
fn corridor_of(
    graph: &LaneGraph,
    route: &[LaneletId],
) -> Result<(Corridor, Vec<LaneletId>), MapTrafficError> {
    // Lanes that start or end along the route (a ramp, a lane drop on the right) are the
    // corridor's lane extents; where the carriageway's edge breaks the corridor ends.
    let corridor = Corridor::along(graph, route)?;
    let end = corridor
        .truncated_at
        .and_then(|t| route.iter().position(|id| *id == t))
        .unwrap_or(route.len())
        .max(1);
    if corridor.fit_error <= MAX_FIT_ERROR || end == 1 {
        let corridor = if end < route.len() {
            Corridor::along(graph, &route[..end])?
        } else {
            corridor
        };
        return Ok((corridor, route[..end].to_vec()));
    }
    // The fit error grows with the route (a longer route holds every bend of a shorter one):
    // bisect on the number of lanelets kept.
    let (mut good, mut bad) = (1, end);
    let mut kept = Corridor::along(graph, &route[..1])?;
    while bad - good > 1 {
        let mid = (good + bad) / 2;
        let c = Corridor::along(graph, &route[..mid])?;
        if c.fit_error <= MAX_FIT_ERROR {
            good = mid;
            kept = c;
        } else {
            bad = mid;
        }
    }
    Ok((kept, route[..good].to_vec()))
}

/// Station on `road` of the start and end of `lanelet`'s centreline.
fn stations(road: &Highway, graph: &LaneGraph, lanelet: LaneletId) -> Option<(f64, f64)> {
    let l = graph.get(lanelet)?;
    let a = l.centre.first();
    let b = l.centre.last();
    Some((road.to_frenet(a.x, a.y).s, road.to_frenet(b.x, b.y).s))
}

/// The route and its corridor.
fn choose_route(
    graph: &LaneGraph,
    spec: &MapTraffic,
    rng: &mut ChaCha8Rng,
) -> Result<(Corridor, Vec<LaneletId>), MapTrafficError> {
    let lanelets = graph.lanelets();
    if lanelets.is_empty() {
        return Err(MapTrafficError::EmptyMap);
    }
    match spec.route {
        RouteChoice::Between { start, goal } => {
            let from = lanelet_at(graph, "start", start)?;
            let to = lanelet_at(graph, "goal", goal)?;
            let route = graph
                .shortest_route(from, to, LANE_CHANGE_COST)
                .ok_or(MapTrafficError::NoRoute { from, to })?;
            corridor_of(graph, &route)
        }
        RouteChoice::Random => {
            let wanted = spec.duration * FALLBACK_SPEED.max(30.0) * 1.2;
            let mut best: Option<(f64, Corridor, Vec<LaneletId>)> = None;
            let mut last_error = None;
            for _ in 0..ROUTE_DRAWS {
                let start = lanelets[rng.gen_range(0..lanelets.len())].id;
                let walk = random_walk(graph, start, wanted, rng);
                match corridor_of(graph, &walk) {
                    Ok((corridor, route)) => {
                        let Ok(road) = corridor.highway() else {
                            continue;
                        };
                        let ahead = route
                            .first()
                            .zip(route.last())
                            .and_then(|(a, b)| {
                                Some(stations(&road, graph, *b)?.1 - stations(&road, graph, *a)?.0)
                            })
                            .unwrap_or(0.0);
                        if best.as_ref().is_none_or(|(len, _, _)| ahead > *len) {
                            best = Some((ahead, corridor, route));
                        }
                    }
                    Err(e) => last_error = Some(e),
                }
            }
            match (best, last_error) {
                (Some((_, c, r)), _) => Ok((c, r)),
                (None, Some(e)) => Err(e),
                (None, None) => Err(MapTrafficError::EmptyMap),
            }
        }
    }
}

/// Speed limit of the lanelet under `(s, d)` on `road`, if the map has that lane there.
fn lane_at(graph: &LaneGraph, road: &Highway, s: f64, d: f64) -> Option<Option<f64>> {
    let (p, heading) = road.to_global_point(s, d);
    let m = graph.locate(p, Some(heading), 0.5)?;
    // Driving its direction, and its centre on the lanelet.
    (m.heading_error.abs() < 0.5 && m.offset.abs() <= m.width / 2.0)
        .then(|| graph.get(m.lanelet).and_then(|l| l.speed_limit))
}

/// The simulation of `spec` on `graph`, with the planner settings `planner` for a planner ego.
pub fn on_map(
    graph: &LaneGraph,
    spec: &MapTraffic,
    planner: &PlannerConfig,
) -> Result<MapRun, MapTrafficError> {
    check(spec)?;
    let mut rng = ChaCha8Rng::seed_from_u64(spec.seed);
    let (corridor, route) = choose_route(graph, spec, &mut rng)?;
    let road = corridor.highway().map_err(CorridorError::from)?;
    let first = *route.first().ok_or(CorridorError::EmptyRoute)?;
    let ego_lanelet = graph
        .get(first)
        .ok_or(CorridorError::UnknownLanelet(first))?;
    // The ego starts a car length into its lanelet, on its centreline.
    let (p0, _) = ego_lanelet
        .centre
        .at(5.0_f64.min(ego_lanelet.length() / 2.0));
    let ego_pose = road.to_frenet(p0.x, p0.y);
    let ego_lane = road.lane_of(ego_pose.d).clamp(0, corridor.lanes as i64 - 1);
    let route_end = route
        .last()
        .and_then(|id| stations(&road, graph, *id))
        .map_or(ego_pose.s, |(_, b)| b);
    let forks = route
        .windows(2)
        .filter(|w| {
            graph
                .get(w[0])
                .is_some_and(|l| l.successors.len() > 1 && l.successors.contains(&w[1]))
        })
        .filter_map(|w| {
            Some(Fork {
                lanelet: w[1],
                s: stations(&road, graph, w[1])?.0,
            })
        })
        .collect();
    let limit = ego_lanelet.speed_limit.unwrap_or(FALLBACK_SPEED);
    let size = BoxDims::default();
    let mut vehicles = vec![VehicleSpec {
        id: EGO_ID,
        lane: Some(ego_lane + 1),
        route: None,
        s: ego_pose.s,
        speed: limit * 0.8,
        desired_speed: limit,
        weights: None,
        behaviour: match spec.driver {
            EgoDriver::Planner => BehaviourSpec::Ne,
            EgoDriver::IdmMobil => BehaviourSpec::IdmMobil,
        },
        size: None,
        assumed_others_speed_weight: None,
        envelope: match spec.driver {
            EgoDriver::Planner => planner.envelope,
            EgoDriver::IdmMobil => None,
        },
        intentions: false,
        idm_mobil: None,
    }];
    // Traffic from the corridor's start (followers come from behind) to the route's end.
    let s_from = road
        .to_frenet(corridor.origin.0, corridor.origin.1)
        .s
        .max(0.0);
    let mut next_id = 1u32;
    if spec.density > 0.0 {
        let mean_gap = 1000.0 / spec.density;
        for lane in 0..corridor.lanes as i64 {
            let d = road.lane_center(lane);
            // Behind the ego only in the lanes the ego's stretch has: a lane that ends before
            // it (an on-ramp behind) would lead its vehicles off the map.
            let lane_at_ego = lane_at(graph, &road, ego_pose.s, d).is_some();
            let mut s = s_from + rng.gen_range(0.0..mean_gap);
            let mut last: Option<(f64, f64)> = None; // (station, speed) of the vehicle ahead
            while s < route_end {
                let gap_draw = -mean_gap * (1.0 - rng.gen_range(0.0..1.0_f64)).ln();
                let here = s;
                s += gap_draw.max(size.length + S0);
                // On a lanelet of the map that is a lane of the road here: beside a lane's
                // extent lies another lanelet (an off-ramp leaving), not the lane.
                if !road.lane_exists(lane, here) {
                    continue;
                }
                let Some(lane_limit) = lane_at(graph, &road, here, d) else {
                    continue;
                };
                if here < ego_pose.s && !lane_at_ego {
                    continue;
                }
                let desired = lane_limit.unwrap_or(limit)
                    * rng.gen_range(DESIRED_SPEED_SPREAD.0..DESIRED_SPEED_SPREAD.1);
                let speed = desired * 0.9;
                // Not in a lane that ends before the vehicle could leave it.
                if road
                    .lane_end(lane, here)
                    .is_some_and(|end| end - here < speed * MIN_TIME_TO_LANE_END)
                {
                    continue;
                }
                let clear_of_ego = lane != ego_lane
                    || (here - ego_pose.s).abs() > size.length + EGO_CLEARANCE + limit;
                // Vehicles are placed back to front: the one behind must keep IDM's safe gap.
                let safe = last.is_none_or(|(s_prev, v_prev)| {
                    here - s_prev >= size.length + S0 + v_prev * T_HEADWAY
                });
                if !(clear_of_ego && safe) {
                    continue;
                }
                vehicles.push(VehicleSpec {
                    id: next_id,
                    lane: Some(lane + 1),
                    route: None,
                    s: here,
                    speed,
                    desired_speed: desired.max(1.0),
                    weights: None,
                    behaviour: BehaviourSpec::IdmMobil,
                    size: None,
                    assumed_others_speed_weight: None,
                    envelope: None,
                    intentions: false,
                    idm_mobil: None,
                });
                last = Some((here, speed));
                next_id += 1;
            }
        }
    }
    let traffic = vehicles.len() - 1;
    let non_strategic = match spec.driver {
        EgoDriver::Planner => (1..next_id).collect(),
        EgoDriver::IdmMobil => Vec::new(),
    };
    let scenario = Scenario {
        name: "map".into(),
        description: format!(
            "IDM/MOBIL traffic at {} veh/km/lane on a route of {} lanelets, seed {}",
            spec.density,
            route.len(),
            spec.seed
        ),
        duration: spec.duration,
        sim_dt: 0.05,
        decision_period: 0.5,
        seed: spec.seed,
        ego: EGO_ID,
        solver: SolverKind::Pfo,
        game: planner.game,
        tanh_box: planner.tanh_box,
        inverse_distance: planner.inverse_distance,
        actions: planner.actions.clone(),
        idm: Default::default(),
        idm_mobil: IdmMobilParams::car(),
        weights: Weights::default(),
        vehicle_size: size,
        planning_range: planner.range,
        max_players: planner.max_players,
        non_strategic,
        road: RoadSpec::Highway(HighwaySpec::from_corridor(&corridor)),
        vehicles,
    };
    Ok(MapRun {
        scenario,
        corridor,
        route,
        route_end,
        forks,
        desired_speed: limit,
        traffic,
    })
}

/// Whether a vehicle at `p` with `heading` is on a lanelet of the map driving its direction
/// (centre within the lanelet's bounds, `margin` m of slack).
pub fn on_lanelet(graph: &LaneGraph, p: Point2<f64>, heading: f64, margin: f64) -> bool {
    graph
        .locate(p, Some(heading), margin.max(0.0))
        .is_some_and(|m| m.offset.abs() <= m.width / 2.0 + margin && m.heading_error.abs() < 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::map::lanelet2;

    fn motorway() -> LaneGraph {
        lanelet2::parse(
            include_str!("../../params/maps/motorway_ramps.osm"),
            &Default::default(),
        )
        .expect("motorway map")
        .graph
    }

    fn spec(seed: u64) -> MapTraffic {
        MapTraffic {
            route: RouteChoice::Random,
            density: 30.0,
            duration: 30.0,
            seed,
            driver: EgoDriver::Planner,
        }
    }

    /// Every vehicle starts on a lanelet of the map driving its direction, the ego's lane has
    /// room ahead and behind it, and followers keep IDM's safe gap.
    #[test]
    fn traffic_is_placed_on_the_map_with_safe_gaps() {
        let graph = motorway();
        for seed in 0..6 {
            let run = on_map(&graph, &spec(seed), &PlannerConfig::highway_safe()).expect("run");
            let sc = &run.scenario;
            let RoadSpec::Highway(h) = &sc.road else {
                panic!("a map run is on a highway road")
            };
            let road = Highway::new(
                h.lanes,
                h.lane_width,
                (h.origin.x, h.origin.y, h.origin.heading),
                &h.segments,
            )
            .expect("road");
            assert!(run.traffic > 0 && run.route_end > 100.0, "seed {seed}");
            let mut by_lane: std::collections::BTreeMap<i64, Vec<(f64, f64)>> = Default::default();
            for v in &sc.vehicles {
                let lane = v.lane.expect("lane") - 1;
                let (p, heading) = road.to_global_point(v.s, road.lane_center(lane));
                assert!(
                    on_lanelet(&graph, p, heading, 0.0),
                    "seed {seed}: vehicle {} at {p:?} is off the map",
                    v.id
                );
                by_lane.entry(lane).or_default().push((v.s, v.speed));
            }
            for cars in by_lane.values_mut() {
                cars.sort_by(|a, b| a.0.total_cmp(&b.0));
                for w in cars.windows(2) {
                    let gap = w[1].0 - w[0].0 - 5.0;
                    assert!(
                        gap >= S0 + w[0].1 * T_HEADWAY - 1e-9 || gap >= EGO_CLEARANCE,
                        "seed {seed}: gap {gap}"
                    );
                }
            }
        }
    }

    /// The on-ramp's acceleration lane (102-104, beside lane 1 from 100 m to 350 m of the
    /// right edge) is the corridor's rightmost lane, existing only there; the route from it
    /// into the motorway is not cut where the lane ends.
    #[test]
    fn an_on_ramp_is_a_lane_that_ends_on_the_motorways_corridor() {
        let graph = motorway();
        let start = graph.get(LaneletId(102)).expect("102").centre.at(5.0).0;
        let goal = graph.get(LaneletId(208)).expect("208").centre.at(50.0).0;
        let run = on_map(
            &graph,
            &MapTraffic {
                route: RouteChoice::Between { start, goal },
                ..spec(3)
            },
            &PlannerConfig::highway_safe(),
        )
        .expect("run");
        assert_eq!(run.route.first(), Some(&LaneletId(102)));
        assert_eq!(run.route.last(), Some(&LaneletId(208)));
        let c = &run.corridor;
        assert_eq!(c.lanes, 5);
        assert!(c.fit_error < 0.05, "{}", c.fit_error);
        assert_eq!(c.lane_extents.len(), 1, "{:?}", c.lane_extents);
        let e = c.lane_extents[0];
        let road = c.highway().expect("road");
        let station = |id: i64, end: bool| {
            let l = graph.get(LaneletId(id)).expect("lanelet");
            let p = if end {
                l.centre.last()
            } else {
                l.centre.first()
            };
            road.to_frenet(p.x, p.y).s
        };
        assert_eq!(e.lane, 0);
        assert!((e.from - station(102, false)).abs() < 0.05, "{e:?}");
        assert!((e.to - station(104, true)).abs() < 0.05, "{e:?}");
        assert!((e.to - e.from - 250.0).abs() < 2.0, "{e:?}");
        let RoadSpec::Highway(h) = &run.scenario.road else {
            panic!("a map run is on a highway road")
        };
        assert_eq!(h.lane_extents, c.lane_extents);
        // Traffic in the acceleration lane only where it has time to leave it.
        for v in run
            .scenario
            .vehicles
            .iter()
            .filter(|v| v.lane == Some(1) && v.id != EGO_ID)
        {
            assert!(e.to - v.s >= v.speed * MIN_TIME_TO_LANE_END, "{v:?}");
        }
    }

    #[test]
    fn a_seed_gives_one_run() {
        let graph = motorway();
        let cfg = PlannerConfig::highway_safe();
        let a = on_map(&graph, &spec(7), &cfg).expect("a").scenario;
        let b = on_map(&graph, &spec(7), &cfg).expect("b").scenario;
        let c = on_map(&graph, &spec(8), &cfg).expect("c").scenario;
        assert_eq!(a, b);
        assert_ne!(a.vehicles, c.vehicles);
    }

    #[test]
    fn bad_requests_are_typed_errors() {
        let graph = motorway();
        let cfg = PlannerConfig::highway_safe();
        for (density, duration) in [(f64::NAN, 10.0), (-1.0, 10.0), (500.0, 10.0), (10.0, 0.0)] {
            let s = MapTraffic {
                density,
                duration,
                ..spec(0)
            };
            assert!(matches!(
                on_map(&graph, &s, &cfg),
                Err(MapTrafficError::Invalid { .. })
            ));
        }
        let far = MapTraffic {
            route: RouteChoice::Between {
                start: Point2::new(1e6, 1e6),
                goal: Point2::new(0.0, 0.0),
            },
            ..spec(0)
        };
        assert!(matches!(
            on_map(&graph, &far, &cfg),
            Err(MapTrafficError::OffMap { what: "start", .. })
        ));
    }
}
