//! Exact potential-function optimisation for finite games (the paper's Algorithm 2), as MAP
//! inference on the pairwise energy `F(s) = sum_i U_i(s_i) + sum_{i~j} P_ij(s_i, s_j)`.
//!
//! # Method
//! 1. Build the unary and pair tables once ([`FiniteTables`]); pairs that cannot meet within
//!    the horizon have no table, so the interaction graph is usually sparse.
//! 2. Split the interaction graph into connected components; `F` is a sum over components,
//!    each minimised on its own.
//! 3. Each component: an incumbent from iterated conditional modes (best-response sweeps from
//!    the unary minimisers), then depth-first branch-and-bound. The bound at a node is
//!    `g + sum_w min_s' [e_w(s') + r_w(s')]` where `g` is the exact cost of the assigned
//!    agents, `e_w` is agent `w`'s unary row plus its pair rows with the assigned agents
//!    (forward checking), and `r_w(s') = sum_{x later than w} min_s'' P_wx(s', s'')` charges
//!    each pair among unassigned agents its row minimum once (directional arc consistency).
//!    A child's bound is computed exactly for all of its values at once (the pair rows with
//!    the new agent enter each neighbour's minimum), children are explored best-bound first,
//!    and the variable order is max-cardinality from the densest agent.
//! 4. Large components (more than `diffuse_above` agents), and small ones whose first search
//!    exceeds `diffusion_after_nodes` nodes, are first reparametrised by min-sum diffusion:
//!    the same `F` on every profile, but pair costs moved onto the agents so that the
//!    row-minimum charges see them. A second incumbent is the reparametrised rows' minimisers
//!    polished by best response (an LP rounding). This is what makes dense highway traffic
//!    tractable: without it 20 vehicles rarely finish within the cycle.
//! 5. Ties: with `lexicographic_ties`, a second depth-first pass in agent-index order with the
//!    proven optimum as threshold stops at the first profile within [`tie_tolerance`] of it,
//!    which is the lowest-index optimal profile: the same rule as
//!    [`BruteForce`](super::brute::BruteForce). The pass has a node budget
//!    (`tie_pass_nodes`); if it runs out the main search's optimal profile is kept.
//!
//! # Anytime
//! With a time budget the search stops when it runs out and returns the best profile found and
//! a proven lower bound: the minimum over the incumbent and the bounds of every unexplored
//! branch (for components not searched at all, their root bound).
//!
//! # Requirements on the problem
//! A finite game (every strategy set finite and non-empty); pair tables of any sign and size.
//! The search is fastest when most pairs have no table (vehicles that cannot meet) and when
//! pair costs are zero for most strategy pairs (collision terms). Worst case exponential in
//! the component size, like any exact method for this NP-hard problem; the budget bounds it.
//!
//! # Reference
//! Potential game paper, Algorithm 2 and Theorem 2 (a minimiser of the potential is a pure Nash
//! equilibrium). Bounds: T. Schiex et al., "Valued constraint satisfaction problems" (IJCAI
//! 1995) and M. Cooper, "Reduction operations in fuzzy or valued constraint satisfaction"
//! (2003) for directional arc consistency in weighted CSP branch-and-bound; T. Werner, "A
//! linear programming approach to max-sum problem: a review" (IEEE TPAMI 2007) for min-sum
//! diffusion.
//!
//! # Example
//! ```
//! use pgame::game::GameConfig;
//! use pgame::solve::bench_gen::HighwayTraffic;
//! use pgame::solve::{ExactPfo, Solver, Status};
//!
//! let game = HighwayTraffic::new(5).game(1, 0, GameConfig::default()).unwrap();
//! let sol = ExactPfo::default().solve(&game).unwrap();
//! assert_eq!(sol.status, Status::Optimal);
//! assert_eq!(sol.lower_bound, sol.potential);
//! assert!(sol.ne_gaps.iter().all(|&g| g == 0.0)); // a potential minimiser is a Nash equilibrium
//! ```

// The search works on parallel index arrays (positions, offsets, strategies); index loops
// read more clearly there than zipped iterators.
#![allow(clippy::needless_range_loop)]

use super::certificate::finite_gaps;
use super::diffusion::diffused;
use super::tables::{tie_tolerance, FiniteTables, PairTable};
use super::{Solution, Solver, Status};
use crate::error::SolveError;
use crate::game::Game;
use std::time::{Duration, Instant};

/// Relative rounding slack of the search's comparisons between a bound and a value `v`:
/// `ROUNDING * (1 + |v|)`. A bound and a value add up the same table entries in different
/// orders, so two that are equal on paper can differ by about this much. The branch-and-bound
/// prunes a branch whose bound is within it of the incumbent (it cannot be better by more than
/// rounding), and the tie pass keeps a branch whose bound is within it above the threshold.
/// Far below [`tie_tolerance`] (`1e-10`), which decides what counts as a tie.
const ROUNDING: f64 = 1e-12;

/// The rounding slack around `v`: `ROUNDING * (1 + |v|)`.
fn rounding_slack(v: f64) -> f64 {
    ROUNDING * (1.0 + v.abs())
}

