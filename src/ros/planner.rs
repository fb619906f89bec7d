//! The planner's decision core, independent of DDS: validated inputs in, command and
//! status out. The node (`planner_node.rs`) only moves messages and keeps time.
//!
//! One decision: the ego and the surrounding vehicles (validated, nearest first, capped)
//! become the players of the game the simulator's planner step builds
//! ([`crate::sim::planner::build_game`], the same function `pgame simulate` uses) on the
//! configured highway or the scenario's road (highway or intersection); the configured
//! solver finds an equilibrium within the time budget (anytime: past it, the best solution
//! found so far, flagged); the ego's action becomes its plan (the acceleration and the
//! planned path, the ego's rollout at the game's sub-step) and the command (that
//! acceleration, and the pure-pursuit steering on the path from the state now, or on a
//! route the steering its curvature gives), every agent's equilibrium rollout a predicted
//! trajectory. Between decisions the node's control loop calls [`Planner::control_command`]
//! with the latest ego state. A lane change in progress is part of the state a decision
//! starts from: the planner remembers it until it settles or is aborted, and meanwhile
//! the ego chooses between finishing and aborting it ([`crate::planner::manoeuvre`]).
//!
//! On an intersection every vehicle names its route (`VehicleState.route`); its station
//! along the route is `VehicleState.station` when that agrees with `x, y`, else the
//! projection of `x, y` onto the route. Unknown routes and vehicles farther than
//! `route_tolerance` from their route are rejected and counted.

use std::collections::{HashMap, HashSet};
use std::path::Path;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use crate::game::BoxDims;
use crate::game::{
    advance_1d, advance_1d_capped, Action, AgentId, Environment, Game, Kinematics, TanhBox, Weights,
};
use crate::planner::control::{self, PathPoint, PurePursuitParams};
use crate::planner::decider::{Decided, Decider};
use crate::planner::envelope::{EnvelopeParams, Restriction};
use crate::planner::intentions::Intentions;
use crate::planner::manoeuvre::{self, LaneChangeHold};
use crate::planner::stitch::Stitcher;
use crate::road::{Highway, Route};
use crate::sim::planner::{ActionKind, Observed, Plan, PlannerConfig as SimPlannerConfig};
use crate::sim::scenario::{Scenario, SolverKind};
use crate::solve::{BestResponse, ContinuousPfo, ExactPfo, Solver, Status};
use crate::vehicle::{BicycleParams, LaneChoice, VehicleState as ModelState};

use super::args::{checks, ArgsError, ParamDecl, ParamValue, Params, Range};
use super::msgs::{self, PlannerStatus, PredictedTrajectory, VehicleBelief};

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
    /// Most agents put into one game (the ego and the nearest others).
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
        description: "most agents in one game (ego + nearest others)",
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
        description: "[m/s^2] firm but bounded brake of the fallback command, in (0, 3]",
        range: Range::above_zero(3.0),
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
        description: "[m/s] incoming vehicles faster than this are rejected",
        range: Range::above_zero(150.0),
        check: checks::positive,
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

fn check_decel(v: &ParamValue) -> Result<(), String> {
    match v.as_f64() {
        Some(x) if x.is_finite() && x > 0.0 && x <= 3.0 => Ok(()),
        _ => Err(format!(
            "must be in (0, 3] m/s^2 (the action bounds), got {v}"
        )),
    }
}

/// Solver names this build knows ("" = the scenario's, else `pfo`).
pub fn solver_names() -> &'static [&'static str] {
    &["pfo", "brd"]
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

// ---------------------------------------------------------------------------------------
// Input validation

/// Why an incoming vehicle was rejected.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Rejection {
    NonFinite,
    Implausible,
    DuplicateId,
    Oversized,
    Unsupported,
    UnknownRoute,
    OffRoute,
    /// `length` / `width` not within (0, [`MAX_BODY_LENGTH`]] / (0, [`MAX_BODY_WIDTH`]]
    /// (0, -0, negative, below [`MIN_BODY_SIZE`] such as denormals, or absurdly large).
    BadSize,
    /// `phi` beyond +-[`MAX_HEADING`] or `beta` beyond +-pi/2.
    BadHeading,
    /// Highway: `lane` beyond the road's lanes, or not the lane `y` lies in.
    BadLane,
    /// Highway: the reference point farther than [`OFF_ROAD_MARGIN`] lanes outside the road.
    OffRoad,
    /// `route` or `header.frame_id` longer than [`MAX_ROUTE_BYTES`] / [`MAX_FRAME_ID_BYTES`].
    LongString,
}

impl Rejection {
    pub const ALL: [Rejection; 12] = [
        Rejection::NonFinite,
        Rejection::Implausible,
        Rejection::DuplicateId,
        Rejection::Oversized,
        Rejection::Unsupported,
        Rejection::UnknownRoute,
        Rejection::OffRoute,
        Rejection::BadSize,
        Rejection::BadHeading,
        Rejection::BadLane,
        Rejection::OffRoad,
        Rejection::LongString,
    ];
    pub fn key(self) -> &'static str {
        match self {
            Rejection::NonFinite => "rejected_non_finite",
            Rejection::Implausible => "rejected_implausible",
            Rejection::DuplicateId => "rejected_duplicate_id",
            Rejection::Oversized => "rejected_oversized",
            Rejection::Unsupported => "rejected_unsupported",
            Rejection::UnknownRoute => "rejected_unknown_route",
            Rejection::OffRoute => "rejected_off_route",
            Rejection::BadSize => "rejected_bad_size",
            Rejection::BadHeading => "rejected_bad_heading",
            Rejection::BadLane => "rejected_bad_lane",
            Rejection::OffRoad => "rejected_off_road",
            Rejection::LongString => "rejected_long_string",
        }
    }
    /// Position in [`Rejection::ALL`].
    pub fn index(self) -> usize {
        self as usize
    }
}

/// \[m\] Smallest plausible body dimension. `VehicleState.msg` documents `length` and
/// `width` as required and `> 0` (no "0 = unknown", unlike `desired_speed`), so 0 and -0
/// are invalid; this floor also refuses denormals and other sizes no road user has.
pub const MIN_BODY_SIZE: f64 = 0.1;
/// \[m\] Longest plausible body (a long road train is about 25 m).
pub const MAX_BODY_LENGTH: f64 = 30.0;
/// \[m\] Widest plausible body (wide loads are about 4.5 m).
pub const MAX_BODY_WIDTH: f64 = 5.0;
/// \[rad\] Headings are accepted within +-2 pi (one turn either way: a sender that does not
/// wrap its yaw, or wraps it to [0, 2 pi), is still understood) and normalised to
/// (-pi, pi] as the .msg documents ([`normalized_heading`]); beyond that the number is
/// not a heading any sender meant and the vehicle is rejected.
pub const MAX_HEADING: f64 = 2.0 * std::f64::consts::PI;
/// \[lanes\] Highway: a vehicle whose reference point lies farther than this many lane widths
/// outside the road edges is not on this road (an ego there gets the fallback).
pub const OFF_ROAD_MARGIN: f64 = 0.5;
/// \[bytes\] Longest accepted `route` name.
pub const MAX_ROUTE_BYTES: usize = 64;
/// \[bytes\] Longest accepted `header.frame_id` (the `frame_id` parameter's limit: the ego's
/// is copied into every outgoing message when that parameter is empty).
pub const MAX_FRAME_ID_BYTES: usize = 256;

/// `phi` wrapped to (-pi, pi].
pub fn normalized_heading(phi: f64) -> f64 {
    use std::f64::consts::PI;
    let r = phi.rem_euclid(2.0 * PI); // [0, 2 pi)
    if r > PI {
        r - 2.0 * PI
    } else {
        r
    }
}

/// Checks one vehicle's numbers (the road-specific checks are [`Planner::locate`]'s);
/// `Err` names the first problem.
pub fn validate_vehicle(
    v: &msgs::VehicleState,
    cfg: &PlannerConfig,
) -> Result<(), (Rejection, String)> {
    let finite = [
        ("x", v.x),
        ("y", v.y),
        ("speed", v.speed),
        ("phi", v.phi),
        ("beta", v.beta),
        ("length", v.length),
        ("width", v.width),
    ];
    for (name, value) in finite {
        if !value.is_finite() {
            return Err((
                Rejection::NonFinite,
                format!("vehicle {}: {name} = {value}", v.id),
            ));
        }
    }
    if v.desired_speed.is_infinite() || v.desired_speed < 0.0 {
        return Err((
            Rejection::NonFinite,
            format!("vehicle {}: desired_speed = {}", v.id, v.desired_speed),
        ));
    }
    let reject = |kind: Rejection, what: String| Err((kind, format!("vehicle {}: {what}", v.id)));
    if v.route.len() > MAX_ROUTE_BYTES {
        return reject(
            Rejection::LongString,
            format!(
                "route name of {} bytes (max {MAX_ROUTE_BYTES})",
                v.route.len()
            ),
        );
    }
    if v.header.frame_id.len() > MAX_FRAME_ID_BYTES {
        return reject(
            Rejection::LongString,
            format!(
                "frame_id of {} bytes (max {MAX_FRAME_ID_BYTES})",
                v.header.frame_id.len()
            ),
        );
    }
    let implausible = |what: String| reject(Rejection::Implausible, what);
    if v.x.abs() > 1e7 || v.y.abs() > 1e7 {
        return implausible(format!("position ({}, {}) is outside +-1e7 m", v.x, v.y));
    }
    if v.speed < 0.0 || v.speed > cfg.max_speed {
        return implausible(format!(
            "speed {} m/s outside [0, {}]",
            v.speed, cfg.max_speed
        ));
    }
    if v.desired_speed > cfg.max_speed {
        return implausible(format!(
            "desired_speed {} m/s above {}",
            v.desired_speed, cfg.max_speed
        ));
    }
    if v.beta.abs() > std::f64::consts::FRAC_PI_2 || v.phi.abs() > MAX_HEADING {
        return reject(
            Rejection::BadHeading,
            format!(
                "phi {} rad beyond +-2 pi or beta {} rad beyond +-pi/2",
                v.phi, v.beta
            ),
        );
    }
    // NaN is already refused above; `!(a..=b).contains` also catches -0 (== 0 < MIN).
    if !(MIN_BODY_SIZE..=MAX_BODY_LENGTH).contains(&v.length)
        || !(MIN_BODY_SIZE..=MAX_BODY_WIDTH).contains(&v.width)
    {
        return reject(
            Rejection::BadSize,
            format!(
                "size {:e} x {:e} m outside [{MIN_BODY_SIZE}, {MAX_BODY_LENGTH}] x [{MIN_BODY_SIZE}, {MAX_BODY_WIDTH}]",
                v.length, v.width
            ),
        );
    }
    if v.lane < msgs::VehicleState::LANE_UNKNOWN {
        return reject(Rejection::BadLane, format!("lane index {}", v.lane));
    }
    Ok(())
}

