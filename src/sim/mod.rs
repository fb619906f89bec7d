//! Closed-loop simulation: the world, traffic behaviours, scenario files, episode logs.
//!
//! - [`World`] holds the vehicles (bicycle model with the lane driver on highways, 1-D motion
//!   along routes at intersections) and their [`Behaviour`]s; [`World::step`] advances one
//!   integration step (default 0.05 s), letting every behaviour decide every decision period
//!   (default 0.5 s) from the same snapshot (receding horizon), and detects collisions between
//!   oriented boxes.
//! - [`crate::planner::build::plan`] is "decide for one vehicle": build the game from its point of view,
//!   solve, take its own component. The `ne` behaviour and the ROS planner node both use it.
//! - [`Behaviour::Replay`] drives a vehicle along a given trajectory ([`replay`]): recorded
//!   traffic that does not react, and [`replay::tracks_from_log`] records a run's for it.
//! - [`Scenario`] parses and validates a scenario file and builds the world;
//!   [`run_episode`] runs it and [`Episode`] produces `summary.json` and `log.csv`.

pub mod behaviour;
pub mod log;
pub mod map_traffic;
pub mod recorded;
pub mod replay;
pub mod scenario;
pub mod traffic;
pub mod world;

pub use crate::planner::{
    build_game, plan, ActionConfig, ActionKind, Observed, Plan, PlannerConfig,
};
pub use crate::road::{BoxDims, OrientedBox};
pub use behaviour::{Behaviour, Controller, Decision, IdmParams, ScriptedAction};
pub use log::{run_episode, Episode, HardBrake, LaneChange, Summary, Timing, HARD_BRAKE};
pub use replay::{ReplayError, ReplaySample, ReplaySpec, Trajectory};
pub use scenario::{Scenario, ScenarioError, SolverKind};
pub use traffic::{IdmMobilParams, IdmModel, MobilParams};
pub use world::{
    Collision, DecisionRecord, Motion, PlanInfo, Pose, SimVehicle, StepRecord, VehicleRecord,
    World, WorldConfig,
};

use crate::error::{GameError, SolveError};
use thiserror::Error;

/// Why a simulation step (or a planner decision) failed.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum SimError {
    #[error("vehicle {id}: cannot build its game: {source}")]
    Game { id: u32, source: GameError },
    #[error("vehicle {id}: solver failed: {source}")]
    Solve { id: u32, source: SolveError },
    #[error("vehicle {id}: controller failed: {reason}")]
    Controller { id: u32, reason: String },
    #[error("no vehicle with id {id}")]
    UnknownVehicle { id: u32 },
    #[error("invalid world: {0}")]
    Setup(String),
}

/// A planner's failure is the simulation step's, with the same message (the vehicle and why).
impl From<crate::planner::PlanError> for SimError {
    fn from(e: crate::planner::PlanError) -> Self {
        use crate::planner::PlanError;
        match e {
            PlanError::Game { id, source } => SimError::Game { id, source },
            PlanError::Solve { id, source } => SimError::Solve { id, source },
            PlanError::Controller { id, reason } => SimError::Controller { id, reason },
            PlanError::UnknownVehicle { id } => SimError::UnknownVehicle { id },
        }
    }
}
