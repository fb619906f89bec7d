//! Planar paths made of straight lines and circular arcs, parameterised by arc length.
//!
//! Used for the highway's right edge and for intersection routes. Beyond either end a path
//! continues straight along its end tangent, so every station has a pose.

use super::geometry::{
    heading_vector, left_normal, length as length_of, Point2, UnitComplex, Vector2,
};
use rstar::primitives::{GeomWithData, Rectangle};
use rstar::{RTree, AABB};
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

impl PathPose {
    /// The point on the path, m.
    #[inline]
    pub fn position(&self) -> Point2<f64> {
        Point2::new(self.x, self.y)
    }

    fn at(s: f64, p: Point2<f64>, heading: f64, curvature: f64) -> Self {
        Self {
            s,
            x: p.x,
            y: p.y,
            heading,
            curvature,
            offset: 0.0,
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
struct Placed {
    piece: Piece,
    s0: f64,
    start: Point2<f64>,
    h0: f64,
    /// Unit vector of `h0`: poses are evaluated for every predicted point of every
    /// candidate action, so the start direction is computed once.
    dir0: Vector2<f64>,
}

/// A tangent-continuous chain of pieces.
#[derive(Debug, Clone, PartialEq)]
pub struct Path {
    placed: Vec<Placed>,
    length: f64,
    /// Bounding boxes of the pieces, for paths of many pieces (a map's road fitted by arcs of
    /// a few metres has hundreds): a projection visits the pieces near the point instead of
    /// all of them.
    index: Option<PieceIndex>,
}

/// Paths with more pieces than this get a [`PieceIndex`]; for fewer, a scan is as fast.
const INDEX_FROM: usize = 16;
/// Half the side of the square a projection searches first, m: about two lanes (a vehicle
/// further from the edge is found by the nearest-box search after it).
const NEAR: f64 = 8.0;

type PieceBox = GeomWithData<Rectangle<[f64; 2]>, usize>;

/// An R*-tree of the pieces' bounding boxes. It is derived from the pieces, so two paths with
/// equal pieces are equal whatever their trees.
#[derive(Debug, Clone)]
struct PieceIndex(RTree<PieceBox>);

impl PartialEq for PieceIndex {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl PieceIndex {
    /// Every point of a piece lies within half its length of its middle: that square holds it.
    fn new(placed: &[Placed]) -> Self {
        let boxes = placed
            .iter()
            .enumerate()
            .map(|(i, pl)| {
                let half = pl.piece.length() / 2.0;
                let m = pl.pose_at(half).position();
                PieceBox::new(
                    Rectangle::from_corners([m.x - half, m.y - half], [m.x + half, m.y + half]),
                    i,
                )
            })
            .collect();
        Self(RTree::bulk_load(boxes))
    }
}

fn wrap(a: f64) -> f64 {
    let mut a = (a + PI) % (2.0 * PI);
    if a < 0.0 {
        a += 2.0 * PI;
    }
    a - PI
}

/// Station along and left offset from the line through `origin` with unit direction `dir`.
#[inline]
fn along_and_left(origin: &Point2<f64>, dir: &Vector2<f64>, p: &Point2<f64>) -> (f64, f64) {
    // The frame change into the line's frame: rotate the displacement by -heading.
    let local =
        UnitComplex::from_cos_sin_unchecked(dir.x, dir.y).inverse_transform_vector(&(p - origin));
    (local.x, local.y)
}

impl Placed {
    fn pose_at(&self, t: f64) -> PathPose {
        self.pose_dir_at(t).0
    }

    /// Pose at `t` along this piece and the heading's unit vector.
    fn pose_dir_at(&self, t: f64) -> (PathPose, Vector2<f64>) {
        match self.piece {
            Piece::Line { .. } => (
                PathPose::at(self.s0 + t, self.start + self.dir0 * t, self.h0, 0.0),
                self.dir0,
            ),
            Piece::Arc { curvature: k, .. } => {
                let h = self.h0 + k * t;
                let dir = heading_vector(h);
                // The chord of a circular arc: the turn of the direction, a quarter turn
                // right, over the curvature.
                let turn = dir - self.dir0;
                let chord = Vector2::new(turn.y, -turn.x) / k;
                (PathPose::at(self.s0 + t, self.start + chord, h, k), dir)
            }
        }
    }

    /// Local station and left offset of a point relative to this piece (unclamped).
    fn local(&self, p: &Point2<f64>) -> (f64, f64) {
        match self.piece {
            Piece::Line { .. } => along_and_left(&self.start, &self.dir0, p),
            Piece::Arc {
                length,
                curvature: k,
            } => {
                let centre = self.start + left_normal(&self.dir0) / k;
                let r = p - centre;
                let h = if k > 0.0 {
                    r.x.atan2(-r.y)
                } else {
                    (-r.x).atan2(r.y)
                };
                let mid = k * length / 2.0;
                let dh = wrap(h - self.h0 - mid) + mid;
                (dh / k, 1.0 / k - k.signum() * length_of(&r))
            }
        }
    }
}

impl Path {
    /// A path starting at `start` with heading `heading` (rad) made of `pieces` in order.
    pub fn new(start: Point2<f64>, heading: f64, pieces: Vec<Piece>) -> Self {
        let mut placed = Vec::with_capacity(pieces.len());
        let (mut p, mut h, mut s) = (start, heading, 0.0);
        for piece in pieces {
            let pl = Placed {
                piece,
                s0: s,
                start: p,
                h0: h,
                dir0: heading_vector(h),
            };
            let end = pl.pose_at(piece.length());
            p = end.position();
            h = end.heading;
            s += piece.length();
            placed.push(pl);
        }
        let index = (placed.len() > INDEX_FROM).then(|| PieceIndex::new(&placed));
        Self {
            placed,
            length: s,
            index,
        }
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
    /// path the projection of `p` is exactly `p - start` (heading and curvature 0), which
    /// callers in hot loops use instead of [`project`](Self::project).
    pub fn straight_x_origin(&self) -> Option<Point2<f64>> {
        self.is_straight_x().then(|| self.placed[0].start)
    }

    /// Pose at station `s` (extended straight beyond both ends).
    pub fn pose(&self, s: f64) -> PathPose {
        self.pose_and_direction(s).0
    }

    /// [`Path::pose`] and the heading's `(cos, sin)`, which it computes anyway.
    pub fn pose_with_direction(&self, s: f64) -> (PathPose, (f64, f64)) {
        let (p, dir) = self.pose_and_direction(s);
        (p, (dir.x, dir.y))
    }

    /// [`Path::pose`] and the heading's unit vector, which it computes anyway.
    pub fn pose_and_direction(&self, s: f64) -> (PathPose, Vector2<f64>) {
        let first = &self.placed[0];
        if s <= 0.0 {
            let (p, dir) = first.pose_dir_at(0.0);
            let at = p.position() + dir * s;
            return (PathPose::at(s, at, p.heading, 0.0), dir);
        }
        // The first piece that ends at or past `s` (ends are non-decreasing).
        let k = self
            .placed
            .partition_point(|pl| s - pl.s0 > pl.piece.length());
        if let Some(pl) = self.placed.get(k) {
            return pl.pose_dir_at(s - pl.s0);
        }
        let last = &self.placed[self.placed.len() - 1];
        let (p, dir) = last.pose_dir_at(last.piece.length());
        let at = p.position() + dir * (s - self.length);
        (PathPose::at(s, at, p.heading, 0.0), dir)
    }

    /// Nearest-piece projection of the point `(x, y)`: see [`Path::project_point`].
    pub fn project(&self, x: f64, y: f64) -> PathPose {
        self.project_point(&Point2::new(x, y))
    }

    /// The projection of `q` onto piece `idx` and its score (the distance to the piece), if
    /// `q` lies beside it: points past an interior joint belong to the neighbouring piece; the
    /// first and last pieces extend straight so that every point has a projection.
    fn candidate(&self, idx: usize, q: &Point2<f64>) -> Option<(f64, PathPose)> {
        let n = self.placed.len();
        let pl = &self.placed[idx];
        let (t, d) = pl.local(q);
        let len = pl.piece.length();
        let before_start = t < 0.0 && idx > 0;
        let after_end = t > len && idx + 1 < n;
        let (t, d) = if before_start || after_end {
            return None;
        } else if t > len && matches!(pl.piece, Piece::Arc { .. }) {
            // Past the end of a final arc: continue along the end tangent.
            let end = pl.pose_at(len);
            let (t, d) = along_and_left(&end.position(), &heading_vector(end.heading), q);
            (len + t, d)
        } else if t < 0.0 && matches!(pl.piece, Piece::Arc { .. }) {
            along_and_left(&pl.start, &pl.dir0, q)
        } else {
            (t, d)
        };
        let tc = t.clamp(0.0, len);
        let mut p = pl.pose_at(tc);
        if t != tc {
            p.curvature = 0.0;
        }
        p.s = pl.s0 + t;
        p.offset = d;
        Some((d.abs(), p))
    }

    /// Nearest-piece projection of a point: station, left offset, heading and curvature there.
    /// The nearest piece is the one with the smallest distance, the first of equals.
    pub fn project_point(&self, q: &Point2<f64>) -> PathPose {
        let mut best: Option<(f64, usize, PathPose)> = None;
        let consider = |idx: usize, best: &mut Option<(f64, usize, PathPose)>| {
            if let Some((score, p)) = self.candidate(idx, q) {
                if best
                    .as_ref()
                    .is_none_or(|(b, i, _)| score < *b || (score == *b && idx < *i))
                {
                    *best = Some((score, idx, p));
                }
            }
        };
        match &self.index {
            None => (0..self.placed.len()).for_each(|i| consider(i, &mut best)),
            Some(index) => {
                // The end pieces reach to infinity; the others lie in their boxes, and a
                // piece beside the point is as far as its box or further, so the boxes beyond
                // the best distance so far hold nothing nearer.
                consider(0, &mut best);
                consider(self.placed.len() - 1, &mut best);
                // First the boxes within NEAR of the point (vehicles are on the road): a
                // piece at most NEAR away has its box there, so a best within NEAR is final.
                let near = AABB::from_corners([q.x - NEAR, q.y - NEAR], [q.x + NEAR, q.y + NEAR]);
                for entry in index.0.locate_in_envelope_intersecting(near) {
                    consider(entry.data, &mut best);
                }
                if best.as_ref().is_none_or(|(b, _, _)| *b > NEAR) {
                    for (entry, d2) in index.0.nearest_neighbor_iter_with_distance_2([q.x, q.y]) {
                        if best.as_ref().is_some_and(|(b, _, _)| d2 > b * b) {
                            break;
                        }
                        consider(entry.data, &mut best);
                    }
                }
            }
        }
        let best = best.map(|(score, _, p)| (score, p));
        match best {
            Some((_, p)) => p,
            None => {
                // In the wedge outside a joint: use the nearest joint point.
                let mut p = self.pose(0.0);
                let mut best_d = f64::INFINITY;
                for pl in &self.placed {
                    let j = pl.pose_at(0.0);
                    let dist = length_of(&(q - j.position()));
                    if dist < best_d {
                        best_d = dist;
                        p = j;
                    }
                }
                p.offset = along_and_left(&p.position(), &heading_vector(p.heading), q).1;
                p
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The indexed projection of a path of many pieces is the scan's, point for point, near
    /// the path, far from it and at its ends.
    #[test]
    fn indexed_projection_equals_the_scan() {
        let pieces: Vec<Piece> = (0..300)
            .map(|k| match k % 3 {
                0 => Piece::Line {
                    length: 2.5 + (k % 7) as f64,
                },
                1 => Piece::Arc {
                    length: 5.0,
                    curvature: 0.02 * ((k as f64) * 0.37).sin(),
                },
                _ => Piece::Arc {
                    length: 2.5,
                    curvature: -0.05 * ((k as f64) * 0.11).cos(),
                },
            })
            .collect();
        let indexed = Path::new(Point2::new(3.0, -7.0), 0.4, pieces);
        assert!(indexed.index.is_some());
        let mut scan = indexed.clone();
        scan.index = None;
        let mut state = 12345u64;
        let mut next = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..4000 {
            let s = (next() * 1.4 - 0.2) * indexed.length();
            let base = indexed.pose(s);
            let q = Point2::new(
                base.x + (next() - 0.5) * 60.0,
                base.y + (next() - 0.5) * 60.0,
            );
            assert_eq!(indexed.project_point(&q), scan.project_point(&q), "{q:?}");
        }
    }

    #[test]
    fn arc_geometry_closes_a_circle() {
        let r = 10.0;
        let p = Path::new(
            Point2::origin(),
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
            Point2::new(5.0, -3.0),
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
