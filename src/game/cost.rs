//! Cost terms of the paper's cost designs (eqs. cost_1, cost_2, trackspeed, tanh_cost,
//! cost_inverse). Self terms depend on one agent's predicted trajectory only; pair terms are
//! symmetric functions of two agents' predicted points at the same time step, which is what
//! makes the game an exact potential game (Theorems 3 and 6).

use crate::road::geometry::{heading_vector, Point2, Vector2};
use crate::road::BoxDims;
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
    /// Footprint of the vehicle this point belongs to (pair terms with real footprints read
    /// it; [`Game::rollout`](crate::game::Game::rollout) copies the agent's own).
    pub dims: BoxDims,
}

impl TrajPoint {
    /// This point with heading `phi` (and its cosine and sine).
    pub fn with_heading(self, phi: f64) -> Self {
        let dir = heading_vector(phi);
        let (cos_phi, sin_phi) = (dir.x, dir.y);
        Self {
            phi,
            cos_phi,
            sin_phi,
            ..self
        }
    }

    /// Global position, m.
    #[inline]
    pub fn position(&self) -> Point2<f64> {
        Point2::new(self.x, self.y)
    }

    /// Unit vector of the heading (from the stored cosine and sine).
    #[inline]
    pub fn direction(&self) -> Vector2<f64> {
        Vector2::new(self.cos_phi, self.sin_phi)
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
///
/// Two switches extend the paper's term (both off by default, which is the paper's term):
///
/// - `footprints`: the box is sized by the two vehicles' own footprints,
///   `dxc = (L_i + L_j) / 2 + margin_x`, `dyc = (W_i + W_j) / 2 + margin_y`. The paper's fixed
///   7 m ignores the vehicles' size: a car touches a 12 m truck at 8.25 m between centres.
///   Both sizes are sums, so the term stays exactly symmetric in the pair.
/// - `swept`: the term also looks between the samples. Within one planning step the relative
///   position `(s_i - s_j, d_i - d_j)` is taken as moving on the straight segment between the
///   two samples; if that segment crosses the box, the step costs at least the term at the
///   middle of the crossing. A plan in which the ego passes through its leader between two
///   0.5 s samples (ends up ahead of it) then costs as a contact instead of nothing. The
///   segment of step `k` starts at step `k - 1` (at the current state for the first step), and
///   the relative segment of `(j, i)` is the exact negation of that of `(i, j)`, so this too is
///   exactly symmetric.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TanhBox {
    /// Longitudinal collision distance, m (paper: 7; unused with `footprints`).
    pub dxc: f64,
    /// Lateral collision distance, m (paper: 4.5; unused with `footprints`).
    pub dyc: f64,
    /// Steepness, 1/m^2 (paper: 1000).
    pub beta: f64,
    /// Size the box by both vehicles' own length and width (paper: no).
    pub footprints: bool,
    /// With `footprints`: longitudinal clearance added to the half-length sum, m. 2.5 m gives
    /// the paper's 7 m between two 4.5 m cars.
    pub margin_x: f64,
    /// With `footprints`: lateral clearance added to the half-width sum, m. 2.0 m gives 4 m
    /// between two 2 m cars (the paper's 4.5 m leaves only 0.5 m of the 5 m lane spacing, and
    /// two 2.5 m trucks in adjacent lanes would touch the box); two trucks get 4.5 m.
    pub margin_y: f64,
    /// Also charge crossings between samples (paper: no).
    pub swept: bool,
    /// With `footprints`: the road's lane width, m, when known. The lateral extent then
    /// stays at most `lane_width - LANE_KEEPING_SLACK`, so that a vehicle centred in the
    /// adjacent lane is no contact on narrow lanes (on 3.5 m lanes two 2 m cars would be at
    /// 3.5 m, inside the 4 m of `margin_y` alone); the extent never drops below the
    /// half-width sum (bodies that overlap laterally are a contact). `None`: `margin_y` as
    /// it is (the 5 m lanes `margin_y` was chosen for are unaffected either way).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lane_width: Option<f64>,
}

/// \[m\] how far inside the adjacent lane's centre the lateral extent of the footprint box
/// ends ([`TanhBox::lane_width`]): a neighbour that keeps its lane within this much of its
/// centre is no contact.
pub const LANE_KEEPING_SLACK: f64 = 0.5;

impl Default for TanhBox {
    fn default() -> Self {
        Self {
            dxc: 7.0,
            dyc: 4.5,
            beta: 1000.0,
            footprints: false,
            margin_x: 2.5,
            margin_y: 2.0,
            swept: false,
            lane_width: None,
        }
    }
}

impl TanhBox {
    /// The paper's term (eq. tanh_cost with its 7 m x 4.5 m box, samples only).
    pub fn paper() -> Self {
        Self::default()
    }

