//! The planner node's parameters: declarations (defaults, ranges, checks, whether live),
//! the validated [`PlannerConfig`] built from them, and a scenario's defaults.

use crate::game::{BoxDims, Weights};
use crate::planner::control::PurePursuitParams;
use crate::planner::envelope::EnvelopeParams;
use crate::road::Highway;
use crate::sim::scenario::{Scenario, SolverKind};
use crate::vehicle::BicycleParams;
use std::path::Path;

use super::super::args::{checks, ArgsError, ParamDecl, ParamValue, Params, Range};
use super::super::dds::qos::InputReliability;
use super::super::ecosystem::{EgoSource, ObjectsSource};

/// Planner parameters (`params/planner.yaml`), validated.
#[derive(Debug, Clone, PartialEq)]
pub struct PlannerConfig {
    /// \[s\] time between decisions (ROS time).
    pub decision_period: f64,
    /// \[s\] inputs older than this trigger the fallback.
    pub state_timeout: f64,
    /// \[s\] wall-time budget of one game build + solve.
    pub time_budget: f64,
    /// Solver name (see [`solver_names`]).
    pub solver: String,
    /// Largest accepted `/traffic/vehicles` array (a longer one is rejected whole).
    pub max_vehicles: usize,
    /// Most agents put into one game (the ego and the most relevant others).
    pub max_agents: usize,
    /// \[m\] vehicles farther than this from the ego are left out of the game (0 = none).
    pub interaction_range: f64,
    /// [m/s] desired speed of vehicles that do not say theirs.
    pub default_desired_speed: f64,
    /// [m/s] the ego's desired speed when its state does not say.
    pub ego_desired_speed: f64,
    /// [m/s^2] deceleration of the fallback command (> 0; applied as -value).
    pub fallback_deceleration: f64,
    /// Road: number of lanes, lane width \[m\], length \[m\].
    pub lanes: usize,
    pub lane_width: f64,
    pub road_length: f64,
    /// Map file whose route from `map_start` to `map_goal` is the road (empty = none).
    pub map: String,
    /// \[m\] start and goal of the map route, in the map's frame.
    pub map_start: (f64, f64),
    pub map_goal: (f64, f64),
    /// Planning horizon steps (the step is `decision_period`).
    pub horizon_steps: usize,
    /// Cost weights theta.
    pub weights: Weights,
    /// Frame id put on outgoing headers.
    pub frame_id: String,
    /// [m/s] plausibility bound on speeds of incoming vehicles.
    pub max_speed: f64,
    /// \[m\] intersection: vehicles farther than this from their route are rejected.
    pub route_tolerance: f64,
    /// Timing statistics file written at shutdown (empty = none).
    pub stats_file: String,
    /// Scenario file to take the planning set-up from (empty = parameters).
    pub scenario: String,
    /// SCHED_FIFO priority of the decision and watchdog threads (0 = normal scheduling).
    pub thread_priority: i64,
    /// \[s\] with the system clock, the decision thread busy-waits this long before each
    /// decision instant instead of sleeping.
    pub spin_before: f64,
    /// \[Hz\] `/ego/command` rate between decisions (ROS time).
    pub control_rate: f64,
    /// The path-tracking law (`control.*`).
    pub pursuit: PurePursuitParams,
    /// The ego's geometry and steering limit (`vehicle.lf`, `.lr`, `.max_steer`).
    pub bicycle: BicycleParams,
    /// [rad/s] the ego's steering rate limit: consecutive commands differ by at most this.
    pub max_steer_rate: f64,
    /// The ego's footprint (`vehicle.length`, `.width`).
    pub ego_dims: BoxDims,
    /// The safety envelope restricting the ego's strategy set (`envelope.*`; `None` = off).
    pub envelope: Option<EnvelopeParams>,
    /// Tracks and beliefs about the other vehicles ([`crate::planner::decider`]).
    pub intentions: bool,
    /// Where the ego state comes from (`input.ego`).
    pub ego_source: EgoSource,
    /// Where the other vehicles come from (`input.objects`).
    pub objects_source: ObjectsSource,
    /// The reliability the input subscriptions request (`input.reliability`).
    pub input_reliability: InputReliability,
    /// Every command also as an `autoware_control_msgs/Control` (`output.control`).
    pub control_output: bool,
}

fn check_range(v: &ParamValue) -> Result<(), String> {
    checks::non_negative(v).map_err(|e| format!("{e} (0 = no limit)"))
}

fn check_spin(v: &ParamValue) -> Result<(), String> {
    match v.as_f64() {
        Some(x) if (0.0..=0.1).contains(&x) => Ok(()),
        _ => Err(format!("must be in [0, 0.1] s, got {v}")),
    }
}

