//! Planar paths made of straight lines and circular arcs, parameterised by arc length.
//!
//! Used for the highway's right edge and for intersection routes. Beyond either end a path
//! continues straight along its end tangent, so every station has a pose.

use std::f64::consts::PI;

/// One piece of a path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Piece {
    Line {
        length: f64,
    },
    /// Circular arc; curvature in 1/m, positive turning left.
    Arc {
        length: f64,
        curvature: f64,
    },
}

impl Piece {
    pub fn length(&self) -> f64 {
        match *self {
            Piece::Line { length } | Piece::Arc { length, .. } => length,
        }
    }
}

/// A pose on a path at station `s`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathPose {
    pub s: f64,
    pub x: f64,
    pub y: f64,
    pub heading: f64,
    pub curvature: f64,
    /// Signed lateral offset (left positive) of the projected point; 0 for [`Path::pose`].
    pub offset: f64,
}

#[derive(Debug, Clone, PartialEq)]
struct Placed {
    piece: Piece,
    s0: f64,
    x0: f64,
    y0: f64,
    h0: f64,
    /// `h0.cos()`, `h0.sin()`: poses are evaluated for every predicted point of every
    /// candidate action, so the start direction is computed once.
    cos_h0: f64,
    sin_h0: f64,
}

/// A tangent-continuous chain of pieces.
#[derive(Debug, Clone, PartialEq)]
pub struct Path {
    placed: Vec<Placed>,
    length: f64,
}

fn wrap(a: f64) -> f64 {
    let mut a = (a + PI) % (2.0 * PI);
    if a < 0.0 {
        a += 2.0 * PI;
    }
    a - PI
}

impl Placed {
    fn pose_at(&self, t: f64) -> PathPose {
        self.pose_dir_at(t).0
    }

    /// Pose at `t` along this piece and the heading's `(cos, sin)`.
    fn pose_dir_at(&self, t: f64) -> (PathPose, (f64, f64)) {
        let (x0, y0, h0) = (self.x0, self.y0, self.h0);
        let (cs0, sn0) = (self.cos_h0, self.sin_h0);
        match self.piece {
            Piece::Line { .. } => (
                PathPose {
                    s: self.s0 + t,
                    x: x0 + t * cs0,
                    y: y0 + t * sn0,
                    heading: h0,
                    curvature: 0.0,
                    offset: 0.0,
                },
                (cs0, sn0),
            ),
            Piece::Arc { curvature: k, .. } => {
                let h = h0 + k * t;
                let (sn, cs) = h.sin_cos();
                (
                    PathPose {
                        s: self.s0 + t,
                        x: x0 + (sn - sn0) / k,
                        y: y0 - (cs - cs0) / k,
                        heading: h,
                        curvature: k,
                        offset: 0.0,
                    },
                    (cs, sn),
                )
            }
        }
    }

    /// Local station and left offset of a point relative to this piece (unclamped).
    fn local(&self, x: f64, y: f64) -> (f64, f64) {
        match self.piece {
            Piece::Line { .. } => {
                let (sn, cs) = self.h0.sin_cos();
                let (dx, dy) = (x - self.x0, y - self.y0);
                (dx * cs + dy * sn, -dx * sn + dy * cs)
            }
            Piece::Arc {
                length,
                curvature: k,
            } => {
                let (cx, cy) = (self.x0 - self.h0.sin() / k, self.y0 + self.h0.cos() / k);
                let (rx, ry) = (x - cx, y - cy);
                let r = rx.hypot(ry);
                let h = if k > 0.0 {
                    rx.atan2(-ry)
                } else {
                    (-rx).atan2(ry)
                };
                let mid = k * length / 2.0;
                let dh = wrap(h - self.h0 - mid) + mid;
                (dh / k, 1.0 / k - k.signum() * r)
            }
        }
    }
}

impl Path {
    /// A path starting at `start` with heading `heading` (rad) made of `pieces` in order.
    pub fn new(start: (f64, f64), heading: f64, pieces: Vec<Piece>) -> Self {
        let mut placed = Vec::with_capacity(pieces.len());
        let (mut x, mut y, mut h, mut s) = (start.0, start.1, heading, 0.0);
        for piece in pieces {
            let (sin_h0, cos_h0) = h.sin_cos();
            let p = Placed {
                piece,
                s0: s,
                x0: x,
                y0: y,
                h0: h,
                cos_h0,
                sin_h0,
            };
            let end = p.pose_at(piece.length());
            x = end.x;
            y = end.y;
            h = end.heading;
            s += piece.length();
            placed.push(p);
        }
        Self { placed, length: s }
    }

    pub fn length(&self) -> f64 {
        self.length
    }

    /// True for a single straight piece along +x (lets callers use `s = x - x0`, `d = y - y0`).
    pub fn is_straight_x(&self) -> bool {
        self.placed.len() == 1
            && matches!(self.placed[0].piece, Piece::Line { .. })
            && self.placed[0].h0 == 0.0
    }

