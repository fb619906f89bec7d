//! The lane graph: lanelets with their bounds, centreline and width, the references between
//! them, a spatial index for matching a point to the lanelet it lies on, and shortest routes.
//!
//! Every reader (CommonRoad, Lanelet2, the roads the project draws itself) builds one through
//! [`LaneGraph::new`], which validates what no reader may let through: finite points, bounds
//! of positive length, references to lanelets that exist, sizes within bounded memory.

use super::error::MapError;
pub use super::id::LaneletId;
use super::polyline::{Polyline, PolylineError, Projection};
use crate::road::geometry::{length, wrap_angle as wrap, Point2};
use rstar::primitives::{GeomWithData, Rectangle};
use rstar::{RTree, AABB};
use std::cmp::Ordering;
use std::collections::{BinaryHeap, HashMap};
use std::f64::consts::PI;

/// Most lanelets a lane graph holds (a country's motorway network is some 10^4; more is a
/// broken or hostile file, refused before it takes the memory).
pub const MAX_LANELETS: usize = 100_000;
/// Most boundary points over all lanelets.
pub const MAX_POINTS: usize = 5_000_000;

/// Left or right of a lanelet, seen in its direction of travel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    Left,
    Right,
}

/// The lanelet beside another, sharing a bound.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Neighbour {
    pub id: LaneletId,
    /// True when traffic on it runs the same way (a lane one may change into).
    pub same_direction: bool,
}

/// A lanelet as a reader gives it; [`LaneGraph::new`] checks it.
#[derive(Debug, Clone, PartialEq)]
pub struct LaneletSpec {
    pub id: LaneletId,
    /// Left bound, in the direction of travel.
    pub left: Vec<Point2<f64>>,
    /// Right bound, in the direction of travel.
    pub right: Vec<Point2<f64>>,
    pub predecessors: Vec<LaneletId>,
    pub successors: Vec<LaneletId>,
    pub left_neighbour: Option<Neighbour>,
    pub right_neighbour: Option<Neighbour>,
    /// m/s.
    pub speed_limit: Option<f64>,
    /// Where traffic on this lanelet must stop (a stop or give-way line), as its two ends.
    pub stop_line: Option<[Point2<f64>; 2]>,
}

impl LaneletSpec {
    /// A lanelet between two bounds with no references.
    pub fn new(id: i64, left: Vec<Point2<f64>>, right: Vec<Point2<f64>>) -> Self {
        Self {
            id: LaneletId(id),
            left,
            right,
            predecessors: Vec::new(),
            successors: Vec::new(),
            left_neighbour: None,
            right_neighbour: None,
            speed_limit: None,
            stop_line: None,
        }
    }
}

/// A checked lanelet.
#[derive(Debug, Clone, PartialEq)]
pub struct Lanelet {
    pub id: LaneletId,
    pub left: Polyline,
    pub right: Polyline,
    /// Midway between the bounds, point by point at equal fractions of their lengths.
    pub centre: Polyline,
    pub predecessors: Vec<LaneletId>,
    pub successors: Vec<LaneletId>,
    pub left_neighbour: Option<Neighbour>,
    pub right_neighbour: Option<Neighbour>,
    pub speed_limit: Option<f64>,
    pub stop_line: Option<[Point2<f64>; 2]>,
}

impl Lanelet {
    /// Length of the centreline, m.
    pub fn length(&self) -> f64 {
        self.centre.length()
    }

    /// Distance between the bounds at centreline station `s`, m.
    pub fn width_at(&self, s: f64) -> f64 {
        let f = (s / self.length()).clamp(0.0, 1.0);
        let (l, _) = self.left.at(f * self.left.length());
        let (r, _) = self.right.at(f * self.right.length());
        length(&(l - r))
    }

    /// The neighbour on `side`.
    pub fn neighbour(&self, side: Side) -> Option<Neighbour> {
        match side {
            Side::Left => self.left_neighbour,
            Side::Right => self.right_neighbour,
        }
    }
}

/// Where a point lies on the map.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LaneMatch {
    pub lanelet: LaneletId,
    /// Station along the lanelet's centreline, m.
    pub s: f64,
    /// Offset from the centreline, m, positive to the left.
    pub offset: f64,
    /// Lanelet width at `s`, m.
    pub width: f64,
    /// The given heading minus the centreline's, in (-pi, pi]; 0 when no heading was given.
    pub heading_error: f64,
}

type Entry = GeomWithData<Rectangle<[f64; 2]>, usize>;

/// Lanelets, their references and a spatial index of their bounding boxes.
#[derive(Debug, Clone)]
pub struct LaneGraph {
    lanelets: Vec<Lanelet>,
    by_id: HashMap<LaneletId, usize>,
    index: RTree<Entry>,
}

