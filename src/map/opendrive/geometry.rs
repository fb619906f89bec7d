//! Reference-line geometry of OpenDRIVE roads: straight lines, arcs, clothoids (spirals),
//! cubic polynomials and parametric cubics, each evaluated at stations along its arc length.
//!
//! Lines and arcs have closed forms. A clothoid (curvature linear in s) has no elementary
//! closed form; its position is integrated numerically with 5-point Gauss–Legendre panels
//! short enough that the heading turns at most 0.05 rad across one, which keeps the position
//! error far below a millimetre for any road a file describes. A `poly3` is given in its
//! local u coordinate, not in arc length, so its stations are found through a table of arc
//! length against u. A `paramPoly3`'s parameter is taken as proportional to arc length, as
//! the standard defines it (p = s for `arcLength`, p = s / length for `normalized`).

/// A point on a reference line with the line's heading there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    pub x: f64,
    pub y: f64,
    /// rad, counter-clockwise from +x.
    pub hdg: f64,
}

/// The shape of one `<geometry>` record, in its local frame.
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    Line,
    Arc {
        curvature: f64,
    },
    Spiral {
        curv_start: f64,
        curv_end: f64,
    },
    Poly3 {
        a: f64,
        b: f64,
        c: f64,
        d: f64,
    },
    ParamPoly3 {
        u: [f64; 4],
        v: [f64; 4],
        /// True for `pRange="normalized"` (p in [0, 1]), false for `arcLength`.
        normalized: bool,
    },
}

/// One `<geometry>` record: where it starts on the road, its start pose, length and shape.
#[derive(Debug, Clone, PartialEq)]
pub struct Segment {
    pub s: f64,
    pub start: Pose,
    pub length: f64,
    pub shape: Shape,
}

/// Gauss–Legendre nodes and weights on [-1, 1], 5 points.
const GL_X: [f64; 5] = [
    0.0,
    -0.538_469_310_105_683_1,
    0.538_469_310_105_683_1,
    -0.906_179_845_938_664,
    0.906_179_845_938_664,
];
const GL_W: [f64; 5] = [
    0.568_888_888_888_888_9,
    0.478_628_670_499_366_5,
    0.478_628_670_499_366_5,
    0.236_926_885_056_189_1,
    0.236_926_885_056_189_1,
];

/// Most quadrature panels one step of a clothoid takes: a hostile curvature cannot make
/// sampling hang; a real road needs a handful.
const MAX_PANELS: usize = 4096;

fn cubic(c: &[f64; 4], p: f64) -> f64 {
    c[0] + p * (c[1] + p * (c[2] + p * c[3]))
}

fn cubic_slope(c: &[f64; 4], p: f64) -> f64 {
    c[1] + p * (2.0 * c[2] + p * 3.0 * c[3])
}

impl Segment {
    /// The pose at local station `ds` (0 at the segment's start).
    pub fn pose_at(&self, ds: f64) -> Pose {
        self.sample(&[ds]).pop().unwrap_or(self.start)
    }

    /// Poses at increasing local stations `ds`, one per station.
    pub fn sample(&self, ds: &[f64]) -> Vec<Pose> {
        let Pose { x, y, hdg } = self.start;
        let (sh, ch) = hdg.sin_cos();
        // Local (u, v, local heading) to global.
        let place = |u: f64, v: f64, h: f64| Pose {
            x: x + u * ch - v * sh,
            y: y + u * sh + v * ch,
            hdg: hdg + h,
        };
        match &self.shape {
            Shape::Line => ds.iter().map(|&s| place(s, 0.0, 0.0)).collect(),
            Shape::Arc { curvature: k } => ds
                .iter()
                .map(|&s| {
                    let a = k * s;
                    if a.abs() < 1e-9 {
                        // sin(a)/k and (1 - cos a)/k by their series: no 0/0.
                        place(s - k * k * s * s * s / 6.0, k * s * s / 2.0, a)
                    } else {
                        place(a.sin() / k, (1.0 - a.cos()) / k, a)
                    }
                })
                .collect(),
            Shape::Spiral {
                curv_start,
                curv_end,
            } => {
                let k0 = *curv_start;
                let rate = if self.length > 0.0 {
                    (curv_end - curv_start) / self.length
                } else {
                    0.0
                };
                let theta = |s: f64| s * (k0 + 0.5 * rate * s);
                let (mut u, mut v, mut at) = (0.0, 0.0, 0.0);
                let mut out = Vec::with_capacity(ds.len());
                for &s in ds {
                    let span = s - at;
                    if span > 0.0 {
                        let kmax = (k0 + rate * at).abs().max((k0 + rate * s).abs());
                        let turns = (kmax * span / 0.05).ceil();
                        let panels = if turns.is_finite() {
                            (turns as usize).clamp(1, MAX_PANELS)
                        } else {
                            MAX_PANELS
                        };
                        let h = span / panels as f64;
                        for p in 0..panels {
                            let mid = at + (p as f64 + 0.5) * h;
                            for (xi, w) in GL_X.iter().zip(GL_W) {
                                let t = theta(mid + 0.5 * h * xi);
                                u += 0.5 * h * w * t.cos();
                                v += 0.5 * h * w * t.sin();
                            }
                        }
                        at = s;
                    }
                    out.push(place(u, v, theta(at)));
                }
                out
            }
            Shape::Poly3 { a, b, c, d } => {
                let coef = [*a, *b, *c, *d];
                let mut table = Poly3Table::new(&coef);
                ds.iter()
                    .map(|&s| {
                        let uu = table.u_at(s);
                        place(uu, cubic(&coef, uu), cubic_slope(&coef, uu).atan())
                    })
                    .collect()
            }
            Shape::ParamPoly3 {
                u: cu,
                v: cv,
                normalized,
            } => ds
                .iter()
                .map(|&s| {
                    let p = if *normalized && self.length > 0.0 {
                        s / self.length
                    } else {
                        s
                    };
                    let (du, dv) = (cubic_slope(cu, p), cubic_slope(cv, p));
                    let h = if du == 0.0 && dv == 0.0 {
                        0.0
                    } else {
                        dv.atan2(du)
                    };
                    place(cubic(cu, p), cubic(cv, p), h)
                })
                .collect(),
        }
    }
}