/// Result of validating one `/traffic/vehicles` message.
#[derive(Debug, Clone, Default)]
pub struct Screened {
    pub accepted: Vec<msgs::VehicleState>,
    pub rejected: Vec<(Rejection, String)>,
}

// ---------------------------------------------------------------------------------------
// Decisions

/// The ego command of one decision.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Command {
    /// [m/s^2] within the action bounds.
    pub acceleration: f64,
    /// \[rad\] within the steering limit.
    pub steering_angle: f64,
    /// [m/s] expected speed after one decision period.
    pub speed: f64,
    pub lane_change: i8,
}

/// One planned decision (or fallback) ready to publish.
#[derive(Debug, Clone)]
pub struct Decision {
    pub command: Command,
    pub status: PlannerStatus,
    /// What the control loop tracks until the next decision.
    pub plan: EgoPlan,
}

/// The ego's plan between two decisions: its path and acceleration.
#[derive(Debug, Clone, PartialEq)]
pub struct EgoPlan {
    /// The planned path, every game sub-step from the decision's state (highway: the lane
    /// driver's rollout of the decision; route: poses along the route). Empty when the ego
    /// state was unusable.
    pub path: Vec<PathPoint>,
    /// [m/s^2] within the action bounds.
    pub acceleration: f64,
    pub lane_change: i8,
    /// [m/s] where positive accelerations stop (the ego's desired speed when the game's
    /// strategies saturate there, `GameConfig::saturate_at_desired`), so the commands between
    /// decisions do what the game predicted: accelerate to the desired speed, then hold it.
    pub speed_cap: Option<f64>,
}

impl EgoPlan {
    /// The acceleration to command at measured speed `v` for the next `dt` seconds: the
    /// plan's, a positive one reduced so the speed stops at [`EgoPlan::speed_cap`] (as the
    /// game's rollout does at each sub-step).
    pub fn acceleration_at(&self, v: f64, dt: f64) -> f64 {
        if v.is_finite() && dt > 0.0 {
            crate::game::capped_accel(v, self.acceleration, self.speed_cap, dt)
        } else {
            self.acceleration
        }
    }

    /// [m/s] the speed expected `dt` seconds from now at measured speed `v`, holding the
    /// plan's acceleration up to the cap (`Command.speed`).
    pub fn speed_after(&self, v: f64, dt: f64) -> f64 {
        advance_1d_capped(0.0, v.max(0.0), self.acceleration, self.speed_cap, dt).1
    }
}

fn lane_code(l: LaneChoice) -> i8 {
    match l {
        LaneChoice::Left => PredictedTrajectory::LANE_CHANGE_LEFT,
        LaneChoice::Keep => PredictedTrajectory::LANE_CHANGE_KEEP,
        LaneChoice::Right => PredictedTrajectory::LANE_CHANGE_RIGHT,
    }
}

fn model_state(v: &msgs::VehicleState) -> ModelState {
    ModelState {
        x: v.x,
        y: v.y,
        v: v.speed,
        phi: normalized_heading(v.phi),
        beta: v.beta,
    }
}

/// Highway: the vehicle is on the road (at most [`OFF_ROAD_MARGIN`] lane widths outside
/// its edges) and its `lane`, when given, is one of the road's and the one its position
/// lies in (the lane centre within half a lane width of the position).
fn on_the_road(road: &Highway, v: &msgs::VehicleState) -> Result<(), (Rejection, String)> {
    let d = road.to_frenet(v.x, v.y).d;
    let w = road.lane_width();
    let margin = OFF_ROAD_MARGIN * w;
    if !d.is_finite() || d < -margin || d > road.width() + margin {
        return Err((
            Rejection::OffRoad,
            format!(
                "vehicle {}: ({:.2}, {:.2}) is {d:.2} m from the right edge, off the {:.2} m wide road",
                v.id,
                v.x,
                v.y,
                road.width()
            ),
        ));
    }
    if v.lane == msgs::VehicleState::LANE_UNKNOWN {
        return Ok(());
    }
    if v.lane < 0 || v.lane as usize >= road.lanes() {
        return Err((
            Rejection::BadLane,
            format!(
                "vehicle {}: lane {} beyond the road's {} lanes",
                v.id,
                v.lane,
                road.lanes()
            ),
        ));
    }
    let off = d - road.lane_center(i64::from(v.lane));
    if off.abs() > 0.5 * w + 1e-9 {
        return Err((
            Rejection::BadLane,
            format!(
                "vehicle {}: lane {} disagrees with its position ({off:+.2} m from the lane centre, more than half a lane)",
                v.id, v.lane
            ),
        ));
    }
    Ok(())
}

/// A published `station` is used when its pose is this close to the published `x, y` \[m\].
pub const STATION_AGREEMENT: f64 = 0.1;

/// The node's planner: the library's decision core ([`Decider`]: tracks, beliefs, envelope,
/// game, solve) behind the validation and conversion of ROS messages. Its settings are
/// immutable: a parameter change builds a new one with [`Planner::reconfigure`] (road,
/// scenario, and the tracks and beliefs stay).
pub struct Planner {
    pub cfg: PlannerConfig,
    env: Environment,
    sim_cfg: SimPlannerConfig,
    /// What the scenario says about individual vehicles, by id (empty without a scenario).
    scenario_vehicles: Arc<HashMap<u32, ScenarioVehicle>>,
    /// The solver a scenario names (pfo without one); `solver: ""` means this one.
    default_kind: SolverKind,
    kind: SolverKind,
    /// Tracks and beliefs, fed by [`Planner::observe`] as states arrive and updated at each
    /// decision; shared with the planner a reconfiguration builds.
    decider: Arc<Tracking>,
    /// The ego's lane change in progress, from one decision to the next (shared with the
    /// planner a reconfiguration builds).
    manoeuvre: Arc<Mutex<LaneChangeHold>>,
    /// The ego's last plan, where its next game starts while it follows it
    /// ([`crate::planner::stitch`], as the simulator's ego; shared likewise).
    ego_plan: Arc<Mutex<Stitcher>>,
}

/// The decision core's state and the states that arrived since the last decision. Arrivals
/// are queued, not fed to the tracks at once: the decider is locked for a whole solve, and
/// the traffic reader must not wait for one. The queue is drained into the tracks at the
/// start of each decision.
struct Tracking {
    decider: Mutex<Decider>,
    arrivals: Mutex<std::collections::VecDeque<(f64, Observed)>>,
}

/// Arrivals kept between two decisions: 50 Hz x 0.5 s x 320 vehicles. Past it the oldest
/// go first (the tracks only get sparser).
const MAX_ARRIVALS: usize = 8000;

/// Locks that survive a panic elsewhere: a poisoned lock's state is still usable.
fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
}

fn new_decider(intentions: bool) -> Arc<Tracking> {
    Arc::new(Tracking {
        decider: Mutex::new(Decider::new(intentions.then(Intentions::default))),
        arrivals: Mutex::default(),
    })
}

/// A scenario's per-vehicle settings that shape the game the way `pgame simulate` plays it.
#[derive(Debug, Clone, Copy, PartialEq)]
struct ScenarioVehicle {
    /// Own speed-tracking and off-road weights (the pair weight is common: `weights.pair`).
    speed_weight: Option<f64>,
    off_road_weight: Option<f64>,
    /// As the ego: the speed weight it assumes for every other vehicle.
    assumed_others_speed_weight: Option<f64>,
}

/// Errors of one decision (answered with the fallback).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum DecideError {
    #[error("{0}")]
    Sim(#[from] crate::sim::SimError),
    #[error("ego state rejected: {0}")]
    BadEgo(String),
}

impl Planner {
    /// From the parameters; with `scenario` set, the road, game, strategy sets and solver
    /// come from that scenario file, exactly as `pgame simulate` plans.
    pub fn new(cfg: PlannerConfig) -> Result<Planner, ArgsError> {
        let bad = |name: &str, reason: String| ArgsError::BadParameter {
            name: name.into(),
            reason,
        };
        let (env, sim_cfg, default_kind, vehicles) = if cfg.scenario.is_empty() {
            let road = cfg.highway().map_err(|e| bad("road", e.to_string()))?;
            let mut sim_cfg = SimPlannerConfig::default();
            sim_cfg.game.horizon.dt = cfg.decision_period;
            (
                Environment::Highway(Arc::new(road)),
                sim_cfg,
                SolverKind::Pfo,
                HashMap::new(),
            )
        } else {
            let sc = Scenario::load(Path::new(&cfg.scenario))
                .map_err(|e| bad("scenario", e.to_string()))?;
            let env = sc
                .environment()
                .map_err(|e| bad("scenario", e.to_string()))?;
            let vehicles = sc
                .vehicles
                .iter()
                .map(|v| {
                    (
                        v.id,
                        ScenarioVehicle {
                            speed_weight: v.weights.map(|w| w.speed),
                            off_road_weight: v.weights.map(|w| w.off_road),
                            assumed_others_speed_weight: v.assumed_others_speed_weight,
                        },
                    )
                })
                .collect();
            (env, sc.planner_config(), sc.solver, vehicles)
        };
        let decider = new_decider(cfg.intentions);
        Self::with(cfg, env, sim_cfg, default_kind, Arc::new(vehicles), decider)
    }

    fn with(
        cfg: PlannerConfig,
        env: Environment,
        mut sim_cfg: SimPlannerConfig,
        default_kind: SolverKind,
        scenario_vehicles: Arc<HashMap<u32, ScenarioVehicle>>,
        decider: Arc<Tracking>,
    ) -> Result<Planner, ArgsError> {
        let kind =
            solver_kind(&cfg.solver, default_kind).ok_or_else(|| ArgsError::BadParameter {
                name: "solver".into(),
                reason: format!("unknown solver `{}`", cfg.solver),
            })?;
        if cfg.scenario.is_empty() {
            sim_cfg.game.horizon.steps = cfg.horizon_steps;
            // Without a scenario the node is our highway planner (the study's `pfo`,
            // `SimPlannerConfig::highway_safe`) whenever its envelope is on: real footprints
            // checked between samples, and accelerations that stop at the desired speed. With
            // `envelope.enabled: false` it is the paper's method (the fixed box at the
            // samples), as a scenario without `envelope:` is. Decided here, not in `new`, so a
            // live `envelope.enabled` write switches both together.
            let ours = cfg.envelope.is_some();
            sim_cfg.game.saturate_at_desired = ours;
            sim_cfg.tanh_box = if ours {
                TanhBox::footprints()
            } else {
                TanhBox::default()
            };
        }
        // The game's bicycle is the ego's (`vehicle.*`; the model is common to all agents).
        sim_cfg.game.bicycle = cfg.bicycle;
        sim_cfg.envelope = cfg.envelope;
        // The node picks the players itself (interaction_range, max_agents).
        sim_cfg.range = None;
        Ok(Planner {
            cfg,
            env,
            sim_cfg,
            scenario_vehicles,
            default_kind,
            kind,
            decider,
            manoeuvre: Arc::default(),
            ego_plan: Arc::default(),
        })
    }