fn polyline(
    id: LaneletId,
    bound: &'static str,
    pts: Vec<Point2<f64>>,
) -> Result<Polyline, MapError> {
    Polyline::new(pts).map_err(|e| match e {
        PolylineError::TooFewPoints(points) => MapError::TooFewPoints {
            lanelet: id,
            bound,
            points,
        },
        PolylineError::NotFinite { index, x, y } => MapError::NotFinite {
            lanelet: id,
            bound,
            index,
            x,
            y,
        },
        PolylineError::ZeroLength => MapError::ZeroLength { lanelet: id, bound },
    })
}

/// Most points of a centreline: enough for a point every metre on a 2 km lanelet.
const MAX_CENTRE_POINTS: usize = 2000;

fn centreline(id: LaneletId, left: &Polyline, right: &Polyline) -> Result<Polyline, MapError> {
    let longest = left.length().max(right.length());
    let n = left
        .points()
        .len()
        .max(right.points().len())
        .max(longest.ceil() as usize + 1)
        .min(MAX_CENTRE_POINTS);
    let l = left.resample(n);
    let r = right.resample(n);
    let mid = l
        .iter()
        .zip(&r)
        .map(|(a, b)| Point2::from((a.coords + b.coords) / 2.0))
        .collect();
    polyline(id, "centre", mid)
}

impl LaneGraph {
    /// Checks the lanelets and indexes them.
    pub fn new(specs: Vec<LaneletSpec>) -> Result<Self, MapError> {
        if specs.is_empty() {
            return Err(MapError::Empty);
        }
        if specs.len() > MAX_LANELETS {
            return Err(MapError::TooManyLanelets {
                count: specs.len(),
                limit: MAX_LANELETS,
            });
        }
        let points: usize = specs.iter().map(|s| s.left.len() + s.right.len()).sum();
        if points > MAX_POINTS {
            return Err(MapError::TooManyPoints {
                count: points,
                limit: MAX_POINTS,
            });
        }
        let mut by_id = HashMap::with_capacity(specs.len());
        for (k, s) in specs.iter().enumerate() {
            if by_id.insert(s.id, k).is_some() {
                return Err(MapError::DuplicateId(s.id));
            }
        }
        let mut lanelets = Vec::with_capacity(specs.len());
        for s in specs {
            let refs = s
                .predecessors
                .iter()
                .map(|t| ("predecessor", *t))
                .chain(s.successors.iter().map(|t| ("successor", *t)))
                .chain(s.left_neighbour.map(|n| ("left neighbour", n.id)))
                .chain(s.right_neighbour.map(|n| ("right neighbour", n.id)));
            for (field, target) in refs {
                if !by_id.contains_key(&target) {
                    return Err(MapError::DanglingReference {
                        lanelet: s.id,
                        field,
                        target,
                    });
                }
            }
            if let Some(v) = s.speed_limit {
                if !(v.is_finite() && v > 0.0) {
                    return Err(MapError::BadSpeedLimit {
                        lanelet: s.id,
                        value: v,
                    });
                }
            }
            if let Some(line) = &s.stop_line {
                if line.iter().any(|p| !(p.x.is_finite() && p.y.is_finite())) {
                    return Err(MapError::BadLanelet {
                        lanelet: s.id,
                        reason: "its stop line has a point that is not finite".into(),
                    });
                }
            }
            let left = polyline(s.id, "left", s.left)?;
            let right = polyline(s.id, "right", s.right)?;
            let centre = centreline(s.id, &left, &right)?;
            lanelets.push(Lanelet {
                id: s.id,
                left,
                right,
                centre,
                predecessors: s.predecessors,
                successors: s.successors,
                left_neighbour: s.left_neighbour,
                right_neighbour: s.right_neighbour,
                speed_limit: s.speed_limit,
                stop_line: s.stop_line,
            });
        }
        let entries = lanelets
            .iter()
            .enumerate()
            .map(|(k, l)| {
                let (a, b) = l.left.bounds();
                let (c, d) = l.right.bounds();
                let lo = [a[0].min(c[0]), a[1].min(c[1])];
                let hi = [b[0].max(d[0]), b[1].max(d[1])];
                GeomWithData::new(Rectangle::from_corners(lo, hi), k)
            })
            .collect();
        Ok(Self {
            lanelets,
            by_id,
            index: RTree::bulk_load(entries),
        })
    }

    pub fn lanelets(&self) -> &[Lanelet] {
        &self.lanelets
    }

    pub fn get(&self, id: LaneletId) -> Option<&Lanelet> {
        self.by_id.get(&id).map(|&k| &self.lanelets[k])
    }