/// Bound at or above which a branch cannot beat `incumbent` by more than rounding, so the
/// branch-and-bound prunes it.
fn prune_level(incumbent: f64) -> f64 {
    incumbent - rounding_slack(incumbent)
}

/// Exact finite potential minimiser; see the module documentation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExactPfo {
    /// Wall-clock budget for the search (tables included when solving a [`Game`]); `None`
    /// searches to proven optimality however long it takes.
    pub time_budget: Option<Duration>,
    /// Return the lowest-index profile among those within [`tie_tolerance`] of the optimum
    /// (the brute-force rule). Costs one more, tightly pruned, search per component.
    pub lexicographic_ties: bool,
    /// Branch-and-bound nodes on the original tables before a component is reparametrised
    /// by min-sum diffusion and searched again with the tighter bounds.
    pub diffusion_after_nodes: u64,
    /// Components with more agents than this are reparametrised before the first search.
    pub diffuse_above: usize,
    /// Node budget of the tie pass per component; when it runs out the (proven optimal)
    /// profile of the main search is kept, whose tie-break may then differ from brute force.
    pub tie_pass_nodes: u64,
    /// Cap on min-sum diffusion rounds (each costs about one pass over the pair tables).
    pub diffusion_rounds: usize,
    /// Components with more agents than this are searched AND/OR style: wherever the
    /// unassigned agents fall into independent groups, each group is minimised on its own
    /// under a cutoff derived from the incumbent (`usize::MAX` disables). It pays off on long
    /// roads, where the middle of the traffic separates its two ends; on shorter ones the
    /// per-part set-up costs more than it saves (measured with `pgame bench --scaling`).
    pub split_above: usize,
}

impl Default for ExactPfo {
    /// Budget 0.4 s, leaving part of the paper's 0.5 s decision cycle for everything else.
    fn default() -> Self {
        Self {
            time_budget: Some(Duration::from_millis(400)),
            lexicographic_ties: true,
            diffusion_after_nodes: 3000,
            diffuse_above: 6,
            tie_pass_nodes: 2_000,
            diffusion_rounds: 60,
            split_above: 32,
        }
    }
}

/// Result of minimising `F` over tables.
#[derive(Debug, Clone, PartialEq)]
pub struct Minimum {
    /// Best profile found (strategy indices).
    pub idx: Vec<usize>,
    /// `F` at `idx`, as [`FiniteTables::potential`] computes it.
    pub value: f64,
    /// Proven lower bound on `min F` (equal to `value` when `proven`).
    pub lower_bound: f64,
    /// Whether `idx` is proven optimal.
    pub proven: bool,
    /// Branch-and-bound nodes expanded.
    pub nodes: u64,
}

impl ExactPfo {
    /// Minimises `F` over the tables, with a deadline derived from the time budget.
    pub fn minimise(&self, t: &FiniteTables) -> Minimum {
        let deadline = self.time_budget.map(|b| Instant::now() + b);
        self.minimise_until(t, deadline)
    }

    /// Minimises `F` over the tables, stopping at `deadline` if given.
    pub fn minimise_until(&self, t: &FiniteTables, deadline: Option<Instant>) -> Minimum {
        self.minimise_below(t, deadline, f64::INFINITY).0
    }

    /// As [`minimise_until`](Self::minimise_until), but for a connected table the search only
    /// looks for profiles below `cutoff`. Returns `(result, cut)`: with `cut` the search
    /// proved that no profile is below `cutoff` (the returned profile is just a heuristic
    /// one and `lower_bound >= cutoff`).
    fn minimise_below(
        &self,
        t: &FiniteTables,
        deadline: Option<Instant>,
        cutoff: f64,
    ) -> (Minimum, bool) {
        let mut clock = Clock::new(deadline);
        let comps = components(t);
        // `F` is a sum over the components: only a single one can be held to the cutoff.
        let cutoff = if comps.len() == 1 {
            cutoff
        } else {
            f64::INFINITY
        };
        let mut so_far = Progress::new(t.n());
        for comp in &comps {
            self.minimise_component(t, comp, cutoff, &mut clock, &mut so_far);
        }
        so_far.finish(t)
    }

    /// Minimises `F` over one component and adds the result to `so_far`, in four steps:
    /// 1. the first search, on diffused tables if the component is large;
    /// 2. if a small component's first search ran out of nodes, a second one on diffused
    ///    tables from its best profile;
    /// 3. if still unproven, best-response polishing of the best profile;
    /// 4. if proven, the tie pass for the lowest-index optimal profile.
    fn minimise_component(
        &self,
        t: &FiniteTables,
        comp: &[usize],
        cutoff: f64,
        clock: &mut Clock,
        so_far: &mut Progress,
    ) {
        let order = max_cardinality_order(t, comp);
        let large = comp.len() > self.diffuse_above;
        let mut reparam =
            large.then(|| diffused(t, comp, self.diffusion_rounds, &mut || clock.expired()));
        let energy = reparam.as_ref().unwrap_or(t);
        let mut found = self.first_search(energy, &order, large, cutoff, clock, so_far);
        if !found.proven && !so_far.cut && !large && !clock.expired() {
            let e = diffused(t, comp, self.diffusion_rounds, &mut || clock.expired());
            found = self.search_again(&e, &order, found, clock, so_far);
            reparam = Some(e);
        }
        let energy = reparam.as_ref().unwrap_or(t);
        if !found.proven && !so_far.cut {
            found = polish(energy, &order, found);
        }
        place(&mut so_far.idx, &order, &found.best);
        if found.proven && self.lexicographic_ties {
            self.break_ties(energy, comp, found.value, clock, so_far);
        }
        so_far.lower += if found.proven {
            found.value
        } else {
            found.lower
        };
        so_far.proven &= found.proven;
    }

