//! Typed errors for the library's boundaries.
//!
//! Stopping early (a time budget, an iteration cap) is not an error: it is a
//! solver status (`solve::Status`) inside an ordinary solution. `Err` is reserved for bad input
//! and numerical breakdown.

use thiserror::Error;

/// Why a game could not be built (bad input, or a cost design that is not an exact potential game).
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum GameError {
    #[error("a game needs at least one agent")]
    EmptyGame,
    #[error("agent {agent}: {field} is not finite ({value})")]
    NonFinite {
        agent: u32,
        field: &'static str,
        value: f64,
    },
    #[error("agent {agent}: desired speed must be > 0 m/s, got {value}")]
    BadDesiredSpeed { agent: u32, value: f64 },
    #[error("agent {agent}: {field} must be >= 0, got {value}")]
    NegativeWeight {
        agent: u32,
        field: &'static str,
        value: f64,
    },
    #[error("agent id {agent} appears more than once")]
    DuplicateAgent { agent: u32 },
    #[error("agent {agent}: empty strategy set")]
    EmptyStrategySet { agent: u32 },
    #[error("agent {agent}: invalid action interval [{lo}, {hi}]")]
    BadInterval { agent: u32, lo: f64, hi: f64 },
    #[error(
        "inconsistent strategy sets: agent {first} has {first_kind} strategies but agent {other} has {other_kind}"
    )]
    MixedStrategyKinds {
        first: u32,
        first_kind: &'static str,
        other: u32,
        other_kind: &'static str,
    },
    #[error("agent {agent}: {reason}")]
    IncompatibleAgent { agent: u32, reason: String },
    #[error(
        "not an exact potential game: pair term '{term}' between agents {i} and {j} is asymmetric ({detail})"
    )]
    AsymmetricPairTerm {
        i: u32,
        j: u32,
        term: String,
        detail: String,
    },
    #[error(
        "not an exact potential game: agents {i} and {j} weight their pair term '{term}' differently ({wi} vs {wj}); the pair weight must be common"
    )]
    PairWeightMismatch {
        i: u32,
        j: u32,
        term: String,
        wi: f64,
        wj: f64,
    },
    #[error("agent {agent}: state is outside the road model ({reason})")]
    OutsideModel { agent: u32, reason: String },
    #[error("agent {agent}: cost at profile {profile:?} is not finite ({value})")]
    NonFiniteCost {
        agent: u32,
        profile: Vec<usize>,
        value: f64,
    },
    #[error("too many profiles to tabulate: strategy counts {sizes:?} exceed {limit} profiles")]
    TooManyProfiles { sizes: Vec<usize>, limit: usize },
}

/// Why road or intersection geometry was refused.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum GeometryError {
    #[error("{field} must be {expected}, got {value}")]
    BadParameter {
        field: &'static str,
        expected: &'static str,
        value: f64,
    },
    #[error("a highway needs at least one segment")]
    NoSegments,
    #[error("unknown route '{0}'")]
    UnknownRoute(String),
    #[error("route name '{0}' is empty or given to two routes")]
    DuplicateRoute(String),
}

/// Why a solver could not produce an answer.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum SolveError {
    #[error("solver '{solver}' does not handle {kind} games")]
    UnsupportedGame {
        solver: &'static str,
        kind: &'static str,
    },
    #[error("numerical breakdown: {0}")]
    Numerical(String),
    #[error("invalid solver settings: {0}")]
    BadSettings(String),
    #[error("invalid profile: {0}")]
    BadProfile(String),
}
