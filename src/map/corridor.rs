//! A route of a lane graph as the planner's multi-lane road: a [`Highway`] whose lanes are the
//! route's carriageway.
//!
//! The planner's game, safety envelope and simulator work in one road frame (station `s`
//! along the right edge, offset `d` to its left, lanes of one width). A corridor gives a map
//! route that frame without changing them:
//! - the *spine* is the route's sequence of lanelets along successors (lane changes within the
//!   route do not break it), extended backwards along predecessors so that followers behind
//!   the ego have stations too;
//! - the carriageway at each spine lanelet is its group of same-direction neighbours; its left
//!   edge (the leftmost lane's left bound: the median or centre line, which ramps and lane drops
//!   on the right leave alone) is followed by a chain of circular arcs, each ending on the edge;
//! - the right edge of the planner's road is that chain offset to the right by `lanes *
//!   lane_width` (an offset arc is an arc about the same centre), `lanes` being the most
//!   same-direction lanes along the spine and `lane_width` their median width;
//! - where the edge breaks (a junction, where the carriageway's lanes turn apart), the
//!   corridor ends ([`Corridor::truncated_at`]): junctions are not yet a corridor's.
//!
//! Map coordinates stay map coordinates: vehicles are projected onto the fitted edge, so the
//! simulator's plant, the replayed traffic and the planner all work in the map's frame.

use super::graph::{LaneGraph, LaneletId};
use crate::error::GeometryError;
use crate::road::geometry::{heading_vector, left_normal, length, wrap_angle as wrap, Point2};
use crate::road::{Highway, LaneExtent, Segment};
use thiserror::Error;

/// Lengths of the fitted arcs tried, m, longest first: 20 m keeps a road of a few kilometres
/// to a few hundred pieces (a projection visits every piece) and follows a motorway's edge to
/// centimetres; tighter roads need shorter arcs.
const PIECES: [f64; 4] = [20.0, 10.0, 5.0, 2.5];
/// A fit this close to the map's edge is kept, m.
const FIT_TOLERANCE: f64 = 0.2;
/// How far back along predecessors the spine reaches, m.
const BEHIND: f64 = 150.0;
/// Gap between consecutive lanelets of the left edge beyond which it is broken, m.
const MAX_GAP: f64 = 1.0;

/// Why a route gives no corridor.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum CorridorError {
    #[error("the route is empty")]
    EmptyRoute,
    #[error("the route names lanelet {0}, which the map does not hold")]
    UnknownLanelet(LaneletId),
    #[error("the corridor's road is refused: {0}")]
    Road(#[from] GeometryError),
}

/// A route's carriageway as the planner's road.
#[derive(Debug, Clone, PartialEq)]
pub struct Corridor {
    /// Most same-direction lanes along the spine.
    pub lanes: usize,
    /// Median lane width of the spine's carriageway, m.
    pub lane_width: f64,
    /// Start `(x, y, heading)` of the road's right edge.
    pub origin: (f64, f64, f64),
    /// The right edge's pieces.
    pub segments: Vec<Segment>,
    /// Lanelets whose successors the road follows, first to last.
    pub spine: Vec<LaneletId>,
    /// The route's first lanelet beyond the corridor, where the carriageway's edge breaks (a
    /// junction, the end of a carriageway): the road continues straight past its end.
    pub truncated_at: Option<LaneletId>,
    /// Largest distance between the map's left edge and the fitted one, m.
    pub fit_error: f64,
    /// The lanes that do not run the whole corridor (an on-ramp's acceleration lane, a lane
    /// that ends), with the stations where the map has them.
    pub lane_extents: Vec<LaneExtent>,
}