    /// The lanelets whose bounding boxes meet the box from `lo` to `hi`, in no set order.
    pub fn lanelets_in_box(
        &self,
        lo: [f64; 2],
        hi: [f64; 2],
    ) -> impl Iterator<Item = &Lanelet> + '_ {
        self.index
            .locate_in_envelope_intersecting(AABB::from_corners(lo, hi))
            .map(|e| &self.lanelets[e.data])
    }

    /// The lanelet a point lies on: among the lanelets whose bounds pass within `tolerance`
    /// (m) of it, the one it is most inside (smallest offset relative to the half width),
    /// heading within a quarter turn of the lanelet's when a `heading` is given (a vehicle on
    /// a two-way road belongs to its own direction's lane).
    pub fn locate(
        &self,
        p: Point2<f64>,
        heading: Option<f64>,
        tolerance: f64,
    ) -> Option<LaneMatch> {
        let tol = if tolerance.is_finite() {
            tolerance.max(0.0)
        } else {
            0.0
        };
        if !(p.x.is_finite() && p.y.is_finite()) {
            return None;
        }
        let query = AABB::from_corners([p.x - tol, p.y - tol], [p.x + tol, p.y + tol]);
        let mut best: Option<(f64, LaneMatch)> = None;
        for entry in self.index.locate_in_envelope_intersecting(query) {
            let lanelet = &self.lanelets[entry.data];
            let Projection {
                s,
                offset,
                heading: h,
            } = lanelet.centre.project(&p);
            let width = lanelet.width_at(s);
            let half = width / 2.0;
            if offset.abs() > half + tol {
                continue;
            }
            let heading_error = heading.map_or(0.0, |yaw| wrap(yaw - h));
            if heading_error.abs() > PI / 2.0 {
                continue;
            }
            // Inside first, then the smaller heading error; a point on a shared bound goes to
            // the lanelet its heading fits.
            let score = (offset.abs() / half.max(1e-6)).max(0.0) + heading_error.abs() / PI;
            let m = LaneMatch {
                lanelet: lanelet.id,
                s,
                offset,
                width,
                heading_error,
            };
            if best.as_ref().is_none_or(|(b, _)| score < *b) {
                best = Some((score, m));
            }
        }
        best.map(|(_, m)| m)
    }

    /// The lanelets beside `id` that run its way, rightmost first (`id` among them).
    pub fn same_direction_group(&self, id: LaneletId) -> Vec<LaneletId> {
        let mut right = Vec::new();
        let mut cur = id;
        while let Some(n) = self.get(cur).and_then(|l| l.right_neighbour) {
            if !n.same_direction || n.id == id || right.contains(&n.id) || right.len() > 64 {
                break;
            }
            right.push(n.id);
            cur = n.id;
        }
        right.reverse();
        right.push(id);
        cur = id;
        while let Some(n) = self.get(cur).and_then(|l| l.left_neighbour) {
            if !n.same_direction || right.contains(&n.id) || right.len() > 128 {
                break;
            }
            right.push(n.id);
            cur = n.id;
        }
        right
    }

    /// The shortest lanelet sequence from `from` to `to` along successors and changes into
    /// same-direction neighbours (a change costs `lane_change_cost` m on top of the
    /// lanelet's length, so that a route changes lanes only where it must); `None` when `to`
    /// cannot be reached.
    pub fn shortest_route(
        &self,
        from: LaneletId,
        to: LaneletId,
        lane_change_cost: f64,
    ) -> Option<Vec<LaneletId>> {
        #[derive(PartialEq)]
        struct Open(f64, usize);
        impl Eq for Open {}
        impl PartialOrd for Open {
            fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
                Some(self.cmp(other))
            }
        }
        impl Ord for Open {
            fn cmp(&self, other: &Self) -> Ordering {
                other.0.total_cmp(&self.0).then(other.1.cmp(&self.1))
            }
        }
        let start = *self.by_id.get(&from)?;
        let goal = *self.by_id.get(&to)?;
        let change = if lane_change_cost.is_finite() {
            lane_change_cost.max(0.0)
        } else {
            0.0
        };
        let mut dist = vec![f64::INFINITY; self.lanelets.len()];
        let mut prev = vec![usize::MAX; self.lanelets.len()];
        let mut open = BinaryHeap::new();
        dist[start] = 0.0;
        open.push(Open(0.0, start));
        while let Some(Open(d, k)) = open.pop() {
            if k == goal {
                break;
            }
            if d > dist[k] {
                continue;
            }
            let l = &self.lanelets[k];
            let along = l.successors.iter().map(|id| (*id, l.length()));
            let beside = [l.left_neighbour, l.right_neighbour]
                .into_iter()
                .flatten()
                .filter(|n| n.same_direction)
                .map(|n| (n.id, change));
            for (id, cost) in along.chain(beside) {
                let Some(&j) = self.by_id.get(&id) else {
                    continue;
                };
                let nd = d + cost;
                if nd < dist[j] {
                    dist[j] = nd;
                    prev[j] = k;
                    open.push(Open(nd, j));
                }
            }
        }
        if !dist[goal].is_finite() {
            return None;
        }
        let mut route = vec![self.lanelets[goal].id];
        let mut k = goal;
        while k != start {
            k = prev[k];
            route.push(self.lanelets[k].id);
        }
        route.reverse();
        Some(route)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two parallel 100 m lanes of 4 m along +x (ids 1 right, 2 left), followed by lane 3
    /// after lane 1.
    fn two_lanes() -> LaneGraph {
        let p = |x: f64, y: f64| Point2::new(x, y);
        let mut a = LaneletSpec::new(
            1,
            vec![p(0.0, 4.0), p(100.0, 4.0)],
            vec![p(0.0, 0.0), p(100.0, 0.0)],
        );
        let mut b = LaneletSpec::new(
            2,
            vec![p(0.0, 8.0), p(100.0, 8.0)],
            vec![p(0.0, 4.0), p(100.0, 4.0)],
        );
        let mut c = LaneletSpec::new(
            3,
            vec![p(100.0, 4.0), p(200.0, 4.0)],
            vec![p(100.0, 0.0), p(200.0, 0.0)],
        );
        a.left_neighbour = Some(Neighbour {
            id: LaneletId(2),
            same_direction: true,
        });
        b.right_neighbour = Some(Neighbour {
            id: LaneletId(1),
            same_direction: true,
        });
        a.successors = vec![LaneletId(3)];
        c.predecessors = vec![LaneletId(1)];
        LaneGraph::new(vec![a, b, c]).unwrap()
    }

    #[test]
    fn a_point_is_matched_to_the_lane_it_lies_in() {
        let g = two_lanes();
        let m = g.locate(Point2::new(50.0, 5.0), Some(0.1), 0.5).unwrap();
        assert_eq!(m.lanelet, LaneletId(2));
        assert!((m.s - 50.0).abs() < 1e-9 && (m.offset + 1.0).abs() < 1e-9);
        assert!((m.width - 4.0).abs() < 1e-12);
        assert_eq!(
            g.locate(Point2::new(150.0, 1.0), None, 0.5)
                .unwrap()
                .lanelet,
            LaneletId(3)
        );
        // Driving the wrong way matches nothing; neither does a point off the road.
        assert!(g.locate(Point2::new(50.0, 5.0), Some(PI), 0.5).is_none());
        assert!(g.locate(Point2::new(50.0, 20.0), None, 0.5).is_none());
        assert!(g.locate(Point2::new(f64::NAN, 0.0), None, 0.5).is_none());
    }

    #[test]
    fn groups_and_routes_follow_the_references() {
        let g = two_lanes();
        assert_eq!(
            g.same_direction_group(LaneletId(2)),
            vec![LaneletId(1), LaneletId(2)]
        );
        assert_eq!(
            g.shortest_route(LaneletId(2), LaneletId(3), 10.0),
            Some(vec![LaneletId(2), LaneletId(1), LaneletId(3)])
        );
        assert_eq!(g.shortest_route(LaneletId(3), LaneletId(1), 10.0), None);
    }

    #[test]
    fn bad_lanelets_are_named() {
        let p = |x: f64, y: f64| Point2::new(x, y);
        let mut a = LaneletSpec::new(
            7,
            vec![p(0.0, 4.0), p(10.0, 4.0)],
            vec![p(0.0, 0.0), p(10.0, 0.0)],
        );
        a.successors = vec![LaneletId(9)];
        assert_eq!(
            LaneGraph::new(vec![a.clone()]).unwrap_err(),
            MapError::DanglingReference {
                lanelet: LaneletId(7),
                field: "successor",
                target: LaneletId(9)
            }
        );
        a.successors.clear();
        assert_eq!(
            LaneGraph::new(vec![a.clone(), a.clone()]).unwrap_err(),
            MapError::DuplicateId(LaneletId(7))
        );
        a.left = vec![p(0.0, 4.0), p(0.0, 4.0)];
        assert_eq!(
            LaneGraph::new(vec![a]).unwrap_err(),
            MapError::ZeroLength {
                lanelet: LaneletId(7),
                bound: "left"
            }
        );
        assert_eq!(LaneGraph::new(vec![]).unwrap_err(), MapError::Empty);
    }
}