fn check_priority(v: &ParamValue) -> Result<(), String> {
    match v.as_i64() {
        Some(p) if (0..=99).contains(&p) => Ok(()),
        _ => Err(format!(
            "must be an integer in 0..=99 (0 = normal scheduling), got {v}"
        )),
    }
}

/// The planner's declared parameters, with defaults, checks and whether they may change
/// while the node runs (a change takes effect at the next decision).
pub static PLANNER_PARAMS: &[ParamDecl] = &[
    ParamDecl {
        name: "decision_period",
        default: ParamValue::Double(0.5),
        description: "[s] time between decisions (ROS time; follows /clock with use_sim_time)",
        range: Range::above_zero(5.0),
        check: checks::positive,
        read_only: true,
    },
    ParamDecl {
        name: "state_timeout",
        default: ParamValue::Double(1.0),
        description: "[s] ego state or traffic older than this triggers the fallback brake",
        range: Range::above_zero(5.0),
        check: checks::positive,
        read_only: false,
    },
    ParamDecl {
        name: "time_budget",
        default: ParamValue::Double(0.2),
        description: "[s] wall-time budget of one game build + solve (< decision_period); past it the best solution found so far is published (flagged), or the fallback if there is none",
        range: Range::above_zero(5.0),
        check: checks::positive,
        read_only: false,
    },
    ParamDecl {
        name: "solver",
        default: ParamValue::String(String::new()),
        description: "solver: pfo (exact / continuous potential minimisation) or brd; empty = the scenario's, else pfo",
        range: Range::MaxLen(64),
        check: check_solver,
        read_only: false,
    },
    ParamDecl {
        name: "max_vehicles",
        default: ParamValue::Integer(64),
        description: "largest accepted /traffic/vehicles array; a longer one is rejected whole",
        range: Range::Integer { from: 1, to: 1024 },
        check: checks::positive_int,
        read_only: false,
    },
    ParamDecl {
        name: "max_agents",
        default: ParamValue::Integer(5),
        description: "most agents in one game: the ego and the most relevant others (the leaders and followers in its lane and the lanes next to it, then by time to conflict); the safety envelope checks every vehicle within interaction_range whatever this is",
        range: Range::Integer { from: 1, to: 64 },
        check: checks::positive_int,
        read_only: false,
    },
    ParamDecl {
        name: "interaction_range",
        default: ParamValue::Double(100.0),
        description: "[m] vehicles farther from the ego are ignored (0 = no limit); with a scenario not set explicitly: the scenario's planning_range",
        range: Range::closed(0.0, 10000.0),
        check: check_range,
        read_only: false,
    },
    ParamDecl {
        name: "default_desired_speed",
        default: ParamValue::Double(25.0),
        description: "[m/s] desired speed assumed for vehicles that do not state one",
        range: Range::above_zero(100.0),
        check: checks::positive,
        read_only: false,
    },
    ParamDecl {
        name: "ego_desired_speed",
        default: ParamValue::Double(30.0),
        description: "[m/s] ego desired speed when /ego/state does not state one",
        range: Range::above_zero(100.0),
        check: checks::positive,
        read_only: false,
    },
    ParamDecl {
        name: "fallback_deceleration",
        default: ParamValue::Double(3.0),
        description: "[m/s^2] firm but bounded brake of the fallback command, in [2, 3]: at the floor the fallback still stops from 36 m/s (130 km/h) within 324 m (18 s); the ceiling is the action set's bound",
        range: Range::closed(MIN_FALLBACK_DECELERATION, 3.0),
        check: check_decel,
        read_only: false,
    },
    ParamDecl {
        name: "road.lanes",
        default: ParamValue::Integer(3),
        description: "number of lanes of the straight highway (without a scenario)",
        range: Range::Integer { from: 1, to: 16 },
        check: checks::positive_int,
        read_only: true,
    },
    ParamDecl {
        name: "road.lane_width",
        default: ParamValue::Double(5.0),
        description: "[m] lane width (without a scenario)",
        range: Range::closed(1.0, 10.0),
        check: checks::positive,
        read_only: true,
    },
    ParamDecl {
        name: "road.length",
        default: ParamValue::Double(100000.0),
        description: "[m] road length (without a scenario)",
        range: Range::above_zero(1.0e7),
        check: checks::positive,
        read_only: true,
    },
    ParamDecl {
        name: "map",
        default: ParamValue::String(String::new()),
        description: "map file (.xml CommonRoad, .osm Lanelet2, .xodr OpenDRIVE): the road is the carriageway of the shortest route from map.start_x/y to map.goal_x/y, in the map's coordinates (vehicles come in map coordinates); empty = the road.* parameters or the scenario's road. A map that cannot be read stops the node with the reason",
        range: Range::MaxLen(4096),
        check: checks::any,
        read_only: true,
    },
    ParamDecl {
        name: "map.start_x",
        default: ParamValue::Double(0.0),
        description: "[m] with `map`: x of the route's start (where the ego starts), in the map's frame",
        range: Range::closed(-1.0e7, 1.0e7),
        check: checks::any,
        read_only: true,
    },
    ParamDecl {
        name: "map.start_y",
        default: ParamValue::Double(0.0),
        description: "[m] with `map`: y of the route's start, in the map's frame",
        range: Range::closed(-1.0e7, 1.0e7),
        check: checks::any,
        read_only: true,
    },
    ParamDecl {
        name: "map.goal_x",
        default: ParamValue::Double(0.0),
        description: "[m] with `map`: x of the route's goal, in the map's frame",
        range: Range::closed(-1.0e7, 1.0e7),
        check: checks::any,
        read_only: true,
    },
    ParamDecl {
        name: "map.goal_y",
        default: ParamValue::Double(0.0),
        description: "[m] with `map`: y of the route's goal, in the map's frame",
        range: Range::closed(-1.0e7, 1.0e7),
        check: checks::any,
        read_only: true,
    },
    ParamDecl {
        name: "horizon_steps",
        default: ParamValue::Integer(8),
        description: "planning horizon T in decision periods (without a scenario; a scenario sets its own)",
        range: Range::Integer { from: 1, to: 40 },
        check: checks::positive_int,
        read_only: false,
    },
    ParamDecl {
        name: "weights.speed",
        default: ParamValue::Double(1.0),
        description: "theta_1: speed tracking weight (with a scenario not set explicitly: the scenario's)",
        range: Range::closed(0.0, 1.0e6),
        check: checks::non_negative,
        read_only: false,
    },
    ParamDecl {
        name: "weights.off_road",
        default: ParamValue::Double(1.0),
        description: "theta_2: off-road weight (with a scenario not set explicitly: the scenario's)",
        range: Range::closed(0.0, 1.0e6),
        check: checks::non_negative,
        read_only: false,
    },
    ParamDecl {
        name: "weights.pair",
        default: ParamValue::Double(4.0),
        description: "theta_3: pair (collision) weight, common to all agents (with a scenario not set explicitly: the scenario's)",
        range: Range::closed(0.0, 1.0e6),
        check: checks::non_negative,
        read_only: false,
    },
    ParamDecl {
        name: "input.ego",
        default: ParamValue::String(String::new()),
        description: "where the ego state comes from: pgame (pgame_msgs/VehicleState on ego/state) or odometry (nav_msgs/Odometry on localization/kinematic_state, size from vehicle.length/width); empty = pgame",
        range: Range::MaxLen(32),
        check: check_ego_source,
        read_only: true,
    },
    ParamDecl {
        name: "input.objects",
        default: ParamValue::String(String::new()),
        description: "where the other vehicles come from: pgame (pgame_msgs/VehicleStateArray on traffic/vehicles), predicted_objects (autoware_perception_msgs/PredictedObjects on perception/object_recognition/objects) or tracked_objects (TrackedObjects on perception/object_recognition/tracking/objects); empty = pgame",
        range: Range::MaxLen(32),
        check: check_objects_source,
        read_only: true,
    },
    ParamDecl {
        name: "input.reliability",
        default: ParamValue::String(String::new()),
        description: "reliability the ego and objects subscriptions request: reliable (every sample of a reliable publisher arrives or is repaired; a best-effort publisher, such as one with sensor-data QoS, does not match) or best_effort (matches reliable and best-effort publishers alike; a sample lost on the wire stays lost); empty = reliable",
        range: Range::MaxLen(32),
        check: check_input_reliability,
        read_only: true,
    },
    ParamDecl {
        name: "output.control",
        default: ParamValue::Bool(false),
        description: "also publish every command as autoware_control_msgs/Control on control/command/control_cmd",
        range: Range::Unbounded,
        check: checks::any,
        read_only: true,
    },
    ParamDecl {
        name: "frame_id",
        default: ParamValue::String(String::new()),
        description: "frame_id of outgoing headers (empty: copy the ego state's)",
        range: Range::MaxLen(256),
        check: checks::any,
        read_only: false,
    },
    ParamDecl {
        name: "max_speed",
        default: ParamValue::Double(80.0),
        description: "[m/s] incoming vehicles faster than this are rejected as implausible, in [50, 150]: the floor (180 km/h) is above every posted speed limit, so the bound never rejects a vehicle that drives as real traffic does",
        range: Range::closed(MIN_PLAUSIBLE_SPEED_BOUND, 150.0),
        check: check_max_speed,
        read_only: false,
    },
    ParamDecl {
        name: "route_tolerance",
        default: ParamValue::Double(2.0),
        description: "[m] intersection: vehicles farther than this from their route's centre line are rejected",
        range: Range::above_zero(50.0),
        check: checks::positive,
        read_only: false,
    },
    ParamDecl {
        name: "stats_file",
        default: ParamValue::String(String::new()),
        description: "write timing statistics (JSON) here at shutdown; empty = none",
        range: Range::MaxLen(4096),
        check: checks::any,
        read_only: true,
    },
    ParamDecl {
        name: "scenario",
        default: ParamValue::String(String::new()),
        description: "scenario file whose road (highway or intersection), game, strategy sets, weights (per vehicle id too, and the ego's assumed_others_speed_weight), range and solver to plan with (as `pgame simulate` does); empty = the road.* / weights.* parameters",
        range: Range::MaxLen(4096),
        check: checks::any,
        read_only: true,
    },
    ParamDecl {
        name: "thread_priority",
        default: ParamValue::Integer(0),
        description: "SCHED_FIFO priority (1..99) of the decision and watchdog threads, for a loaded machine; 0 = normal scheduling. Needs CAP_SYS_NICE (else a warning)",
        range: Range::Integer { from: 0, to: 99 },
        check: check_priority,
        read_only: true,
    },
    ParamDecl {
        name: "spin_before",
        default: ParamValue::Double(0.001),
        description: "[s] system clock: busy-wait this long before each decision instant instead of sleeping (wake-up latency vs CPU), in [0, 0.1]",
        range: Range::closed(0.0, 0.1),
        check: check_spin,
        read_only: true,
    },
    ParamDecl {
        name: "control_rate",
        default: ParamValue::Double(20.0),
        description: "[Hz] /ego/command rate: between decisions the path-tracking law recomputes the steering from the latest /ego/state (ROS time; sim time with use_sim_time); a multiple of 1/decision_period",
        range: Range::closed(1.0, 200.0),
        check: check_control_rate,
        read_only: true,
    },
    ParamDecl {
        name: "control.lookahead_time",
        default: ParamValue::Double(1.0),
        description: "[s] pure pursuit: lookahead distance = max(min_lookahead, lookahead_time * speed), in [0.1, 5]",
        range: Range::closed(0.1, 5.0),
        check: checks::positive,
        read_only: false,
    },
    ParamDecl {
        name: "control.min_lookahead",
        default: ParamValue::Double(6.0),
        description: "[m] pure pursuit: smallest lookahead distance, in [0.5, 100]",
        range: Range::closed(0.5, 100.0),
        check: checks::positive,
        read_only: false,
    },
    ParamDecl {
        name: "vehicle.lf",
        default: ParamValue::Double(1.5),
        description: "[m] ego: centre of mass to front axle (the game's bicycle model)",
        range: Range::above_zero(10.0),
        check: check_axle,
        read_only: true,
    },
    ParamDecl {
        name: "vehicle.lr",
        default: ParamValue::Double(1.5),
        description: "[m] ego: centre of mass to rear axle (the game's bicycle model)",
        range: Range::above_zero(10.0),
        check: check_axle,
        read_only: true,
    },
    ParamDecl {
        name: "vehicle.max_steer",
        default: ParamValue::Double(0.3490658503988659),
        description: "[rad] ego: front steering limit (20 deg)",
        range: Range::above_zero(1.5),
        check: check_max_steer,
        read_only: true,
    },
    ParamDecl {
        name: "vehicle.max_steer_rate",
        default: ParamValue::Double(0.5),
        description: "[rad/s] ego: steering rate limit; consecutive commands differ by at most this times their interval",
        range: Range::above_zero(10.0),
        check: checks::positive,
        read_only: true,
    },
    ParamDecl {
        name: "vehicle.length",
        default: ParamValue::Double(4.5),
        description: "[m] ego footprint length in the game (the others' from their messages)",
        range: Range::above_zero(30.0),
        check: checks::positive,
        read_only: true,
    },
    ParamDecl {
        name: "vehicle.width",
        default: ParamValue::Double(2.0),
        description: "[m] ego footprint width in the game (the others' from their messages)",
        range: Range::above_zero(5.0),
        check: checks::positive,
        read_only: true,
    },
    ParamDecl {
        name: "intentions",
        default: ParamValue::Bool(true),
        description: "track every vehicle and believe what kind of driver it is (player, follower, constant speed); vehicles believed not to play are held to their predictions in the game",
        range: Range::Unbounded,
        check: checks::any,
        read_only: false,
    },
    ParamDecl {
        name: "envelope.enabled",
        default: ParamValue::Bool(true),
        description: "restrict the ego's strategy set by the safety envelope (RSS) before solving",
        range: Range::Unbounded,
        check: checks::any,
        read_only: false,
    },
    ParamDecl {
        name: "envelope.response_time",
        default: ParamValue::Double(0.5),
        description: "[s] envelope: the ego's response time",
        range: Range::closed(0.0, 5.0),
        check: checks::non_negative,
        read_only: false,
    },
    ParamDecl {
        name: "envelope.ego_brake",
        default: ParamValue::Double(6.0),
        description: "[m/s^2] envelope: braking the ego is sure to apply after its response time",
        range: Range::closed(0.0, 15.0),
        check: checks::non_negative,
        read_only: false,
    },
    ParamDecl {
        name: "envelope.ego_max_accel",
        default: ParamValue::Double(3.0),
        description: "[m/s^2] envelope: the ego's largest acceleration during its response time",
        range: Range::closed(0.0, 10.0),
        check: checks::non_negative,
        read_only: false,
    },
    ParamDecl {
        name: "envelope.others_max_accel",
        default: ParamValue::Double(2.0),
        description: "[m/s^2] envelope: largest acceleration of any other vehicle",
        range: Range::closed(0.0, 10.0),
        check: checks::non_negative,
        read_only: false,
    },
    ParamDecl {
        name: "envelope.others_accel_time",
        default: ParamValue::Double(crate::planner::envelope::UNBOUNDED_ACCEL_TIME),
        description: "[s] envelope (intersection): how long another vehicle may go on accelerating towards a crossing; 60 = no bound",
        range: Range::closed(0.0, crate::planner::envelope::UNBOUNDED_ACCEL_TIME),
        check: checks::non_negative,
        read_only: false,
    },
    ParamDecl {
        name: "envelope.players_accel_time",
        default: ParamValue::Double(0.5),
        description: "[s] envelope (intersection): the same for a vehicle the beliefs trust to play the game (intentions on)",
        range: Range::closed(0.0, crate::planner::envelope::UNBOUNDED_ACCEL_TIME),
        check: checks::non_negative,
        read_only: false,
    },
    ParamDecl {
        name: "envelope.others_max_brake",
        default: ParamValue::Double(6.0),
        description: "[m/s^2] envelope: strongest braking of any other vehicle",
        range: Range::closed(0.0, 15.0),
        check: checks::non_negative,
        read_only: false,
    },
    ParamDecl {
        name: "envelope.others_min_brake",
        default: ParamValue::Double(4.0),
        description: "[m/s^2] envelope: braking another vehicle applies at least when it must respond",
        range: Range::closed(0.0, 15.0),
        check: checks::non_negative,
        read_only: false,
    },
    ParamDecl {
        name: "envelope.margin",
        default: ParamValue::Double(1.0),
        description: "[m] envelope: longitudinal margin added to every safe distance",
        range: Range::closed(0.0, 100.0),
        check: checks::non_negative,
        read_only: false,
    },
    ParamDecl {
        name: "envelope.lateral_margin",
        default: ParamValue::Double(0.5),
        description: "[m] envelope (highway): lateral margin added to each vehicle's width",
        range: Range::closed(0.0, 10.0),
        check: checks::non_negative,
        read_only: false,
    },
    ParamDecl {
        name: "envelope.lateral_motion",
        default: ParamValue::Double(0.5),
        description: "[m/s] envelope (highway): a vehicle moving sideways faster than this also occupies the next lane",
        range: Range::closed(0.0, 10.0),
        check: checks::non_negative,
        read_only: false,
    },
    ParamDecl {
        name: "live.port",
        default: ParamValue::Integer(0),
        description: "TCP port of the live view: a Foxglove WebSocket server (channels /live/scene, /live/status, /live/command; needs the `live` feature); 0 = off",
        range: Range::Integer { from: 0, to: 65535 },
        check: checks::any,
        read_only: true,
    },
    ParamDecl {
        name: "live.host",
        default: ParamValue::String(String::new()),
        description: "address the live view listens on; empty = 127.0.0.1 (this machine only; 0.0.0.0 for every interface)",
        range: Range::MaxLen(255),
        check: checks::any,
        read_only: true,
    },
];