impl Corridor {
    /// The corridor of `route` (lanelets in driving order, as [`LaneGraph::shortest_route`]
    /// gives them).
    pub fn along(graph: &LaneGraph, route: &[LaneletId]) -> Result<Self, CorridorError> {
        let (full, ego_index) = spine(graph, route)?;
        // The left edge's lanelet at each spine lanelet: the previous one's successor in the
        // carriageway while there is one (a turn bay opening on the left stays outside), else
        // the carriageway's leftmost lane.
        let groups: Vec<Vec<LaneletId>> = full
            .iter()
            .map(|&id| graph.same_direction_group(id))
            .collect();
        // Where the edge's lane ends and the carriageway goes on to its right (a lane dropped
        // on the left), the edge runs on beside the lane now leftmost, as far left of it as
        // the dropped lanes were wide (`dropped`: their number, and that offset in m), so
        // that the corridor keeps its lanes and the dropped ones become lanes with an end.
        let mut edge_lanelets: Vec<LaneletId> = Vec::with_capacity(full.len());
        let mut dropped: Vec<(usize, f64)> = Vec::with_capacity(full.len());
        for (&id, group) in full.iter().zip(&groups) {
            let prev = edge_lanelets.last().and_then(|p| graph.get(*p));
            let carried = dropped.last().copied().unwrap_or((0, 0.0));
            let tracked =
                prev.and_then(|l| l.successors.iter().find(|s| group.contains(s)).copied());
            let (edge, drop) = match (tracked, prev.and_then(|l| left_drop(graph, l, group))) {
                (Some(t), _) => (t, carried),
                (None, Some((t, lanes, width))) => (t, (carried.0 + lanes, carried.1 + width)),
                (None, None) => (*group.last().unwrap_or(&id), (0, 0.0)),
            };
            edge_lanelets.push(edge);
            dropped.push(drop);
        }
        let bounds: Vec<Vec<Point2<f64>>> = edge_lanelets
            .iter()
            .zip(&dropped)
            .map(|(id, &(_, offset))| {
                let points = graph
                    .get(*id)
                    .ok_or(CorridorError::UnknownLanelet(*id))?
                    .left
                    .points();
                Ok(if offset > 0.0 {
                    offset_left(points, offset)
                } else {
                    points.to_vec()
                })
            })
            .collect::<Result<_, CorridorError>>()?;
        let bound_of = |i: usize| -> &[Point2<f64>] { &bounds[i] };
        // Where the edge breaks (a junction, a carriageway that ends), the corridor ends: a
        // break behind the ego drops what lies behind it, one ahead what lies beyond.
        let (mut first, mut last) = (0, full.len());
        let mut truncated_at = None;
        for (i, pair) in bounds.windows(2).enumerate().map(|(k, w)| (k + 1, w)) {
            let end = pair[0].last().copied();
            let start = pair[1].first().copied();
            let gap = match (end, start) {
                (Some(a), Some(b)) => length(&(b - a)),
                _ => 0.0,
            };
            if gap > MAX_GAP {
                if i <= ego_index {
                    first = i;
                } else {
                    last = i;
                    truncated_at = Some(full[i]);
                    break;
                }
            }
        }
        let spine = full[first..last].to_vec();
        let mut edge: Vec<Point2<f64>> = Vec::new();
        let mut widths = Vec::new();
        // The planner's lanes at each spine lanelet: the carriageway's lanes from the right
        // up to the edge's lanelet (a turn bay opening left of the edge lies outside).
        let lanes_here: Vec<usize> = groups[first..last]
            .iter()
            .zip(&edge_lanelets[first..last])
            .map(|(group, left)| {
                group
                    .iter()
                    .position(|g| g == left)
                    .map_or(group.len(), |e| e + 1)
            })
            .collect();
        let dropped_here: Vec<usize> = dropped[first..last].iter().map(|d| d.0).collect();
        let lanes = lanes_here
            .iter()
            .zip(&dropped_here)
            .map(|(n, d)| n + d)
            .max()
            .unwrap_or(1)
            .max(1);
        for (k, group) in groups[first..last].iter().enumerate() {
            for g in group {
                if let Some(l) = graph.get(*g) {
                    widths.push(l.width_at(l.length() / 2.0));
                }
            }
            let bound = bound_of(first + k);
            if edge.is_empty() {
                edge.extend_from_slice(bound);
            } else {
                edge.extend_from_slice(bound.get(1..).unwrap_or(&[]));
            }
        }
        widths.sort_by(f64::total_cmp);
        let lane_width = widths.get(widths.len() / 2).copied().unwrap_or(3.5);
        let width = lanes as f64 * lane_width;
        let edge = super::Polyline::new(edge).map_err(|_| {
            CorridorError::Road(GeometryError::BadParameter {
                field: "corridor edge",
                expected: "at least two distinct finite points",
                value: f64::NAN,
            })
        })?;
        // Arcs of 20 m follow a motorway to centimetres; a tighter road gets shorter arcs
        // until the fit is within tolerance (or the best one is kept, and said).
        let mut best: Option<Corridor> = None;
        let mut refused = None;
        for piece in PIECES {
            let (start, heading, arcs) = fit_arcs(&edge, piece);
            // The right edge: each arc offset by `width` to the right keeps its centre, so its
            // curvature is k / (1 + k w) and its length L (1 + k w).
            let right = start - left_normal(&heading_vector(heading)) * width;
            let segments = arcs
                .iter()
                .map(|&(len, k)| Segment {
                    length: len * (1.0 + k * width),
                    curvature: k / (1.0 + k * width),
                })
                .collect();
            let mut corridor = Corridor {
                lanes,
                lane_width,
                origin: (right.x, right.y, heading),
                segments,
                spine: spine.clone(),
                truncated_at,
                fit_error: 0.0,
                lane_extents: Vec::new(),
            };
            let road = match corridor.highway() {
                Ok(road) => road,
                Err(e) => {
                    // A right turn tighter than the road is wide folds the offset edge.
                    refused = Some(e);
                    continue;
                }
            };
            corridor.fit_error = edge
                .points()
                .iter()
                .map(|p| (road.to_frenet(p.x, p.y).d - width).abs())
                .fold(0.0, f64::max);
            let done = corridor.fit_error <= FIT_TOLERANCE;
            if best
                .as_ref()
                .is_none_or(|b| corridor.fit_error < b.fit_error)
            {
                best = Some(corridor);
            }
            if done {
                break;
            }
        }
        match (best, refused) {
            (Some(mut c), _) => {
                c.lane_extents = lane_extents(
                    graph,
                    &c,
                    &edge_lanelets[first..last],
                    &lanes_here,
                    &dropped_here,
                )?;
                Ok(c)
            }
            (None, Some(e)) => Err(e.into()),
            (None, None) => Err(CorridorError::EmptyRoute),
        }
    }

