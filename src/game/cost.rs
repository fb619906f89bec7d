//! Cost terms of the paper's cost designs (eqs. cost_1, cost_2, trackspeed, tanh_cost,
//! cost_inverse). Self terms depend on one agent's predicted trajectory only; pair terms are
//! symmetric functions of two agents' predicted points at the same time step, which is what
//! makes the game an exact potential game (Theorems 3 and 6).

use serde::{Deserialize, Serialize};
use std::fmt;
use std::sync::Arc;

/// One predicted point of a trajectory (after each planning step).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TrajPoint {
    /// Global position, m.
    pub x: f64,
    pub y: f64,
    /// Speed, m/s.
    pub v: f64,
    /// Heading, rad.
    pub phi: f64,
    /// `phi.cos()` and `phi.sin()`, computed once per point because footprint distances
    /// (evaluated for every pair of strategies) need them; [`TrajPoint::with_heading`] sets all three.
    pub cos_phi: f64,
    pub sin_phi: f64,
    /// Station along the road (highway) or along the route (intersection), m.
    pub s: f64,
    /// Lateral offset from the road's right edge (highway; 0 on routes), m.
    pub d: f64,
}

impl TrajPoint {
    /// This point with heading `phi` (and its cosine and sine).
    pub fn with_heading(self, phi: f64) -> Self {
        let (sin_phi, cos_phi) = phi.sin_cos();
        Self {
            phi,
            cos_phi,
            sin_phi,
            ..self
        }
    }
}

/// Speed tracking `sum_k ((v_k - v_d) / v_d)^2` (eq. trackspeed).
pub fn speed_tracking(points: &[TrajPoint], desired_speed: f64) -> f64 {
    points
        .iter()
        .map(|p| {
            let e = (p.v - desired_speed) / desired_speed;
            e * e
        })
        .sum()
}

/// `tanh(x) + 1`, exact to f64 precision but skipping the transcendental where it saturates
/// (|x| > 20 gives tanh = +-1 to within 1e-17, i.e. the same double).
#[inline]
fn tanh_plus_one(x: f64) -> f64 {
    if x > 20.0 {
        2.0
    } else if x < -20.0 {
        0.0
    } else {
        x.tanh() + 1.0
    }
}

/// The tanh box collision cost of eq. tanh_cost: about 4 when the two vehicles are closer
/// than `dxc` longitudinally *and* `dyc` laterally, about 0 otherwise. Distances are taken in
/// the road frame (station and offset), which equals the paper's x/y on a straight road.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TanhBox {
    /// Longitudinal collision distance, m (paper: 7).
    pub dxc: f64,
    /// Lateral collision distance, m (paper: 4.5).
    pub dyc: f64,
    /// Steepness, 1/m^2 (paper: 1000).
    pub beta: f64,
}

impl Default for TanhBox {
    fn default() -> Self {
        Self {
            dxc: 7.0,
            dyc: 4.5,
            beta: 1000.0,
        }
    }
}

impl TanhBox {
    #[inline]
    pub fn eval(&self, a: &TrajPoint, b: &TrajPoint) -> f64 {
        let dd = a.d - b.d;
        let ty = tanh_plus_one(self.beta * (self.dyc * self.dyc - dd * dd));
        if ty == 0.0 {
            return 0.0;
        }
        let ds = a.s - b.s;
        ty * tanh_plus_one(self.beta * (self.dxc * self.dxc - ds * ds))
    }

    /// Squared distances beyond which a factor is exactly zero (used to prune pairs).
    pub fn reach(&self) -> (f64, f64) {
        let tail = 20.0 / self.beta;
        (
            (self.dxc * self.dxc + tail).sqrt(),
            (self.dyc * self.dyc + tail).sqrt(),
        )
    }
}

/// The inverse-distance cost of eq. cost_inverse, `1 / (d^2 + delta)`, applied only to pairs in
/// conflict (see [`crate::road::Intersection::in_conflict`]).
///
/// The paper takes `d` between the vehicles' centres (`body: None`, the default). With real
/// footprints that measure barely separates a crossing from a collision: two 4.5 x 2 m cars
/// meeting at a right angle touch at a centre distance of about 3.25 m, where the cost is
/// only 40% higher than at a safe 4.25 m. With `body` set, `d` is the clearance between the
/// two footprints instead, each covered by three discs along its axis (conservative by at
/// most 0.25 m for the default size); it is a symmetric function of the two points, so the
/// game stays an exact potential game, and the cost reaches `1 / delta` at contact.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct InverseDistance {
    /// Regulariser of the denominator, m^2 (paper: 0.01).
    pub delta: f64,
    /// How far past the end of its conflict zone a vehicle must be before the pair stops
    /// counting as in conflict, m.
    pub clearance: f64,
    /// Footprint whose clearance `d` measures (`None`: distance between centres, as the paper).
    pub body: Option<BoxDims>,
}