    /// A search over `energy` in `order`, splitting into independent parts if the component
    /// is large enough for that to pay.
    fn search<'t>(&self, energy: &'t FiniteTables, order: &[usize]) -> Search<'t> {
        let mut s = Search::new(energy, order.to_vec());
        if order.len() > self.split_above {
            s.enable_splitting(*self);
        }
        s
    }

    /// Step 1: incumbents by best response, then branch-and-bound below the better of the
    /// incumbent and the cutoff (on a small component's original tables, for at most
    /// `diffusion_after_nodes` nodes). Out of time before it starts, the incumbent stands with
    /// the root bound; proved that nothing beats the cutoff, it stands with the cutoff as its
    /// bound and `so_far.cut` is set.
    fn first_search(
        &self,
        energy: &FiniteTables,
        order: &[usize],
        large: bool,
        cutoff: f64,
        clock: &mut Clock,
        so_far: &mut Progress,
    ) -> Outcome {
        let mut s = self.search(energy, order);
        let (inc, inc_val) = s.incumbent(large);
        let found = if clock.expired() {
            let lower = s.root_bound().min(inc_val);
            Outcome::unproven(inc, inc_val, lower)
        } else {
            if !large {
                s.node_limit = self.diffusion_after_nodes;
            }
            let r = s.branch_and_bound(inc.clone(), inc_val.min(cutoff), clock);
            if r.proven && r.value >= cutoff && inc_val >= cutoff {
                // Nothing below the cutoff: report the heuristic profile honestly.
                so_far.cut = true;
                Outcome::unproven(inc, inc_val, cutoff)
            } else {
                r
            }
        };
        so_far.nodes += s.nodes;
        found
    }

    /// Step 2, for a hard small component: search again on the reparametrised tables
    /// `energy` (tighter bounds) from the best profile so far. Both searches' bounds are
    /// valid; the larger is kept.
    fn search_again(
        &self,
        energy: &FiniteTables,
        order: &[usize],
        first: Outcome,
        clock: &mut Clock,
        so_far: &mut Progress,
    ) -> Outcome {
        let mut s = self.search(energy, order);
        let v = s.value(&first.best);
        let again = s.branch_and_bound(first.best, v, clock);
        so_far.nodes += s.nodes;
        Outcome {
            lower: first.lower.max(again.lower),
            ..again
        }
    }

    /// Step 4: a depth-first pass in agent-index order for the first profile within the tie
    /// tolerance of the proven `optimum`, which replaces the component's profile in
    /// `so_far` if found within `tie_pass_nodes`.
    fn break_ties(
        &self,
        energy: &FiniteTables,
        comp: &[usize],
        optimum: f64,
        clock: &mut Clock,
        so_far: &mut Progress,
    ) {
        let mut lex = Search::new(energy, comp.to_vec());
        lex.node_limit = self.tie_pass_nodes;
        if let Some(first) = lex.first_within(optimum + tie_tolerance(optimum), clock) {
            place(&mut so_far.idx, comp, &first);
        }
        so_far.nodes += lex.nodes;
    }
}

/// The minimisation of a whole table, component by component.
struct Progress {
    /// The profile (strategy index of every agent); components not yet minimised hold 0.
    idx: Vec<usize>,
    /// Sum over the components done of their optimum, or of their lower bound if unproven.
    lower: f64,
    /// Every component done is proven optimal.
    proven: bool,
    /// Nodes of every search so far (tie passes and independent parts included).
    nodes: u64,
    /// A search proved that nothing is below the cutoff. Once set it also skips steps 2 and 3
    /// of every later component (the cutoff is finite only for a single component, so later
    /// components see it only when a component's every profile is infinite).
    cut: bool,
}

impl Progress {
    fn new(n: usize) -> Self {
        Self {
            idx: vec![0usize; n],
            lower: 0.0,
            proven: true,
            nodes: 0,
            cut: false,
        }
    }

    /// The result: `F` of the profile recomputed on the whole table, and whether it was cut.
    fn finish(self, t: &FiniteTables) -> (Minimum, bool) {
        let value = t.potential(&self.idx);
        let m = Minimum {
            lower_bound: if self.proven {
                value
            } else {
                self.lower.min(value)
            },
            idx: self.idx,
            value,
            proven: self.proven,
            nodes: self.nodes,
        };
        (m, self.cut)
    }
}

/// Writes a component's profile `best` (by position in `order`) into the table's profile.
fn place(idx: &mut [usize], order: &[usize], best: &[usize]) {
    for (p, &g) in order.iter().enumerate() {
        idx[g] = best[p];
    }
}