    /// Box with real footprints and the check between samples.
    pub fn footprints() -> Self {
        Self {
            footprints: true,
            swept: true,
            ..Self::default()
        }
    }

    /// The collision distances `(dxc, dyc)` between the vehicles of sizes `a` and `b`.
    #[inline]
    pub fn extent(&self, a: &BoxDims, b: &BoxDims) -> (f64, f64) {
        if self.footprints {
            let bodies = 0.5 * (a.width + b.width);
            let margin_y = match self.lane_width {
                Some(w) => self
                    .margin_y
                    .min((w - LANE_KEEPING_SLACK - bodies).max(0.0)),
                None => self.margin_y,
            };
            (
                0.5 * (a.length + b.length) + self.margin_x,
                bodies + margin_y,
            )
        } else {
            (self.dxc, self.dyc)
        }
    }

    /// The first field outside its range, with the reason.
    pub fn invalid_field(&self) -> Option<(&'static str, f64)> {
        [
            ("tanh_box.dxc", self.dxc),
            ("tanh_box.dyc", self.dyc),
            ("tanh_box.beta", self.beta),
            ("tanh_box.margin_x", self.margin_x),
            ("tanh_box.margin_y", self.margin_y),
            ("tanh_box.lane_width", self.lane_width.unwrap_or(0.0)),
        ]
        .into_iter()
        .find(|&(_, v)| !(v.is_finite() && v >= 0.0))
    }

    #[inline]
    fn box_value(&self, ds: f64, dd: f64, dxc: f64, dyc: f64) -> f64 {
        let ty = tanh_plus_one(self.beta * (dyc * dyc - dd * dd));
        if ty == 0.0 {
            return 0.0;
        }
        ty * tanh_plus_one(self.beta * (dxc * dxc - ds * ds))
    }

    #[inline]
    pub fn eval(&self, a: &TrajPoint, b: &TrajPoint) -> f64 {
        let (dxc, dyc) = self.extent(&a.dims, &b.dims);
        self.box_value(a.s - b.s, a.d - b.d, dxc, dyc)
    }

    /// The term at the middle of the part of the relative segment from `(a0 - b0)` to
    /// `(a1 - b1)` that lies inside the box (0 when the segment misses it).
    pub fn swept_eval(
        &self,
        a0: &TrajPoint,
        b0: &TrajPoint,
        a1: &TrajPoint,
        b1: &TrajPoint,
    ) -> f64 {
        let (dxc, dyc) = self.extent(&a1.dims, &b1.dims);
        let (mut s0, mut d0, mut s1, mut d1) = (a0.s - b0.s, a0.d - b0.d, a1.s - b1.s, a1.d - b1.d);
        // Canonical orientation: (j, i) gives the exact negation of (i, j); flip to one of
        // the two so both orders run the same arithmetic.
        if s0 < 0.0
            || (s0 == 0.0 && (d0 < 0.0 || (d0 == 0.0 && (s1 < 0.0 || (s1 == 0.0 && d1 < 0.0)))))
        {
            (s0, d0, s1, d1) = (-s0, -d0, -s1, -d1);
        }
        // Liang-Barsky clip of the segment against [-dxc, dxc] x [-dyc, dyc].
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        for (p, q) in [
            (-(s1 - s0), s0 + dxc),
            (s1 - s0, dxc - s0),
            (-(d1 - d0), d0 + dyc),
            (d1 - d0, dyc - d0),
        ] {
            if p == 0.0 {
                if q < 0.0 {
                    return 0.0;
                }
            } else {
                let r = q / p;
                if p < 0.0 {
                    t0 = t0.max(r);
                } else {
                    t1 = t1.min(r);
                }
            }
        }
        if t0 > t1 {
            return 0.0;
        }
        let t = 0.5 * (t0 + t1);
        self.box_value(s0 + t * (s1 - s0), d0 + t * (d1 - d0), dxc, dyc)
    }

    /// Station and offset distances beyond which the term is exactly zero for vehicles of
    /// sizes `a` and `b` (used to prune pairs).
    pub fn reach_for(&self, a: &BoxDims, b: &BoxDims) -> (f64, f64) {
        let (dxc, dyc) = self.extent(a, b);
        let tail = 20.0 / self.beta;
        ((dxc * dxc + tail).sqrt(), (dyc * dyc + tail).sqrt())
    }