/// Footprint of a vehicle: a rectangle centred on the centre of mass, aligned with the body axis.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct BoxDims {
    /// Length along the body axis, m (default 4.5; the paper's axle distances are
    /// `l_f = l_r = 1.5 m`, so 4.5 m leaves 0.75 m of overhang at each end).
    pub length: f64,
    /// Width, m (default 2.0).
    pub width: f64,
}

impl Default for BoxDims {
    fn default() -> Self {
        Self {
            length: 4.5,
            width: 2.0,
        }
    }
}

impl BoxDims {
    /// Radius of each of the three discs that cover the box along its axis.
    pub fn disc_radius(&self) -> f64 {
        let (a, b) = (self.length / 6.0, self.width / 2.0);
        (a * a + b * b).sqrt()
    }
}

impl Default for InverseDistance {
    fn default() -> Self {
        Self {
            delta: 0.01,
            clearance: 2.5,
            body: None,
        }
    }
}

impl InverseDistance {
    #[inline]
    pub fn eval(&self, a: &TrajPoint, b: &TrajPoint) -> f64 {
        let d2 = match &self.body {
            None => {
                let (dx, dy) = (a.x - b.x, a.y - b.y);
                dx * dx + dy * dy
            }
            Some(f) => {
                let c = body_clearance(a, b, f);
                c * c
            }
        };
        1.0 / (d2 + self.delta)
    }
}

/// Clearance between two footprints of size `f`, each covered by three discs at `-L/3, 0, L/3`
/// along its heading; 0 when the discs overlap.
///
/// This is evaluated for every pair of candidate trajectories at every step, so the minimum
/// over the nine disc pairs is taken in closed form rather than by nine distances. With
/// `c` the centre offset, `a`, `b` the two disc steps (`|a| = |b| = L/3 = l`), the squared
/// distance of discs `(ka, kb)` is `|w + ka a|^2` with `w = c - kb b`, and its minimum over
/// `ka` in {-1, 0, 1} is `|w|^2 + min(0, l^2 - 2 |w.a|)`; `|w|^2` and `w.a` follow from the
/// four products `c.c`, `c.b`, `c.a`, `a.b`.
///
/// The grouping by `kb` is not symmetric in rounding, so the two points are put in a canonical
/// order first: the cost must be exactly symmetric for the game to be an exact potential game.
#[inline]
fn body_clearance(a: &TrajPoint, b: &TrajPoint, f: &BoxDims) -> f64 {
    let (a, b) = if (a.x, a.y) <= (b.x, b.y) {
        (a, b)
    } else {
        (b, a)
    };
    let step = f.length / 3.0;
    let l2 = step * step;
    let (ax, ay) = (step * a.cos_phi, step * a.sin_phi);
    let (bx, by) = (step * b.cos_phi, step * b.sin_phi);
    let (cx, cy) = (a.x - b.x, a.y - b.y);
    let cc = cx * cx + cy * cy;
    let ca = cx * ax + cy * ay;
    let cb = cx * bx + cy * by;
    let ab = ax * bx + ay * by;
    let best = |w2: f64, wa: f64| w2 + (l2 - 2.0 * wa.abs()).min(0.0);
    let mid = best(cc, ca);
    let plus = best(cc - 2.0 * cb + l2, ca - ab);
    let minus = best(cc + 2.0 * cb + l2, ca + ab);
    let min2 = mid.min(plus).min(minus).max(0.0);
    (min2.sqrt() - 2.0 * f.disc_radius()).max(0.0)
}

/// A user-supplied pair cost `J(p_i, p_j)`. The game builder checks it is symmetric on the
/// game's own predicted trajectories and refuses it otherwise.
#[derive(Clone)]
pub struct CustomPair {
    pub name: String,
    #[allow(clippy::type_complexity)]
    pub f: Arc<dyn Fn(&TrajPoint, &TrajPoint) -> f64 + Send + Sync>,
}

impl fmt::Debug for CustomPair {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "CustomPair({})", self.name)
    }
}

impl PartialEq for CustomPair {
    fn eq(&self, other: &Self) -> bool {
        self.name == other.name && Arc::ptr_eq(&self.f, &other.f)
    }
}

/// The pairwise interaction cost an agent uses.
#[derive(Debug, Clone, PartialEq)]
pub enum PairTerm {
    TanhBox(TanhBox),
    InverseDistance(InverseDistance),
    Custom(CustomPair),
    /// No interaction cost (Theorem 1 games).
    None,
}

impl PairTerm {
    pub fn name(&self) -> String {
        match self {
            PairTerm::TanhBox(_) => "tanh_box".into(),
            PairTerm::InverseDistance(_) => "inverse_distance".into(),
            PairTerm::Custom(c) => c.name.clone(),
            PairTerm::None => "none".into(),
        }
    }