/// Step 3: whatever the budget left, hand back an equilibrium: best-response sweeps from
/// the best profile found only lower `F`. The bound stays.
fn polish(energy: &FiniteTables, order: &[usize], found: Outcome) -> Outcome {
    let (best, value) = Search::new(energy, order.to_vec()).icm(Some(found.best));
    Outcome {
        best,
        value,
        ..found
    }
}

impl Solver for ExactPfo {
    fn name(&self) -> &'static str {
        "pfo"
    }

    fn solve(&self, game: &Game) -> Result<Solution, SolveError> {
        let start = Instant::now();
        let deadline = self.time_budget.map(|b| start + b);
        let t = FiniteTables::for_finite(game)?;
        let m = self.minimise_until(&t, deadline);
        if !m.value.is_finite() {
            return Err(SolveError::Numerical(format!("potential is {}", m.value)));
        }
        Ok(Solution {
            profile: t.profile(&m.idx),
            ne_gaps: finite_gaps(&t, &m.idx),
            potential: m.value,
            lower_bound: m.lower_bound,
            status: if m.proven {
                Status::Optimal
            } else {
                Status::BudgetExhausted
            },
            iterations: m.nodes as usize,
            indices: Some(m.idx),
            elapsed: start.elapsed(),
            trace: Vec::new(),
        })
    }
}

/// Deadline checks, amortised over many nodes.
struct Clock {
    deadline: Option<Instant>,
    ticks: u32,
    expired: bool,
}

impl Clock {
    fn new(deadline: Option<Instant>) -> Self {
        Self {
            deadline,
            ticks: 0,
            expired: false,
        }
    }
    fn tick(&mut self) -> bool {
        self.ticks = self.ticks.wrapping_add(1);
        if !self.expired && self.ticks.is_multiple_of(64) {
            self.expired = self.deadline.is_some_and(|d| Instant::now() >= d);
        }
        self.expired
    }
    fn expired(&mut self) -> bool {
        if !self.expired {
            self.expired = self.deadline.is_some_and(|d| Instant::now() >= d);
        }
        self.expired
    }
}

/// Connected components of the interaction graph, each sorted by agent index, in order of
/// their lowest agent.
pub fn components(t: &FiniteTables) -> Vec<Vec<usize>> {
    let n = t.n();
    let mut comp = vec![usize::MAX; n];
    let mut out = Vec::new();
    for root in 0..n {
        if comp[root] != usize::MAX {
            continue;
        }
        let c = out.len();
        let mut members = vec![root];
        comp[root] = c;
        let mut k = 0;
        while k < members.len() {
            let v = members[k];
            k += 1;
            for &(w, _) in &t.neighbors[v] {
                if comp[w] == usize::MAX {
                    comp[w] = c;
                    members.push(w);
                }
            }
        }
        members.sort_unstable();
        out.push(members);
    }
    out
}

/// Max-cardinality search order: start at the agent with most neighbours, then repeatedly take
/// the agent with most already-ordered neighbours (ties: more neighbours, then lower index).
/// Agents that constrain each other end up close in the order, which keeps bounds tight.
fn max_cardinality_order(t: &FiniteTables, comp: &[usize]) -> Vec<usize> {
    let mut order = Vec::with_capacity(comp.len());
    let mut placed = vec![false; t.n()];
    let mut links = vec![0usize; t.n()];
    while order.len() < comp.len() {
        let next = comp
            .iter()
            .copied()
            .filter(|&v| !placed[v])
            .max_by(|&a, &b| {
                (links[a], t.neighbors[a].len(), std::cmp::Reverse(a)).cmp(&(
                    links[b],
                    t.neighbors[b].len(),
                    std::cmp::Reverse(b),
                ))
            })
            .unwrap_or(comp[0]);
        placed[next] = true;
        order.push(next);
        for &(w, _) in &t.neighbors[next] {
            links[w] += 1;
        }
    }
    order
}

/// A pair seen from the earlier agent of a search order.
struct Link {
    /// Position of the later agent.
    later: usize,
    /// The pair table oriented from the earlier agent:
    /// `table[s_earlier * size[later] + s_later]`.
    table: Vec<f64>,
}

/// What a search (or the heuristic standing in for one) found in a component.
struct Outcome {
    /// Best profile found, by position in the search order.
    best: Vec<usize>,
    /// Its value.
    value: f64,
    /// Proven lower bound on the component's minimum.
    lower: f64,
    /// Whether `best` is proven optimal (then `lower` is not used).
    proven: bool,
}

impl Outcome {
    /// A heuristic profile with a lower bound proved some other way.
    fn unproven(best: Vec<usize>, value: f64, lower: f64) -> Self {
        Self {
            best,
            value,
            lower,
            proven: false,
        }
    }
}

