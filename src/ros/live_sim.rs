//! `pgame simulate --live`: the simulator's episode on the same live view as the planner
//! node's ([`super::live`]: channels `/live/scene`, `/live/status`, `/live/command`, the
//! same layout file). Each integration step the ego's applied command goes out on
//! `/live/command`; each decision of the ego its scene (every vehicle's footprint, every
//! player's predicted trajectory, the ego's planned path and text) and its status.
//!
//! What the simulator records of a decision is its action, the equilibrium profile of its
//! players and the solver's evidence ([`crate::sim::world::PlanInfo`]); the node publishes
//! the game's rollouts. Here each player's predicted trajectory, and the ego's path, are
//! its equilibrium action rolled out from its state at the decision by the planner's own
//! path law ([`crate::planner::command::CommandShaper::path_for`], the lane driver on a
//! highway, the route at the held acceleration at an intersection), the law the node's
//! `/planner/path` comes from. Times are simulated time from 0 (ROS time as a bag of the
//! run would have it), in the frame `road`.

use crate::game::{Action, AgentId, Environment, Kinematics};
use crate::planner::command::{CommandShaper, ControlSettings, EgoMeasurement};
use crate::planner::control::PathPoint;
use crate::sim::world::{DecisionRecord, PlanInfo, SimVehicle, StepRecord, VehicleRecord};
use crate::sim::World;
use crate::vehicle::{LaneChoice, VehicleState as ModelState};

use super::markers::{marker_array, Scene};
use super::msgs::{
    AckermannDrive, AckermannDriveStamped, Header, MarkerArray, Path, PlannerStatus, Point, Pose,
    PoseStamped, PredictedTrajectory, Quaternion, Time, VehicleState,
};
use super::planner::{manoeuvre_name, status_name, vehicle_belief};

/// The frame of every message (the simulator's road frame, as the traffic node's).
pub const FRAME: &str = "road";

/// One step's messages: the ego's command, and at a decision of the ego its scene, path
/// and status.
#[derive(Debug, Clone)]
pub struct StepMessages {
    pub command: AckermannDriveStamped,
    pub decision: Option<(MarkerArray, Path, PlannerStatus)>,
}

fn header(t: f64) -> Header {
    Header::new(Time::from_nanos((t * 1e9).round() as i64), FRAME)
}

/// A vehicle of the record as the node's messages carry it.
fn vehicle_msg(r: &VehicleRecord, v: Option<&SimVehicle>, h: &Header) -> VehicleState {
    let route = match v.map(SimVehicle::kinematics) {
        Some(Kinematics::Route { route, .. }) => route.name(),
        _ => String::new(),
    };
    VehicleState {
        header: h.clone(),
        id: r.id.0,
        x: r.x,
        y: r.y,
        speed: r.v,
        phi: r.heading,
        beta: r.beta,
        length: v.map_or(4.5, |v| v.dims.length),
        width: v.map_or(2.0, |v| v.dims.width),
        lane: i32::try_from(r.lane).unwrap_or(-1),
        station: r.s,
        route,
        desired_speed: v.map_or(f64::NAN, |v| v.desired_speed),
    }
}

/// Where the path law starts vehicle `r`: its state at the step, on its route if it has one,
/// its positive accelerations stopping at its desired speed where the game's strategies do.
fn measurement(world: &World, r: &VehicleRecord, v: Option<&SimVehicle>) -> EgoMeasurement {
    let state = ModelState {
        x: r.x,
        y: r.y,
        v: r.v,
        phi: r.heading,
        beta: r.beta,
    };
    let kinematics = match (world.env(), v.map(SimVehicle::kinematics)) {
        (Environment::Intersection(_), Some(Kinematics::Route { route, .. })) => {
            Kinematics::Route {
                route,
                s: r.s,
                v: r.v,
            }
        }
        _ => Kinematics::Highway(state),
    };
    EgoMeasurement {
        state,
        kinematics,
        speed_cap: world
            .config()
            .planner
            .game
            .saturate_at_desired
            .then(|| v.map(|v| v.desired_speed))
            .flatten(),
    }
}

/// The samples of `path` at the planning steps (every `dt` seconds from 0).
fn at_steps(path: &[PathPoint], dt: f64) -> Vec<PathPoint> {
    path.iter()
        .filter(|p| {
            let k = p.t / dt;
            (k - k.round()).abs() < 1e-6
        })
        .copied()
        .collect()
}

