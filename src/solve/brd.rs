//! Best-response dynamics (the paper's Algorithm 1) for finite games, and its modified form
//! for continuous games (epsilon-best response, section IV-C).
//!
//! Agents update one at a time, in game order (Gauss-Seidel sweeps). Finite games: an agent
//! moves to its best response (lowest index among ties) only if that strictly lowers its cost;
//! since `F` changes exactly as the mover's cost, `F` strictly decreases at every accepted move
//! and the dynamics stop, after finitely many moves, at a pure Nash equilibrium (all gaps 0).
//! Continuous games: an agent moves only if its best response (a global 1-D search over its
//! box) improves its cost by at least `epsilon`; every accepted move lowers `F` by at least
//! `epsilon`, so the dynamics stop at an epsilon-equilibrium whenever `F` is bounded below.
//!
//! # Requirements on the problem
//! An exact potential game (guaranteed by [`Game::new`]). Finite games need non-empty finite
//! strategy sets; continuous games need bounded intervals.
//!
//! # Reference
//! Potential game paper, Algorithm 1 and its epsilon modification (section IV-C); D. Monderer
//! and L. Shapley, "Potential games", Games and Economic Behavior 14 (1996), finite
//! improvement property.

use super::certificate::{check_profile, finite_gaps, Frozen};
use super::line::LineSearch;
use super::tables::FiniteTables;
use super::{Solution, Solver, Status, SweepRecord};
use crate::error::SolveError;
use crate::game::{Action, ActionSpace, Game, GameKind};
use std::time::{Duration, Instant};

/// Best-response dynamics for finite games and epsilon-best-response dynamics for continuous
/// games (chosen by the game's kind).
#[derive(Debug, Clone, PartialEq)]
pub struct BestResponse {
    /// Cap on full sweeps over the agents.
    pub max_sweeps: usize,
    /// Starting profile; `None` starts every agent at its own best action ignoring the others
    /// (finite: unary minimiser; continuous: zero acceleration clamped into the box).
    pub initial: Option<Vec<Action>>,
    /// Continuous games: minimum improvement for a move to be accepted, in cost units.
    pub epsilon: f64,
    /// Continuous games: the 1-D search used for each best response and for the certificate.
    pub search: LineSearch,
    /// Wall-clock budget of the dynamics (anytime: every accepted move lowers `F`, so the
    /// profile reached when it runs out is returned, as [`Status::BudgetExhausted`]). Checked
    /// before each agent's update; the tables of a finite game and the final certificate are
    /// not interrupted. `None` = no limit.
    pub time_budget: Option<Duration>,
}

/// The continuous variant is the same type; this name reads better at call sites.
pub type EpsilonBestResponse = BestResponse;

impl Default for BestResponse {
    fn default() -> Self {
        Self {
            max_sweeps: 100,
            initial: None,
            epsilon: 1e-6,
            search: LineSearch::default(),
            time_budget: None,
        }
    }
}

impl BestResponse {
    /// Epsilon-best response with the given epsilon (other settings default).
    #[must_use]
    pub fn epsilon(epsilon: f64) -> Self {
        Self {
            epsilon,
            ..Self::default()
        }
    }

    fn validate(&self) -> Result<(), SolveError> {
        if self.max_sweeps == 0 {
            return Err(SolveError::BadSettings("max_sweeps must be >= 1".into()));
        }
        if !(self.epsilon.is_finite() && self.epsilon > 0.0) {
            return Err(SolveError::BadSettings(format!(
                "epsilon must be finite and > 0, got {}",
                self.epsilon
            )));
        }
        if self.search.grid < 2 {
            return Err(SolveError::BadSettings("search.grid must be >= 2".into()));
        }
        Ok(())
    }

    /// Finite dynamics over tables from a profile of indices. Returns the final indices, the
    /// trace (start first, then one record per sweep), sweeps run and whether it converged.
    pub fn run_tables(
        &self,
        t: &FiniteTables,
        start: Vec<usize>,
    ) -> (Vec<usize>, Vec<SweepRecord>, usize, bool) {
        let (idx, trace, sweeps, converged, _) = self.run_tables_until(t, start, None);
        (idx, trace, sweeps, converged)
    }

    /// [`BestResponse::run_tables`] that stops before an agent's update once `deadline` has
    /// passed; the last value tells whether it did.
    fn run_tables_until(
        &self,
        t: &FiniteTables,
        start: Vec<usize>,
        deadline: Option<Instant>,
    ) -> (Vec<usize>, Vec<SweepRecord>, usize, bool, bool) {
        let mut idx = start;
        let mut cut = false;
        let mut trace = vec![SweepRecord {
            actions: t.profile(&idx),
            potential: t.potential(&idx),
        }];
        let mut converged = false;
        let mut sweeps = 0;
        while sweeps < self.max_sweeps {
            sweeps += 1;
            let mut moved = false;
            for i in 0..t.n() {
                if deadline.is_some_and(|d| Instant::now() >= d) {
                    cut = true;
                    break;
                }
                let now = t.agent_cost_with(i, idx[i], &idx);
                let (s, c) = t.best_response(i, &idx);
                if c < now {
                    idx[i] = s;
                    moved = true;
                }
            }
            trace.push(SweepRecord {
                actions: t.profile(&idx),
                potential: t.potential(&idx),
            });
            if cut {
                break;
            }
            if !moved {
                converged = true;
                break;
            }
        }
        (idx, trace, sweeps, converged, cut)
    }