/// `envelope.*`. Fields the envelope gains later keep their defaults (a full struct literal
/// would break with each new field, hence the reassignments).
#[allow(clippy::field_reassign_with_default)]
fn envelope_params(p: &Params) -> Result<EnvelopeParams, ArgsError> {
    let mut e = EnvelopeParams::default();
    e.response_time = p.f64("envelope.response_time")?;
    e.ego_brake = p.f64("envelope.ego_brake")?;
    e.ego_max_accel = p.f64("envelope.ego_max_accel")?;
    e.others_max_accel = p.f64("envelope.others_max_accel")?;
    e.others_accel_time = p.f64("envelope.others_accel_time")?;
    e.players_accel_time = p.f64("envelope.players_accel_time")?;
    e.others_max_brake = p.f64("envelope.others_max_brake")?;
    e.others_min_brake = p.f64("envelope.others_min_brake")?;
    e.margin = p.f64("envelope.margin")?;
    e.lateral_margin = p.f64("envelope.lateral_margin")?;
    e.lateral_motion = p.f64("envelope.lateral_motion")?;
    Ok(e)
}

fn check_control_rate(v: &ParamValue) -> Result<(), String> {
    match v.as_f64() {
        Some(x) if x.is_finite() && (1.0..=200.0).contains(&x) => Ok(()),
        _ => Err(format!("must be in [1, 200] Hz, got {v}")),
    }
}