    /// Start point of a path that [`is_straight_x`](Self::is_straight_x), else None. On such a
    /// path the projection of `(x, y)` is exactly `(x - x0, y - y0)` (heading and curvature 0),
    /// which callers in hot loops use instead of [`project`](Self::project).
    pub fn straight_x_origin(&self) -> Option<(f64, f64)> {
        self.is_straight_x()
            .then(|| (self.placed[0].x0, self.placed[0].y0))
    }

    /// Pose at station `s` (extended straight beyond both ends).
    pub fn pose(&self, s: f64) -> PathPose {
        self.pose_with_direction(s).0
    }

    /// [`Path::pose`] and the heading's `(cos, sin)`, which it computes anyway.
    pub fn pose_with_direction(&self, s: f64) -> (PathPose, (f64, f64)) {
        let first = &self.placed[0];
        if s <= 0.0 {
            let (mut p, (cs, sn)) = first.pose_dir_at(0.0);
            p.x += s * cs;
            p.y += s * sn;
            p.s = s;
            p.curvature = 0.0;
            return (p, (cs, sn));
        }
        for pl in &self.placed {
            let t = s - pl.s0;
            if t <= pl.piece.length() {
                return pl.pose_dir_at(t);
            }
        }
        let last = &self.placed[self.placed.len() - 1];
        let (mut p, (cs, sn)) = last.pose_dir_at(last.piece.length());
        let extra = s - self.length;
        p.x += extra * cs;
        p.y += extra * sn;
        p.s = s;
        p.curvature = 0.0;
        (p, (cs, sn))
    }

    /// Nearest-piece projection of a point: station, left offset, heading and curvature there.
    pub fn project(&self, x: f64, y: f64) -> PathPose {
        let n = self.placed.len();
        let mut best: Option<(f64, PathPose)> = None;
        for (idx, pl) in self.placed.iter().enumerate() {
            let (t, d) = pl.local(x, y);
            let len = pl.piece.length();
            let before_start = t < 0.0 && idx > 0;
            let after_end = t > len && idx + 1 < n;
            // Points past an interior joint belong to the neighbouring piece; the first and
            // last pieces extend straight (lines) so every point has a projection.
            let (t, d) = if before_start || after_end {
                continue;
            } else if t > len && matches!(pl.piece, Piece::Arc { .. }) {
                // Past the end of a final arc: continue along the end tangent.
                let end = pl.pose_at(len);
                let (sn, cs) = end.heading.sin_cos();
                let (dx, dy) = (x - end.x, y - end.y);
                (len + dx * cs + dy * sn, -dx * sn + dy * cs)
            } else if t < 0.0 && matches!(pl.piece, Piece::Arc { .. }) {
                let (sn, cs) = pl.h0.sin_cos();
                let (dx, dy) = (x - pl.x0, y - pl.y0);
                (dx * cs + dy * sn, -dx * sn + dy * cs)
            } else {
                (t, d)
            };
            let score = d.abs();
            if best.as_ref().is_none_or(|(b, _)| score < *b) {
                let tc = t.clamp(0.0, len);
                let mut p = pl.pose_at(tc);
                if t != tc {
                    p.curvature = 0.0;
                }
                p.s = pl.s0 + t;
                p.offset = d;
                best = Some((score, p));
            }
        }
        match best {
            Some((_, p)) => p,
            None => {
                // In the wedge outside a joint: use the nearest joint point.
                let mut p = self.pose(0.0);
                let mut best_d = f64::INFINITY;
                for pl in &self.placed {
                    let q = pl.pose_at(0.0);
                    let dist = (x - q.x).hypot(y - q.y);
                    if dist < best_d {
                        best_d = dist;
                        p = q;
                    }
                }
                let (sn, cs) = p.heading.sin_cos();
                p.offset = -(x - p.x) * sn + (y - p.y) * cs;
                p
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arc_geometry_closes_a_circle() {
        let r = 10.0;
        let p = Path::new(
            (0.0, 0.0),
            0.0,
            vec![Piece::Arc {
                length: PI * r / 2.0,
                curvature: 1.0 / r,
            }],
        );
        let end = p.pose(PI * r / 2.0);
        assert!((end.x - r).abs() < 1e-9 && (end.y - r).abs() < 1e-9);
        assert!((end.heading - PI / 2.0).abs() < 1e-12);
        let q = p.project(r - 2.0, r * 0.5);
        assert!(q.offset > 0.0, "inside of a left arc is to the left");
    }

    #[test]
    fn projection_inverts_pose_on_mixed_path() {
        let p = Path::new(
            (5.0, -3.0),
            0.3,
            vec![
                Piece::Line { length: 20.0 },
                Piece::Arc {
                    length: 15.0,
                    curvature: -0.05,
                },
                Piece::Line { length: 10.0 },
            ],
        );
        for s in [1.0, 10.0, 22.0, 30.0, 40.0, 50.0] {
            let q = p.pose(s);
            let r = p.project(q.x, q.y);
            assert!((r.s - s).abs() < 1e-9, "{s} vs {}", r.s);
            assert!(r.offset.abs() < 1e-9);
        }
    }
}