    /// The same road and scenario with new (validated) parameters. Fails, naming the
    /// parameter, when they cannot apply (a read-only one changed, an unknown solver).
    pub fn reconfigure(&self, cfg: PlannerConfig) -> Result<Planner, ArgsError> {
        for (name, same) in [
            (
                "decision_period",
                cfg.decision_period == self.cfg.decision_period,
            ),
            ("scenario", cfg.scenario == self.cfg.scenario),
            (
                "road",
                (cfg.lanes, cfg.lane_width, cfg.road_length)
                    == (self.cfg.lanes, self.cfg.lane_width, self.cfg.road_length),
            ),
        ] {
            if !same {
                return Err(ArgsError::BadParameter {
                    name: name.into(),
                    reason: "cannot change while the node runs".into(),
                });
            }
        }
        // Switching intentions on starts from no tracks; switching off drops them.
        let decider = if cfg.intentions == self.cfg.intentions {
            Arc::clone(&self.decider)
        } else {
            new_decider(cfg.intentions)
        };
        let mut p = Self::with(
            cfg,
            self.env.clone(),
            self.sim_cfg.clone(),
            self.default_kind,
            self.scenario_vehicles.clone(),
            decider,
        )?;
        p.manoeuvre = Arc::clone(&self.manoeuvre);
        p.ego_plan = Arc::clone(&self.ego_plan);
        Ok(p)
    }

    /// Queues accepted states that arrived at `t` seconds (node clock) for the tracks (no-op
    /// without intentions); the next decision records them. A state that does not advance
    /// its vehicle's track is refused there.
    pub fn observe(&self, vehicles: &[msgs::VehicleState], t: f64) {
        if !self.cfg.intentions || !t.is_finite() {
            return;
        }
        let seen: Vec<(f64, Observed)> = vehicles
            .iter()
            .filter_map(|v| {
                let k = self.locate(v).ok()?;
                Some((t, self.observed(v, k, self.cfg.default_desired_speed)))
            })
            .collect();
        let mut queue = lock(&self.decider.arrivals);
        queue.extend(seen);
        let excess = queue.len().saturating_sub(MAX_ARRIVALS);
        queue.drain(..excess);
    }

    /// Forgets what earlier decisions carry over, every track and belief and the lane change
    /// in progress (a new episode: the clock went backwards).
    pub fn reset_episode(&self) {
        lock(&self.decider.arrivals).clear();
        lock(&self.decider.decider).reset();
        *self.manoeuvre.lock().unwrap_or_else(|p| p.into_inner()) = LaneChangeHold::default();
        lock(&self.ego_plan).clear();
    }