fn check_axle(v: &ParamValue) -> Result<(), String> {
    match v.as_f64() {
        Some(x) if x.is_finite() && x > 0.0 && x <= 10.0 => Ok(()),
        _ => Err(format!("must be in (0, 10] m, got {v}")),
    }
}

fn check_max_steer(v: &ParamValue) -> Result<(), String> {
    match v.as_f64() {
        Some(x) if x.is_finite() && x > 0.0 && x < std::f64::consts::FRAC_PI_2 => Ok(()),
        _ => Err(format!("must be in (0, pi/2) rad, got {v}")),
    }
}

/// \[m/s^2\] the weakest fallback brake accepted: from 36 m/s (130 km/h) it stops within
/// v^2 / 2a = 324 m, in 18 s. A weaker brake would leave a car with stale inputs rolling at
/// speed for most of a kilometre, which no stack calls a fallback.
pub const MIN_FALLBACK_DECELERATION: f64 = 2.0;

/// \[m/s\] the lowest accepted plausibility bound on incoming speeds: 180 km/h, above every
/// posted limit, so that the bound rejects sensor glitches, not real traffic.
pub const MIN_PLAUSIBLE_SPEED_BOUND: f64 = 50.0;

fn check_decel(v: &ParamValue) -> Result<(), String> {
    match v.as_f64() {
        Some(x) if (MIN_FALLBACK_DECELERATION..=3.0).contains(&x) => Ok(()),
        Some(x) if x > 3.0 => Err("above 3 m/s^2 the fallback leaves the action bounds".into()),
        _ => Err(
            "below 2 m/s^2 the fallback needs more than 324 m to stop from 36 m/s (130 km/h)"
                .into(),
        ),
    }
}

