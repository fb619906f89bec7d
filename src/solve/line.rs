//! One-dimensional minimisation on an interval: dense sampling to locate the basins, then
//! Brent's method (golden section with parabolic steps) inside each promising bracket.
//!
//! Used by the continuous certificate, the continuous solver's coordinate refinement and
//! epsilon-best-response dynamics: in all three the object is one agent's cost as a function
//! of its own acceleration with the others held fixed.

/// Brent's bounded minimiser of `f` on `[a, b]` (Brent 1973, "Algorithms for minimization
/// without derivatives", ch. 5), to absolute tolerance about `tol` in `x`.
///
/// Returns `(x, f(x))`, the best point evaluated. Never evaluates outside `[a, b]`.
pub fn brent<F: FnMut(f64) -> f64>(
    mut f: F,
    a: f64,
    b: f64,
    tol: f64,
    max_iter: usize,
) -> (f64, f64) {
    const CGOLD: f64 = 0.381_966_011_250_105_1;
    let (mut a, mut b) = if a <= b { (a, b) } else { (b, a) };
    let mut x = a + CGOLD * (b - a);
    let (mut w, mut v) = (x, x);
    let mut fx = f(x);
    let (mut fw, mut fv) = (fx, fx);
    let (mut d, mut e) = (0.0f64, 0.0f64);
    for _ in 0..max_iter {
        let xm = 0.5 * (a + b);
        let tol1 = tol.max(1e-15) + 1e-12 * x.abs();
        let tol2 = 2.0 * tol1;
        if (x - xm).abs() <= tol2 - 0.5 * (b - a) {
            break;
        }
        let mut golden = true;
        if e.abs() > tol1 {
            // Parabola through (v, fv), (w, fw), (x, fx).
            let r = (x - w) * (fx - fv);
            let mut q = (x - v) * (fx - fw);
            let mut p = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            }
            q = q.abs();
            let etemp = e;
            e = d;
            if p.abs() < (0.5 * q * etemp).abs() && p > q * (a - x) && p < q * (b - x) {
                d = p / q;
                let u = x + d;
                if u - a < tol2 || b - u < tol2 {
                    d = if xm >= x { tol1 } else { -tol1 };
                }
                golden = false;
            }
        }
        if golden {
            e = if x >= xm { a - x } else { b - x };
            d = CGOLD * e;
        }
        let u = if d.abs() >= tol1 {
            x + d
        } else if d > 0.0 {
            x + tol1
        } else {
            x - tol1
        };
        let u = u.clamp(a, b);
        let fu = f(u);
        if fu <= fx {
            if u >= x {
                a = x;
            } else {
                b = x;
            }
            (v, fv) = (w, fw);
            (w, fw) = (x, fx);
            (x, fx) = (u, fu);
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                (v, fv) = (w, fw);
                (w, fw) = (u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    (x, fx)
}

/// Settings of the global 1-D search.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LineSearch {
    /// Evenly spaced samples over the interval (>= 2).
    pub grid: usize,
    /// How many of the best grid local minima are refined by Brent's method.
    pub refine: usize,
    /// Absolute tolerance of the refinement in the argument.
    pub tol: f64,
}

impl Default for LineSearch {
    fn default() -> Self {
        Self {
            grid: 61,
            refine: 3,
            tol: 1e-8,
        }
    }
}

impl LineSearch {
    /// Global search of `f` over `[lo, hi]`: sample the grid, refine the `refine` lowest grid
    /// local minima within their neighbouring grid cells, and return the best point found.
    /// Extra candidate points (e.g. the current action) are evaluated too, so the result is
    /// never worse than any of them.
    pub fn minimise<F: FnMut(f64) -> f64>(
        &self,
        mut f: F,
        lo: f64,
        hi: f64,
        extra: &[f64],
    ) -> (f64, f64) {
        let g = self.grid.max(2);
        if hi <= lo {
            let v = f(lo);
            return (lo, v);
        }
        let h = (hi - lo) / (g - 1) as f64;
        let xs: Vec<f64> = (0..g)
            .map(|k| if k + 1 == g { hi } else { lo + h * k as f64 })
            .collect();
        let fs: Vec<f64> = xs.iter().map(|&x| f(x)).collect();
        let mut best = (xs[0], fs[0]);
        for (&x, &v) in xs.iter().zip(&fs) {
            if v < best.1 {
                best = (x, v);
            }
        }
        // Grid local minima, best first (ties by position, for determinism).
        let mut minima: Vec<usize> = (0..g)
            .filter(|&k| (k == 0 || fs[k] <= fs[k - 1]) && (k + 1 == g || fs[k] <= fs[k + 1]))
            .collect();
        minima.sort_by(|&p, &q| fs[p].total_cmp(&fs[q]).then(p.cmp(&q)));
        for &k in minima.iter().take(self.refine) {
            let a = xs[k.saturating_sub(1)];
            let b = xs[(k + 1).min(g - 1)];
            let (x, v) = brent(&mut f, a, b, self.tol, 100);
            if v < best.1 {
                best = (x, v);
            }
        }
        for &x in extra {
            if x >= lo && x <= hi {
                let v = f(x);
                if v < best.1 {
                    best = (x, v);
                }
            }
        }
        best
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn brent_finds_parabola_minimum_inside_and_at_edges() {
        let (x, v) = brent(|x| (x - 0.3).powi(2) + 1.0, -3.0, 3.0, 1e-10, 100);
        assert!((x - 0.3).abs() < 1e-7 && (v - 1.0).abs() < 1e-12, "{x} {v}");
        let (x, _) = brent(|x| x, -3.0, 3.0, 1e-10, 100);
        assert!((x + 3.0).abs() < 1e-6, "{x}");
    }

    #[test]
    fn global_search_escapes_a_local_minimum() {
        // Two wells; the deeper one is narrow.
        let f = |x: f64| (x * x - 4.0).powi(2) * 0.1 - 3.0 * (-(x - 2.0).powi(2) * 20.0).exp();
        let (x, _) = LineSearch::default().minimise(f, -3.0, 3.0, &[]);
        assert!((x - 2.0).abs() < 0.05, "{x}");
    }
}
