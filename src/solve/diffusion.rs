//! Min-sum diffusion for the exact minimiser: a reparametrisation of a component's tables
//! that tightens the branch-and-bound's row-minimum charges.

// The loops run over strategy indices of several tables at once, as in the exact solver.
#![allow(clippy::needless_range_loop)]

use super::tables::{FiniteTables, PairTable};

/// Min-sum diffusion stops when a round raises its LP bound `b` by at most
/// `DIFFUSION_MIN_GAIN * (1 + |b|)`. A convergence test, not a rounding slack.
pub(super) const DIFFUSION_MIN_GAIN: f64 = 1e-7;

/// Min-sum diffusion (T. Werner, "A linear programming approach to max-sum problem: a
/// review", IEEE TPAMI 2007) over one component: a reparametrisation of the unary rows and
/// pair tables that leaves `F` unchanged on every profile (up to rounding) but moves pair
/// costs onto the agents, until each agent's row equals every incident pair's row minima.
/// The row-minimum charges of the branch-and-bound then see costs that the original tables
/// hide inside pairs (a collision one of two vehicles must pay for). Returns light tables
/// (no actions or trajectories) holding the reparametrised energy; agents outside `comp` keep
/// their rows. Stops when the LP bound `sum min U + sum min P` gains less than
/// [`DIFFUSION_MIN_GAIN`] relative in a round, after `rounds` rounds, or when `expired` says the deadline has passed.
pub(super) fn diffused(
    t: &FiniteTables,
    comp: &[usize],
    rounds: usize,
    expired: &mut dyn FnMut() -> bool,
) -> FiniteTables {
    let mut unary = t.unary.clone();
    let mut pairs = t.pairs.clone();
    let bound = |unary: &[Vec<f64>], pairs: &[PairTable]| -> f64 {
        let mut b = 0.0;
        for &i in comp {
            b += unary[i].iter().copied().fold(f64::INFINITY, f64::min);
            for &(j, pi) in &t.neighbors[i] {
                if i < j {
                    b += pairs[pi]
                        .values
                        .iter()
                        .copied()
                        .fold(f64::INFINITY, f64::min);
                }
            }
        }
        b
    };
    let mut last = bound(&unary, &pairs);
    let mut mins: Vec<f64> = Vec::new();
    let mut avg: Vec<f64> = Vec::new();
    for _round in 0..rounds {
        for &i in comp {
            let inc = &t.neighbors[i];
            if inc.is_empty() {
                continue;
            }
            let di = unary[i].len();
            mins.clear();
            mins.resize(inc.len() * di, f64::INFINITY);
            for (k, &(_, pi)) in inc.iter().enumerate() {
                let pt = &pairs[pi];
                let mk = &mut mins[k * di..(k + 1) * di];
                if pt.i == i {
                    for s in 0..di {
                        mk[s] = pt.values[s * pt.nj..(s + 1) * pt.nj]
                            .iter()
                            .copied()
                            .fold(f64::INFINITY, f64::min);
                    }
                } else {
                    for row in pt.values.chunks_exact(pt.nj) {
                        for s in 0..di {
                            mk[s] = mk[s].min(row[s]);
                        }
                    }
                }
            }
            let share = 1.0 / (inc.len() as f64 + 1.0);
            avg.clear();
            for s in 0..di {
                let mut tot = unary[i][s];
                for k in 0..inc.len() {
                    tot += mins[k * di + s];
                }
                avg.push(tot * share);
            }
            unary[i].copy_from_slice(&avg);
            for (k, &(_, pi)) in inc.iter().enumerate() {
                let pt = &mut pairs[pi];
                let mk = &mins[k * di..(k + 1) * di];
                let nj = pt.nj;
                if pt.i == i {
                    for s in 0..di {
                        let delta = avg[s] - mk[s];
                        for x in &mut pt.values[s * nj..(s + 1) * nj] {
                            *x += delta;
                        }
                    }
                } else {
                    for row in pt.values.chunks_exact_mut(nj) {
                        for s in 0..di {
                            row[s] += avg[s] - mk[s];
                        }
                    }
                }
            }
        }
        let b = bound(&unary, &pairs);
        let done = b - last <= DIFFUSION_MIN_GAIN * (1.0 + b.abs());
        last = b;
        if done || expired() {
            break;
        }
    }
    FiniteTables {
        actions: Vec::new(),
        trajectories: Vec::new(),
        unary,
        pairs,
        neighbors: t.neighbors.clone(),
    }
}