    /// The planner's road.
    pub fn highway(&self) -> Result<Highway, GeometryError> {
        Highway::new(self.lanes, self.lane_width, self.origin, &self.segments)?
            .with_lane_extents(&self.lane_extents)
    }
}

/// Where the planner's lanes exist along the corridor: beside spine lanelet `k` the
/// carriageway has `lanes_here[k]` lanes from the right up to its edge lanelet
/// `edge_lanelets[k]`, and `dropped[k]` lanes left of it have ended; lane `L` (0 =
/// rightmost) exists there when `lanes - dropped - lanes_here <= L < lanes - dropped`, over
/// the stations of the edge lanelet. Lanes that exist along the whole corridor get no extent;
/// an extent that reaches the corridor's first or last lanelet runs on past that end of the
/// road (`-inf` / `+inf`).
fn lane_extents(
    graph: &LaneGraph,
    corridor: &Corridor,
    edge_lanelets: &[LaneletId],
    lanes_here: &[usize],
    dropped: &[usize],
) -> Result<Vec<LaneExtent>, CorridorError> {
    if lanes_here
        .iter()
        .zip(dropped)
        .all(|(&n, &d)| n == corridor.lanes && d == 0)
    {
        return Ok(Vec::new());
    }
    let road = Highway::new(
        corridor.lanes,
        corridor.lane_width,
        corridor.origin,
        &corridor.segments,
    )?;
    let last = edge_lanelets.len().saturating_sub(1);
    let stations: Vec<(f64, f64)> = edge_lanelets
        .iter()
        .enumerate()
        .map(|(k, id)| {
            let l = graph.get(*id).ok_or(CorridorError::UnknownLanelet(*id))?;
            let (a, b) = (l.centre.first(), l.centre.last());
            let from = if k == 0 {
                f64::NEG_INFINITY
            } else {
                road.to_frenet(a.x, a.y).s
            };
            let to = if k == last {
                f64::INFINITY
            } else {
                road.to_frenet(b.x, b.y).s
            };
            Ok((from, to))
        })
        .collect::<Result<_, CorridorError>>()?;
    let mut extents = Vec::new();
    for lane in 0..corridor.lanes {
        let exists = |k: usize| {
            lanes_here[k] + dropped[k] + lane >= corridor.lanes
                && lane + dropped[k] < corridor.lanes
        };
        if (0..lanes_here.len()).all(exists) {
            continue;
        }
        let mut run: Option<(f64, f64)> = None;
        for (k, &(from, to)) in stations.iter().enumerate() {
            if exists(k) {
                run = Some(run.map_or((from, to), |(a, _)| (a, to)));
            } else if let Some((a, b)) = run.take() {
                extents.push(LaneExtent {
                    lane,
                    from: a,
                    to: b,
                });
            }
        }
        if let Some((a, b)) = run {
            extents.push(LaneExtent {
                lane,
                from: a,
                to: b,
            });
        }
        if !extents.iter().any(|e| e.lane == lane) {
            // Never beside the spine: the lane exists nowhere.
            extents.push(LaneExtent {
                lane,
                from: f64::NEG_INFINITY,
                to: f64::NEG_INFINITY,
            });
        }
    }
    Ok(extents)
}