/// Arc length of a `poly3` against its u coordinate, extended as stations ask for it
/// (stations arrive in increasing order), so that u at a station is found by interpolation.
struct Poly3Table<'a> {
    coef: &'a [f64; 4],
    /// (u, arc length) every `STEP` of u, from (0, 0).
    rows: Vec<(f64, f64)>,
}

impl<'a> Poly3Table<'a> {
    const STEP: f64 = 0.05;

    fn new(coef: &'a [f64; 4]) -> Self {
        Self {
            coef,
            rows: vec![(0.0, 0.0)],
        }
    }

    fn speed(&self, u: f64) -> f64 {
        cubic_slope(self.coef, u).hypot(1.0)
    }

    fn u_at(&mut self, s: f64) -> f64 {
        if s.is_nan() || s <= 0.0 {
            return 0.0;
        }
        // The arc is at least as long as its u span, so u <= s: the table stops growing.
        while let Some(&(u, len)) = self.rows.last() {
            if len >= s || self.rows.len() > 2_000_000 {
                break;
            }
            let h = Self::STEP;
            let mut add = 0.0;
            for (xi, w) in GL_X.iter().zip(GL_W) {
                add += 0.5 * h * w * self.speed(u + 0.5 * h * (1.0 + xi));
            }
            self.rows.push((u + h, len + add));
        }
        let k = self.rows.partition_point(|&(_, len)| len < s);
        match (
            k.checked_sub(1).and_then(|j| self.rows.get(j)),
            self.rows.get(k),
        ) {
            (Some(&(u0, l0)), Some(&(u1, l1))) if l1 > l0 => u0 + (u1 - u0) * (s - l0) / (l1 - l0),
            (_, Some(&(u1, _))) => u1,
            (Some(&(u0, _)), None) => u0,
            (None, None) => 0.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn seg(shape: Shape, length: f64) -> Segment {
        Segment {
            s: 0.0,
            start: Pose {
                x: 1.0,
                y: 2.0,
                hdg: 0.3,
            },
            length,
            shape,
        }
    }

    #[test]
    fn a_clothoid_with_constant_curvature_is_the_arc() {
        let arc = seg(Shape::Arc { curvature: 0.02 }, 100.0);
        let sp = seg(
            Shape::Spiral {
                curv_start: 0.02,
                curv_end: 0.02,
            },
            100.0,
        );
        let stations: Vec<f64> = (0..=100).map(f64::from).collect();
        for (a, b) in arc.sample(&stations).iter().zip(sp.sample(&stations)) {
            assert!((a.x - b.x).abs() < 1e-9 && (a.y - b.y).abs() < 1e-9);
            assert!((a.hdg - b.hdg).abs() < 1e-12);
        }
    }

    #[test]
    fn a_straight_poly3_is_a_line_and_a_sloped_one_is_measured_along_the_curve() {
        let flat = seg(
            Shape::Poly3 {
                a: 0.0,
                b: 0.0,
                c: 0.0,
                d: 0.0,
            },
            10.0,
        );
        let line = seg(Shape::Line, 10.0);
        let (p, q) = (flat.pose_at(7.5), line.pose_at(7.5));
        assert!((p.x - q.x).abs() < 1e-12 && (p.y - q.y).abs() < 1e-12);
        // v = u: a line at 45 degrees in the local frame, so s = u * sqrt(2).
        let slope = seg(
            Shape::Poly3 {
                a: 0.0,
                b: 1.0,
                c: 0.0,
                d: 0.0,
            },
            10.0,
        );
        let p = slope.pose_at(2f64.sqrt() * 3.0);
        let (sh, ch) = 0.3f64.sin_cos();
        assert!((p.x - (1.0 + 3.0 * ch - 3.0 * sh)).abs() < 1e-9);
        assert!((p.y - (2.0 + 3.0 * sh + 3.0 * ch)).abs() < 1e-9);
    }
}
