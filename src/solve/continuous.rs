//! Continuous potential-function optimisation over acceleration boxes.
//!
//! # Method
//! 1. Grid: each agent's interval is sampled at `grid` evenly spaced accelerations and the
//!    resulting finite game is minimised exactly by [`ExactPfo`] (same tables, same
//!    branch-and-bound), which finds the best grid cell of the joint box.
//! 2. Refinement: block-coordinate descent on `F` inside the box. For one agent, `F` as a
//!    function of its own acceleration differs from that agent's cost `V_i` by a constant
//!    (exact potential), so each step is a 1-D Brent minimisation of `V_i` over the current
//!    grid cell around the agent's acceleration. Sweeps repeat until no agent improves `F` by
//!    more than `tol * (1 + |F|)`.
//! 3. Multi-start (`multi_start`): the refinement also starts from the grid equilibrium that
//!    best-response dynamics reach from the agents' own optima, keeping the lower `F`.
//!
//! The result is a coordinate-wise minimum of `F` in the basin of the best grid point; it is
//! reported as [`Status::LocalOptimum`] because a global proof over the continuum is not
//! attempted (`lower_bound` is `-inf`). Gaps come from the continuous certificate.
//!
//! # Anytime
//! With `time_budget`, the grid search gets what is left of it (anytime, see [`ExactPfo`])
//! and refinement stops at the first sweep boundary past the deadline; the best point so far
//! (refined, or the grid's) is returned as [`Status::BudgetExhausted`]. The certificate is
//! computed after the deadline (one 1-D search per agent).
//!
//! # Requirements on the problem
//! A continuous game: every agent has a bounded acceleration interval. `F` should be
//! continuous in each acceleration (true for all built-in cost terms); basins narrower than
//! the grid spacing can be missed.
//!
//! # Reference
//! Potential game paper, section IV (Theorem 6 and the continuous PFO); R. Brent,
//! "Algorithms for minimization without derivatives" (1973) for the 1-D steps.

use super::brd::BestResponse;
use super::certificate::{gaps, Frozen};
use super::exact::ExactPfo;
use super::line::{brent, LineSearch};
use super::tables::FiniteTables;
use super::{Solution, Solver, Status};
use crate::error::SolveError;
use crate::game::{Action, ActionSpace, Game, GameKind};
use std::time::{Duration, Instant};

/// Grid-then-refine continuous potential minimiser; see the module documentation.
#[derive(Debug, Clone, PartialEq)]
pub struct ContinuousPfo {
    /// Grid points per agent interval (>= 2).
    pub grid: usize,
    /// The exact solver used on the grid (its time budget applies to the grid stage).
    pub exact: ExactPfo,
    /// Cap on coordinate-descent sweeps.
    pub max_sweeps: usize,
    /// Relative improvement of `F` below which refinement stops.
    pub tol: f64,
    /// Also refine from a second start (see the module documentation).
    pub multi_start: bool,
    /// The 1-D search of the certificate.
    pub certificate: LineSearch,
    /// Wall-clock budget of grid search + refinement (see "Anytime" in the module
    /// documentation); `None` = the grid solver's own budget and full refinement.
    pub time_budget: Option<Duration>,
}

impl Default for ContinuousPfo {
    fn default() -> Self {
        Self {
            grid: 25,
            exact: ExactPfo::default(),
            max_sweeps: 60,
            tol: 1e-12,
            multi_start: false,
            // 31 samples (0.2 m/s^2 apart on [-3, 3], finer than the 25-point grid the solution
            // comes from) and the two best basins refined: about half the evaluations of the
            // default search, which was a fifth of the solve time; the tests check solutions
            // with a finer search of their own.
            certificate: LineSearch {
                grid: 31,
                refine: 2,
                ..LineSearch::default()
            },
            time_budget: None,
        }
    }
}

/// Each agent's interval, or an error for finite agents.
pub fn boxes(game: &Game) -> Result<Vec<(f64, f64)>, SolveError> {
    if game.kind() != GameKind::Continuous {
        return Err(SolveError::UnsupportedGame {
            solver: "continuous pfo",
            kind: "finite",
        });
    }
    game.agents()
        .iter()
        .map(|a| match a.actions {
            ActionSpace::Interval { lo, hi } => Ok((lo, hi)),
            ActionSpace::Finite(_) => Err(SolveError::UnsupportedGame {
                solver: "continuous pfo",
                kind: "mixed",
            }),
        })
        .collect()
}

/// `g` evenly spaced actions over `[lo, hi]` (one if the interval is a point).
pub fn grid_actions(lo: f64, hi: f64, g: usize) -> Vec<Action> {
    if hi <= lo || g < 2 {
        return vec![Action::keep(lo)];
    }
    (0..g)
        .map(|k| {
            let u = if k + 1 == g {
                hi
            } else {
                lo + (hi - lo) * k as f64 / (g - 1) as f64
            };
            Action::keep(u)
        })
        .collect()
}