fn check_max_speed(v: &ParamValue) -> Result<(), String> {
    match v.as_f64() {
        Some(x) if (MIN_PLAUSIBLE_SPEED_BOUND..=150.0).contains(&x) => Ok(()),
        Some(x) if x > 150.0 => Err("above 150 m/s (540 km/h) the bound screens nothing".into()),
        _ => Err("below 50 m/s (180 km/h) the bound would reject real vehicles".into()),
    }
}

/// Solver names this build knows ("" = the scenario's, else `pfo`).
pub fn solver_names() -> &'static [&'static str] {
    &["pfo", "brd"]
}

fn check_ego_source(v: &ParamValue) -> Result<(), String> {
    match v.as_str() {
        Some("") => Ok(()),
        Some(s) if EgoSource::parse(s).is_some() => Ok(()),
        _ => Err(format!(
            "unknown ego input {v}; available: {}",
            EgoSource::NAMES.join(", ")
        )),
    }
}

fn check_objects_source(v: &ParamValue) -> Result<(), String> {
    match v.as_str() {
        Some("") => Ok(()),
        Some(s) if ObjectsSource::parse(s).is_some() => Ok(()),
        _ => Err(format!(
            "unknown objects input {v}; available: {}",
            ObjectsSource::NAMES.join(", ")
        )),
    }
}

