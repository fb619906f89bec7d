//! Solvers for driving games, behind one trait, each returning its evidence.
//!
//! A [`Solution`] carries the joint profile, the potential `F`, a proven lower bound on the
//! minimum of `F` (when the solver proves one), each agent's equilibrium gap (its best
//! unilateral improvement, from [`certificate`]), a [`Status`], iterations and time.
//! Stopping early is a status, not an error.
//!
//! | file | what |
//! |---|---|
//! | `tables.rs` | unary and pair tables of a finite game (the pairwise energy) |
//! | `exact.rs` | [`ExactPfo`]: exact finite potential minimisation, anytime with a bound |
//! | `brd.rs` | [`BestResponse`]: best-response dynamics (finite) and epsilon-BRD (continuous) |
//! | `continuous.rs` | [`ContinuousPfo`]: grid through the exact solver, then refinement |
//! | `certificate.rs` | each agent's equilibrium gap at any profile: the test oracle |
//! | `line.rs` | 1-D global search (grid + Brent) used by certificates and continuous solvers |
//! | `brute.rs` | brute-force enumeration (reference for the exact solver) |
//! | `reference.rs` | slow dense reference minimiser for continuous games |
//! | `bench_gen.rs` | random highway / intersection situations for benches and tests |
//!
//! The potential checker for arbitrary cost functions is [`crate::game::checker`].

pub mod bench_gen;
pub mod brd;
pub mod brute;
pub mod certificate;
pub mod continuous;
mod diffusion;
pub mod exact;
pub mod line;
pub mod reference;
pub mod tables;

pub use brd::{BestResponse, EpsilonBestResponse};
pub use continuous::ContinuousPfo;
pub use exact::ExactPfo;

use crate::error::SolveError;
use crate::game::{Action, Game};
use std::time::Duration;

/// How a solve ended.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum Status {
    /// Global minimiser of the potential, proven (finite games) or to the stated tolerance.
    Optimal,
    /// Time budget ran out: the best profile found is returned (with a proven lower bound
    /// where the solver has one).
    BudgetExhausted,
    /// Best-response dynamics stopped at an (epsilon-)equilibrium.
    Converged,
    /// Best-response dynamics hit its iteration cap before converging.
    MaxIterations,
    /// A local method stopped at a stationary point without a global proof.
    LocalOptimum,
}

/// One sweep of best-response dynamics: every agent's choice and `F` after the sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepRecord {
    pub actions: Vec<Action>,
    pub potential: f64,
}

/// What a solver returns.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// Joint profile, one action per agent in game order.
    pub profile: Vec<Action>,
    /// Index of each agent's action in its finite set (None for continuous games).
    pub indices: Option<Vec<usize>>,
    /// Potential `F` at `profile`.
    pub potential: f64,
    /// Proven lower bound on `min F` (equal to `potential` when proven optimal;
    /// `-inf` when the method proves nothing).
    pub lower_bound: f64,
    /// Each agent's equilibrium gap: `V_i(profile) - min_{u_i} V_i(u_i, profile_-i) >= 0`.
    pub ne_gaps: Vec<f64>,
    pub status: Status,
    pub iterations: usize,
    pub elapsed: Duration,
    /// Best-response iteration trace (empty for other solvers).
    pub trace: Vec<SweepRecord>,
}

impl Solution {
    /// The largest equilibrium gap over agents.
    pub fn max_ne_gap(&self) -> f64 {
        self.ne_gaps.iter().cloned().fold(0.0, f64::max)
    }
    /// `potential - lower_bound` (0 when optimal).
    pub fn optimality_gap(&self) -> f64 {
        self.potential - self.lower_bound
    }
}

/// A method that finds an equilibrium of a game.
pub trait Solver: Send + Sync {
    /// Short name (`pfo`, `brd`, ...), as used on the command line.
    fn name(&self) -> &'static str;
    fn solve(&self, game: &Game) -> Result<Solution, SolveError>;
}