fn lane_code(l: LaneChoice) -> i8 {
    match l {
        LaneChoice::Left => PredictedTrajectory::LANE_CHANGE_LEFT,
        LaneChoice::Keep => PredictedTrajectory::LANE_CHANGE_KEEP,
        LaneChoice::Right => PredictedTrajectory::LANE_CHANGE_RIGHT,
    }
}

/// The messages of `record`, a step `world` has just made; `decision` numbers the ego's
/// decisions (the status' counter), `solver` names the solver its vehicles use.
pub fn step_messages(
    world: &World,
    record: &StepRecord,
    decision: u64,
    solver: &str,
) -> StepMessages {
    let h = header(record.time);
    let ego = world.ego();
    let sim = |id: AgentId| world.vehicles().iter().find(|v| v.id == id);
    let rec = |id: AgentId| record.vehicles.iter().find(|v| v.id == id);
    let command = AckermannDriveStamped {
        header: h.clone(),
        drive: rec(ego).map_or_else(AckermannDrive::default, |r| AckermannDrive {
            steering_angle: r.steer as f32,
            steering_angle_velocity: 0.0,
            speed: r.v as f32,
            acceleration: r.accel as f32,
            jerk: 0.0,
        }),
    };
    let decided = record
        .decisions
        .iter()
        .find(|d| d.id == ego)
        .and_then(|d| d.plan.as_ref().map(|p| (d, p)));
    let decision = decided.and_then(|(d, plan)| {
        let r = rec(ego)?;
        let scene = Scene {
            ego: Some(vehicle_msg(r, sim(ego), &h)),
            ego_dims: sim(ego).map(|v| v.dims).unwrap_or_default(),
            others: record
                .vehicles
                .iter()
                .filter(|v| v.id != ego)
                .map(|v| vehicle_msg(v, sim(v.id), &h))
                .collect(),
        };
        let status = status(world, record, (d, plan), decision, solver, &h);
        let path = ego_path(world, r, &d.action, &h);
        let markers = marker_array(&h, &scene, &status);
        Some((markers, path, status))
    });
    StepMessages { command, decision }
}

fn shaper<'a>(world: &'a World, control: &'a ControlSettings) -> CommandShaper<'a> {
    CommandShaper {
        env: world.env(),
        cfg: &world.config().planner,
        control,
    }
}

/// The shaper's control settings: [`CommandShaper::path_for`], the one use here, reads none
/// of them (they shape commands, which the simulator's record already has).
fn control_settings() -> ControlSettings {
    ControlSettings {
        control_rate: 20.0,
        pursuit: Default::default(),
        max_steer_rate: 0.5,
    }
}

/// The ego's planned path: its action rolled out from its state at the decision.
fn ego_path(world: &World, r: &VehicleRecord, action: &Action, h: &Header) -> Path {
    let control = control_settings();
    let start = measurement(world, r, world.vehicles().iter().find(|v| v.id == r.id));
    let t0 = h.stamp.to_nanos();
    Path {
        header: h.clone(),
        poses: shaper(world, &control)
            .path_for(&start, action)
            .iter()
            .map(|p| PoseStamped {
                header: Header::new(Time::from_nanos(t0 + (p.t * 1e9).round() as i64), FRAME),
                pose: Pose {
                    position: Point {
                        x: p.x,
                        y: p.y,
                        z: 0.0,
                    },
                    orientation: Quaternion::from_yaw(p.heading),
                },
            })
            .collect(),
    }
}