    /// Name of the solver in use (`pfo`, `brd`).
    pub fn solver_name(&self) -> &'static str {
        self.kind.name()
    }

    /// Whether the game is played on an intersection (route vehicles).
    pub fn is_intersection(&self) -> bool {
        matches!(self.env, Environment::Intersection(_))
    }

    /// The configured solver with an optional wall-clock budget (every solver is anytime).
    fn solver(&self, budget: Option<Duration>) -> Box<dyn Solver> {
        let exact = ExactPfo {
            time_budget: budget,
            ..ExactPfo::default()
        };
        match (self.kind, self.sim_cfg.actions.kind) {
            (SolverKind::Pfo, ActionKind::Finite) => Box::new(exact),
            (SolverKind::Pfo, ActionKind::Continuous) => Box::new(ContinuousPfo {
                exact,
                time_budget: budget,
                ..ContinuousPfo::default()
            }),
            (SolverKind::Brd, _) => Box::new(BestResponse {
                time_budget: budget,
                ..BestResponse::default()
            }),
        }
    }

    fn road(&self) -> Option<&Highway> {
        match &self.env {
            Environment::Highway(r) => Some(r),
            Environment::Intersection(_) => None,
        }
    }

    /// The vehicle's state as the game sees it: the bicycle state on a highway; on an
    /// intersection its route and the station along it (see the module documentation).
    pub fn locate(&self, v: &msgs::VehicleState) -> Result<Kinematics, (Rejection, String)> {
        match &self.env {
            Environment::Highway(road) => {
                if v.route.is_empty() {
                    on_the_road(road, v)?;
                    Ok(Kinematics::Highway(model_state(v)))
                } else {
                    Err((
                        Rejection::Unsupported,
                        format!(
                            "vehicle {}: route `{}` given, but the planner plays a highway game",
                            v.id, v.route
                        ),
                    ))
                }
            }
            Environment::Intersection(ix) => {
                if v.route.is_empty() {
                    return Err((
                        Rejection::Unsupported,
                        format!(
                            "vehicle {}: no route, but the planner plays an intersection game",
                            v.id
                        ),
                    ));
                }
                let route = ix.route_by_name(&v.route).map_err(|_| {
                    let known: Vec<String> = ix.routes().iter().map(|r| r.name()).collect();
                    (
                        Rejection::UnknownRoute,
                        format!(
                            "vehicle {}: unknown route `{}` (known: {})",
                            v.id,
                            v.route,
                            known.join(", ")
                        ),
                    )
                })?;
                let s = self.station_on(&route, v)?;
                Ok(Kinematics::Route {
                    route,
                    s,
                    v: v.speed,
                })
            }
        }
    }

    fn station_on(
        &self,
        route: &Route,
        v: &msgs::VehicleState,
    ) -> Result<f64, (Rejection, String)> {
        let near = |s: f64| {
            let p = route.path.pose(s);
            (p.x - v.x).hypot(p.y - v.y)
        };
        if v.station.is_finite() && near(v.station) <= STATION_AGREEMENT {
            return Ok(v.station);
        }
        let p = route.path.project(v.x, v.y);
        let off = near(p.s);
        if p.s.is_finite() && off <= self.cfg.route_tolerance {
            Ok(p.s)
        } else {
            Err((
                Rejection::OffRoute,
                format!(
                    "vehicle {}: ({:.2}, {:.2}) is {off:.2} m off route `{}` (route_tolerance {} m)",
                    v.id,
                    v.x,
                    v.y,
                    route.name(),
                    self.cfg.route_tolerance
                ),
            ))
        }
    }

    /// Validates one vehicle completely: numbers, then road (route, station).
    pub fn check(&self, v: &msgs::VehicleState) -> Result<(), (Rejection, String)> {
        validate_vehicle(v, &self.cfg)?;
        self.locate(v).map(|_| ())
    }

    /// Validates a traffic array: an array longer than `max_vehicles` is rejected whole;
    /// each vehicle is checked ([`Planner::check`]); the second and later vehicles with an
    /// id already seen (or the ego's id) are rejected.
    pub fn screen(&self, vehicles: &[msgs::VehicleState], ego_id: Option<u32>) -> Screened {
        let mut out = Screened::default();
        if vehicles.len() > self.cfg.max_vehicles {
            out.rejected = vehicles
                .iter()
                .map(|v| {
                    (
                        Rejection::Oversized,
                        format!(
                            "vehicle {}: array of {} exceeds max_vehicles {}",
                            v.id,
                            vehicles.len(),
                            self.cfg.max_vehicles
                        ),
                    )
                })
                .collect();
            return out;
        }
        let mut seen: HashSet<u32> = HashSet::new();
        if let Some(e) = ego_id {
            seen.insert(e);
        }
        for v in vehicles {
            if let Err(r) = self.check(v) {
                out.rejected.push(r);
            } else if !seen.insert(v.id) {
                out.rejected.push((
                    Rejection::DuplicateId,
                    format!("vehicle {}: id already used in this scene", v.id),
                ));
            } else {
                out.accepted.push(v.clone());
            }
        }
        out
    }

    /// The game's view of a vehicle: the `weights.*` parameters, except the speed and
    /// off-road weights a scenario gives this vehicle id (the pair weight is common).
    /// The ego's speed cap in its own rollouts: its desired speed (as the game assumes it)
    /// when the strategies saturate there, else none.
    fn ego_speed_cap(&self, ego: &msgs::VehicleState) -> Option<f64> {
        self.sim_cfg.game.saturate_at_desired.then(|| {
            ego.known_desired_speed()
                .unwrap_or(self.cfg.ego_desired_speed)
        })
    }

    fn observed(&self, v: &msgs::VehicleState, kinematics: Kinematics, desired: f64) -> Observed {
        let mut weights = self.cfg.weights;
        if let Some(sv) = self.scenario_vehicles.get(&v.id) {
            weights.speed = sv.speed_weight.unwrap_or(weights.speed);
            weights.off_road = sv.off_road_weight.unwrap_or(weights.off_road);
        }
        Observed {
            id: AgentId(v.id),
            kinematics,
            desired_speed: v.known_desired_speed().unwrap_or(desired),
            weights,
            dims: v.footprint(),
            believed_player: false,
        }
    }

    /// One decision at `now` (s, node clock) for `ego` among the (validated) `others`,
    /// through the library's decision core ([`Decider::decide`]): beliefs updated, vehicles
    /// believed not to play held to their predictions, the envelope applied, the lane-change
    /// hold, the configured solver. With a `deadline`, the solver stops there and returns
    /// the best solution found so far (flagged `budget_exceeded`).
    pub fn decide(
        &self,
        ego: &msgs::VehicleState,
        others: &[msgs::VehicleState],
        now: f64,
        deadline: Option<Instant>,
    ) -> Result<Decision, DecideError> {
        validate_vehicle(ego, &self.cfg).map_err(|(_, why)| DecideError::BadEgo(why))?;
        let ego_kin = self
            .locate(ego)
            .map_err(|(_, why)| DecideError::BadEgo(why))?;
        let range = self.cfg.interaction_range;
        let mut near: Vec<(f64, &msgs::VehicleState)> = others
            .iter()
            .filter(|o| o.id != ego.id)
            .map(|o| ((o.x - ego.x).hypot(o.y - ego.y), o))
            .filter(|(d, _)| range <= 0.0 || *d <= range)
            .collect();
        near.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.id.cmp(&b.1.id)));
        near.truncate(self.cfg.max_agents.saturating_sub(1));
        let mut me_observed = self.observed(ego, ego_kin.clone(), self.cfg.ego_desired_speed);
        me_observed.dims = self.cfg.ego_dims;
        let reference_speed = me_observed.desired_speed;
        let mut observed = vec![me_observed];
        let mut announced: HashSet<AgentId> = HashSet::new();
        for (_, v) in &near {
            // Screened on arrival; a vehicle the current parameters refuse is left out.
            if let Ok(k) = self.locate(v) {
                observed.push(self.observed(v, k, self.cfg.default_desired_speed));
                if v.known_desired_speed().is_some() {
                    announced.insert(AgentId(v.id));
                }
            }
        }
        // An ego with a belief about the others (a scenario's `assumed_others_speed_weight`)
        // plays the game it believes in, as its `ne` behaviour in the simulator does.
        if let Some(w) = self
            .scenario_vehicles
            .get(&ego.id)
            .and_then(|sv| sv.assumed_others_speed_weight)
        {
            for o in observed.iter_mut().skip(1) {
                o.weights.speed = w;
            }
        }
        let me = AgentId(ego.id);
        let budget = deadline.map(|d| d.saturating_duration_since(Instant::now()));
        let solver = self.solver(budget);
        let arrived = std::mem::take(&mut *lock(&self.decider.arrivals));
        let mut decider = lock(&self.decider.decider);
        for (t, o) in &arrived {
            // A refused sample (time did not advance) leaves the track as it was.
            let _ = decider.observe(*t, &self.env, o);
        }
        // The game starts from the ego's last plan while it follows it (trajectory
        // stitching); the envelope, inside the decision core, judges the measured `ego`.
        let (start, stitched) = self.ego_start(ego, now);
        let decided = decider.decide(
            &self.env,
            &self.sim_cfg,
            now,
            me,
            &observed,
            // An announced desired speed is kept; the others' are estimated from the tracks.
            &|id| announced.contains(&id),
            // Stitched, the game starts where its own lane-change law has the ego and decides
            // as freely as for the lane driver; re-planned from a measurement, the change in
            // progress is held (as the simulator's ego does, `World::shape_ego_game`).
            &|game| {
                if stitched {
                    manoeuvre::with_own_start(&game, me, model_state(&start))
                        .map_err(|source| crate::sim::SimError::Game { id: me.0, source })
                } else {
                    self.hold_manoeuvre(game, me, &start)
                }
            },
            solver.as_ref(),
        )?;
        self.remember_manoeuvre(&start, &decided.plan.action);
        let mut d = self.decision_from(&decided.game, &decided.plan, ego, &start, &ego_kin);
        if let Some(road) = self.road() {
            // The plan the next decision stitches to: the lane driver from where this one
            // started, at the control step, for two decision periods.
            let step = 1.0 / self.cfg.control_rate;
            let period = self.cfg.decision_period;
            let state = model_state(&start);
            let action = &decided.plan.action;
            let game = &self.sim_cfg.game;
            lock(&self.ego_plan).record(road, game, now, &state, action, step, 2.0 * period);
        }
        d.status.reference_speed = reference_speed;
        d.status.beliefs = belief_messages(&decided);
        Ok(d)
    }

    /// The ego's state its game starts from at `now` (s, node clock), and whether it is
    /// stitched: on a highway its last plan's state while `ego` (measured) is within the
    /// tolerance of it ([`Stitcher::start`]), `ego` otherwise.
    fn ego_start(&self, ego: &msgs::VehicleState, now: f64) -> (msgs::VehicleState, bool) {
        let Some(road) = self.road() else {
            return (ego.clone(), false);
        };
        let start = lock(&self.ego_plan).start(road, now, &model_state(ego));
        if !start.stitched {
            return (ego.clone(), false);
        }
        let s = start.state;
        let stitched = msgs::VehicleState {
            x: s.x,
            y: s.y,
            speed: s.v,
            phi: s.phi,
            ..ego.clone()
        };
        (stitched, true)
    }

    /// The decision's messages and plan: `ego` as measured (the command's steering tracks
    /// the plan from it), `start` as the game started (the plan and the target lane).
    fn decision_from(
        &self,
        game: &Game,
        plan: &Plan,
        ego: &msgs::VehicleState,
        start: &msgs::VehicleState,
        ego_kin: &Kinematics,
    ) -> Decision {
        let sol = &plan.solution;
        let (command, ego_plan) = self.plan_for(ego, start, ego_kin, &plan.action);
        let (target_lane, route) = self.target_of(start, ego_kin, &plan.action);
        let envelope = plan.envelope.as_ref();
        let dt = self.sim_cfg.game.horizon.dt;
        let mut predictions: Vec<PredictedTrajectory> = game
            .agents()
            .iter()
            .enumerate()
            .zip(&sol.profile)
            .map(|((i, a), act)| {
                let traj = game.rollout(i, act);
                PredictedTrajectory {
                    id: a.id.0,
                    acceleration: act.accel,
                    lane_change: lane_code(act.lane),
                    dt,
                    x: traj.iter().map(|p| p.x).collect(),
                    y: traj.iter().map(|p| p.y).collect(),
                    speed: traj.iter().map(|p| p.v).collect(),
                    phi: traj.iter().map(|p| p.phi).collect(),
                }
            })
            .collect();
        if let Some(k) = predictions.iter().position(|p| p.id == ego.id) {
            predictions[..=k].rotate_right(1);
        }
        let gap = sol.optimality_gap();
        let status = PlannerStatus {
            manoeuvre: manoeuvre_name(&plan.action, self.is_intersection()),
            acceleration: command.acceleration,
            steering_angle: command.steering_angle,
            lane_change: command.lane_change,
            solver: self.solver_name().to_string(),
            solver_status: status_name(sol.status).to_string(),
            potential: sol.potential,
            ne_gap: sol.max_ne_gap(),
            num_agents: game.n() as u32,
            iterations: u32::try_from(sol.iterations).unwrap_or(u32::MAX),
            budget_exceeded: sol.status == Status::BudgetExhausted,
            optimality_gap: if gap.is_nan() { f64::INFINITY } else { gap },
            target_lane,
            route,
            envelope_bound: envelope.is_some_and(|r| r.bound),
            envelope_binding_ids: envelope
                .map(|r| r.binding.iter().map(|b| b.by.0).collect())
                .unwrap_or_default(),
            envelope_rules: envelope.map(rule_names).unwrap_or_default(),
            predictions,
            ..Default::default()
        };
        Decision {
            command,
            status,
            plan: ego_plan,
        }
    }

    /// The game with the ego's set restricted by the lane change in progress
    /// ([`LaneChangeHold::restrict`]): finished or aborted, not extended to a third lane.
    fn hold_manoeuvre(
        &self,
        game: Game,
        me: AgentId,
        ego: &msgs::VehicleState,
    ) -> Result<Game, crate::sim::SimError> {
        let (Some(road), Some(i)) = (self.road(), game.index_of(me)) else {
            return Ok(game);
        };
        let hold = *self.manoeuvre.lock().unwrap_or_else(|p| p.into_inner());
        let Some(held) = hold.restrict(road, &model_state(ego), &game.agents()[i].actions) else {
            return Ok(game);
        };
        manoeuvre::with_own_actions(&game, me, held)
            .map_err(|source| crate::sim::SimError::Game { id: me.0, source })
    }

    /// Remembers the lane change `action` starts, continues or aborts from `ego`'s state
    /// ([`LaneChangeHold::record`]).
    fn remember_manoeuvre(&self, ego: &msgs::VehicleState, action: &Action) {
        if let Some(road) = self.road() {
            let mut hold = self.manoeuvre.lock().unwrap_or_else(|p| p.into_inner());
            hold.record(road, &model_state(ego), action);
        }
    }

    /// The lane the action drives to (highway) or the ego's route (intersection).
    fn target_of(
        &self,
        ego: &msgs::VehicleState,
        kinematics: &Kinematics,
        action: &Action,
    ) -> (i32, String) {
        match (self.road(), kinematics) {
            (Some(road), _) => {
                let d = road.to_frenet(ego.x, ego.y).d;
                let current = road.lane_of(d).clamp(0, road.lanes() as i64 - 1);
                let lane = current + action.lane.delta();
                (
                    i32::try_from(lane).unwrap_or(PlannerStatus::NO_LANE),
                    String::new(),
                )
            }
            (None, Kinematics::Route { route, .. }) => (PlannerStatus::NO_LANE, route.name()),
            (None, Kinematics::Highway(_)) => (PlannerStatus::NO_LANE, String::new()),
        }
    }

    /// The ego's planned path for `action` from its state: on a highway the game's rollout
    /// at its sub-step (what the game predicted for the ego, densely); on a route the poses
    /// along the route at the same instants.
    pub fn path_for(
        &self,
        ego: &msgs::VehicleState,
        kinematics: &Kinematics,
        action: &Action,
    ) -> Vec<PathPoint> {
        let game = &self.sim_cfg.game;
        match (self.road(), kinematics) {
            (Some(road), _) => control::highway_path(
                road,
                game,
                &model_state(ego),
                action,
                None,
                self.ego_speed_cap(ego),
            ),
            (None, Kinematics::Route { route, s, v }) => {
                let h = game.horizon;
                let sub = h.dt / h.substeps as f64;
                let (mut s, mut v) = (*s, *v);
                let mut out = Vec::with_capacity(h.steps * h.substeps + 1);
                for k in 0..=h.steps * h.substeps {
                    if k > 0 {
                        (s, v) = advance_1d(s, v, action.accel, sub);
                    }
                    let p = route.path.pose(s);
                    out.push(PathPoint {
                        x: p.x,
                        y: p.y,
                        heading: p.heading,
                        v,
                        t: k as f64 * sub,
                    });
                }
                out
            }
            (None, Kinematics::Highway(_)) => Vec::new(),
        }
    }

    /// The command of a decision and the plan the control loop then tracks.
    /// `ego` as measured, `start` where the decision started (the path starts there).
    fn plan_for(
        &self,
        ego: &msgs::VehicleState,
        start: &msgs::VehicleState,
        kinematics: &Kinematics,
        action: &Action,
    ) -> (Command, EgoPlan) {
        let mut command = self.command_for(ego, kinematics, action);
        let path = self.path_for(start, kinematics, action);
        let plan = EgoPlan {
            path,
            acceleration: command.acceleration,
            lane_change: command.lane_change,
            speed_cap: self.ego_speed_cap(ego),
        };
        command.acceleration = plan.acceleration_at(ego.speed, 1.0 / self.cfg.control_rate);
        command.speed = plan.speed_after(ego.speed, self.sim_cfg.game.horizon.dt);
        if self.road().is_some() {
            if let Some(steer) = self.track(&plan, ego) {
                command.steering_angle = steer;
            }
        }
        (command, plan)
    }

    /// Highway: the steering (rad) that tracks `plan` from the ego state now (pure pursuit,
    /// [`crate::planner::control`]); route: the steering that follows the route's curvature
    /// at the ego's station. `None` when the state is unusable or the plan has no path.
    pub fn track(&self, plan: &EgoPlan, ego: &msgs::VehicleState) -> Option<f64> {
        validate_vehicle(ego, &self.cfg).ok()?;
        let bike = &self.sim_cfg.game.bicycle;
        match &self.env {
            Environment::Highway(_) => {
                control::pure_pursuit(&plan.path, &model_state(ego), bike, &self.cfg.pursuit)
            }
            Environment::Intersection(_) => {
                let k = self.locate(ego).ok()?;
                Some(
                    self.command_for(ego, &k, &Action::keep(plan.acceleration))
                        .steering_angle,
                )
            }
        }
    }

    /// The command at a control tick between decisions: the plan's acceleration, the
    /// tracking steering from the latest ego state, at most `max_steer_rate * dt` away from
    /// the previous command's steering. `None` when nothing can be tracked.
    pub fn control_command(
        &self,
        plan: &EgoPlan,
        ego: &msgs::VehicleState,
        previous_steer: f64,
        dt: f64,
    ) -> Option<Command> {
        let steer = self.track(plan, ego)?;
        let step = self.cfg.max_steer_rate * dt;
        let steer = previous_steer + (steer - previous_steer).clamp(-step, step);
        Some(Command {
            acceleration: plan.acceleration_at(ego.speed, dt),
            steering_angle: steer,
            speed: plan.speed_after(ego.speed, self.sim_cfg.game.horizon.dt),
            lane_change: plan.lane_change,
        })
    }

    /// The command that starts `action` from `ego`'s state now: its acceleration (clamped
    /// to the action bounds) and the steering the lane driver gives at this instant, or on
    /// a route the steering that follows the route's curvature here (the kinematic
    /// bicycle's slip `asin(l_r kappa)`, as the lane driver's feed-forward on curved roads).
    pub fn command_for(
        &self,
        ego: &msgs::VehicleState,
        kinematics: &Kinematics,
        action: &Action,
    ) -> Command {
        let s = model_state(ego);
        let bike = &self.sim_cfg.game.bicycle;
        let steer = match (self.road(), kinematics) {
            (Some(road), _) => {
                let f = road.to_frenet(s.x, s.y);
                let mut driver = crate::vehicle::LaneDriver::start(road, f.d, action.lane);
                driver.steer(road, bike, &self.sim_cfg.game.steering, &s)
            }
            (None, Kinematics::Route { route, s, .. }) => {
                let kappa = route.path.pose(*s).curvature;
                if kappa == 0.0 {
                    0.0
                } else {
                    bike.steer_for_slip((bike.lr * kappa).clamp(-1.0, 1.0).asin())
                }
            }
            (None, Kinematics::Highway(_)) => 0.0,
        };
        let (lo, hi) = self.accel_bounds();
        let accel = if action.accel.is_finite() {
            action.accel.clamp(lo, hi)
        } else {
            lo
        };
        let (_, speed) = advance_1d(0.0, s.v.max(0.0), accel, self.sim_cfg.game.horizon.dt);
        Command {
            acceleration: accel,
            steering_angle: if steer.is_finite() {
                steer.clamp(-bike.max_steer, bike.max_steer)
            } else {
                0.0
            },
            speed,
            lane_change: lane_code(action.lane),
        }
    }

    /// [m/s^2] the action bounds: the strategy set's, within the paper's [-3, 3].
    pub fn accel_bounds(&self) -> (f64, f64) {
        let a = &self.sim_cfg.actions;
        let (lo, hi) = match a.kind {
            ActionKind::Continuous => (a.accel_min, a.accel_max),
            ActionKind::Finite => a
                .accelerations
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &x| {
                    (l.min(x), h.max(x))
                }),
        };
        let (lo, hi) = (lo.max(-3.0), hi.min(3.0));
        let (lo, hi) = if lo <= hi { (lo, hi) } else { (-3.0, 3.0) };
        // The envelope's minimal-risk action brakes at `ego_brake`, beyond the game's -3: a
        // command must be able to carry it, or the guarantee would not hold on the vehicle.
        match &self.sim_cfg.envelope {
            Some(e) => (lo.min(-e.ego_brake), hi),
            None => (lo, hi),
        }
    }

    /// The safe fallback: brake at `fallback_deceleration`, steer to hold the current lane
    /// or route (straight ahead if the ego state is unknown or unusable).
    pub fn fallback(&self, ego: Option<&msgs::VehicleState>, reason: &str) -> Decision {
        let action = Action::keep(-self.cfg.fallback_deceleration);
        // The ego no longer follows the last plan: the next decision starts afresh.
        lock(&self.ego_plan).clear();
        let located = ego.and_then(|e| {
            validate_vehicle(e, &self.cfg).ok()?;
            self.locate(e).ok().map(|k| (e, k))
        });
        let (command, plan) = match located {
            Some((e, k)) => self.plan_for(e, e, &k, &action),
            None => {
                let accel = action.accel.max(self.accel_bounds().0);
                (
                    Command {
                        acceleration: accel,
                        steering_angle: 0.0,
                        speed: 0.0,
                        lane_change: 0,
                    },
                    EgoPlan {
                        path: Vec::new(),
                        acceleration: accel,
                        lane_change: 0,
                        speed_cap: None,
                    },
                )
            }
        };
        Decision {
            command,
            plan,
            status: PlannerStatus {
                manoeuvre: "fallback_brake".into(),
                acceleration: command.acceleration,
                steering_angle: command.steering_angle,
                lane_change: 0,
                solver: self.solver_name().to_string(),
                solver_status: "not_run".into(),
                potential: f64::NAN,
                ne_gap: f64::NAN,
                optimality_gap: f64::NAN,
                fallback: true,
                fallback_reason: reason.to_string(),
                target_lane: PlannerStatus::NO_LANE,
                reference_speed: f64::NAN,
                ..Default::default()
            },
        }
    }
}