/// Branch-and-bound over one component in a fixed agent order (positions `0..len`). The
/// agent at depth `d` is the one at position `d`; the search assigns positions in order, so
/// at depth `d` the assigned agents are positions `0..d`.
///
/// Per-strategy values of all positions are kept in flat arrays: position `q`'s strategies
/// occupy `offset[q]..offset[q] + size[q]`, `stride` entries in all.
struct Search<'t> {
    t: &'t FiniteTables,
    /// Unary rows by position (reparametrised when diffusion ran).
    unary: Vec<Vec<f64>>,
    /// Agent (index into `t`) at each position.
    order: Vec<usize>,
    /// Number of strategies of the agent at each position.
    size: Vec<usize>,
    /// Start of each position's strategies in the flat arrays.
    offset: Vec<usize>,
    /// Strategies over all positions: the length of `charge` and of one depth of `forward`.
    stride: usize,
    /// For each position, its pairs with later positions.
    later: Vec<Vec<Link>>,
    /// For each position, for each later position: index into `later[p]` or usize::MAX.
    link_of: Vec<Vec<usize>>,
    /// Directional row-minimum charges `r_q(s) = sum_{x later than q} min_s' P_qx(s, s')`,
    /// flat: each pair among unassigned agents is charged once, to its earlier agent, so the
    /// bound can count it without knowing the later agent's strategy.
    charge: Vec<f64>,
    /// Forward-checked costs `e_q(s)` at each depth: the unary row plus the pair rows with the
    /// agents assigned above that depth, `forward[depth * stride + offset[q] + s]`. Depth 0
    /// holds the unary rows; [`descend`](Self::descend) writes depth `d + 1` from depth `d`.
    forward: Vec<f64>,
    /// `floor[depth * len + q] = min_s e_q(s) + r_q(s)` at that depth: the least that the
    /// unassigned agent `q` and its charged pairs can add to a bound there.
    floor: Vec<f64>,
    /// The current partial profile, by position (positions `0..depth` are assigned).
    assign: Vec<usize>,
    /// Nodes expanded so far (branch-and-bound and tie pass, parts included).
    nodes: u64,
    /// Branch-and-bound gives up (unproven) after this many nodes.
    node_limit: u64,
    /// Branch-and-bound: the best complete profile so far (positions), which every branch
    /// must beat to be explored.
    incumbent: Vec<usize>,
    /// Value of `incumbent` (or the cutoff when that is lower).
    incumbent_value: f64,
    /// Branch-and-bound: least bound among the branches left unexplored when it stopped early.
    open_bound: f64,
    /// For each depth: the connected components (position lists) of the unassigned agents
    /// when they fall apart into two or more, else None. Static, because the assigned set at a
    /// depth is always the prefix of the order.
    splits: Vec<Option<Vec<Vec<usize>>>>,
    /// Solver used on the independent parts after a split (`None`: no splitting).
    split_solver: Option<ExactPfo>,
}

/// Start of each strategy list in a flat array of them all, and the array's length.
fn offsets(size: &[usize]) -> (Vec<usize>, usize) {
    let mut offset = Vec::with_capacity(size.len());
    let mut total = 0;
    for &n in size {
        offset.push(total);
        total += n;
    }
    (offset, total)
}

/// Each position's pairs with later positions in `order`, oriented from the earlier agent,
/// and the index of each pair in its earlier position's list (`link_of[p][q]`).
fn links(t: &FiniteTables, order: &[usize], size: &[usize]) -> (Vec<Vec<Link>>, Vec<Vec<usize>>) {
    let len = order.len();
    let mut pos = vec![usize::MAX; t.n()];
    for (p, &g) in order.iter().enumerate() {
        pos[g] = p;
    }
    let mut later: Vec<Vec<Link>> = (0..len).map(|_| Vec::new()).collect();
    let mut link_of = vec![vec![usize::MAX; len]; len];
    for (p, &g) in order.iter().enumerate() {
        for &(w, pi) in &t.neighbors[g] {
            let q = pos[w];
            if q == usize::MAX || q <= p {
                continue;
            }
            let pair = &t.pairs[pi];
            let mut table = Vec::with_capacity(size[p] * size[q]);
            for s in 0..size[p] {
                for s2 in 0..size[q] {
                    table.push(pair.get_for(g, s, s2));
                }
            }
            link_of[p][q] = later[p].len();
            later[p].push(Link { later: q, table });
        }
    }
    (later, link_of)
}

/// The directional row-minimum charges `r` (see [`Search::charge`]).
fn directional_charges(
    later: &[Vec<Link>],
    size: &[usize],
    offset: &[usize],
    stride: usize,
) -> Vec<f64> {
    let mut charge = vec![0.0; stride];
    for p in 0..later.len() {
        for link in &later[p] {
            let nq = size[link.later];
            for s in 0..size[p] {
                let row = &link.table[s * nq..(s + 1) * nq];
                charge[offset[p] + s] += row.iter().copied().fold(f64::INFINITY, f64::min);
            }
        }
    }
    charge
}

/// Strategies in best-bound-first order (ties: lower index first).
fn best_first(bounds: &[f64]) -> Vec<usize> {
    let mut children: Vec<usize> = (0..bounds.len()).collect();
    children.sort_by(|&a, &b| bounds[a].total_cmp(&bounds[b]).then(a.cmp(&b)));
    children
}

