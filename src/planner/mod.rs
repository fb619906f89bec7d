//! The planner around the game, independent of DDS: what a deciding vehicle does besides
//! solving (docs/architecture.md).
//!
//! - [`envelope`]: a formal safety envelope (Responsibility-Sensitive Safety) that restricts
//!   the deciding vehicle's own strategy set before the game is solved. Restricting one
//!   player's strategy set keeps the game an exact potential game: the potential `F` is the
//!   same function, only its domain shrinks, so a minimiser of `F` over the smaller product set
//!   is still a Nash equilibrium of the restricted game (no player can improve unilaterally
//!   within its own set).
//!
//! - [`tracks`]: per vehicle id, a short history of observed states.
//! - [`beliefs`]: per track, which kind of driver it is (player, follower, constant speed,
//!   or following the path a perception stack predicted for it) and its desired speed,
//!   updated each decision from what it did.
//! - [`predicted_path`]: such a predicted path, checked and read as the game's action.
//! - [`intentions`]: tracks and beliefs around one vehicle's decisions (observe, prepare the
//!   scene, record the predictions), used by the simulator and the node alike.
//! - [`decider`]: the decision core (tracks, beliefs, envelope, game, solve) of one deciding
//!   vehicle, shared by the simulator's `ne` behaviour with intentions and the ROS node.
//! - [`control`]: the plan as a path and the tracking law (pure pursuit) that turns it into a
//!   command at control rate from the latest state, with the actuator model of a real plant.
//! - [`manoeuvre`]: a lane change in progress, remembered from decision to decision until it
//!   settles or is aborted, restricting the vehicle's own lane choices meanwhile.
//! - [`stitch`]: trajectory stitching, the ego's game started from its previous plan while
//!   the measured state is within a tolerance of it (safety still judged on the measurement).
//!
//! - [`ego`]: the ego's planner, what it carries between decisions (the last plan for
//!   stitching, the lane change in progress) and the order a decision uses it; the node and
//!   the simulator's ego both decide through it. [`command`]: the decision as a planned path
//!   and the commands that follow it.
//! - [`scene`], [`config`], [`build`]: what the planner knows of each vehicle, what shapes
//!   its game, and the game built and solved for one deciding vehicle.
//!
//! The simulator's `ne` behaviour with intentions and the ROS planner node both decide
//! through [`decider::Decider`]; the game itself comes from [`build::build_restricted_game`].

pub mod beliefs;
pub mod build;
pub mod command;
pub mod config;
pub mod control;
pub mod decider;
pub mod ego;
pub mod envelope;
pub mod input;
pub mod intentions;
pub mod manoeuvre;
pub mod merge;
pub mod predicted_path;
pub mod scene;
pub mod stitch;
pub mod tracks;

pub use build::{build_game, build_restricted_game, plan, solve_for, Plan, PlanError};
pub use config::{ActionConfig, ActionKind, PlannerConfig};
pub use scene::{position, Observed};