    fn deadline(&self, start: Instant) -> Option<Instant> {
        self.time_budget.map(|b| start + b)
    }

    fn status(converged: bool, cut: bool) -> Status {
        if cut {
            Status::BudgetExhausted
        } else if converged {
            Status::Converged
        } else {
            Status::MaxIterations
        }
    }

    fn solve_finite(&self, game: &Game, start: Instant) -> Result<Solution, SolveError> {
        let t = FiniteTables::for_finite(game)?;
        let idx0: Vec<usize> = match &self.initial {
            None => t
                .unary
                .iter()
                .map(|u| (0..u.len()).fold(0, |b, k| if u[k] < u[b] { k } else { b }))
                .collect(),
            Some(p) => {
                check_profile(game, p)?;
                p.iter()
                    .enumerate()
                    .map(|(i, a)| {
                        t.actions[i].iter().position(|x| x == a).ok_or_else(|| {
                            SolveError::BadProfile(format!(
                                "initial action {a:?} of agent index {i} is not in its strategy set"
                            ))
                        })
                    })
                    .collect::<Result<_, _>>()?
            }
        };
        let (idx, trace, sweeps, converged, cut) =
            self.run_tables_until(&t, idx0, self.deadline(start));
        let potential = t.potential(&idx);
        Ok(Solution {
            profile: t.profile(&idx),
            ne_gaps: finite_gaps(&t, &idx),
            indices: Some(idx),
            potential,
            lower_bound: f64::NEG_INFINITY,
            status: Self::status(converged, cut),
            iterations: sweeps,
            elapsed: start.elapsed(),
            trace,
        })
    }

    fn solve_continuous(&self, game: &Game, start: Instant) -> Result<Solution, SolveError> {
        let initial = match &self.initial {
            Some(p) => p.clone(),
            None => game
                .agents()
                .iter()
                .map(|a| match a.actions {
                    ActionSpace::Interval { lo, hi } => Action::keep(0.0f64.clamp(lo, hi)),
                    ActionSpace::Finite(_) => Action::keep(0.0),
                })
                .collect(),
        };
        let mut frozen = Frozen::new(game, &initial)?;
        let mut trace = vec![SweepRecord {
            actions: frozen.profile().to_vec(),
            potential: game.potential(frozen.profile()),
        }];
        let mut converged = false;
        let mut sweeps = 0;
        // An agent's cost function changes only when an agent it interacts with moves; until
        // then its last best-response search stands (it either moved onto its best response
        // or could not improve by epsilon), so it is not searched again.
        let mut stale = vec![true; game.n()];
        // For the same reason an agent's gap from its last search is its gap at the final
        // profile unless it went stale since: the certificate reuses it instead of repeating
        // the search (the same search on the same function gives the same answer).
        let mut gap: Vec<Option<f64>> = vec![None; game.n()];
        let deadline = self.deadline(start);
        let mut cut = false;
        while sweeps < self.max_sweeps {
            sweeps += 1;
            let mut moved = false;
            for i in 0..game.n() {
                if !stale[i] {
                    continue;
                }
                if deadline.is_some_and(|d| Instant::now() >= d) {
                    cut = true;
                    break;
                }
                stale[i] = false;
                let now = frozen.cost_now(i);
                let (a, c) = frozen.best_response(i, &self.search);
                if now - c >= self.epsilon {
                    frozen.set(i, a);
                    moved = true;
                    for (j, s) in stale.iter_mut().enumerate() {
                        if game.interacts(i, j) {
                            *s = true;
                            gap[j] = None;
                        }
                    }
                    // It now plays the best point its search found.
                    gap[i] = Some((frozen.cost_now(i) - c).max(0.0));
                } else {
                    gap[i] = Some((now - c).max(0.0));
                }
            }
            trace.push(SweepRecord {
                actions: frozen.profile().to_vec(),
                potential: game.potential(frozen.profile()),
            });
            if cut {
                break;
            }
            if !moved {
                converged = true;
                break;
            }
        }
        let profile = frozen.profile().to_vec();
        let potential = game.potential(&profile);
        if !potential.is_finite() {
            return Err(SolveError::Numerical(format!("potential is {potential}")));
        }
        let ne_gaps = (0..game.n())
            .map(|i| {
                gap[i].unwrap_or_else(|| {
                    let (_, best) = frozen.best_response(i, &self.search);
                    (frozen.cost_now(i) - best).max(0.0)
                })
            })
            .collect();
        Ok(Solution {
            ne_gaps,
            profile,
            indices: None,
            potential,
            lower_bound: f64::NEG_INFINITY,
            status: Self::status(converged, cut),
            iterations: sweeps,
            elapsed: start.elapsed(),
            trace,
        })
    }
}

impl Solver for BestResponse {
    fn name(&self) -> &'static str {
        "brd"
    }

    fn solve(&self, game: &Game) -> Result<Solution, SolveError> {
        let start = Instant::now();
        self.validate()?;
        match game.kind() {
            GameKind::Finite => self.solve_finite(game, start),
            GameKind::Continuous => self.solve_continuous(game, start),
        }
    }
}