fn check_input_reliability(v: &ParamValue) -> Result<(), String> {
    match v.as_str() {
        Some("") => Ok(()),
        Some(s) if InputReliability::parse(s).is_some() => Ok(()),
        _ => Err(format!(
            "unknown reliability {v}; available: {}",
            InputReliability::NAMES.join(", ")
        )),
    }
}

fn check_solver(v: &ParamValue) -> Result<(), String> {
    match v.as_str() {
        Some("") => Ok(()),
        Some(s) if solver_names().contains(&s) => Ok(()),
        _ => Err(format!(
            "unknown solver {v}; available: {}",
            solver_names().join(", ")
        )),
    }
}

/// The solver kind for a (validated) name; empty = `default`.
pub fn solver_kind(name: &str, default: SolverKind) -> Option<SolverKind> {
    match name {
        "" => Some(default),
        "pfo" => Some(SolverKind::Pfo),
        "brd" => Some(SolverKind::Brd),
        _ => None,
    }
}

impl PlannerConfig {
    /// From resolved parameters (types and ranges already checked on the way in); also
    /// checks the rules between parameters.
    pub fn from_params(p: &Params) -> Result<PlannerConfig, ArgsError> {
        let usize_of = |name: &str| -> Result<usize, ArgsError> {
            usize::try_from(p.i64(name)?).map_err(|_| ArgsError::BadParameter {
                name: name.to_string(),
                reason: "out of range".into(),
            })
        };
        let cfg = PlannerConfig {
            decision_period: p.f64("decision_period")?,
            state_timeout: p.f64("state_timeout")?,
            time_budget: p.f64("time_budget")?,
            solver: p.string("solver")?,
            max_vehicles: usize_of("max_vehicles")?,
            max_agents: usize_of("max_agents")?,
            interaction_range: p.f64("interaction_range")?,
            default_desired_speed: p.f64("default_desired_speed")?,
            ego_desired_speed: p.f64("ego_desired_speed")?,
            fallback_deceleration: p.f64("fallback_deceleration")?,
            lanes: usize_of("road.lanes")?,
            lane_width: p.f64("road.lane_width")?,
            road_length: p.f64("road.length")?,
            map: p.string("map")?,
            map_start: (p.f64("map.start_x")?, p.f64("map.start_y")?),
            map_goal: (p.f64("map.goal_x")?, p.f64("map.goal_y")?),
            horizon_steps: usize_of("horizon_steps")?,
            weights: Weights {
                speed: p.f64("weights.speed")?,
                off_road: p.f64("weights.off_road")?,
                pair: p.f64("weights.pair")?,
            },
            frame_id: p.string("frame_id")?,
            max_speed: p.f64("max_speed")?,
            route_tolerance: p.f64("route_tolerance")?,
            stats_file: p.string("stats_file")?,
            scenario: p.string("scenario")?,
            thread_priority: p.i64("thread_priority")?,
            spin_before: p.f64("spin_before")?,
            control_rate: p.f64("control_rate")?,
            pursuit: PurePursuitParams {
                lookahead_time: p.f64("control.lookahead_time")?,
                min_lookahead: p.f64("control.min_lookahead")?,
            },
            bicycle: BicycleParams {
                lf: p.f64("vehicle.lf")?,
                lr: p.f64("vehicle.lr")?,
                max_steer: p.f64("vehicle.max_steer")?,
            },
            max_steer_rate: p.f64("vehicle.max_steer_rate")?,
            ego_dims: BoxDims {
                length: p.f64("vehicle.length")?,
                width: p.f64("vehicle.width")?,
            },
            envelope: if p.bool("envelope.enabled")? {
                Some(envelope_params(p)?)
            } else {
                None
            },
            intentions: p.bool("intentions")?,
            ego_source: EgoSource::parse(&p.string("input.ego")?).unwrap_or(EgoSource::Pgame),
            objects_source: ObjectsSource::parse(&p.string("input.objects")?)
                .unwrap_or(ObjectsSource::Pgame),
            input_reliability: InputReliability::parse(&p.string("input.reliability")?)
                .unwrap_or(InputReliability::Reliable),
            control_output: p.bool("output.control")?,
        };
        let bad = |name: &str, reason: String| ArgsError::BadParameter {
            name: name.into(),
            reason,
        };
        if let Some((field, why)) = cfg.pursuit.invalid_field() {
            return Err(bad(&format!("control.{field}"), why));
        }
        if let Some((field, why)) = cfg.envelope.as_ref().and_then(|e| e.invalid_field()) {
            return Err(bad(&format!("envelope.{field}"), why));
        }
        let per_decision = cfg.control_rate * cfg.decision_period;
        if (per_decision - per_decision.round()).abs() > 1e-6 || per_decision.round() < 1.0 {
            return Err(bad(
                "control_rate",
                format!(
                    "must be a whole multiple of 1/decision_period ({} Hz), got {} Hz",
                    1.0 / cfg.decision_period,
                    cfg.control_rate
                ),
            ));
        }
        if !cfg.map.is_empty() && !cfg.scenario.is_empty() {
            return Err(ArgsError::BadParameter {
                name: "map".into(),
                reason: "a map and a scenario each give the road: set one of them".into(),
            });
        }
        if cfg.time_budget >= cfg.decision_period {
            return Err(ArgsError::BadParameter {
                name: "time_budget".into(),
                reason: format!(
                    "must be shorter than decision_period ({} s), got {} s",
                    cfg.decision_period, cfg.time_budget
                ),
            });
        }
        Ok(cfg)
    }

