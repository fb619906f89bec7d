//! `pgame simulate --map`: the ego on a route of a map among IDM/MOBIL traffic
//! ([`crate::sim::map_traffic`]), judged as the highway study judges ([`super::highway`]: RSS
//! blame, hard brakes with their causes) and against the map: how much of the time each
//! vehicle keeps to the map's lanelets, and whether the ego completes its route.
//!
//! The ego is driven by its commands, as on a vehicle (20 Hz pure pursuit through the default
//! actuator with 50 ms latency on the kinematic bicycle), whichever drives it: the planner or
//! the IDM/MOBIL baseline.

use super::highway::{scenario_episode, HighwayMethod};
use super::StudyError;
use crate::map::LaneGraph;
use crate::planner::control::{ActuatorParams, PurePursuitParams};
use crate::road::geometry::Point2;
use crate::road::Highway;
use crate::sim::map_traffic::{on_lanelet, on_map, MapRun, MapTraffic};
use crate::sim::recorded::EgoDriver;
use crate::sim::world::CommandPlant;
use crate::sim::StepRecord;
use serde::Serialize;
use std::collections::BTreeMap;

/// Delay from a command to its effect, s.
const COMMAND_LATENCY: f64 = 0.05;
/// Period of the ego's commands, s (20 Hz).
const CONTROL_PERIOD: f64 = 0.05;
/// Slack of the map check: a vehicle's centre this far outside its lanelet still counts as on
/// it, m (lane changes cross the bound between two lanelets; the check finds the nearer one).
const ON_MAP_MARGIN: f64 = 0.3;
/// The route counts as completed once the ego is this close to its end, m.
const COMPLETION_MARGIN: f64 = 1.0;

/// `summary.json` of `pgame simulate --map`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MapSummary {
    /// `planner` or `idm_mobil`.
    pub ego: &'static str,
    pub seed: u64,
    /// Vehicles per km and lane.
    pub traffic_density: f64,
    /// Simulated time, s (to the end, or to the ego's first collision).
    pub duration: f64,
    pub route: Vec<i64>,
    /// m
    pub route_length: f64,
    pub corridor_lanes: usize,
    /// m
    pub corridor_lane_width: f64,
    /// Largest distance between the map's carriageway edge and the planner's road edge, m.
    pub corridor_fit_error: f64,
    /// The first lanelet beyond the corridor where the route's carriageway breaks.
    pub corridor_truncated_at: Option<i64>,
    pub traffic_vehicles: usize,
    /// Collisions of the ego (the run stops at the first) and between traffic vehicles.
    pub collision_count: usize,
    pub ego_collisions: usize,
    pub ego_at_fault_collisions: usize,
    pub traffic_collisions: usize,
    /// RSS blame of the ego's collision, if any.
    pub ego_collision_blame: Option<&'static str>,
    /// Ego steps, before it completed its route, with its centre on no lanelet of the map
    /// driving its direction.
    pub off_road_steps: usize,
    /// Traffic vehicles' steps off the map's lanelets, summed over vehicles (a lane that the
    /// planner's road holds and the map does not: ramps and lane drops).
    pub traffic_off_road_steps: usize,
    /// m/s
    pub ego_mean_speed: f64,
    /// Forks of the route (a lanelet with several successors) the ego drove through.
    pub junctions_crossed: usize,
    pub ego_route_completed: bool,
    /// s
    pub route_completed_time: Option<f64>,
    pub decisions: usize,
    /// Decisions braking harder than 3 m/s^2; of them, the envelope's minimal-risk actions,
    /// and the count per nearest cause.
    pub hard_brakes: usize,
    pub hard_brakes_minimal_risk: usize,
    pub hard_brake_causes: BTreeMap<String, usize>,
}

/// A run on a map with its steps.
#[derive(Debug, Clone)]
pub struct MapSimulation {
    pub summary: MapSummary,
    pub steps: Vec<StepRecord>,
    pub run: MapRun,
}

/// Runs `spec` on `graph`.
pub fn simulate(graph: &LaneGraph, spec: &MapTraffic) -> Result<MapSimulation, StudyError> {
    let planner = super::highway::our_planner();
    let run = on_map(graph, spec, &planner).map_err(|e| StudyError::BadConfig {
        field: "map",
        reason: e.to_string(),
    })?;
    simulate_run(graph, spec, run)
}