impl<'t> Search<'t> {
    fn new(t: &'t FiniteTables, order: Vec<usize>) -> Self {
        let len = order.len();
        let size: Vec<usize> = order.iter().map(|&g| t.unary[g].len()).collect();
        let (offset, stride) = offsets(&size);
        let unary: Vec<Vec<f64>> = order.iter().map(|&g| t.unary[g].clone()).collect();
        let (later, link_of) = links(t, &order, &size);
        let charge = directional_charges(&later, &size, &offset, stride);
        let mut forward = vec![0.0; (len + 1) * stride];
        for p in 0..len {
            forward[offset[p]..offset[p] + size[p]].copy_from_slice(&unary[p]);
        }
        let mut s = Self {
            t,
            unary,
            order,
            size,
            offset,
            stride,
            later,
            link_of,
            charge,
            forward,
            floor: vec![0.0; (len + 1) * len],
            assign: vec![0; len],
            nodes: 0,
            node_limit: u64::MAX,
            incumbent: Vec::new(),
            incumbent_value: f64::INFINITY,
            open_bound: f64::INFINITY,
            splits: Vec::new(),
            split_solver: None,
        };
        for q in 0..len {
            s.floor[q] = s.floor_at(0, q);
        }
        s
    }

    /// Number of positions (agents in the component).
    fn len(&self) -> usize {
        self.order.len()
    }

    /// `min_s e_q(s) + r_q(s)` at `depth`, computed from `forward` and `charge`.
    fn floor_at(&self, depth: usize, q: usize) -> f64 {
        let base = depth * self.stride + self.offset[q];
        let mut best = f64::INFINITY;
        for s in 0..self.size[q] {
            best = best.min(self.forward[base + s] + self.charge[self.offset[q] + s]);
        }
        best
    }

    /// `e_p(s)` at `depth` for the agent at position `p`, strategies `s` in order.
    fn forward_row(&self, depth: usize, p: usize) -> &[f64] {
        let base = depth * self.stride + self.offset[p];
        &self.forward[base..base + self.size[p]]
    }

    /// Exact component value of a full assignment (positions order).
    fn value(&self, a: &[usize]) -> f64 {
        let mut f = 0.0;
        for p in 0..self.len() {
            f += self.unary[p][a[p]];
            for l in &self.later[p] {
                f += l.table[a[p] * self.size[l.later] + a[l.later]];
            }
        }
        f
    }

    /// Lower bound before anything is assigned: every agent's floor at depth 0.
    fn root_bound(&self) -> f64 {
        (0..self.len()).map(|q| self.floor[q]).sum()
    }

    /// Starting incumbent: best-response sweeps from the unary minimisers and, with
    /// `second_start`, also from those of `unary` (the better is kept, the first on a tie).
    fn incumbent(&self, second_start: bool) -> (Vec<usize>, f64) {
        let (mut inc, mut inc_val) = self.icm(None);
        if second_start {
            // Second start: the reparametrised rows' minimisers (an LP rounding). As this
            // search is built on the reparametrised tables, it is the first start again.
            let start: Vec<usize> = self.unary.iter().map(|u| argmin(u)).collect();
            let (a, v) = self.icm(Some(start));
            if v < inc_val {
                (inc, inc_val) = (a, v);
            }
        }
        (inc, inc_val)
    }

    /// Iterated conditional modes (best-response sweeps, lowest index among ties) from
    /// `start`, or from the unary minimisers.
    fn icm(&self, start: Option<Vec<usize>>) -> (Vec<usize>, f64) {
        let len = self.len();
        let mut a: Vec<usize> = start.unwrap_or_else(|| {
            (0..len)
                .map(|p| argmin(&self.t.unary[self.order[p]]))
                .collect()
        });
        let mut global = vec![0usize; self.t.n()];
        for (p, &g) in self.order.iter().enumerate() {
            global[g] = a[p];
        }
        for _ in 0..50 {
            let mut moved = false;
            for p in 0..len {
                let g = self.order[p];
                let now = self.t.agent_cost_with(g, global[g], &global);
                let (s, c) = self.t.best_response(g, &global);
                if c < now {
                    global[g] = s;
                    a[p] = s;
                    moved = true;
                }
            }
            if !moved {
                break;
            }
        }
        let v = self.value(&a);
        (a, v)
    }

    /// Bounds of every value of the agent at `depth` (all earlier agents assigned, their cost
    /// `g`), and the per-link minima they were made of (`link_minima[s * links + l]`, which
    /// are the linked agents' floors one depth down if `s` is chosen).
    fn child_bounds(
        &self,
        depth: usize,
        g: f64,
        bounds: &mut Vec<f64>,
        link_minima: &mut Vec<f64>,
    ) {
        let len = self.len();
        let p = depth;
        let links = &self.later[p];
        // Unlinked later agents add their floor whatever `p` plays.
        let mut base = g;
        for q in (p + 1)..len {
            if self.link_of[p][q] == usize::MAX {
                base += self.floor[depth * len + q];
            }
        }
        let np = self.size[p];
        bounds.clear();
        link_minima.clear();
        link_minima.resize(np * links.len(), 0.0);
        // e_q + r_q for every linked later agent, once per node.
        let mut charged: Vec<f64> =
            Vec::with_capacity(links.iter().map(|l| self.size[l.later]).sum());
        for link in links {
            let q = link.later;
            let eq = self.forward_row(depth, q);
            let rq = &self.charge[self.offset[q]..self.offset[q] + self.size[q]];
            charged.extend(eq.iter().zip(rq).map(|(a, b)| a + b));
        }
        let ep = self.forward_row(depth, p);
        for s in 0..np {
            let mut v = base + ep[s];
            let mut at = 0;
            for (l, link) in links.iter().enumerate() {
                let nq = self.size[link.later];
                let hq = &charged[at..at + nq];
                at += nq;
                let row = &link.table[s * nq..(s + 1) * nq];
                let mut mn = f64::INFINITY;
                for k in 0..nq {
                    let x = hq[k] + row[k];
                    mn = if x < mn { x } else { mn };
                }
                link_minima[s * links.len() + l] = mn;
                v += mn;
            }
            bounds.push(v);
        }
    }

