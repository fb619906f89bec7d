//! pgame: potential-game decision making for autonomous driving.
//!
//! The library is pure (no I/O, no ROS): vehicle model, road and route geometry, games and
//! their potentials, solvers with equilibrium certificates. The ROS nodes and the CLI are
//! thin edges over it.

#[cfg(feature = "studies")]
pub mod baselines;
pub mod drivers;
pub mod error;
pub mod game;
pub mod map;
pub mod planner;
#[cfg(feature = "figures")]
pub mod plot;
pub mod road;
pub mod sim;
pub mod solve;
#[cfg(feature = "studies")]
pub mod study;
pub mod vehicle;

pub use error::{GameError, GeometryError, SolveError};

#[cfg(feature = "ros")]
pub mod ros;