    /// Per-step cost `J(a, b)`.
    #[inline]
    pub fn eval(&self, a: &TrajPoint, b: &TrajPoint) -> f64 {
        match self {
            PairTerm::TanhBox(t) => t.eval(a, b),
            PairTerm::InverseDistance(t) => t.eval(a, b),
            PairTerm::Custom(c) => (c.f)(a, b),
            PairTerm::None => 0.0,
        }
    }

    /// Cumulative pair cost `V_ij = sum_k J(a_k, b_k)` (eq. collision_design).
    pub fn cumulative(&self, a: &[TrajPoint], b: &[TrajPoint]) -> f64 {
        a.iter().zip(b).map(|(p, q)| self.eval(p, q)).sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pt(s: f64, d: f64) -> TrajPoint {
        TrajPoint {
            x: s,
            y: d,
            s,
            d,
            ..Default::default()
        }
    }

    #[test]
    fn tanh_box_is_four_inside_zero_outside() {
        let t = TanhBox::default();
        assert!((t.eval(&pt(0.0, 2.5), &pt(5.0, 2.5)) - 4.0).abs() < 1e-12);
        assert_eq!(t.eval(&pt(0.0, 2.5), &pt(8.0, 2.5)), 0.0);
        assert_eq!(
            t.eval(&pt(0.0, 2.5), &pt(1.0, 7.5)),
            0.0,
            "adjacent lane is not a threat"
        );
        let a = pt(3.0, 1.0);
        let b = pt(9.99, 4.0);
        assert_eq!(t.eval(&a, &b), t.eval(&b, &a));
    }

    #[test]
    fn inverse_distance_matches_formula() {
        let t = InverseDistance::default();
        let v = t.eval(&pt(0.0, 0.0), &pt(3.0, 4.0));
        assert!((v - 1.0 / 25.01).abs() < 1e-15);
    }

    /// The closed-form disc minimum equals the nine explicit disc distances.
    #[test]
    fn body_clearance_equals_the_nine_disc_distances() {
        use rand::{Rng, SeedableRng};
        let f = BoxDims::default();
        let brute = |a: &TrajPoint, b: &TrajPoint| {
            let step = f.length / 3.0;
            let mut min2 = f64::INFINITY;
            for ka in [-1.0, 0.0, 1.0] {
                for kb in [-1.0, 0.0, 1.0] {
                    let dx = a.x + ka * step * a.cos_phi - b.x - kb * step * b.cos_phi;
                    let dy = a.y + ka * step * a.sin_phi - b.y - kb * step * b.sin_phi;
                    min2 = min2.min(dx * dx + dy * dy);
                }
            }
            (min2.sqrt() - 2.0 * f.disc_radius()).max(0.0)
        };
        let mut rng = rand::rngs::StdRng::seed_from_u64(7);
        for k in 0..20_000 {
            // Mostly near contact, where the value matters, some far apart.
            let r = if k % 4 == 0 { 60.0 } else { 6.0 };
            let p = |rng: &mut rand::rngs::StdRng| {
                TrajPoint {
                    x: rng.gen_range(-r..r),
                    y: rng.gen_range(-r..r),
                    ..Default::default()
                }
                .with_heading(rng.gen_range(-4.0..4.0))
            };
            let (a, b) = (p(&mut rng), p(&mut rng));
            let (fast, slow) = (body_clearance(&a, &b, &f), brute(&a, &b));
            assert!((fast - slow).abs() < 1e-9, "{a:?} {b:?}: {fast} vs {slow}");
        }
    }

    #[test]
    fn body_inverse_distance_measures_footprint_clearance() {
        let t = InverseDistance {
            body: Some(BoxDims {
                length: 4.5,
                width: 2.0,
            }),
            ..Default::default()
        };
        let at = |x: f64, y: f64, phi: f64| {
            TrajPoint {
                x,
                y,
                ..Default::default()
            }
            .with_heading(phi)
        };
        let r2 = 2.0 * 1.25;
        // Side by side, both heading +x, 5 m apart: clearance 5 - 2r.
        let v = t.eval(&at(0.0, 0.0, 0.0), &at(0.0, 5.0, 0.0));
        let c = 5.0 - r2;
        assert!((v - 1.0 / (c * c + 0.01)).abs() < 1e-12);
        // A right-angle nose-to-side touch (centres 3.25 m apart) is a contact: 1 / delta.
        let touch = t.eval(
            &at(0.0, 0.0, 0.0),
            &at(3.25, 0.0, std::f64::consts::FRAC_PI_2),
        );
        assert!((touch - 100.0).abs() < 1e-9);
        // Symmetric in its two arguments.
        let (p, q) = (at(1.0, -2.0, 0.3), at(-4.0, 3.0, 2.0));
        assert_eq!(t.eval(&p, &q), t.eval(&q, &p));
        // Far apart it approaches the centre measure minus the discs' reach.
        assert!(t.eval(&p, &q) > InverseDistance::default().eval(&p, &q));
    }
}