/// Runs a map run built from `spec` (by [`on_map`], then adjusted by a study: the ego's
/// speeds, the traffic kept), judged as [`simulate`] judges.
pub fn simulate_run(
    graph: &LaneGraph,
    spec: &MapTraffic,
    run: MapRun,
) -> Result<MapSimulation, StudyError> {
    let sc = &run.scenario;
    let road: Highway = run.corridor.highway().map_err(|e| StudyError::BadConfig {
        field: "map",
        reason: e.to_string(),
    })?;
    let method = match spec.driver {
        EgoDriver::Planner => HighwayMethod::Pfo,
        EgoDriver::IdmMobil => HighwayMethod::IdmMobil,
    };
    let kinds: Vec<&'static str> = sc
        .vehicles
        .iter()
        .map(|v| if v.id == sc.ego { "ego" } else { "idm_mobil" })
        .collect();
    let plant = CommandPlant::tracking(
        sc.game.bicycle,
        ActuatorParams {
            latency: COMMAND_LATENCY,
            ..ActuatorParams::default()
        },
        PurePursuitParams::default(),
        (CONTROL_PERIOD / sc.sim_dt).round().max(1.0) as u64,
    );
    let mut steps = Vec::new();
    let out = scenario_episode(sc, method, spec.seed, &kinds, Some(plant), Some(&mut steps))?;
    let ego = sc.ego;
    let mut completed = None;
    let mut off_road_steps = 0;
    let mut traffic_off_road_steps = 0;
    let mut furthest = f64::NEG_INFINITY;
    for rec in &steps {
        for r in &rec.vehicles {
            let on = on_lanelet(graph, Point2::new(r.x, r.y), r.heading, ON_MAP_MARGIN);
            if r.id.0 == ego {
                let s = road.to_frenet(r.x, r.y).s;
                furthest = furthest.max(s);
                if completed.is_none() && s >= run.route_end - COMPLETION_MARGIN {
                    completed = Some(rec.time);
                }
                if completed.is_none() && !on {
                    off_road_steps += 1;
                }
            } else if !on && road.to_frenet(r.x, r.y).s <= run.route_end {
                traffic_off_road_steps += 1;
            }
        }
    }
    let mut causes = BTreeMap::new();
    for h in &out.hard_brakes {
        let nearest = h.cause.split(';').next().unwrap_or("").to_string();
        *causes.entry(nearest).or_insert(0) += 1;
    }
    let route_start = steps
        .first()
        .and_then(|rec| rec.vehicles.iter().find(|r| r.id.0 == ego))
        .map_or(run.route_end, |r| road.to_frenet(r.x, r.y).s);
    let ego_collisions = usize::from(out.collision.is_some());
    let summary = MapSummary {
        ego: match spec.driver {
            EgoDriver::Planner => "planner",
            EgoDriver::IdmMobil => "idm_mobil",
        },
        seed: spec.seed,
        traffic_density: spec.density,
        duration: steps.len() as f64 * sc.sim_dt,
        route: run.route.iter().map(|id| id.0).collect(),
        route_length: (run.route_end - route_start).max(0.0),
        corridor_lanes: run.corridor.lanes,
        corridor_lane_width: run.corridor.lane_width,
        corridor_fit_error: run.corridor.fit_error,
        corridor_truncated_at: run.corridor.truncated_at.map(|id| id.0),
        traffic_vehicles: run.traffic,
        collision_count: ego_collisions + out.traffic_collisions,
        ego_collisions,
        ego_at_fault_collisions: usize::from(out.collision.is_some_and(|c| c.blame.ego_at_fault())),
        traffic_collisions: out.traffic_collisions,
        ego_collision_blame: out.collision.map(|c| c.blame.name()),
        off_road_steps,
        traffic_off_road_steps,
        ego_mean_speed: out.ego_mean_speed,
        junctions_crossed: run.forks.iter().filter(|f| furthest > f.s).count(),
        ego_route_completed: completed.is_some(),
        route_completed_time: completed,
        decisions: out.decisions,
        hard_brakes: out.hard_brakes.len(),
        hard_brakes_minimal_risk: out.hard_brakes.iter().filter(|h| h.minimal_risk).count(),
        hard_brake_causes: causes,
    };
    Ok(MapSimulation {
        summary,
        steps,
        run,
    })
}