/// The beliefs about the vehicles in this decision's game, by id.
fn belief_messages(d: &Decided) -> Vec<VehicleBelief> {
    d.beliefs
        .iter()
        .filter(|b| d.vehicles.iter().any(|v| v.id == b.id))
        .map(|b| {
            let [p, f, c] = b.belief.probabilities;
            VehicleBelief {
                id: b.id.0,
                p_player: p,
                p_follower: f,
                p_constant_speed: c,
                most_likely: b.most_likely.name().to_string(),
                desired_speed: b.belief.desired_speed,
                updates: b.belief.updates,
                predicted: d.is_predicted(b.id),
                trusted: b.trusted,
            }
        })
        .collect()
}

/// The envelope's rule names ([`crate::planner::envelope::Rule::name`]), one per binding vehicle.
fn rule_names(r: &Restriction) -> Vec<String> {
    r.binding
        .iter()
        .map(|b| b.rule.name().to_string())
        .collect()
}

/// `keep_lane a=+1.0`, `change_left a=-2.0`, ...; on routes `follow_route a=+1.23`.
pub fn manoeuvre_name(a: &Action, route: bool) -> String {
    if route {
        return format!("follow_route a={:+.2}", a.accel);
    }
    let lane = match a.lane {
        LaneChoice::Left => "change_left",
        LaneChoice::Keep => "keep_lane",
        LaneChoice::Right => "change_right",
    };
    format!("{lane} a={:+.1}", a.accel)
}