/// The status of the ego's decision `d`: its manoeuvre and the solver's evidence, the
/// beliefs, and each player's equilibrium action rolled out (the ego first).
fn status(
    world: &World,
    record: &StepRecord,
    (d, plan): (&DecisionRecord, &PlanInfo),
    decision: u64,
    solver: &str,
    h: &Header,
) -> PlannerStatus {
    let control = control_settings();
    let shaper = shaper(world, &control);
    let dt = world.config().planner.game.horizon.dt;
    let on_route = matches!(world.env(), Environment::Intersection(_));
    let mut predictions: Vec<PredictedTrajectory> = plan
        .players
        .iter()
        .zip(&plan.profile)
        .filter_map(|(id, a)| {
            let r = record.vehicles.iter().find(|v| v.id == *id)?;
            let v = world.vehicles().iter().find(|v| v.id == *id);
            let start = measurement(world, r, v);
            let pts = at_steps(&shaper.path_for(&start, a), dt);
            Some(PredictedTrajectory {
                id: id.0,
                acceleration: a.accel,
                lane_change: lane_code(a.lane),
                dt,
                x: pts.iter().map(|p| p.x).collect(),
                y: pts.iter().map(|p| p.y).collect(),
                speed: pts.iter().map(|p| p.v).collect(),
                phi: pts.iter().map(|p| p.heading).collect(),
            })
        })
        .collect();
    if let Some(k) = predictions.iter().position(|p| p.id == d.id.0) {
        predictions[..=k].rotate_right(1);
    }
    let ego = record.vehicles.iter().find(|v| v.id == d.id);
    PlannerStatus {
        header: h.clone(),
        decision,
        manoeuvre: manoeuvre_name(&d.action, on_route),
        acceleration: ego.map_or(d.action.accel, |r| r.accel),
        steering_angle: ego.map_or(0.0, |r| r.steer),
        lane_change: lane_code(d.action.lane),
        solver: solver.to_string(),
        solver_status: status_name(plan.status).to_string(),
        potential: plan.potential,
        ne_gap: plan.max_ne_gap,
        solve_time: plan.solve_ms * 1e-3,
        num_agents: plan.players.len() as u32,
        iterations: u32::try_from(plan.iterations).unwrap_or(u32::MAX),
        target_lane: ego.map_or(PlannerStatus::NO_LANE, |r| {
            i32::try_from(r.lane + d.action.lane.delta()).unwrap_or(PlannerStatus::NO_LANE)
        }),
        reference_speed: world
            .vehicles()
            .iter()
            .find(|v| v.id == d.id)
            .map_or(f64::NAN, |v| v.desired_speed),
        envelope_bound: plan.envelope.as_ref().is_some_and(|e| e.bound),
        envelope_binding_ids: plan
            .envelope
            .as_ref()
            .map(|e| e.binding.iter().map(|b| b.by.0).collect())
            .unwrap_or_default(),
        envelope_rules: plan
            .envelope
            .as_ref()
            .map(|e| {
                e.binding
                    .iter()
                    .map(|b| b.rule.name().to_string())
                    .collect()
            })
            .unwrap_or_default(),
        beliefs: plan
            .beliefs
            .iter()
            .map(|(b, held)| vehicle_belief(b, *held))
            .collect(),
        predictions,
        inputs: "pgame simulate (no DDS)".into(),
        ..Default::default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::scenario::RunOptions;
    use crate::sim::Scenario;

    /// Lane-change scenario 1 until the ego's second decision: its scene holds every
    /// vehicle, its path starts at the ego, every player has its trajectory, and the status
    /// carries the solver's evidence.
    #[test]
    fn a_decision_of_the_simulated_ego_is_its_scene_path_and_status() {
        let file = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/params/scenarios/lane_change_1.yaml"
        );
        let scenario = Scenario::load(std::path::Path::new(file)).expect("scenario");
        let mut world = scenario.build_world(RunOptions::default()).expect("world");
        let mut decided = Vec::new();
        let mut commands = 0u64;
        while decided.len() < 2 {
            let record = world.step().expect("step");
            let m = step_messages(&world, &record, decided.len() as u64, "pfo");
            assert_eq!(m.command.header.frame_id, FRAME);
            commands += 1;
            if let Some(d) = m.decision {
                decided.push((record, d));
            }
        }
        let (record, (markers, path, status)) = &decided[1];
        assert_eq!(status.decision, 1);
        let t_ns = (record.time * 1e9).round() as i64;
        assert_eq!(status.header.stamp.to_nanos(), t_ns);
        assert!(
            status.potential.is_finite() && status.ne_gap == 0.0,
            "{status:?}"
        );
        assert_eq!(status.solver, "pfo");
        let at = |id: u32| {
            record
                .vehicles
                .iter()
                .find(|v| v.id.0 == id)
                .expect("vehicle")
        };
        let ego = at(world.ego().0);
        let p0 = &path.poses[0].pose.position;
        assert_eq!((p0.x, p0.y), (ego.x, ego.y));
        assert!(path.poses.len() > 8);
        assert_eq!(status.predictions[0].id, world.ego().0, "the ego first");
        let horizon = world.config().planner.game.horizon.steps;
        for p in &status.predictions {
            assert_eq!(p.x.len(), horizon + 1, "{p:?}");
            assert_eq!(p.x[0], at(p.id).x, "from its state at the decision");
        }
        let footprints = markers
            .markers
            .iter()
            .filter(|m| m.ns == super::super::markers::NS_FOOTPRINTS)
            .count();
        assert_eq!(footprints, record.vehicles.len());
        // A command every step, a decision every decision period (the first at step 0).
        assert_eq!(commands, world.config().steps_per_decision + 1);
    }
}