    pub fn highway(&self) -> Result<Highway, crate::GeometryError> {
        Highway::straight(self.lanes, self.lane_width, self.road_length)
    }

    /// With `map` set: the carriageway of the shortest route from `map_start` to `map_goal`
    /// as the road ([`crate::map::Corridor`]), or why there is none.
    pub fn map_road(&self) -> Option<Result<Highway, String>> {
        if self.map.is_empty() {
            return None;
        }
        Some(map_road(&self.map, self.map_start, self.map_goal))
    }
}

/// With `scenario` set, the scenario's `weights` and `planning_range` become the values of
/// `weights.*` and `interaction_range` (no range = 0 = no limit), and its ego's envelope and
/// intentions those of `envelope.*` and `intentions`, unless a parameter file or `-p` set
/// them: the node then plans as `pgame simulate` does. Returns what it set.
pub fn apply_scenario_defaults(p: &mut Params) -> Result<Vec<(String, ParamValue)>, ArgsError> {
    let file = p.string("scenario")?;
    if file.is_empty() {
        return Ok(Vec::new());
    }
    let sc = Scenario::load(Path::new(&file)).map_err(|e| ArgsError::BadParameter {
        name: "scenario".into(),
        reason: e.to_string(),
    })?;
    // The envelope as the scenario's ego plays it (as `pgame simulate` does): on with its
    // `envelope:` limits if it has them, off (the paper's method) if not; the limits then
    // stay ready for a live `envelope.enabled:=true`: the intersection values on an
    // intersection, else the parameter defaults (the highway's, `EnvelopeParams::highway`).
    let scenario_envelope = sc
        .vehicles
        .iter()
        .find(|v| v.id == sc.ego)
        .and_then(|v| v.envelope);
    let ego_envelope = scenario_envelope.or_else(|| {
        matches!(sc.road, crate::sim::scenario::RoadSpec::Intersection(_))
            .then(EnvelopeParams::default)
    });
    let envelope_values = ego_envelope.map(|e| {
        [
            ("envelope.response_time", e.response_time),
            ("envelope.ego_brake", e.ego_brake),
            ("envelope.ego_max_accel", e.ego_max_accel),
            ("envelope.others_max_accel", e.others_max_accel),
            ("envelope.others_accel_time", e.others_accel_time),
            ("envelope.players_accel_time", e.players_accel_time),
            ("envelope.others_max_brake", e.others_max_brake),
            ("envelope.others_min_brake", e.others_min_brake),
            ("envelope.margin", e.margin),
            ("envelope.lateral_margin", e.lateral_margin),
            ("envelope.lateral_motion", e.lateral_motion),
        ]
        .map(|(n, v)| (n, ParamValue::Double(v)))
    });
    let scenario_intentions = sc
        .vehicles
        .iter()
        .find(|v| v.id == sc.ego)
        .is_some_and(|v| v.intentions);
    let values = [
        (
            "envelope.enabled",
            ParamValue::Bool(scenario_envelope.is_some()),
        ),
        ("intentions", ParamValue::Bool(scenario_intentions)),
        ("weights.speed", ParamValue::Double(sc.weights.speed)),
        ("weights.off_road", ParamValue::Double(sc.weights.off_road)),
        ("weights.pair", ParamValue::Double(sc.weights.pair)),
        (
            "interaction_range",
            ParamValue::Double(sc.planning_range.unwrap_or(0.0)),
        ),
    ];
    let mut set = Vec::new();
    for (name, value) in values
        .into_iter()
        .chain(envelope_values.into_iter().flatten())
    {
        if !p.is_explicit(name) {
            p.set_checked(
                PLANNER_PARAMS,
                name,
                value.clone(),
                &format!("scenario {file}"),
            )?;
            set.push((name.to_string(), value));
        }
    }
    Ok(set)
}