/// A lane dropped on the left: `edge` (the carriageway's leftmost lanelet) has no successor,
/// and the successor of a same-direction lanelet to its right is `group`'s leftmost lanelet.
/// That lanelet, how many lanes ended (those from `edge` to just left of the one it
/// follows) and how far left of it their edge ran, m (the gap between the two left bounds).
fn left_drop(
    graph: &LaneGraph,
    edge: &super::Lanelet,
    group: &[LaneletId],
) -> Option<(LaneletId, usize, f64)> {
    if !edge.successors.is_empty() {
        return None;
    }
    let leftmost = *group.last()?;
    let mut at = edge;
    for lanes in 1..=group.len().max(1) {
        let n = at.right_neighbour.filter(|n| n.same_direction)?;
        at = graph.get(n.id)?;
        if at.successors.contains(&leftmost) {
            let next = graph.get(leftmost)?;
            let offset = length(&(next.left.first() - edge.left.last()));
            return Some((leftmost, lanes, offset));
        }
    }
    None
}

/// `points` moved `offset` m to their left (normal to the line through their neighbours).
fn offset_left(points: &[Point2<f64>], offset: f64) -> Vec<Point2<f64>> {
    let n = points.len();
    (0..n)
        .map(|i| {
            let (a, b) = (points[i.saturating_sub(1)], points[(i + 1).min(n - 1)]);
            let d = b - a;
            let len = length(&d);
            if len > 0.0 {
                points[i] + left_normal(&(d / len)) * offset
            } else {
                points[i]
            }
        })
        .collect()
}

/// The route's lanelets along successors, lane changes folded in, extended backwards; and the
/// index of the route's first lanelet (the ego's) in it.
fn spine(graph: &LaneGraph, route: &[LaneletId]) -> Result<(Vec<LaneletId>, usize), CorridorError> {
    let first = *route.first().ok_or(CorridorError::EmptyRoute)?;
    let mut spine = vec![first];
    for &id in &route[1..] {
        let last = *spine.last().unwrap_or(&first);
        let l = graph.get(last).ok_or(CorridorError::UnknownLanelet(last))?;
        if graph.get(id).is_none() {
            return Err(CorridorError::UnknownLanelet(id));
        }
        if l.successors.contains(&id) {
            spine.push(id);
        } else if graph.same_direction_group(last).contains(&id) {
            // A lane change: the carriageway, and its left edge, stay the same.
            if let Some(end) = spine.last_mut() {
                *end = id;
            }
        } else {
            spine.push(id);
        }
    }
    // Backwards along the carriageway's leftmost lane, whose left bound is the corridor's
    // edge: from an on-ramp's acceleration lane the edge is still the motorway's, not the
    // ramp that converges onto it.
    let mut behind = 0.0;
    let mut head = *graph.same_direction_group(first).last().unwrap_or(&first);
    while behind < BEHIND {
        let Some(p) = graph
            .get(head)
            .and_then(|l| l.predecessors.first().copied())
        else {
            break;
        };
        if spine.contains(&p) {
            break;
        }
        behind += graph.get(p).map_or(0.0, |l| l.length());
        spine.insert(0, p);
        head = p;
    }
    let ego = spine.iter().position(|id| *id == first).unwrap_or(0);
    Ok((spine, ego))
}