    /// Sets up depth `depth + 1` after assigning `s` at `depth`: the later agents' forward
    /// costs gain their pair rows with `s`, and their floors follow (`link_minima` from
    /// [`child_bounds`](Self::child_bounds)).
    fn descend(&mut self, depth: usize, s: usize, link_minima: &[f64]) {
        let len = self.len();
        let p = depth;
        let (lo, hi) = (depth * self.stride, (depth + 1) * self.stride);
        let nl = self.later[p].len();
        for q in (p + 1)..len {
            let (oq, nq) = (self.offset[q], self.size[q]);
            let (src, dst) = self.forward.split_at_mut(hi);
            let src = &src[lo + oq..lo + oq + nq];
            let dst = &mut dst[oq..oq + nq];
            let l = self.link_of[p][q];
            if l == usize::MAX {
                dst.copy_from_slice(src);
                self.floor[(depth + 1) * len + q] = self.floor[depth * len + q];
            } else {
                let row = &self.later[p][l].table[s * nq..(s + 1) * nq];
                for k in 0..nq {
                    dst[k] = src[k] + row[k];
                }
                self.floor[(depth + 1) * len + q] = link_minima[s * nl + l];
            }
        }
        self.assign[p] = s;
    }

    /// Best-first depth-first branch-and-bound from an incumbent.
    fn branch_and_bound(&mut self, inc: Vec<usize>, inc_val: f64, clock: &mut Clock) -> Outcome {
        self.incumbent = inc;
        self.incumbent_value = inc_val;
        self.open_bound = f64::INFINITY;
        let aborted = !self.dfs(0, 0.0, clock);
        let value = self.incumbent_value;
        Outcome {
            best: std::mem::take(&mut self.incumbent),
            value,
            lower: self.open_bound.min(value),
            proven: !aborted,
        }
    }

    /// The current assignment, of value `value`, is the new incumbent.
    fn record_incumbent(&mut self, value: f64) {
        self.incumbent_value = value;
        self.incumbent.clone_from(&self.assign);
    }

    /// The search stops before exploring `children`: their bounds join the open bound.
    fn leave_open(&mut self, children: &[usize], bounds: &[f64]) {
        for &s in children {
            self.open_bound = self.open_bound.min(bounds[s]);
        }
    }

    /// Whether the clock or the node budget has run out (ticks the clock).
    fn out_of_budget(&mut self, clock: &mut Clock) -> bool {
        clock.tick() || self.nodes >= self.node_limit
    }

    /// Returns false when the clock ran out (after recording the bounds of open branches).
    fn dfs(&mut self, depth: usize, g: f64, clock: &mut Clock) -> bool {
        self.nodes += 1;
        if self.split_solver.is_some() && self.splits.get(depth).is_some_and(Option::is_some) {
            return self.solve_parts(depth, g, clock);
        }
        let mut bounds = Vec::new();
        let mut link_minima = Vec::new();
        self.child_bounds(depth, g, &mut bounds, &mut link_minima);
        let children = best_first(&bounds);
        let last = depth + 1 == self.len();
        for (k, &s) in children.iter().enumerate() {
            if bounds[s] >= prune_level(self.incumbent_value) {
                break; // best first: the rest are no better
            }
            if last {
                // A leaf's bound is its exact value.
                self.assign[depth] = s;
                self.record_incumbent(bounds[s]);
                continue;
            }
            if self.out_of_budget(clock) {
                self.leave_open(&children[k..], &bounds);
                return false;
            }
            let gs = g + self.forward_row(depth, depth)[s];
            self.descend(depth, s, &link_minima);
            if !self.dfs(depth + 1, gs, clock) {
                self.leave_open(&children[k + 1..], &bounds);
                return false;
            }
        }
        true
    }

    /// Lets the search solve the unassigned agents part by part wherever they fall apart into
    /// independent groups (AND/OR search): the proof then costs the sum, not the product, of
    /// the parts' proofs. Each part is minimised by `solver` (no tie pass, no diffusion).
    fn enable_splitting(&mut self, solver: ExactPfo) {
        let len = self.len();
        let mut adj = vec![Vec::new(); len];
        for p in 0..len {
            for l in &self.later[p] {
                adj[p].push(l.later);
                adj[l.later].push(p);
            }
        }
        self.splits = (0..len)
            .map(|depth| {
                let mut seen = vec![false; len];
                let mut parts = Vec::new();
                for root in depth..len {
                    if seen[root] {
                        continue;
                    }
                    seen[root] = true;
                    let mut part = vec![root];
                    let mut k = 0;
                    while k < part.len() {
                        let v = part[k];
                        k += 1;
                        for &w in &adj[v] {
                            if w >= depth && !seen[w] {
                                seen[w] = true;
                                part.push(w);
                            }
                        }
                    }
                    part.sort_unstable();
                    parts.push(part);
                }
                (parts.len() > 1).then_some(parts)
            })
            .collect();
        self.split_solver = Some(ExactPfo {
            lexicographic_ties: false,
            diffuse_above: usize::MAX,
            diffusion_after_nodes: u64::MAX,
            ..solver
        });
    }