    /// [`TanhBox::reach_for`] of two default-size vehicles.
    pub fn reach(&self) -> (f64, f64) {
        self.reach_for(&BoxDims::default(), &BoxDims::default())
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
            None => (a.position() - b.position()).norm_squared(),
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
    let (da, db) = (a.direction() * step, b.direction() * step);
    let c = a.position() - b.position();
    let cc = c.norm_squared();
    let ca = c.dot(&da);
    let cb = c.dot(&db);
    let ab = da.dot(&db);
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

    /// [`PairTerm::cumulative`] of trajectories that start from the current points `a0`, `b0`
    /// (not part of the sums): a swept tanh box also charges crossings between samples,
    /// step `k` costing `max(J(a_k, b_k), J_swept(k - 1 -> k))`.
    pub fn cumulative_from(
        &self,
        a0: &TrajPoint,
        b0: &TrajPoint,
        a: &[TrajPoint],
        b: &[TrajPoint],
    ) -> f64 {
        match self {
            PairTerm::TanhBox(t) if t.swept => {
                let (mut pa, mut pb) = (a0, b0);
                let mut sum = 0.0;
                for (p, q) in a.iter().zip(b) {
                    sum += t.eval(p, q).max(t.swept_eval(pa, pb, p, q));
                    (pa, pb) = (p, q);
                }
                sum
            }
            _ => self.cumulative(a, b),
        }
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
    fn footprint_box_is_sized_by_both_vehicles() {
        let truck = BoxDims {
            length: 12.0,
            width: 2.5,
        };
        let with = |mut p: TrajPoint, dims: BoxDims| {
            p.dims = dims;
            p
        };
        let (car, lorry) = (
            with(pt(0.0, 2.5), BoxDims::default()),
            with(pt(10.0, 2.5), truck),
        );
        // A car 10 m behind a truck's centre is 1.75 m from its tail: a contact for the
        // footprint box, nothing for the paper's 7 m box.
        assert_eq!(TanhBox::paper().eval(&car, &lorry), 0.0);
        let t = TanhBox::footprints();
        assert!((t.eval(&car, &lorry) - 4.0).abs() < 1e-9);
        assert_eq!(t.eval(&car, &lorry), t.eval(&lorry, &car));
        // Two cars: the paper's 7 m; a truck in the next lane (5 m) is no contact.
        assert_eq!(
            t.extent(&BoxDims::default(), &BoxDims::default()),
            (7.0, 4.0)
        );
        assert_eq!(t.eval(&car, &with(pt(3.0, 7.5), truck)), 0.0);
    }

    #[test]
    fn passing_through_a_vehicle_between_samples_costs_as_a_contact() {
        // The follower goes from 10 m behind to 10 m ahead of its leader in one step: both
        // samples are outside the 7 m box.
        let (a0, a1) = (pt(0.0, 2.5), pt(20.0, 2.5));
        let (b0, b1) = (pt(10.0, 2.5), pt(10.0, 2.5));
        let paper = PairTerm::TanhBox(TanhBox::paper());
        assert_eq!(paper.cumulative_from(&a0, &b0, &[a1], &[b1]), 0.0);
        let swept = PairTerm::TanhBox(TanhBox::footprints());
        let c = swept.cumulative_from(&a0, &b0, &[a1], &[b1]);
        assert!((c - 4.0).abs() < 1e-9, "{c}");
        assert_eq!(c, swept.cumulative_from(&b0, &a0, &[b1], &[a1]));
        // In the next lane the same pass is no contact.
        let b_next = pt(10.0, 7.5);
        assert_eq!(swept.cumulative_from(&a0, &b_next, &[a1], &[b_next]), 0.0);
    }

    #[test]
    fn swept_term_is_exactly_symmetric() {
        use rand::{Rng, SeedableRng};
        let t = TanhBox::footprints();
        let mut rng = rand::rngs::StdRng::seed_from_u64(3);
        let p = |rng: &mut rand::rngs::StdRng| {
            let mut q = pt(rng.gen_range(-20.0..20.0), rng.gen_range(0.0..15.0));
            q.dims.length = rng.gen_range(4.0..12.0);
            q
        };
        for _ in 0..10_000 {
            let (a0, b0, a1, b1) = (p(&mut rng), p(&mut rng), p(&mut rng), p(&mut rng));
            assert_eq!(
                t.swept_eval(&a0, &b0, &a1, &b1),
                t.swept_eval(&b0, &a0, &b1, &a1)
            );
        }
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