pub fn status_name(s: Status) -> &'static str {
    match s {
        Status::Optimal => "optimal",
        Status::BudgetExhausted => "budget_exhausted",
        Status::Converged => "converged",
        Status::MaxIterations => "max_iterations",
        Status::LocalOptimum => "local_optimum",
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ros::args::{parse_ros_args, Params};

    fn cfg_with(args: &[&str]) -> PlannerConfig {
        let mut a = vec!["--ros-args", "-p", "max_vehicles:=4"];
        a.extend_from_slice(args);
        let args = parse_ros_args(a).expect("args");
        let mut p = Params::resolve(PLANNER_PARAMS, &args, "/", "pgame_planner").expect("params");
        apply_scenario_defaults(&mut p).expect("scenario");
        PlannerConfig::from_params(&p).expect("config")
    }

    fn cfg() -> PlannerConfig {
        cfg_with(&[])
    }

    fn car(id: u32, x: f64, lane: i64, speed: f64) -> msgs::VehicleState {
        msgs::VehicleState {
            id,
            x,
            y: (lane as f64 + 0.5) * 5.0,
            speed,
            length: 4.5,
            width: 1.8,
            lane: lane as i32,
            desired_speed: f64::NAN,
            station: f64::NAN,
            ..Default::default()
        }
    }

    const INTERSECTION: &str = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/params/scenarios/intersection.yaml"
    );

    fn on_route(p: &Planner, id: u32, route: &str, s: f64, speed: f64) -> msgs::VehicleState {
        let Environment::Intersection(ix) = &p.env else {
            panic!("not an intersection")
        };
        let r = ix.route_by_name(route).expect("route");
        let q = r.path.pose(s);
        msgs::VehicleState {
            id,
            x: q.x,
            y: q.y,
            speed,
            phi: q.heading,
            length: 4.5,
            width: 2.0,
            lane: msgs::VehicleState::LANE_UNKNOWN,
            route: route.into(),
            desired_speed: 5.0,
            station: s,
            ..Default::default()
        }
    }

    /// With a scenario, the node plays the game `pgame simulate` plays for the ego, including
    /// the ego's belief about the others (the cautious scenario): same first acceleration.
    #[test]
    fn the_ego_plays_the_scenarios_game_with_its_beliefs() {
        let file = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/params/scenarios/intersection_cautious.yaml"
        );
        let sc = crate::sim::Scenario::load(file).expect("scenario loads");
        assert!(sc
            .vehicles
            .iter()
            .any(|v| v.assumed_others_speed_weight.is_some()));
        let mut world = sc.build_world(Default::default()).expect("world");
        let start: Vec<msgs::VehicleState> = world
            .vehicles()
            .iter()
            .map(|v| {
                let crate::sim::Motion::Route { route, s, v: speed } = &v.motion else {
                    panic!("route vehicle")
                };
                let q = route.path.pose(*s);
                msgs::VehicleState {
                    id: v.id.0,
                    x: q.x,
                    y: q.y,
                    speed: *speed,
                    phi: q.heading,
                    length: v.dims.length,
                    width: v.dims.width,
                    lane: msgs::VehicleState::LANE_UNKNOWN,
                    route: route.name(),
                    desired_speed: v.desired_speed,
                    station: *s,
                    ..Default::default()
                }
            })
            .collect();
        world.step().expect("first step");
        let ego = world.index_of(AgentId(sc.ego)).expect("ego");
        let simulated = world.vehicles()[ego].action.accel;
        let scenario = format!("scenario:={file}");
        let p = Planner::new(cfg_with(&["-p", &scenario])).expect("planner");
        let me = start.iter().find(|v| v.id == sc.ego).expect("ego state");
        let d = p.decide(me, &start, 0.0, None).expect("decision");
        assert_eq!(d.command.acceleration, simulated);
    }

    #[test]
    fn shipped_params_file_states_the_defaults() {
        let file = concat!(env!("CARGO_MANIFEST_DIR"), "/params/planner.yaml");
        let args = parse_ros_args(["--ros-args", "--params-file", file]).expect("args");
        let from_file = Params::resolve(PLANNER_PARAMS, &args, "/", "pgame_planner").expect("file");
        let defaults = Params::resolve(
            PLANNER_PARAMS,
            &parse_ros_args(Vec::<String>::new()).expect("none"),
            "/",
            "pgame_planner",
        )
        .expect("defaults");
        assert_eq!(from_file, defaults);
    }

    #[test]
    fn budget_must_fit_in_the_period() {
        let args = parse_ros_args(["--ros-args", "-p", "time_budget:=0.6"]).expect("args");
        let p = Params::resolve(PLANNER_PARAMS, &args, "/", "n").expect("params");
        let e = PlannerConfig::from_params(&p).expect_err("too long");
        assert!(e.to_string().contains("`time_budget`"), "{e}");
    }

    #[test]
    fn a_scenario_sets_intentions_as_its_ego_plays_it() {
        assert!(cfg().intentions, "on without a scenario");
        let scenario = format!("scenario:={INTERSECTION}");
        // The paper's intersection ego plays without intentions: off, as `pgame simulate`.
        assert!(!cfg_with(&["-p", &scenario]).intentions);
        assert!(cfg_with(&["-p", &scenario, "-p", "intentions:=true"]).intentions);
    }

    #[test]
    fn a_scenario_sets_the_envelope_as_its_ego_plays_it() {
        // Without a scenario: on, with the highway limits.
        let c = cfg();
        assert_eq!(c.envelope, Some(EnvelopeParams::highway()));
        // The paper's intersection scenario has no ego envelope: off, as `pgame simulate`
        // plays it; switched on explicitly, the intersection limits apply.
        let scenario = format!("scenario:={INTERSECTION}");
        assert_eq!(cfg_with(&["-p", &scenario]).envelope, None);
        let on = cfg_with(&["-p", &scenario, "-p", "envelope.enabled:=true"]);
        assert_eq!(on.envelope, Some(EnvelopeParams::default()));
    }

    #[test]
    fn without_a_scenario_the_node_plays_the_highway_planner_while_its_envelope_is_on() {
        // An ego 2 m/s below its desired speed on an empty road: the highway planner's
        // strategies accelerate to the desired speed and hold it; the paper's hold one
        // acceleration for the whole horizon, so no predicted trajectory ends on it.
        let ego = car(0, 0.0, 1, 25.0);
        let desired = 27.0;
        let setting = format!("ego_desired_speed:={desired}");
        let ego_speeds = |p: &Planner| {
            let d = p.decide(&ego, &[], 0.0, None).expect("decision");
            d.status.predictions[0].speed.clone()
        };
        let ours = Planner::new(cfg_with(&["-p", &setting])).expect("planner");
        assert_eq!(ours.sim_cfg.tanh_box, TanhBox::footprints());
        let v = ego_speeds(&ours);
        assert!(v.iter().all(|&s| s <= desired + 1e-9), "{v:?}");
        assert!((v.last().unwrap() - desired).abs() < 1e-9, "{v:?}");
        // Its commands do the same: once the ego is at its desired speed the 20 Hz commands
        // stop accelerating, and its path's poses at the steps are the prediction's.
        let d = ours.decide(&ego, &[], 0.0, None).expect("decision");
        assert!(d.plan.acceleration > 0.0, "{}", d.plan.acceleration);
        assert_eq!(d.command.acceleration, d.plan.acceleration);
        let pred = &d.status.predictions[0];
        for (k, (x, y)) in pred.x.iter().zip(&pred.y).enumerate() {
            let q = d.plan.path[(k + 1) * 5];
            assert_eq!((q.x, q.y), (*x, *y), "step {k}");
        }
        let mut there = ego.clone();
        there.speed = desired;
        let c = ours
            .control_command(&d.plan, &there, 0.0, 0.05)
            .expect("command");
        assert_eq!((c.acceleration, c.speed), (0.0, desired));
        there.speed = desired - 0.01;
        let c = ours
            .control_command(&d.plan, &there, 0.0, 0.05)
            .expect("command");
        assert!((c.acceleration - 0.2).abs() < 1e-9, "{}", c.acceleration);
        // Switched off live: the paper's method, as a scenario without `envelope:` plays.
        let off = cfg_with(&["-p", &setting, "-p", "envelope.enabled:=false"]);
        let paper = ours.reconfigure(off).expect("reconfigure");
        assert_eq!(paper.sim_cfg.tanh_box, TanhBox::default());
        let v = ego_speeds(&paper);
        assert!((v.last().unwrap() - desired).abs() > 0.4, "{v:?}");
        // And on again.
        let again = paper
            .reconfigure(cfg_with(&["-p", &setting]))
            .expect("reconfigure");
        assert!(again.sim_cfg.game.saturate_at_desired);
    }

    #[test]
    fn a_scenario_supplies_weights_and_range_unless_set_explicitly() {
        let scenario = format!("scenario:={INTERSECTION}");
        let c = cfg_with(&["-p", &scenario]);
        let file = crate::sim::Scenario::load(INTERSECTION).expect("scenario loads");
        assert_eq!(c.weights.pair, file.weights.pair);
        assert_ne!(c.weights.pair, crate::game::Weights::default().pair);
        assert_eq!(c.interaction_range, 0.0, "no planning_range = no limit");
        let c = cfg_with(&["-p", &scenario, "-p", "weights.pair:=7.0"]);
        assert_eq!(c.weights.pair, 7.0);
        assert_eq!(c.weights.speed, 1.0);
    }

    #[test]
    fn screening_counts_each_kind_of_bad_vehicle() {
        let p = Planner::new(cfg()).expect("planner");
        let mut nan = car(2, 10.0, 1, 20.0);
        nan.x = f64::NAN;
        let mut inf = car(3, 10.0, 1, 20.0);
        inf.speed = f64::INFINITY;
        let fast = car(4, 10.0, 1, 500.0);
        let s = p.screen(&[car(1, 30.0, 0, 20.0), nan, inf, fast], Some(0));
        assert_eq!(s.accepted.len(), 1);
        let kinds: Vec<Rejection> = s.rejected.iter().map(|r| r.0).collect();
        assert_eq!(
            kinds,
            [
                Rejection::NonFinite,
                Rejection::NonFinite,
                Rejection::Implausible
            ]
        );

        let dup = p.screen(
            &[
                car(1, 30.0, 0, 20.0),
                car(1, 60.0, 2, 20.0),
                car(0, 5.0, 1, 1.0),
            ],
            Some(0),
        );
        assert_eq!(dup.accepted.len(), 1);
        assert!(dup.rejected.iter().all(|r| r.0 == Rejection::DuplicateId));

        let many: Vec<_> = (1..=5).map(|i| car(i, 10.0 * i as f64, 0, 20.0)).collect();
        let big = p.screen(&many, Some(0));
        assert!(big.accepted.is_empty());
        assert_eq!(big.rejected.len(), 5);
        assert!(big.rejected.iter().all(|r| r.0 == Rejection::Oversized));

        let mut routed = car(5, 10.0, 1, 20.0);
        routed.route = "south_straight".into();
        let r = p.screen(&[routed], Some(0));
        assert_eq!(r.rejected[0].0, Rejection::Unsupported);
    }

    /// The kind of `v`'s rejection by `p` (None: accepted).
    fn kind_of(p: &Planner, v: &msgs::VehicleState) -> Option<Rejection> {
        p.check(v).err().map(|e| e.0)
    }

    #[test]
    fn body_sizes_must_be_plausible_and_positive_as_the_msg_says() {
        let p = Planner::new(cfg()).expect("planner");
        let sized = |length: f64, width: f64| {
            let mut v = car(1, 10.0, 1, 20.0);
            (v.length, v.width) = (length, width);
            v
        };
        for (l, w) in [
            (0.0, 1.8),
            (-0.0, 1.8),
            (4.5, 0.0),
            (4.5, -0.0),
            (-4.5, 1.8),
            (5e-324, 1.8),
            (4.5, f64::MIN_POSITIVE / 2.0),
            (30.5, 1.8),
            (4.5, 5.01),
            (1e300, 1e300),
        ] {
            assert_eq!(
                kind_of(&p, &sized(l, w)),
                Some(Rejection::BadSize),
                "{l} x {w}"
            );
        }
        for (l, w) in [(4.5, 1.8), (30.0, 5.0), (MIN_BODY_SIZE, MIN_BODY_SIZE)] {
            assert_eq!(kind_of(&p, &sized(l, w)), None, "{l} x {w}");
        }
        // Accepted sizes reach the game unchanged (no silent default).
        assert_eq!(sized(12.0, 2.5).footprint().length, 12.0);
    }

    #[test]
    fn headings_are_normalised_within_one_turn_and_rejected_beyond() {
        use std::f64::consts::PI;
        let p = Planner::new(cfg()).expect("planner");
        let headed = |phi: f64, beta: f64| {
            let mut v = car(1, 10.0, 1, 20.0);
            (v.phi, v.beta) = (phi, beta);
            v
        };
        for (phi, beta) in [(4.0 * PI, 0.0), (-2.0 * PI - 1e-6, 0.0), (0.0, 1.6)] {
            assert_eq!(
                kind_of(&p, &headed(phi, beta)),
                Some(Rejection::BadHeading),
                "{phi} / {beta}"
            );
        }
        for phi in [PI, -PI, 1.5 * PI, 2.0 * PI, -2.0 * PI] {
            assert_eq!(kind_of(&p, &headed(phi, 0.0)), None, "{phi}");
        }
        assert_eq!(normalized_heading(PI), PI);
        assert_eq!(normalized_heading(-PI), PI);
        assert_eq!(normalized_heading(2.0 * PI), 0.0);
        assert!((normalized_heading(1.5 * PI) + 0.5 * PI).abs() < 1e-12);
        assert!((normalized_heading(-0.25) + 0.25).abs() < 1e-15);
        // The game sees the normalised heading.
        assert!((model_state(&headed(1.5 * PI, 0.0)).phi + 0.5 * PI).abs() < 1e-12);
    }

    #[test]
    fn lanes_must_be_the_roads_and_agree_with_y() {
        let p = Planner::new(cfg()).expect("planner");
        // The default road: 3 lanes of 5 m.
        let beyond = car(1, 10.0, 3, 20.0);
        let e = p.check(&beyond).unwrap_err();
        assert_eq!(e.0, Rejection::BadLane);
        assert!(e.1.contains("beyond the road's 3 lanes"), "{}", e.1);
        let mut negative = car(1, 10.0, 1, 20.0);
        negative.lane = -2;
        assert_eq!(kind_of(&p, &negative), Some(Rejection::BadLane));
        let mut wrong = car(1, 10.0, 1, 20.0);
        wrong.lane = 0; // y = 7.5 is lane 1's centre: 5 m from lane 0's
        let e = p.check(&wrong).unwrap_err();
        assert_eq!(e.0, Rejection::BadLane);
        assert!(e.1.contains("disagrees"), "{}", e.1);
        let mut edge = car(1, 10.0, 1, 20.0);
        edge.y = 7.5 + 2.5; // on the boundary: still half a lane
        assert_eq!(kind_of(&p, &edge), None);
        edge.y = 7.5 + 2.6;
        assert_eq!(kind_of(&p, &edge), Some(Rejection::BadLane));
        edge.lane = msgs::VehicleState::LANE_UNKNOWN; // derived from y: fine
        assert_eq!(kind_of(&p, &edge), None);
    }

    #[test]
    fn vehicles_off_the_road_are_rejected_and_an_ego_there_falls_back_with_the_reason() {
        let p = Planner::new(cfg()).expect("planner");
        let at = |y: f64| {
            let mut v = car(1, 10.0, 1, 20.0);
            (v.y, v.lane) = (y, msgs::VehicleState::LANE_UNKNOWN);
            v
        };
        for y in [1000.0, -2.6, 15.0 + 2.6, -1000.0] {
            assert_eq!(kind_of(&p, &at(y)), Some(Rejection::OffRoad), "y {y}");
        }
        for y in [-2.5, 0.0, 15.0, 17.5] {
            assert_eq!(kind_of(&p, &at(y)), None, "y {y}");
        }
        let mut ego = car(0, 0.0, 1, 25.0);
        (ego.y, ego.lane) = (1000.0, msgs::VehicleState::LANE_UNKNOWN);
        match p.decide(&ego, &[car(1, 40.0, 1, 20.0)], 0.0, None) {
            Err(DecideError::BadEgo(why)) => assert!(why.contains("off the"), "{why}"),
            other => panic!("an ego 1 km off the road was planned for: {other:?}"),
        }
    }

    #[test]
    fn long_routes_and_frame_ids_are_rejected() {
        let p = Planner::new(cfg()).expect("planner");
        let mut route = car(1, 10.0, 1, 20.0);
        route.route = "r".repeat(MAX_ROUTE_BYTES + 1);
        assert_eq!(kind_of(&p, &route), Some(Rejection::LongString));
        let mut frame = car(1, 10.0, 1, 20.0);
        frame.header.frame_id = "f".repeat(MAX_FRAME_ID_BYTES + 1);
        let e = p.check(&frame).unwrap_err();
        assert_eq!(e.0, Rejection::LongString);
        assert!(e.1.contains("frame_id of 257 bytes"), "{}", e.1);
        frame.header.frame_id = "f".repeat(MAX_FRAME_ID_BYTES);
        assert_eq!(kind_of(&p, &frame), None);
    }

    #[test]
    fn every_rejection_kind_has_its_own_diagnostics_key() {
        let keys: HashSet<&str> = Rejection::ALL.iter().map(|r| r.key()).collect();
        assert_eq!(keys.len(), Rejection::ALL.len());
        for (i, r) in Rejection::ALL.iter().enumerate() {
            assert_eq!(r.index(), i);
        }
    }

    #[test]
    fn a_decision_is_an_equilibrium_with_bounded_command() {
        let p = Planner::new(cfg()).expect("planner");
        let ego = car(0, 0.0, 1, 25.0);
        let others = [car(1, 25.0, 1, 20.0), car(2, -20.0, 0, 22.0)];
        let d = p.decide(&ego, &others, 0.0, None).expect("decision");
        assert_eq!(d.status.num_agents, 3);
        assert!(
            d.status.ne_gap.abs() < 1e-9,
            "exact solver: gap {}",
            d.status.ne_gap
        );
        assert!(!d.status.fallback && !d.status.budget_exceeded);
        assert_eq!(d.status.optimality_gap, 0.0);
        assert!((-3.0..=3.0).contains(&d.command.acceleration));
        assert!(d.command.steering_angle.abs() <= 20f64.to_radians() + 1e-12);
        assert_eq!(d.status.predictions.len(), 3);
        assert_eq!(d.status.predictions[0].x.len(), 8);
    }

    #[test]
    fn the_plan_is_the_egos_prediction_and_is_tracked_between_decisions() {
        let p = Planner::new(cfg()).expect("planner");
        let ego = car(0, 0.0, 1, 25.0);
        let d = p.decide(&ego, &[], 0.0, None).expect("decision");
        assert_eq!(d.status.lane_change, 0, "alone: keeps its lane");
        assert_eq!((d.status.target_lane, d.status.route.as_str()), (1, ""));
        assert_eq!(d.status.reference_speed, 30.0);
        assert!(!d.status.envelope_bound && d.status.envelope_binding_ids.is_empty());
        let pred = &d.status.predictions[0];
        assert_eq!(pred.id, 0);
        assert_eq!(d.plan.path.len(), 8 * 5 + 1);
        for (k, (x, y)) in pred.x.iter().zip(&pred.y).enumerate() {
            let q = d.plan.path[(k + 1) * 5];
            assert_eq!((q.x, q.y), (*x, *y), "step {k}");
        }
        // Between decisions the ego has drifted 0.3 m left of the path: the command steers
        // back right, at most max_steer_rate * dt from the previous command.
        let mut later = ego.clone();
        later.x += 5.0;
        later.y += 0.3;
        let c = p
            .control_command(&d.plan, &later, 0.0, 0.05)
            .expect("command");
        assert!(c.steering_angle < 0.0, "{}", c.steering_angle);
        assert!(
            c.steering_angle >= -0.5 * 0.05 - 1e-12,
            "{}",
            c.steering_angle
        );
        assert_eq!(c.acceleration, d.command.acceleration);
        let mut bad = later.clone();
        bad.x = f64::NAN;
        assert!(p.control_command(&d.plan, &bad, 0.0, 0.05).is_none());
    }

    #[test]
    fn an_ego_between_two_lanes_does_not_plan_a_third() {
        // The rule alone: with the safety envelope on, staying 20 m behind a car 10 m/s
        // slower is not RSS-safe, so the envelope leaves only the change on to lane 2, and
        // safety takes precedence over the rule (which then removes nothing).
        let p = Planner::new(cfg_with(&["-p", "envelope.enabled:=false"])).expect("planner");
        // 1.8 m past the boundary into lane 1 (0.7 m right of its centre), heading left, a
        // slow car ahead in lane 1, lane 2 free: going on to lane 2 would pay, but the change
        // under way (from lane 0) is finished or aborted first.
        let mut ego = car(0, 0.0, 1, 25.0);
        ego.y = 6.8;
        ego.phi = 0.1;
        let slow = [car(1, 20.0, 1, 15.0)];
        let d = p.decide(&ego, &slow, 0.0, None).expect("decision");
        assert_ne!(d.status.lane_change, 1, "{}", d.status.manoeuvre);
    }

    #[test]
    fn a_change_under_way_is_remembered_past_the_target_centre() {
        let cfg = cfg_with(&["-p", "envelope.enabled:=false"]);
        // A slow car ahead in lane 0, lanes 1 and 2 free: the ego changes to lane 1.
        let p = Planner::new(cfg.clone()).expect("planner");
        let ego = car(0, 0.0, 0, 25.0);
        let d = p
            .decide(&ego, &[car(1, 25.0, 0, 15.0)], 0.0, None)
            .expect("decision");
        assert_eq!(d.status.lane_change, 1, "{}", d.status.manoeuvre);
        assert_eq!(d.status.target_lane, 1);
        // A fast plant has overshot lane 1's centre by 1.6 m, still heading left, and a slow
        // car is now ahead in lane 1: without the memory the game goes on to lane 2 ...
        let mut past = car(0, 40.0, 1, 25.0);
        past.y = 9.1;
        past.phi = 0.05;
        let slow = [car(2, 65.0, 1, 15.0)];
        let fresh = Planner::new(cfg).expect("planner");
        let f = fresh.decide(&past, &slow, 0.5, None).expect("decision");
        assert_eq!(f.status.lane_change, 1, "{}", f.status.manoeuvre);
        // ... with it, the change to lane 1 is finished (or aborted), and survives a
        // reconfiguration.
        let p = p.reconfigure(p.cfg.clone()).expect("reconfigured");
        let h = p.decide(&past, &slow, 0.5, None).expect("decision");
        assert_ne!(h.status.lane_change, 1, "{}", h.status.manoeuvre);
        assert!(
            [0, 1].contains(&h.status.target_lane),
            "{}",
            h.status.target_lane
        );
    }

    #[test]
    fn a_decision_starts_from_the_last_plan_while_the_ego_follows_it() {
        let p = Planner::new(cfg_with(&["-p", "envelope.enabled:=false"])).expect("planner");
        let others = [car(1, 25.0, 0, 15.0)];
        let d = p
            .decide(&car(0, 0.0, 0, 25.0), &others, 0.0, None)
            .expect("decision");
        assert_eq!(d.status.lane_change, 1, "{}", d.status.manoeuvre);
        // Half a second on, 0.3 m to the right of where the plan has it: the game starts
        // from the plan (the lane driver at the control step, within centimetres of the
        // path at 0.5 s), the command steers the measured state onto the new path.
        let q = d.plan.path[5];
        let mut off = car(0, q.x, 0, q.v);
        (off.y, off.phi) = (q.y - 0.3, q.heading);
        let s = p.decide(&off, &others, 0.5, None).expect("decision");
        let start = s.plan.path[0];
        assert!((start.y - q.y).abs() < 0.05, "{start:?} vs {q:?}");
        assert!(s.command.steering_angle > 0.0, "back onto the path");
        // 2 m off: re-planned from the measurement.
        let mut far = off.clone();
        (far.x, far.y) = (q.x + 12.5, q.y - 2.0);
        let r = p.decide(&far, &others, 1.0, None).expect("decision");
        assert_eq!((r.plan.path[0].x, r.plan.path[0].y), (far.x, far.y));
    }

    #[test]
    fn fallback_brakes_and_holds_the_lane() {
        let p = Planner::new(cfg()).expect("planner");
        let ego = car(0, 0.0, 1, 25.0);
        let d = p.fallback(Some(&ego), "ego state stale");
        assert_eq!(d.command.acceleration, -3.0);
        assert!(d.command.steering_angle.abs() < 1e-6);
        assert!(d.status.fallback);
        let mut bad = ego.clone();
        bad.y = f64::NAN;
        let d = p.fallback(Some(&bad), "x");
        assert_eq!(d.command.steering_angle, 0.0);
    }

    #[test]
    fn reconfigure_keeps_the_road_and_refuses_read_only_changes() {
        let p = Planner::new(cfg()).expect("planner");
        let mut c = p.cfg.clone();
        c.solver = "brd".into();
        c.weights.pair = 9.0;
        let q = p.reconfigure(c).expect("live change");
        assert_eq!(q.solver_name(), "brd");
        assert_eq!(q.cfg.weights.pair, 9.0);
        let mut c = p.cfg.clone();
        c.lanes = 4;
        let e = p.reconfigure(c).err().expect("road is fixed");
        assert!(e.to_string().contains("`road`"), "{e}");
    }

    #[test]
    fn intersection_vehicles_are_located_on_their_routes() {
        let scenario = format!("scenario:={INTERSECTION}");
        let p = Planner::new(cfg_with(&["-p", &scenario])).expect("planner");
        assert!(p.is_intersection());
        // The published station is used when it agrees with x, y ...
        let v = on_route(&p, 1, "south_straight", 18.0, 5.0);
        match p.locate(&v) {
            Ok(Kinematics::Route { s, v, .. }) => assert_eq!((s, v), (18.0, 5.0)),
            other => panic!("{other:?}"),
        }
        // ... else x, y are projected onto the route.
        let mut w = v.clone();
        w.station = 0.0;
        w.x += 0.5;
        match p.locate(&w) {
            Ok(Kinematics::Route { s, .. }) => assert!((s - 18.0).abs() < 1e-9, "{s}"),
            other => panic!("{other:?}"),
        }
        let mut far = v.clone();
        far.station = f64::NAN;
        far.x += 5.0;
        assert_eq!(p.locate(&far).err().map(|e| e.0), Some(Rejection::OffRoute));
        let mut unknown = v.clone();
        unknown.route = "south_sideways".into();
        let e = p.locate(&unknown).expect_err("unknown");
        assert_eq!(e.0, Rejection::UnknownRoute);
        assert!(
            e.1.contains("south_sideways") && e.1.contains("north_left"),
            "{}",
            e.1
        );
        let mut none = v.clone();
        none.route.clear();
        assert_eq!(
            p.locate(&none).err().map(|e| e.0),
            Some(Rejection::Unsupported)
        );
    }

    #[test]
    fn intersection_decision_matches_the_simulators_game() {
        let scenario = format!("scenario:={INTERSECTION}");
        let p = Planner::new(cfg_with(&["-p", &scenario])).expect("planner");
        let ego = on_route(&p, 1, "south_straight", 18.0, 5.0);
        let others = [
            on_route(&p, 2, "north_left", 0.0, 5.0),
            on_route(&p, 3, "west_straight", 24.0, 5.0),
        ];
        let d = p.decide(&ego, &others, 0.0, None).expect("decision");
        assert_eq!(d.status.num_agents, 3);
        assert!(!d.status.fallback);
        assert!(d.status.manoeuvre.starts_with("follow_route"));
        assert_eq!(d.command.steering_angle, 0.0, "straight route");
        assert!((-3.0..=3.0).contains(&d.command.acceleration));
        let expect = (5.0 + d.command.acceleration * 0.5).max(0.0);
        assert!((d.command.speed - expect).abs() < 1e-12);
        assert_eq!(
            d.status.optimality_gap,
            f64::INFINITY,
            "continuous: no bound"
        );
        assert_eq!(d.status.solver_status, "local_optimum");
        assert!(!d.status.budget_exceeded);
        // On the left turn's arc the command steers left by the route's curvature.
        let turning = on_route(&p, 2, "north_left", 45.0, 5.0);
        let d = p.decide(&turning, &[], 0.0, None).expect("decision");
        assert!(
            d.command.steering_angle > 0.01,
            "{}",
            d.command.steering_angle
        );
    }

    #[test]
    fn a_tiny_budget_stops_the_continuous_game_with_its_best_point() {
        tiny_budget_on_the_intersection("pfo");
    }

    #[test]
    fn a_tiny_budget_stops_best_response_dynamics_where_they_are() {
        tiny_budget_on_the_intersection("brd");
    }

    fn tiny_budget_on_the_intersection(solver: &str) {
        let scenario = format!("scenario:={INTERSECTION}");
        let solver = format!("solver:={solver}");
        let p = Planner::new(cfg_with(&[
            "-p",
            &scenario,
            "-p",
            &solver,
            "-p",
            "max_agents:=24",
            "-p",
            "max_vehicles:=64",
        ]))
        .expect("planner");
        let ego = on_route(&p, 0, "south_straight", 30.0, 5.0);
        let routes = [
            "west_straight",
            "east_straight",
            "north_left",
            "north_straight",
        ];
        let others: Vec<_> = (1..24u32)
            .map(|i| {
                let r = routes[i as usize % routes.len()];
                on_route(&p, i, r, 6.0 * f64::from(i / 4), 4.0 + f64::from(i % 3))
            })
            .collect();
        let started = Instant::now();
        let d = p
            .decide(&ego, &others, 0.0, Some(started + Duration::from_millis(1)))
            .expect("decision");
        assert!(
            started.elapsed() < Duration::from_millis(400),
            "{:?}",
            started.elapsed()
        );
        assert_eq!(d.status.num_agents, 24);
        assert!(d.status.budget_exceeded, "{}", d.status.solver_status);
        assert!(d.status.potential.is_finite());
        assert!(
            d.command.acceleration.is_finite() && (-3.0..=3.0).contains(&d.command.acceleration)
        );
    }

    #[test]
    fn a_tiny_budget_still_gives_a_bounded_flagged_solution() {
        let p = Planner::new(cfg_with(&[
            "-p",
            "max_agents:=40",
            "-p",
            "max_vehicles:=64",
            "-p",
            "interaction_range:=0.0",
        ]))
        .expect("planner");
        let ego = car(0, 0.0, 1, 25.0);
        let others: Vec<_> = (1..40)
            .map(|i| {
                car(
                    i,
                    -150.0 + 8.0 * i as f64,
                    i64::from(i % 3),
                    20.0 + f64::from(i % 7),
                )
            })
            .collect();
        let started = Instant::now();
        let d = p
            .decide(&ego, &others, 0.0, Some(started + Duration::from_millis(2)))
            .expect("decision");
        let took = started.elapsed();
        assert!(took < Duration::from_millis(150), "{took:?}");
        assert!(!d.status.fallback);
        assert_eq!(d.status.num_agents, 40);
        assert!(d.status.budget_exceeded, "{}", d.status.solver_status);
        assert_eq!(d.status.solver_status, "budget_exhausted");
        assert!(d.status.optimality_gap >= 0.0);
        // Within the action bounds, or the envelope's minimal-risk braking.
        let (lo, hi) = p.accel_bounds();
        assert_eq!((lo, hi), (-6.0, 3.0));
        assert!(d.command.acceleration.is_finite() && (lo..=hi).contains(&d.command.acceleration));
        assert!(d.command.steering_angle.abs() <= 20f64.to_radians() + 1e-12);
    }

    /// The node's decision core keeps tracks and beliefs: a slower car ahead that keeps its
    /// speed while the game predicts it would speed up toward the assumed desired speed
    /// stops being believed a player, is held to its prediction, and its desired speed is
    /// estimated from what it does; all of it on `/planner/status`.
    #[test]
    fn a_car_that_ignores_the_game_is_believed_not_to_play_and_reported() {
        let run = |intentions: &str| {
            let p = Planner::new(cfg_with(&["-p", intentions])).expect("planner");
            let mut last = None;
            for k in 0..12 {
                let t = 0.5 * k as f64;
                let ego = car(1, 25.0 * t, 1, 25.0);
                let slow = car(2, 60.0 + 20.0 * t, 1, 20.0);
                p.observe(std::slice::from_ref(&slow), t);
                last = Some(p.decide(&ego, &[slow], t, None).expect("decision"));
            }
            last.expect("decided").status
        };
        let status = run("intentions:=true");
        let b = status
            .beliefs
            .iter()
            .find(|b| b.id == 2)
            .unwrap_or_else(|| panic!("no belief about car 2: {:?}", status.beliefs));
        assert_ne!(b.most_likely, "player", "{b:?}");
        assert!(b.p_player < 0.5, "{b:?}");
        assert!(b.predicted, "{b:?}");
        assert!(!b.trusted, "{b:?}");
        assert!(b.updates >= 5, "{b:?}");
        assert!((b.desired_speed - 20.0).abs() < 1.0, "{b:?}");
        let sum = b.p_player + b.p_follower + b.p_constant_speed;
        assert!((sum - 1.0).abs() < 1e-9, "{b:?}");
        // Without intentions the paper's planner: no beliefs, every vehicle a player.
        assert!(run("intentions:=false").beliefs.is_empty());
    }

    /// The other side: a car that does what the game predicted for it at the last decision
    /// (the acceleration of its `/planner/status` prediction) earns trust, and the status
    /// says so; trust never comes without *player* being likely.
    #[test]
    fn a_car_that_plays_the_predicted_equilibrium_is_reported_trusted() {
        let p = Planner::new(cfg_with(&["-p", "intentions:=true"])).expect("planner");
        let mut other = car(2, 40.0, 0, 24.0);
        let mut trusted_at = None;
        for k in 0..12 {
            let t = 0.5 * k as f64;
            let ego = car(1, 25.0 * t, 1, 25.0);
            p.observe(std::slice::from_ref(&other), t);
            let status = p
                .decide(&ego, std::slice::from_ref(&other), t, None)
                .expect("decision")
                .status;
            let b = status
                .beliefs
                .iter()
                .find(|b| b.id == 2)
                .expect("a belief about car 2");
            assert!(
                !b.trusted || (b.most_likely == "player" && b.p_player >= 0.8),
                "{b:?}"
            );
            if b.trusted && trusted_at.is_none() {
                trusted_at = Some(k);
            }
            let a = status
                .predictions
                .iter()
                .find(|q| q.id == 2)
                .map(|q| q.acceleration)
                .unwrap_or_else(|| panic!("no prediction for car 2: {:?}", status.predictions));
            other.x += other.speed * 0.5 + 0.5 * a * 0.25;
            other.speed += a * 0.5;
        }
        let k = trusted_at.expect("car 2 trusted at some decision");
        assert!(
            k >= 2,
            "trusted after {k} decisions, before two fitting updates"
        );
    }
}