/// How far from a lanelet the route's start and goal may lie, m.
const MAP_POINT_TOLERANCE: f64 = 2.0;

/// The map at `path` and the shortest route on it from the lanelet under `start` to the one
/// under `goal`, or why there is none.
pub fn map_route(
    path: &str,
    start: (f64, f64),
    goal: (f64, f64),
) -> Result<(crate::map::LaneGraph, Vec<crate::map::LaneletId>), String> {
    use crate::map::parse_by_extension;
    use crate::road::geometry::Point2;
    let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read {path}: {e}"))?;
    let ext = Path::new(path)
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("");
    let graph = parse_by_extension(ext, &text).map_err(|e| format!("{path}: {e}"))?;
    let on_map = |(x, y): (f64, f64), what: &str| {
        graph
            .locate(Point2::new(x, y), None, MAP_POINT_TOLERANCE)
            .map(|m| m.lanelet)
            .ok_or_else(|| {
                format!("{path}: the route's {what} ({x}, {y}) lies on no lanelet (within {MAP_POINT_TOLERANCE} m)")
            })
    };
    let (from, to) = (on_map(start, "start")?, on_map(goal, "goal")?);
    let route = graph.shortest_route(from, to, 50.0).ok_or_else(|| {
        format!("{path}: lanelet {to} (the goal) cannot be reached from lanelet {from} (the start)")
    })?;
    Ok((graph, route))
}

fn map_road(path: &str, start: (f64, f64), goal: (f64, f64)) -> Result<Highway, String> {
    let (graph, route) = map_route(path, start, goal)?;
    let corridor =
        crate::map::Corridor::along(&graph, &route).map_err(|e| format!("{path}: {e}"))?;
    corridor.highway().map_err(|e| format!("{path}: {e}"))
}
