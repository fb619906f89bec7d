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
    /// An arc's sector (sweeps below a half turn): tells cheaply that a point is not
    /// beside the arc, which is most of a projection's candidates.
    sector: Option<Sector>,
}

/// The directions that bound an arc's sector, seen from its centre as tangent directions:
/// a point is beside the arc when the tangent direction at its angle lies between the
/// start and end directions.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Sector {
    centre: Point2<f64>,
    /// Tangent directions at the end and the middle of the arc.
    dir_end: Vector2<f64>,
    dir_mid: Vector2<f64>,
    /// +1 for a left turn, -1 for a right one.
    turn: f64,
}

/// Cross products this far inside a sector's bound (relative to the point's distance from
/// the centre) count as on the bound: [`Placed::outside`] answers only when it is sure.
const SECTOR_SLACK: f64 = 1e-9;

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
/// Pieces a hinted projection walks along the path from its hint before it searches the
/// index instead (a sub-step moves a vehicle across a few pieces at most).
const HINT_WALK: usize = 8;
/// Pieces either side of a hinted projection's best piece that it always evaluates, so that
/// [`PieceIndex::clearance`] can stand for the box search.
const CLEAR_SPAN: usize = 2;
/// Largest clearance computed, m (beyond it the box search is as cheap as the proof).
const CLEAR_CAP: f64 = 64.0;

type PieceBox = GeomWithData<Rectangle<[f64; 2]>, usize>;

/// An R*-tree of the pieces' bounding boxes. It is derived from the pieces, so two paths with
/// equal pieces are equal whatever their trees.
#[derive(Debug, Clone)]
struct PieceIndex {
    tree: RTree<PieceBox>,
    /// The first and the last piece: they extend straight beyond the path's ends, outside
    /// their boxes (see [`EndReach`]).
    ends: [EndReach; 2],
    /// Per piece, the distance from its box to the nearest box of a piece more than
    /// [`CLEAR_SPAN`] pieces away along the path (at most [`CLEAR_CAP`]): a point whose best
    /// candidate on that piece is nearer than half of it has no nearer piece further away.
    clearance: Vec<f64>,
}

/// Where an end piece reaches: its box and the straight ray that extends the path beyond
/// that end. A point's distance to the piece (its score) is at least its distance to the
/// union of the two, which is cheap to compute.
#[derive(Debug, Clone, Copy)]
struct EndReach {
    lo: [f64; 2],
    hi: [f64; 2],
    origin: Point2<f64>,
    /// Unit direction of the ray, away from the path.
    dir: Vector2<f64>,
}

impl EndReach {
    /// Squared distance from `q` to the box or the ray, whichever is nearer.
    fn distance_sq(&self, q: &Point2<f64>) -> f64 {
        let dx = (self.lo[0] - q.x).max(q.x - self.hi[0]).max(0.0);
        let dy = (self.lo[1] - q.y).max(q.y - self.hi[1]).max(0.0);
        let to_box = dx * dx + dy * dy;
        let v = q - self.origin;
        let along = v.dot(&self.dir);
        let to_ray = if along <= 0.0 {
            v.norm_squared()
        } else {
            let across = v.x * self.dir.y - v.y * self.dir.x;
            across * across
        };
        to_box.min(to_ray)
    }
}

