//! Monte Carlo study reproducing the paper's Tables I–III (sections V-C and V-D), with the
//! envelope egos (`*_rss`: the paper's methods with the intersection safety envelope) beside
//! the paper's columns, RSS blame for every collision ([`blame`]) and a search that tells
//! whether a collision was avoidable ([`avoidable`]). A table's rates carry Clopper-Pearson
//! intervals ([`confidence`]); a run can be split into shards ([`shard`]) whose outputs
//! ([`episodes`], [`manifest`]) resume after an interruption and merge into the table of the
//! whole range.

pub mod avoidable;
pub mod blame;
pub mod columns;
pub mod confidence;
pub mod episodes;
pub mod highway;
pub mod junction;
pub mod manifest;
pub mod metrics;
pub mod on_map;
pub mod on_ramp;
pub mod recorded;
pub mod rl_env;
pub mod runner;
pub mod shard;
pub mod situations;
pub mod tables;

use thiserror::Error;

/// Why a study could not run.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum StudyError {
    #[error("invalid study configuration {field}: {reason}")]
    BadConfig { field: &'static str, reason: String },
    #[error(transparent)]
    Baseline(#[from] crate::baselines::BaselineError),
    #[error(transparent)]
    Geometry(#[from] crate::GeometryError),
    #[error(transparent)]
    Game(#[from] crate::GameError),
    #[error(transparent)]
    Solve(#[from] crate::SolveError),
    #[error("simulation: {0}")]
    Sim(#[from] crate::sim::SimError),
    /// The caller's sink of finished outcomes ([`runner::Study::run_episodes`]) failed.
    #[error("recording an outcome: {0}")]
    Record(String),
}
