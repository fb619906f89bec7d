//! The potential of a finite game as a pairwise energy: unary tables `U_i(s)` and pair
//! tables `P_ij(s, s')`.
//!
//! Each agent's trajectory depends only on its own strategy, so one rollout per agent and
//! strategy suffices; pairs that cannot come near each other within the horizon (checked on
//! per-step envelopes of the rollouts) get no table at all. Then
//! `F(s) = sum_i U_i(s_i) + sum_{(i,j)} P_ij(s_i, s_j)` and
//! `V_i(s) = U_i(s_i) + sum_{j ~ i} P_ij(s_i, s_j)`.

use crate::error::SolveError;
use crate::game::{Action, ActionSpace, Game, GameKind, PairTerm, TrajPoint};

/// Two values of `F` closer than this count as a tie: `1e-10 * (1 + |f|)`. Far above the
/// rounding error of summing a few hundred table entries, far below any real difference
/// (the default tie-breaking term alone separates strategies by about `1e-7`).
pub fn tie_tolerance(f: f64) -> f64 {
    1e-10 * (1.0 + f.abs())
}

/// Pair table between agents `i < j`, row-major: `values[si * nj + sj]`.
#[derive(Debug, Clone, PartialEq)]
pub struct PairTable {
    pub i: usize,
    pub j: usize,
    pub nj: usize,
    pub values: Vec<f64>,
}

impl PairTable {
    #[inline]
    pub fn get(&self, si: usize, sj: usize) -> f64 {
        self.values[si * self.nj + sj]
    }
    /// Value with the strategies given for agents `a` and `b` in either order.
    #[inline]
    pub fn get_for(&self, a: usize, sa: usize, sb: usize) -> f64 {
        if a == self.i {
            self.get(sa, sb)
        } else {
            self.get(sb, sa)
        }
    }
}

/// Unary and pair tables of a finite game (or of a continuous game on a grid).
#[derive(Debug, Clone, PartialEq)]
pub struct FiniteTables {
    /// Strategies of each agent, in table order.
    pub actions: Vec<Vec<Action>>,
    /// Predicted trajectories, `trajectories[i][s]`.
    pub trajectories: Vec<Vec<Vec<TrajPoint>>>,
    /// `unary[i][s]`: weighted self cost of agent i under strategy s.
    pub unary: Vec<Vec<f64>>,
    /// Non-zero pair tables, `i < j`.
    pub pairs: Vec<PairTable>,
    /// For each agent: `(other agent, index into pairs)`.
    pub neighbors: Vec<Vec<(usize, usize)>>,
}

impl FiniteTables {
    /// Tables of a finite game over its own strategy sets.
    pub fn for_finite(game: &Game) -> Result<Self, SolveError> {
        if game.kind() != GameKind::Finite {
            return Err(SolveError::UnsupportedGame {
                solver: "finite tables",
                kind: "continuous",
            });
        }
        let actions = game
            .agents()
            .iter()
            .map(|a| match &a.actions {
                ActionSpace::Finite(v) => v.clone(),
                ActionSpace::Interval { .. } => unreachable!("kind checked above"),
            })
            .collect();
        Ok(Self::build(game, actions))
    }

    /// Tables over the given strategy lists (one non-empty list per agent).
    pub fn build(game: &Game, actions: Vec<Vec<Action>>) -> Self {
        let n = game.n();
        let trajectories: Vec<Vec<Vec<TrajPoint>>> = (0..n)
            .map(|i| actions[i].iter().map(|a| game.rollout(i, a)).collect())
            .collect();
        let unary = (0..n)
            .map(|i| {
                actions[i]
                    .iter()
                    .zip(&trajectories[i])
                    .map(|(a, t)| game.self_cost(i, t, a))
                    .collect()
            })
            .collect();
        // A swept pair term also looks between samples: prune on the hull of each step and
        // the one before it (the current state before the first).
        let swept = game
            .agents()
            .iter()
            .any(|a| matches!(&a.pair_term, PairTerm::TanhBox(t) if t.swept));
        let starts: Vec<TrajPoint> = (0..n).map(|i| *game.start_point(i)).collect();
        let envelopes: Vec<Envelope> = trajectories
            .iter()
            .zip(&starts)
            .map(|(t, s0)| Envelope::of(t, swept.then_some(s0)))
            .collect();
        let mut pairs = Vec::new();
        let mut neighbors = vec![Vec::new(); n];
        for i in 0..n {
            for j in (i + 1)..n {
                if !game.interacts(i, j) {
                    continue;
                }
                let term = &game.agents()[i].pair_term;
                let nj = actions[j].len();
                // Rows (strategies of i) and columns (of j) whose trajectory cannot come within
                // reach of the other agent's envelope are exactly zero: skip evaluating them.
                let (live_i, live_j) = if let PairTerm::TanhBox(t) = term {
                    let (rx, ry) = t.reach_for(&game.agents()[i].dims, &game.agents()[j].dims);
                    if !envelopes[i].may_meet(&envelopes[j], rx, ry) {
                        continue;
                    }
                    let (si, sj) = (swept.then_some(&starts[i]), swept.then_some(&starts[j]));
                    (
                        trajectories[i]
                            .iter()
                            .map(|tr| envelopes[j].may_reach(tr, si, rx, ry))
                            .collect(),
                        trajectories[j]
                            .iter()
                            .map(|tr| envelopes[i].may_reach(tr, sj, rx, ry))
                            .collect(),
                    )
                } else {
                    (vec![true; actions[i].len()], vec![true; nj])
                };
                let mut values = Vec::with_capacity(actions[i].len() * nj);
                let mut any = false;
                for (ti, &li) in trajectories[i].iter().zip(&live_i) {
                    if !li {
                        values.resize(values.len() + nj, 0.0);
                        continue;
                    }
                    for (tj, &lj) in trajectories[j].iter().zip(&live_j) {
                        let v = if lj {
                            game.pair_cost(i, j, ti, tj)
                        } else {
                            0.0
                        };
                        any |= v != 0.0;
                        values.push(v);
                    }
                }
                if any {
                    neighbors[i].push((j, pairs.len()));
                    neighbors[j].push((i, pairs.len()));
                    pairs.push(PairTable { i, j, nj, values });
                }
            }
        }
        Self {
            actions,
            trajectories,
            unary,
            pairs,
            neighbors,
        }
    }