/// Block-coordinate descent of `F` from `start`, each agent's step a Brent search over
/// `[u_i - h_i, u_i + h_i]` clipped to its box. Returns the profile and its `F` and the
/// number of sweeps.
pub fn coordinate_descent(
    game: &Game,
    start: &[Action],
    boxes: &[(f64, f64)],
    h: &[f64],
    max_sweeps: usize,
    tol: f64,
) -> Result<(Vec<Action>, usize), SolveError> {
    coordinate_descent_until(game, start, boxes, h, max_sweeps, tol, None)
        .map(|(p, sweeps, _)| (p, sweeps))
}

/// [`coordinate_descent`] that also stops before a sweep once `deadline` has passed; the
/// third value tells whether it did (the profile is then the last completed sweep's).
pub fn coordinate_descent_until(
    game: &Game,
    start: &[Action],
    boxes: &[(f64, f64)],
    h: &[f64],
    max_sweeps: usize,
    tol: f64,
    deadline: Option<Instant>,
) -> Result<(Vec<Action>, usize, bool), SolveError> {
    let mut frozen = Frozen::new(game, start)?;
    let mut sweeps = 0;
    // Agents whose neighbours have not moved since their last step keep their optimum.
    let mut stale = vec![true; game.n()];
    let mut cut = false;
    while sweeps < max_sweeps {
        if deadline.is_some_and(|d| Instant::now() >= d) {
            cut = true;
            break;
        }
        sweeps += 1;
        let mut gain = 0.0;
        for i in 0..game.n() {
            if !stale[i] {
                continue;
            }
            stale[i] = false;
            let (lo, hi) = boxes[i];
            let cur = frozen.profile()[i];
            let now = frozen.cost_now(i);
            let (a, b) = ((cur.accel - h[i]).max(lo), (cur.accel + h[i]).min(hi));
            let lane = cur.lane;
            let (x, c) = brent(
                |u| frozen.cost_with(i, &Action { accel: u, lane }),
                a,
                b,
                1e-8,
                80,
            );
            if c < now {
                gain += now - c;
                frozen.set(i, Action { accel: x, lane });
                for (j, s) in stale.iter_mut().enumerate() {
                    *s |= game.interacts(i, j);
                }
                // Stopped at the edge of its window (not of its box): search further next time.
                let edge = |w: f64, bound: f64| (x - w).abs() <= 1e-9 && w != bound;
                stale[i] = edge(a, lo) || edge(b, hi);
            }
        }
        let f = game.potential(frozen.profile());
        if gain <= tol * (1.0 + f.abs()) {
            break;
        }
    }
    Ok((frozen.profile().to_vec(), sweeps, cut))
}

impl Solver for ContinuousPfo {
    fn name(&self) -> &'static str {
        "pfo"
    }

    fn solve(&self, game: &Game) -> Result<Solution, SolveError> {
        let start = Instant::now();
        if self.grid < 2 {
            return Err(SolveError::BadSettings("grid must be >= 2".into()));
        }
        let bx = boxes(game)?;
        let actions: Vec<Vec<Action>> = bx
            .iter()
            .map(|&(lo, hi)| grid_actions(lo, hi, self.grid))
            .collect();
        let h: Vec<f64> = bx
            .iter()
            .map(|&(lo, hi)| (hi - lo) / (self.grid - 1) as f64)
            .collect();
        let deadline = self.time_budget.map(|b| start + b);
        let t = FiniteTables::build(game, actions);
        let exact = match deadline {
            Some(d) => {
                let left = d.saturating_duration_since(Instant::now());
                ExactPfo {
                    time_budget: Some(self.exact.time_budget.map_or(left, |b| b.min(left))),
                    ..self.exact
                }
            }
            None => self.exact,
        };
        let m = exact.minimise(&t);
        let grid_best = t.profile(&m.idx);
        let (mut profile, mut sweeps, mut cut) = coordinate_descent_until(
            game,
            &grid_best,
            &bx,
            &h,
            self.max_sweeps,
            self.tol,
            deadline,
        )?;
        let mut f = game.potential(&profile);
        let late = deadline.is_some_and(|d| Instant::now() >= d);
        if self.multi_start && !late {
            let start_idx: Vec<usize> = t
                .unary
                .iter()
                .map(|u| (0..u.len()).fold(0, |b, k| if u[k] < u[b] { k } else { b }))
                .collect();
            let (idx2, _, _, _) = BestResponse::default().run_tables(&t, start_idx);
            if idx2 != m.idx {
                let (p2, s2, cut2) = coordinate_descent_until(
                    game,
                    &t.profile(&idx2),
                    &bx,
                    &h,
                    self.max_sweeps,
                    self.tol,
                    deadline,
                )?;
                let f2 = game.potential(&p2);
                sweeps += s2;
                cut |= cut2;
                if f2 < f {
                    profile = p2;
                    f = f2;
                }
            }
        }
        if !f.is_finite() {
            return Err(SolveError::Numerical(format!("potential is {f}")));
        }
        Ok(Solution {
            ne_gaps: gaps(game, &profile, &self.certificate)?,
            profile,
            indices: None,
            potential: f,
            lower_bound: f64::NEG_INFINITY,
            // Out of time: the grid optimum was not proven or refinement was cut short.
            status: if cut || (deadline.is_some() && !m.proven) {
                Status::BudgetExhausted
            } else {
                Status::LocalOptimum
            },
            iterations: m.nodes as usize + sweeps,
            elapsed: start.elapsed(),
            trace: Vec::new(),
        })
    }
}