/// Circular arcs through points of `edge` about every `piece` metres, each starting on the
/// previous one's end tangent: the start point and heading, and each arc's `(length,
/// curvature)`. The first heading is the tangent of the circle through the first three
/// targets, so that a straight edge is one straight line and a circle is followed exactly;
/// where the curvature changes, the heading error alternates in sign from arc to arc without
/// growing, and every arc ends on the edge.
pub(crate) fn fit_arcs(edge: &super::Polyline, piece: f64) -> (Point2<f64>, f64, Vec<(f64, f64)>) {
    let total = edge.length();
    let pieces = (total / piece).ceil().max(1.0) as usize;
    let step = total / pieces as f64;
    let start = edge.first();
    let chord_heading = |a: f64, b: f64| {
        let d = edge.at(b).0 - edge.at(a).0;
        d.y.atan2(d.x)
    };
    // The tangent at the start of the circle through the edge at 0, `step` and `2 step`:
    // each equal chord of a circle turns by twice the angle between a chord and its tangent.
    let first = chord_heading(0.0, step);
    let heading0 = if pieces >= 2 {
        first - wrap(chord_heading(step, 2.0 * step) - first) / 2.0
    } else {
        first
    };
    (start, heading0, arcs_from(edge, piece, start, heading0))
}

/// Circular arcs from `start` heading `heading`, each ending on `edge` about every `piece`
/// metres (the points at equal spacing along it) and starting on the previous one's end
/// tangent: each arc's `(length, curvature)`.
pub(crate) fn arcs_from(
    edge: &super::Polyline,
    piece: f64,
    start: Point2<f64>,
    heading: f64,
) -> Vec<(f64, f64)> {
    let total = edge.length();
    let pieces = (total / piece).ceil().max(1.0) as usize;
    let step = total / pieces as f64;
    let (mut p, mut h) = (start, heading);
    let mut arcs: Vec<(f64, f64)> = Vec::with_capacity(pieces);
    for k in 1..=pieces {
        let q = edge.at(step * k as f64).0;
        let c = q - p;
        let chord = length(&c);
        let alpha = wrap(c.y.atan2(c.x) - h);
        let (len, kappa) = if alpha.abs() < 1e-12 {
            (chord, 0.0)
        } else {
            (chord * alpha / alpha.sin(), 2.0 * alpha.sin() / chord)
        };
        // Merge with the previous arc when it bends the same (a straight run is one line).
        match arcs.last_mut() {
            Some(last) if (last.1 - kappa).abs() < 1e-9 => last.0 += len,
            _ => arcs.push((len, kappa)),
        }
        p = q;
        h += 2.0 * alpha;
    }
    arcs
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::map::{LaneletSpec, Neighbour};

    /// `n` lanes of `w` m (ids 10 * i + lane, lane 0 rightmost), in lanelets of `piece` m
    /// along a circle of radius `r` turning left (a straight road when `r` is infinite).
    fn ring(n: usize, w: f64, r: f64, pieces: usize, piece: f64) -> LaneGraph {
        let point = |s: f64, d: f64| -> Point2<f64> {
            if r.is_finite() {
                let a = s / r;
                Point2::new((r - d) * a.sin(), r - (r - d) * a.cos())
            } else {
                Point2::new(s, d)
            }
        };
        let bound = |i: usize, d: f64| -> Vec<Point2<f64>> {
            (0..=20)
                .map(|k| point((i as f64 + k as f64 / 20.0) * piece, d))
                .collect()
        };
        let mut specs = Vec::new();
        for i in 0..pieces {
            for lane in 0..n {
                let id = (10 * i + lane) as i64;
                let mut s = LaneletSpec::new(
                    id,
                    bound(i, (lane + 1) as f64 * w),
                    bound(i, lane as f64 * w),
                );
                if lane + 1 < n {
                    s.left_neighbour = Some(Neighbour {
                        id: LaneletId(id + 1),
                        same_direction: true,
                    });
                }
                if lane > 0 {
                    s.right_neighbour = Some(Neighbour {
                        id: LaneletId(id - 1),
                        same_direction: true,
                    });
                }
                if i + 1 < pieces {
                    s.successors = vec![LaneletId(id + 10)];
                }
                if i > 0 {
                    s.predecessors = vec![LaneletId(id - 10)];
                }
                specs.push(s);
            }
        }
        LaneGraph::new(specs).unwrap()
    }

    #[test]
    fn a_straight_carriageway_is_the_planners_straight_road() {
        let g = ring(3, 3.5, f64::INFINITY, 5, 100.0);
        let route = g
            .shortest_route(LaneletId(21), LaneletId(41), 10.0)
            .unwrap();
        let c = Corridor::along(&g, &route).unwrap();
        assert_eq!(c.lanes, 3);
        assert!((c.lane_width - 3.5).abs() < 1e-9);
        assert_eq!(c.segments.len(), 1, "{:?}", c.segments);
        assert!(c.fit_error < 1e-9);
        // Backwards along the leftmost lane's predecessors: the spine starts at the first
        // lanelet of lane 2; every lane runs the whole corridor.
        assert_eq!(c.spine.first(), Some(&LaneletId(2)));
        assert!(c.lane_extents.is_empty());
        let road = c.highway().unwrap();
        let f = road.to_frenet(250.0, 3.5 * 1.5);
        assert!((f.s - 250.0).abs() < 1e-9 && (f.d - 3.5 * 1.5).abs() < 1e-9);
        assert_eq!(road.lane_of(f.d), 1);
    }

    #[test]
    fn a_curved_carriageway_is_followed_within_centimetres() {
        let (w, r) = (3.75, 400.0);
        let g = ring(4, w, r, 6, 100.0);
        let route = vec![LaneletId(2), LaneletId(12), LaneletId(22), LaneletId(32)];
        let c = Corridor::along(&g, &route).unwrap();
        assert!(c.fit_error < 0.05, "fit error {}", c.fit_error);
        let road = c.highway().unwrap();
        // A point in the map's lane 2 (from the right) is in the planner's lane 2, at the
        // station it has along the right edge.
        for s in [30.0, 170.0, 333.0, 395.0] {
            let a = s / r;
            let d = 2.5 * w;
            let p = Point2::new((r - d) * a.sin(), r - (r - d) * a.cos());
            let f = road.to_frenet(p.x, p.y);
            assert!((f.d - d).abs() < 0.05, "s {s}: d {} vs {d}", f.d);
            assert!((f.s - s).abs() < 0.1, "s {s}: {}", f.s);
            assert_eq!(road.lane_of(f.d), 2);
        }
    }

    #[test]
    fn the_corridor_ends_where_its_edge_breaks() {
        // Two 2-lane pieces of 100 m; the second is 5 m to the left (a junction's offset).
        let p = |x: f64, y: f64| Point2::new(x, y);
        let piece = |id: i64, x0: f64, y0: f64, lane: f64| {
            let (lo, hi) = (y0 + 3.5 * lane, y0 + 3.5 * (lane + 1.0));
            LaneletSpec::new(
                id,
                vec![p(x0, hi), p(x0 + 100.0, hi)],
                vec![p(x0, lo), p(x0 + 100.0, lo)],
            )
        };
        let mut specs = vec![
            piece(1, 0.0, 0.0, 0.0),
            piece(2, 0.0, 0.0, 1.0),
            piece(3, 100.0, 5.0, 0.0),
            piece(4, 100.0, 5.0, 1.0),
        ];
        let same = |id| {
            Some(Neighbour {
                id: LaneletId(id),
                same_direction: true,
            })
        };
        (specs[0].left_neighbour, specs[1].right_neighbour) = (same(2), same(1));
        (specs[2].left_neighbour, specs[3].right_neighbour) = (same(4), same(3));
        specs[0].successors = vec![LaneletId(3)];
        specs[2].predecessors = vec![LaneletId(1)];
        let g = LaneGraph::new(specs).unwrap();
        let ahead = Corridor::along(&g, &[LaneletId(1), LaneletId(3)]).unwrap();
        assert_eq!(ahead.spine, vec![LaneletId(1)]);
        assert_eq!(ahead.truncated_at, Some(LaneletId(3)));
        // Starting beyond the break, what lies behind it is dropped instead.
        let behind = Corridor::along(&g, &[LaneletId(3)]).unwrap();
        assert_eq!(behind.spine, vec![LaneletId(3)]);
        assert_eq!(behind.truncated_at, None);
        assert!(behind.fit_error < 1e-9);
    }

    #[test]
    fn routes_that_leave_the_map_are_refused() {
        let g = ring(2, 3.5, f64::INFINITY, 2, 50.0);
        assert_eq!(Corridor::along(&g, &[]), Err(CorridorError::EmptyRoute));
        assert_eq!(
            Corridor::along(&g, &[LaneletId(0), LaneletId(99)]),
            Err(CorridorError::UnknownLanelet(LaneletId(99)))
        );
    }
}