impl PartialEq for PieceIndex {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl PieceIndex {
    /// Every point of a piece lies within half its length of its middle: that square holds it.
    fn new(placed: &[Placed]) -> Self {
        let square = |pl: &Placed| {
            let half = pl.piece.length() / 2.0;
            let m = pl.pose_at(half).position();
            ([m.x - half, m.y - half], [m.x + half, m.y + half])
        };
        let squares: Vec<_> = placed.iter().map(square).collect();
        let boxes = squares
            .iter()
            .enumerate()
            .map(|(i, &(lo, hi))| PieceBox::new(Rectangle::from_corners(lo, hi), i))
            .collect();
        let tree = RTree::bulk_load(boxes);
        let clearance = squares
            .iter()
            .enumerate()
            .map(|(i, &(lo, hi))| {
                let around = AABB::from_corners(
                    [lo[0] - CLEAR_CAP, lo[1] - CLEAR_CAP],
                    [hi[0] + CLEAR_CAP, hi[1] + CLEAR_CAP],
                );
                tree.locate_in_envelope_intersecting(around)
                    .filter(|e| e.data.abs_diff(i) > CLEAR_SPAN)
                    .map(|e| {
                        let (l, h) = (e.geom().lower(), e.geom().upper());
                        let dx = (l[0] - hi[0]).max(lo[0] - h[0]).max(0.0);
                        let dy = (l[1] - hi[1]).max(lo[1] - h[1]).max(0.0);
                        dx.hypot(dy)
                    })
                    .fold(CLEAR_CAP, f64::min)
            })
            .collect();
        let first = &placed[0];
        let last = &placed[placed.len() - 1];
        let end = last.pose_at(last.piece.length());
        let ((lo0, hi0), (lo1, hi1)) = (square(first), square(last));
        Self {
            tree,
            clearance,
            ends: [
                EndReach {
                    lo: lo0,
                    hi: hi0,
                    origin: first.start,
                    dir: -first.dir0,
                },
                EndReach {
                    lo: lo1,
                    hi: hi1,
                    origin: end.position(),
                    dir: heading_vector(end.heading),
                },
            ],
        }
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

    /// `Less` if `p` lies clearly before this arc (its local station below 0 in
    /// [`Placed::local`]), `Greater` if clearly past it, None when it may be beside it or the
    /// piece is no arc with a sector: the sector's cross products cost a fraction of the
    /// local frame's arc tangent and length, and near the bounds the answer is left to it.
    fn outside(&self, p: &Point2<f64>) -> Option<std::cmp::Ordering> {
        let sec = self.sector.as_ref()?;
        let r = p - sec.centre;
        // The tangent direction at the point's angle around the centre.
        let u = Vector2::new(-r.y, r.x) * sec.turn;
        let cross = |a: &Vector2<f64>, b: &Vector2<f64>| (a.x * b.y - a.y * b.x) * sec.turn;
        let slack = SECTOR_SLACK * (r.x.abs() + r.y.abs());
        let after_start = cross(&self.dir0, &u);
        let before_end = cross(&u, &sec.dir_end);
        if after_start > -slack && before_end > -slack {
            return None;
        }
        // Outside the sector: the side is the one of the middle direction it turns to
        // (local() wraps the angle around the middle); directly behind is left to local().
        let from_mid = cross(&sec.dir_mid, &u);
        if from_mid > slack {
            Some(std::cmp::Ordering::Greater)
        } else if from_mid < -slack {
            Some(std::cmp::Ordering::Less)
        } else {
            None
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
            let mut pl = Placed {
                piece,
                s0: s,
                start: p,
                h0: h,
                dir0: heading_vector(h),
                sector: None,
            };
            if let Piece::Arc { length, curvature } = piece {
                if curvature != 0.0 && (curvature * length).abs() < 0.5 * PI {
                    pl.sector = Some(Sector {
                        centre: p + left_normal(&pl.dir0) / curvature,
                        dir_end: pl.pose_dir_at(length).1,
                        dir_mid: pl.pose_dir_at(0.5 * length).1,
                        turn: curvature.signum(),
                    });
                }
            }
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
        let pl = &self.placed[idx];
        match pl.outside(q) {
            Some(std::cmp::Ordering::Less) if idx > 0 => return None,
            Some(std::cmp::Ordering::Greater) if idx + 1 < self.placed.len() => return None,
            _ => {}
        }
        let (t, d) = pl.local(q);
        self.candidate_at(idx, q, t, d)
    }

    /// [`Path::candidate`] given `q`'s local station `t` and offset `d` on the piece.
    fn candidate_at(&self, idx: usize, q: &Point2<f64>, t: f64, d: f64) -> Option<(f64, PathPose)> {
        let n = self.placed.len();
        let pl = &self.placed[idx];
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
        match &self.index {
            None => {
                let mut best = None;
                (0..self.placed.len()).for_each(|i| self.consider(i, q, &mut best));
                self.settle(q, best)
            }
            Some(index) => self.project_indexed(index, q, None).0,
        }
    }

    /// [`Path::project_point`] starting from the piece `hint` names, which it then sets to the
    /// piece the point projects onto. A vehicle's next projection (a simulation sub-step
    /// later) is on the same piece or a few pieces on, so on a map's corridor (hundreds of
    /// pieces) a walk from there finds a near candidate and only the boxes within its
    /// distance are searched. The result is [`Path::project_point`]'s for any hint.
    pub fn project_point_hinted(&self, q: &Point2<f64>, hint: &mut ProjectionHint) -> PathPose {
        match &self.index {
            None => self.project_point(q),
            Some(index) => {
                let (pose, piece) = self.project_indexed(index, q, hint.0);
                hint.0 = piece;
                pose
            }
        }
    }

    /// Keeps piece `idx` in `best` if `q` lies beside it and it is nearer than the best so
    /// far (or as near and earlier).
    fn consider(&self, idx: usize, q: &Point2<f64>, best: &mut Option<(f64, usize, PathPose)>) {
        keep_better(best, idx, self.candidate(idx, q));
    }

    /// Whether `q` lies before piece `idx` (Less), beside it (Equal, the end pieces' straight
    /// extensions counted) or past it (Greater); beside it, the piece is considered as by
    /// [`Path::consider`] (one local frame computed for both).
    fn probe(
        &self,
        idx: usize,
        q: &Point2<f64>,
        best: &mut Option<(f64, usize, PathPose)>,
    ) -> std::cmp::Ordering {
        use std::cmp::Ordering::{Equal, Greater, Less};
        let pl = &self.placed[idx];
        match pl.outside(q) {
            Some(Less) if idx > 0 => return Less,
            Some(Greater) if idx + 1 < self.placed.len() => return Greater,
            _ => {}
        }
        let (t, d) = pl.local(q);
        let side = if t < 0.0 && idx > 0 {
            Less
        } else if t > pl.piece.length() && idx + 1 < self.placed.len() {
            Greater
        } else {
            Equal
        };
        if side == Equal {
            keep_better(best, idx, self.candidate_at(idx, q, t, d));
        }
        side
    }

    /// The indexed projection and the piece it lands on (None in the wedge outside a joint).
    ///
    /// The end pieces reach to infinity and are always candidates; every other piece lies in
    /// its box, and a piece beside the point is as far as its box or further, so once a
    /// candidate at distance `b` is known, the boxes meeting the square of half-side `b`
    /// around the point hold every nearer piece. The first candidate comes from walking along
    /// the path from `hint`, else from the boxes within [`NEAR`], else from the nearest-box
    /// search.
    fn project_indexed(
        &self,
        index: &PieceIndex,
        q: &Point2<f64>,
        hint: Option<usize>,
    ) -> (PathPose, Option<usize>) {
        let n = self.placed.len();
        let mut best: Option<(f64, usize, PathPose)> = None;
        // The pieces evaluated from the hint: a contiguous run of indices.
        let mut run = None;
        if let Some(h) = hint.filter(|&h| h < n) {
            run = self.walk_from(h, q, &mut best);
        }
        // Whether the pieces around the best cover what the box search would find.
        let mut cleared = false;
        if let (Some((mut lo, mut hi)), Some(_)) = (run, &best) {
            for _ in 0..3 {
                let Some((b, i, _)) = &best else { break };
                let (i, b) = (*i, *b);
                let (from, to) = (i.saturating_sub(CLEAR_SPAN), (i + CLEAR_SPAN).min(n - 1));
                if from >= lo && to <= hi {
                    cleared = 2.0 * b < index.clearance[i];
                    break;
                }
                for j in (from..lo).chain(hi + 1..=to) {
                    self.probe(j, q, &mut best);
                }
                (lo, hi) = (lo.min(from), hi.max(to));
            }
            run = Some((lo, hi));
        }
        let square = |r: f64| AABB::from_corners([q.x - r, q.y - r], [q.x + r, q.y + r]);
        let in_run = |i: usize| run.is_some_and(|(lo, hi)| lo <= i && i <= hi);
        let radius = match &best {
            Some((b, _, _)) => Some(*b),
            None => {
                self.consider(0, q, &mut best);
                self.consider(n - 1, q, &mut best);
                for entry in index.tree.locate_in_envelope_intersecting(square(NEAR)) {
                    self.consider(entry.data, q, &mut best);
                }
                match &best {
                    Some((b, _, _)) if *b <= NEAR => None,
                    Some((b, _, _)) => Some(*b),
                    None => {
                        for (entry, d2) in
                            index.tree.nearest_neighbor_iter_with_distance_2([q.x, q.y])
                        {
                            if best.as_ref().is_some_and(|(b, _, _)| d2 > b * b) {
                                break;
                            }
                            self.consider(entry.data, q, &mut best);
                        }
                        None
                    }
                }
            }
        };
        if let Some(r) = radius.filter(|r| r.is_finite()) {
            if run.is_some() {
                // The end pieces reach beyond their boxes: candidates whatever the square,
                // unless their reach is further than the best (ties go to the first piece).
                for (i, reach) in [(0, &index.ends[0]), (n - 1, &index.ends[1])] {
                    if !in_run(i) && reach.distance_sq(q) <= r * r {
                        self.consider(i, q, &mut best);
                    }
                }
            }
            if !cleared {
                for entry in index.tree.locate_in_envelope_intersecting(square(r)) {
                    if !in_run(entry.data) {
                        self.consider(entry.data, q, &mut best);
                    }
                }
            }
        }
        let piece = best.as_ref().map(|(_, i, _)| *i);
        (self.settle(q, best), piece)
    }

    /// From piece `h`, walks along the path (at most [`HINT_WALK`] pieces) to a piece `q`
    /// lies beside, then takes in its neighbours that `q` lies beside too; returns the run of
    /// pieces evaluated (first, last), or None if the walk found no piece beside `q`.
    fn walk_from(
        &self,
        h: usize,
        q: &Point2<f64>,
        best: &mut Option<(f64, usize, PathPose)>,
    ) -> Option<(usize, usize)> {
        use std::cmp::Ordering::{Equal, Greater, Less};
        let n = self.placed.len();
        let mut i = h;
        let mut found = false;
        for _ in 0..HINT_WALK {
            // probe() never answers Less at the first piece nor Greater at the last.
            match self.probe(i, q, best) {
                Equal => {
                    found = true;
                    break;
                }
                Greater => i += 1,
                Less => i -= 1,
            }
        }
        if !found {
            return None;
        }
        // The run grows over the neighbours q lies beside; a neighbour found not beside q is
        // in the run too (looked at, no candidate).
        let (mut lo, mut hi) = (i, i);
        while lo > 0 && hi - lo < 2 * HINT_WALK {
            lo -= 1;
            if self.probe(lo, q, best) != Equal {
                break;
            }
        }
        while hi + 1 < n && hi - lo < 4 * HINT_WALK {
            hi += 1;
            if self.probe(hi, q, best) != Equal {
                break;
            }
        }
        Some((lo, hi))
    }

    /// The pose of the best candidate, or in the wedge outside a joint (no candidate) the
    /// nearest joint point's with the point's offset from it.
    fn settle(&self, q: &Point2<f64>, best: Option<(f64, usize, PathPose)>) -> PathPose {
        if let Some((_, _, p)) = best {
            return p;
        }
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

/// Keeps piece `idx`'s candidate in `best` if it is nearer than the best so far, or as near
/// and earlier.
fn keep_better(
    best: &mut Option<(f64, usize, PathPose)>,
    idx: usize,
    candidate: Option<(f64, PathPose)>,
) {
    if let Some((score, p)) = candidate {
        if best
            .as_ref()
            .is_none_or(|(b, i, _)| score < *b || (score == *b && idx < *i))
        {
            *best = Some((score, idx, p));
        }
    }
}

/// Which piece of a path a vehicle's last projection landed on, where its next projection
/// starts looking ([`Path::project_point_hinted`]). A hint saves work only: the projection
/// is the same with any hint or none.
#[derive(Debug, Clone, Copy, Default)]
pub struct ProjectionHint(Option<usize>);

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

    /// A hinted projection is the scan's whatever the hint: hints from a vehicle's previous
    /// projection (a few metres back), from anywhere on the path, and stale ones.
    #[test]
    fn hinted_projection_equals_the_scan_for_any_hint() {
        let pieces: Vec<Piece> = (0..400)
            .map(|k| match k % 4 {
                0 => Piece::Line {
                    length: 0.8 + (k % 5) as f64,
                },
                1 => Piece::Arc {
                    length: 1.5,
                    curvature: 0.3 * ((k as f64) * 0.21).sin(),
                },
                2 => Piece::Arc {
                    length: 20.0,
                    curvature: 0.0007 * ((k as f64) * 0.5).cos(),
                },
                _ => Piece::Arc {
                    length: 3.0,
                    curvature: -0.08 * ((k as f64) * 0.13).cos(),
                },
            })
            .collect();
        let indexed = Path::new(Point2::new(-5.0, 2.0), -1.1, pieces);
        assert!(indexed.index.is_some());
        let mut scan = indexed.clone();
        scan.index = None;
        let mut state = 987654321u64;
        let mut next = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let n = indexed.placed.len();
        let mut followed = ProjectionHint::default();
        for k in 0..6000 {
            // A vehicle driving along the path at a varying offset, and random points.
            let q = if k % 2 == 0 {
                let s = (k as f64 / 6000.0) * 1.2 * indexed.length() - 0.1 * indexed.length();
                let base = indexed.pose(s);
                let (_, dir) = indexed.pose_and_direction(s);
                base.position() + left_normal(&dir) * (20.0 * (next() - 0.5))
            } else {
                let base = indexed.pose(next() * indexed.length());
                Point2::new(
                    base.x + (next() - 0.5) * 50.0,
                    base.y + (next() - 0.5) * 50.0,
                )
            };
            let expected = scan.project_point(&q);
            if k % 2 == 0 {
                assert_eq!(indexed.project_point_hinted(&q, &mut followed), expected);
            }
            let mut anywhere = ProjectionHint(Some((next() * n as f64) as usize));
            assert_eq!(indexed.project_point_hinted(&q, &mut anywhere), expected);
            let mut stale = ProjectionHint(Some(n + 7));
            assert_eq!(indexed.project_point_hinted(&q, &mut stale), expected);
        }
    }

    /// Where the path comes back beside itself (a hairpin of two legs 12 m apart, then a
    /// loop), the piece nearest a point may lie far along the path from its hint: the
    /// hinted projection still finds it.
    #[test]
    fn hinted_projection_equals_the_scan_where_the_path_comes_back() {
        let mut pieces = Vec::new();
        for _ in 0..20 {
            pieces.push(Piece::Line { length: 2.5 });
        }
        for _ in 0..16 {
            pieces.push(Piece::Arc {
                length: PI * 6.0 / 16.0,
                curvature: 1.0 / 6.0,
            });
        }
        for _ in 0..20 {
            pieces.push(Piece::Line { length: 2.5 });
        }
        for _ in 0..24 {
            pieces.push(Piece::Arc {
                length: 2.0 * PI * 9.0 / 24.0,
                curvature: -1.0 / 9.0,
            });
        }
        let indexed = Path::new(Point2::new(0.0, 0.0), 0.0, pieces);
        assert!(indexed.index.is_some());
        let mut scan = indexed.clone();
        scan.index = None;
        let n = indexed.placed.len();
        let mut state = 42u64;
        let mut next = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..20000 {
            let q = Point2::new(next() * 80.0 - 20.0, next() * 50.0 - 25.0);
            let expected = scan.project_point(&q);
            for h in [
                0,
                n / 4,
                n / 2,
                3 * n / 4,
                n - 1,
                (next() * n as f64) as usize,
            ] {
                let mut hint = ProjectionHint(Some(h));
                assert_eq!(
                    indexed.project_point_hinted(&q, &mut hint),
                    expected,
                    "{q:?} from {h}"
                );
            }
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