    /// Light tables of one independent part at `depth`: its agents' forward costs there as
    /// unary rows (the assigned agents' pair rows folded in) and the pairs among them.
    fn part_tables(&self, depth: usize, part: &[usize]) -> FiniteTables {
        let mut local = vec![usize::MAX; self.len()];
        for (k, &p) in part.iter().enumerate() {
            local[p] = k;
        }
        let unary: Vec<Vec<f64>> = part
            .iter()
            .map(|&p| self.forward_row(depth, p).to_vec())
            .collect();
        let mut pairs = Vec::new();
        let mut neighbors = vec![Vec::new(); part.len()];
        for &p in part {
            for l in &self.later[p] {
                if local[l.later] == usize::MAX {
                    continue;
                }
                let (i, j) = (local[p], local[l.later]);
                neighbors[i].push((j, pairs.len()));
                neighbors[j].push((i, pairs.len()));
                pairs.push(PairTable {
                    i,
                    j,
                    nj: self.size[l.later],
                    values: l.table.clone(),
                });
            }
        }
        FiniteTables {
            actions: Vec::new(),
            trajectories: Vec::new(),
            unary,
            pairs,
            neighbors,
        }
    }

    /// At a depth where the unassigned agents split: minimise each part on its own, with the
    /// assigned agents' pair rows folded into the part's unary rows, and treat the sum as a
    /// leaf. Returns false when the clock ran out (the parts' bounds are then recorded).
    fn solve_parts(&mut self, depth: usize, g: f64, clock: &mut Clock) -> bool {
        let Some(parts) = self.splits[depth].clone() else {
            return true;
        };
        let Some(solver) = self.split_solver else {
            return true;
        };
        let len = self.len();
        // Root bound of each part (its agents' floors at this depth; parts share no pairs).
        let part_lb: Vec<f64> = parts
            .iter()
            .map(|part| part.iter().map(|&q| self.floor[depth * len + q]).sum())
            .collect();
        let prune = prune_level(self.incumbent_value);
        let mut total = g;
        let mut picks: Vec<(usize, usize)> = Vec::new();
        for (k, part) in parts.iter().enumerate() {
            let rest: f64 = part_lb[k + 1..].iter().sum();
            // This part must come in below `cutoff` for the node to beat the incumbent.
            let cutoff = prune - total - rest;
            if part_lb[k] >= cutoff {
                return true;
            }
            let sub = self.part_tables(depth, part);
            let (r, cut) = solver.minimise_below(&sub, clock.deadline, cutoff);
            self.nodes += r.nodes;
            if cut {
                return true;
            }
            if !r.proven {
                self.open_bound = self.open_bound.min(total + r.lower_bound + rest);
                clock.expired = true;
                return false;
            }
            total += r.value;
            picks.extend(part.iter().zip(&r.idx).map(|(&p, &s)| (p, s)));
        }
        if total < prune {
            for &(p, s) in &picks {
                self.assign[p] = s;
            }
            self.record_incumbent(total);
        }
        true
    }

    /// First profile in lexicographic order (this search's order, values ascending) whose
    /// value is at most `threshold`; None when the clock ran out first.
    fn first_within(&mut self, threshold: f64, clock: &mut Clock) -> Option<Vec<usize>> {
        let margin = rounding_slack(threshold);
        if self.lex(0, 0.0, threshold, margin, clock) == Lex::Found {
            Some(self.assign.clone())
        } else {
            None
        }
    }

    /// Depth-first in lexicographic order: skips a branch whose bound exceeds `thr` by more
    /// than `margin` (rounding), stops at the first leaf of value at most `thr`.
    fn lex(&mut self, depth: usize, g: f64, thr: f64, margin: f64, clock: &mut Clock) -> Lex {
        self.nodes += 1;
        let mut bounds = Vec::new();
        let mut link_minima = Vec::new();
        self.child_bounds(depth, g, &mut bounds, &mut link_minima);
        let last = depth + 1 == self.len();
        for s in 0..bounds.len() {
            if last {
                if bounds[s] <= thr {
                    self.assign[depth] = s;
                    return Lex::Found;
                }
                continue;
            }
            if bounds[s] > thr + margin {
                continue;
            }
            if self.out_of_budget(clock) {
                return Lex::OutOfTime;
            }
            let gs = g + self.forward_row(depth, depth)[s];
            self.descend(depth, s, &link_minima);
            match self.lex(depth + 1, gs, thr, margin, clock) {
                Lex::NotFound => {}
                other => return other,
            }
        }
        Lex::NotFound
    }
}

#[derive(Debug, PartialEq, Eq)]
enum Lex {
    Found,
    NotFound,
    OutOfTime,
}

fn argmin(v: &[f64]) -> usize {
    let mut best = 0;
    for (k, &x) in v.iter().enumerate() {
        if x < v[best] {
            best = k;
        }
    }
    best
}