    pub fn n(&self) -> usize {
        self.unary.len()
    }

    /// Number of strategies of each agent.
    pub fn sizes(&self) -> Vec<usize> {
        self.unary.iter().map(Vec::len).collect()
    }

    /// Potential `F` of a profile of strategy indices.
    pub fn potential(&self, idx: &[usize]) -> f64 {
        let mut f: f64 = (0..self.n()).map(|i| self.unary[i][idx[i]]).sum();
        for p in &self.pairs {
            f += p.get(idx[p.i], idx[p.j]);
        }
        f
    }

    /// Agent i's cost `V_i` if it plays `si` while the others play `idx`.
    pub fn agent_cost_with(&self, i: usize, si: usize, idx: &[usize]) -> f64 {
        let mut c = self.unary[i][si];
        for &(j, p) in &self.neighbors[i] {
            c += self.pairs[p].get_for(i, si, idx[j]);
        }
        c
    }

    /// Agent i's best response to `idx` (lowest index among ties) and its cost.
    pub fn best_response(&self, i: usize, idx: &[usize]) -> (usize, f64) {
        let mut best = (idx[i], f64::INFINITY);
        for si in 0..self.unary[i].len() {
            let c = self.agent_cost_with(i, si, idx);
            if c < best.1 {
                best = (si, c);
            }
        }
        best
    }

    /// Each agent's equilibrium gap at `idx` (exact for the tabulated strategy sets).
    pub fn ne_gaps(&self, idx: &[usize]) -> Vec<f64> {
        (0..self.n())
            .map(|i| {
                let now = self.agent_cost_with(i, idx[i], idx);
                (now - self.best_response(i, idx).1).max(0.0)
            })
            .collect()
    }

    /// Actions of a profile of indices.
    pub fn profile(&self, idx: &[usize]) -> Vec<Action> {
        idx.iter()
            .enumerate()
            .map(|(i, &s)| self.actions[i][s])
            .collect()
    }
}

/// Per-step bounding intervals of an agent's possible positions (road frame and global).
#[derive(Debug, Clone)]
struct Envelope {
    s: Vec<(f64, f64)>,
    d: Vec<(f64, f64)>,
}

/// Bounds of step `k` of `t` (with the step before it, or `start`, when sweeping).
fn step_bounds(t: &[TrajPoint], k: usize, start: Option<&TrajPoint>) -> ((f64, f64), (f64, f64)) {
    let p = &t[k];
    let (mut s, mut d) = ((p.s, p.s), (p.d, p.d));
    if let Some(s0) = start {
        let q = if k == 0 { s0 } else { &t[k - 1] };
        s = (s.0.min(q.s), s.1.max(q.s));
        d = (d.0.min(q.d), d.1.max(q.d));
    }
    (s, d)
}

impl Envelope {
    /// `start`: the agent's current state when pair terms sweep between samples (each step's
    /// bounds then also cover the step before it).
    fn of(trajs: &[Vec<TrajPoint>], start: Option<&TrajPoint>) -> Self {
        let steps = trajs.first().map_or(0, Vec::len);
        let mut s = vec![(f64::INFINITY, f64::NEG_INFINITY); steps];
        let mut d = s.clone();
        for t in trajs {
            for k in 0..t.len() {
                let (bs, bd) = step_bounds(t, k, start);
                s[k] = (s[k].0.min(bs.0), s[k].1.max(bs.1));
                d[k] = (d[k].0.min(bd.0), d[k].1.max(bd.1));
            }
        }
        Self { s, d }
    }

    /// Can this one trajectory come within `rx` / `ry` of the envelope at some step?
    fn may_reach(&self, t: &[TrajPoint], start: Option<&TrajPoint>, rx: f64, ry: f64) -> bool {
        let gap = |a: (f64, f64), b: (f64, f64)| (a.0 - b.1).max(b.0 - a.1);
        (0..t.len()).any(|k| {
            let (bs, bd) = step_bounds(t, k, start);
            gap(bs, self.s[k]) < rx && gap(bd, self.d[k]) < ry
        })
    }

    /// Can the two agents be within `rx` in station and `ry` in offset at some common step?
    fn may_meet(&self, other: &Envelope, rx: f64, ry: f64) -> bool {
        let gap = |a: (f64, f64), b: (f64, f64)| (a.0 - b.1).max(b.0 - a.1);
        (0..self.s.len())
            .any(|k| gap(self.s[k], other.s[k]) < rx && gap(self.d[k], other.d[k]) < ry)
    }
}
