//! A junction of a lane graph as the planner's intersection: every route through it as a
//! 1-D path ([`Intersection::from_routes`]), with who gives way to whom taken from the map's
//! conflict areas ([`super::conflict`]).
//!
//! - The junction's lanelets are a connected group of lanelets that meet in conflict areas
//!   (crossings and merges), together with their siblings (lanelets leaving the same
//!   approach lanelet: a right turn that crosses nothing is still a way through).
//! - A route enters at a junction lanelet none of whose predecessors is in the junction,
//!   follows successors inside it and leaves at the first lanelet outside; before it, its
//!   approach follows the first predecessor back for `approach_length` m, after it the first
//!   successor for `exit_length` m. Routes with the same approach share one fitted path up to
//!   the junction (the same start and the same stations), so that a vehicle on one follows a
//!   vehicle on another as on the paper's intersection.
//! - Each route's centreline is fitted by circular arcs that end on it (the corridor's fit,
//!   `map::corridor`) until the path is within [`FIT_TOLERANCE`] of it.
//! - Two routes are in conflict where their paths come within `conflict_distance` (as on the
//!   paper's intersection); the map says who gives way where a lanelet of one meets a
//!   lanelet of the other in a conflict area with a rule ([`ConflictArea::gives_way`]). Pairs
//!   left to the lights or the order of arrival get no rule.
//!
//! The game on such a junction is the paper's continuous intersection game unchanged: the
//! rules enter the safety envelope and the simulated drivers, not the pair costs, so the
//! game stays an exact potential game.

use super::conflict::ConflictArea;
use super::corridor::{arcs_from, fit_arcs};
use super::{LaneGraph, LaneletId, Polyline};
use crate::error::GeometryError;
use crate::road::geometry::Point2;
use crate::road::{Intersection, Path, Piece, RightOfWay, RouteSpec};
use std::collections::{BTreeMap, BTreeSet, HashMap};

/// A fitted route is kept once it is this close to the map's centreline, m.
pub const FIT_TOLERANCE: f64 = 0.1;
/// Arc lengths tried for the fit, m, longest first.
const PIECES: [f64; 5] = [10.0, 5.0, 2.5, 1.0, 0.5];
/// Most routes through one junction (a hostile map could otherwise ask for millions).
pub const MAX_ROUTES: usize = 256;
/// Most junction lanelets one route passes through.
const MAX_DEPTH: usize = 8;
/// Most lanelets an approach or an exit is followed over.
const MAX_CHAIN: usize = 64;

/// How a junction's routes are laid out.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JunctionParams {
    /// Length of each route before it enters the junction (where the map has it), m.
    pub approach_length: f64,
    /// Length after it leaves, m.
    pub exit_length: f64,
    /// Centre-line distance below which two routes conflict, m (as on the paper's
    /// intersection: about a vehicle width plus a margin).
    pub conflict_distance: f64,
}

impl Default for JunctionParams {
    fn default() -> Self {
        Self {
            approach_length: 60.0,
            exit_length: 40.0,
            conflict_distance: 3.0,
        }
    }
}

/// Why a junction gives no intersection.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum JunctionError {
    #[error("the map has no junction (no two lanelets of different routes meet)")]
    NoJunction,
    #[error("there is no junction {index}: the map has {count}")]
    NoSuchJunction { index: usize, count: usize },
    #[error("junction {0}: no route leads through it")]
    NoRoutes(usize),
    #[error("junction {junction}: more than {MAX_ROUTES} routes")]
    TooManyRoutes { junction: usize },
    #[error("junction {junction}, route {route}: {source}")]
    Road {
        junction: usize,
        route: String,
        source: GeometryError,
    },
}

/// A junction of a map, ready for the intersection game.
#[derive(Debug, Clone)]
pub struct Junction {
    pub intersection: Intersection,
    /// Each route's lanelets in driving order (approach, junction, exit), by route index.
    pub lanelets: Vec<Vec<LaneletId>>,
    /// The lanelets of the junction itself.
    pub members: BTreeSet<LaneletId>,
    /// Largest distance between a route's path and the map's centreline, m.
    pub fit_error: f64,
    /// How many junctions the map has ([`junction_groups`]).
    pub junctions: usize,
}

/// The junctions of a map: groups of lanelets that meet in conflict areas, with their
/// siblings; the largest first (ties by the smallest lanelet id).
pub fn junction_groups(graph: &LaneGraph, areas: &[ConflictArea]) -> Vec<BTreeSet<LaneletId>> {
    let mut parent: HashMap<LaneletId, LaneletId> = HashMap::new();
    fn root(parent: &mut HashMap<LaneletId, LaneletId>, x: LaneletId) -> LaneletId {
        let mut r = x;
        while let Some(&p) = parent.get(&r) {
            if p == r {
                break;
            }
            r = p;
        }
        parent.insert(x, r);
        r
    }
    for a in areas {
        let [x, y] = a.lanelets;
        parent.entry(x).or_insert(x);
        parent.entry(y).or_insert(y);
        let (rx, ry) = (root(&mut parent, x), root(&mut parent, y));
        if rx != ry {
            let (lo, hi) = if rx < ry { (rx, ry) } else { (ry, rx) };
            parent.insert(hi, lo);
        }
    }
    let keys: Vec<LaneletId> = parent.keys().copied().collect();
    let mut groups: BTreeMap<LaneletId, BTreeSet<LaneletId>> = BTreeMap::new();
    for k in keys {
        let r = root(&mut parent, k);
        groups.entry(r).or_default().insert(k);
    }
    let mut out: Vec<BTreeSet<LaneletId>> = groups
        .into_values()
        .map(|mut g| {
            let mut siblings = Vec::new();
            for id in &g {
                for p in graph.get(*id).map_or(&[][..], |l| &l.predecessors[..]) {
                    if g.contains(p) {
                        continue;
                    }
                    if let Some(pl) = graph.get(*p) {
                        siblings.extend(pl.successors.iter().copied());
                    }
                }
            }
            g.extend(siblings.into_iter().filter(|s| graph.get(*s).is_some()));
            g
        })
        .collect();
    out.sort_by(|a, b| b.len().cmp(&a.len()).then(a.first().cmp(&b.first())));
    out
}

/// The junction of `graph` numbered `index` in [`junction_groups`] order.
pub fn junction(
    graph: &LaneGraph,
    areas: &[ConflictArea],
    index: usize,
    params: &JunctionParams,
) -> Result<Junction, JunctionError> {
    let groups = junction_groups(graph, areas);
    if groups.is_empty() {
        return Err(JunctionError::NoJunction);
    }
    let members = groups
        .get(index)
        .ok_or(JunctionError::NoSuchJunction {
            index,
            count: groups.len(),
        })?
        .clone();
    build(graph, areas, index, members, groups.len(), params)
}

/// An approach's fitted path, shared by the routes that come from it.
#[derive(Debug, Clone)]
struct ApproachFit {
    pieces: Vec<Piece>,
    /// Start point and heading.
    start: (Point2<f64>, f64),
    /// End point and heading.
    end: (Point2<f64>, f64),
    length: f64,
}

/// One route through the junction before it is fitted.
struct Draft {
    approach: Vec<LaneletId>,
    inside: Vec<LaneletId>,
    exit: Vec<LaneletId>,
}

fn build(
    graph: &LaneGraph,
    areas: &[ConflictArea],
    index: usize,
    members: BTreeSet<LaneletId>,
    junctions: usize,
    params: &JunctionParams,
) -> Result<Junction, JunctionError> {
    let inside = |id: &LaneletId| members.contains(id);
    let entries: Vec<LaneletId> = members
        .iter()
        .copied()
        .filter(|id| {
            graph
                .get(*id)
                .is_some_and(|l| !l.predecessors.iter().any(inside))
        })
        .collect();
    let mut drafts: Vec<Draft> = Vec::new();
    for &entry in &entries {
        let approach = chain(
            graph,
            entry,
            params.approach_length,
            &members,
            Direction::Back,
        );
        let mut stack: Vec<Vec<LaneletId>> = vec![vec![entry]];
        while let Some(seq) = stack.pop() {
            let Some(last) = seq.last().and_then(|id| graph.get(*id)) else {
                continue;
            };
            let next: Vec<LaneletId> = last
                .successors
                .iter()
                .copied()
                .filter(|s| inside(s) && !seq.contains(s))
                .collect();
            if next.is_empty() || seq.len() >= MAX_DEPTH {
                let exit = chain(graph, last.id, params.exit_length, &members, Direction::On);
                drafts.push(Draft {
                    approach: approach.clone(),
                    inside: seq,
                    exit,
                });
                if drafts.len() > MAX_ROUTES {
                    return Err(JunctionError::TooManyRoutes { junction: index });
                }
                continue;
            }
            for n in next.into_iter().rev() {
                let mut s = seq.clone();
                s.push(n);
                stack.push(s);
            }
        }
    }
    if drafts.is_empty() {
        return Err(JunctionError::NoRoutes(index));
    }
    drafts.sort_by(|a, b| (&a.approach, &a.inside).cmp(&(&b.approach, &b.inside)));

    // Spans of each lanelet that lie in some conflict area.
    let mut spans: HashMap<LaneletId, (f64, f64)> = HashMap::new();
    let mut by_pair: HashMap<(LaneletId, LaneletId), &ConflictArea> = HashMap::new();
    for a in areas {
        for k in 0..2 {
            let e = spans
                .entry(a.lanelets[k])
                .or_insert((f64::INFINITY, f64::NEG_INFINITY));
            *e = (e.0.min(a.spans[k].0), e.1.max(a.spans[k].1));
        }
        by_pair.insert((a.lanelets[0], a.lanelets[1]), a);
    }

    let mut approach_paths: BTreeMap<Vec<LaneletId>, ApproachFit> = BTreeMap::new();
    let mut specs = Vec::with_capacity(drafts.len());
    let mut lanelets = Vec::with_capacity(drafts.len());
    let mut fit_error: f64 = 0.0;
    let approach_keys: Vec<Vec<LaneletId>> = drafts
        .iter()
        .map(|d| {
            if d.approach.is_empty() {
                d.inside.clone()
            } else {
                d.approach.clone()
            }
        })
        .collect();
    let mut approach_index: BTreeMap<&Vec<LaneletId>, usize> = BTreeMap::new();
    for k in &approach_keys {
        let n = approach_index.len();
        approach_index.entry(k).or_insert(n);
    }
    let route_err = |name: &str, source: GeometryError| JunctionError::Road {
        junction: index,
        route: name.to_string(),
        source,
    };
    for (d, key) in drafts.iter().zip(&approach_keys) {
        let name = route_name(d);
        let approach_line = centreline(graph, &d.approach, Some(params.approach_length));
        let rest_ids: Vec<LaneletId> = d.inside.iter().chain(&d.exit).copied().collect();
        let rest_line =
            centreline(graph, &rest_ids, None).ok_or_else(|| route_err(&name, bad_line()))?;
        // The approach path, fitted once per approach.
        let approach_fit = match &approach_line {
            Some(line) => {
                if let Some(found) = approach_paths.get(&d.approach) {
                    found.clone()
                } else {
                    let (start, heading, pieces, err) = fit(line, None);
                    fit_error = fit_error.max(err);
                    let path = Path::new(start, heading, pieces.clone());
                    let end = path.pose(path.length());
                    let v = ApproachFit {
                        pieces,
                        start: (start, heading),
                        end: (end.position(), end.heading),
                        length: path.length(),
                    };
                    approach_paths.insert(d.approach.clone(), v.clone());
                    v
                }
            }
            None => {
                let at = (rest_line.first(), rest_line.heading_at(0.0));
                ApproachFit {
                    pieces: Vec::new(),
                    start: at,
                    end: at,
                    length: 0.0,
                }
            }
        };
        let approach_len = approach_fit.length;
        let (_, _, more, err) = fit(&rest_line, Some(approach_fit.end));
        fit_error = fit_error.max(err);
        let mut pieces = approach_fit.pieces;
        pieces.extend(more);
        let path = Path::new(approach_fit.start.0, approach_fit.start.1, pieces);
        // Where the route enters and leaves the junction.
        let entry = d.inside[0];
        let entry_offset = approach_len;
        let shares_entry = drafts
            .iter()
            .zip(&approach_keys)
            .any(|(o, k)| k == key && o.inside[0] != entry);
        let entry_span = spans.get(&entry).map_or(0.0, |s| s.0.max(0.0));
        let box_entry = if shares_entry {
            entry_offset
        } else {
            entry_offset + entry_span
        };
        let mut offset = entry_offset;
        let mut box_exit = box_entry;
        for (k, id) in d.inside.iter().enumerate() {
            let len = graph.get(*id).map_or(0.0, |l| l.length());
            let last = k + 1 == d.inside.len();
            box_exit = match (last, spans.get(id)) {
                (true, Some(s)) if s.1.is_finite() => offset + s.1.min(len),
                _ => offset + len,
            };
            offset += len;
        }
        let box_exit = box_exit.clamp(box_entry, path.length());
        let box_entry = box_entry.min(box_exit);
        specs.push(RouteSpec {
            name,
            approach: approach_index[key],
            path,
            box_entry,
            box_exit,
        });
        lanelets.push(
            d.approach
                .iter()
                .chain(&d.inside)
                .chain(&d.exit)
                .copied()
                .collect::<Vec<_>>(),
        );
    }

    // Who gives way, from the areas between the routes' junction lanelets.
    let mut rules = Vec::new();
    for a in 0..drafts.len() {
        for b in (a + 1)..drafts.len() {
            if specs[a].approach == specs[b].approach {
                continue;
            }
            let (mut a_yields, mut b_yields) = (false, false);
            for &x in &drafts[a].inside {
                for &y in &drafts[b].inside {
                    let key = if x < y { (x, y) } else { (y, x) };
                    let Some(area) = by_pair.get(&key) else {
                        continue;
                    };
                    a_yields |= area.gives_way(x) == Some(true);
                    b_yields |= area.gives_way(y) == Some(true);
                }
            }
            match (a_yields, b_yields) {
                (true, false) => rules.push((a, b, RightOfWay::Second)),
                (false, true) => rules.push((a, b, RightOfWay::First)),
                _ => {}
            }
        }
    }

    let widths: Vec<f64> = members
        .iter()
        .filter_map(|id| graph.get(*id))
        .map(|l| l.width_at(0.5 * l.length()))
        .collect();
    let lane_width = median(widths).unwrap_or(3.5);
    let centre = {
        let pts: Vec<Point2<f64>> = members
            .iter()
            .filter_map(|id| graph.get(*id))
            .map(|l| l.centre.at(0.5 * l.length()).0)
            .collect();
        let n = pts.len().max(1) as f64;
        let (x, y) = pts.iter().fold((0.0, 0.0), |(x, y), p| (x + p.x, y + p.y));
        (x / n, y / n)
    };
    let approach_length = specs
        .iter()
        .map(|r| r.box_entry)
        .fold(f64::INFINITY, f64::min);
    let exit_length = specs
        .iter()
        .map(|r| r.path.length() - r.box_exit)
        .fold(f64::INFINITY, f64::min);
    let intersection = Intersection::from_routes(
        centre,
        lane_width,
        approach_length.max(1e-3),
        exit_length.max(1e-3),
        params.conflict_distance,
        specs,
    )
    .map_err(|e| route_err("all", e))?
    .with_right_of_way(&rules);
    Ok(Junction {
        intersection,
        lanelets,
        members,
        fit_error,
        junctions,
    })
}

/// Most a route's first heading may be from a compass direction, or its turn from a quarter
/// turn (or none), to be named by [`compass_names`], rad (30 degrees).
const COMPASS_TOLERANCE: f64 = std::f64::consts::PI / 6.0;

/// Names of a junction's routes by the side they come from and their turn, as the paper's
/// intersection names its routes (`south_straight`, `east_left`, ...), for
/// [`Intersection::with_route_names`]: a scenario written for the paper's intersection then
/// runs on a map's junction. The side is the one a route's first heading points away from
/// (north-bound: `south`; +y is north); the turn its heading change to its end: within 30
/// degrees of none `straight`, of a quarter turn counter-clockwise `left`, clockwise `right`.
/// Refuses a route that fits none of them, or two routes given one name (two lanes on an
/// approach), naming them.
pub fn compass_names(ix: &Intersection) -> Result<Vec<String>, CompassError> {
    use std::f64::consts::{FRAC_PI_2, PI};
    let near = |a: f64, b: f64| crate::road::geometry::wrap_angle(a - b).abs() <= COMPASS_TOLERANCE;
    let mut names: Vec<String> = Vec::with_capacity(ix.routes().len());
    for r in ix.routes() {
        let h0 = r.path.pose(0.0).heading;
        let h1 = r.path.pose(r.path.length()).heading;
        let side = [
            (FRAC_PI_2, "south"),
            (0.0, "west"),
            (-FRAC_PI_2, "north"),
            (PI, "east"),
        ]
        .into_iter()
        .find(|(h, _)| near(h0, *h))
        .map(|(_, n)| n);
        let turn = [
            (0.0, "straight"),
            (FRAC_PI_2, "left"),
            (-FRAC_PI_2, "right"),
        ]
        .into_iter()
        .find(|(t, _)| near(h1 - h0, *t))
        .map(|(_, n)| n);
        let (Some(side), Some(turn)) = (side, turn) else {
            return Err(CompassError::NoCompassName {
                route: r.name(),
                heading_deg: h0.to_degrees(),
                turn_deg: crate::road::geometry::wrap_angle(h1 - h0).to_degrees(),
            });
        };
        let name = format!("{side}_{turn}");
        if let Some(k) = names.iter().position(|n| *n == name) {
            return Err(CompassError::SameName {
                name,
                routes: [ix.routes()[k].name(), r.name()],
            });
        }
        names.push(name);
    }
    Ok(names)
}

/// Why a junction's routes have no compass names.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum CompassError {
    #[error(
        "route {route} starts at heading {heading_deg:.1} deg and turns by {turn_deg:.1} deg: \
         no side and turn within 30 deg"
    )]
    NoCompassName {
        route: String,
        heading_deg: f64,
        turn_deg: f64,
    },
    #[error("routes {} and {} would both be {name}", routes[0], routes[1])]
    SameName { name: String, routes: [String; 2] },
}

fn bad_line() -> GeometryError {
    GeometryError::BadParameter {
        field: "route centreline",
        expected: "at least two distinct finite points",
        value: f64::NAN,
    }
}

/// `approach-inside...-exit` by lanelet id: the lanelet it comes from, the junction's, the one
/// it leaves into.
fn route_name(d: &Draft) -> String {
    d.approach
        .last()
        .into_iter()
        .chain(&d.inside)
        .chain(d.exit.first())
        .map(|id| id.0.to_string())
        .collect::<Vec<_>>()
        .join("-")
}

#[derive(Clone, Copy, PartialEq)]
enum Direction {
    Back,
    On,
}

/// Lanelets before (`Back`, in driving order) or after (`On`) `from`, outside the junction,
/// following the first predecessor or successor (smallest id) until `length` m.
fn chain(
    graph: &LaneGraph,
    from: LaneletId,
    length: f64,
    members: &BTreeSet<LaneletId>,
    dir: Direction,
) -> Vec<LaneletId> {
    let mut out: Vec<LaneletId> = Vec::new();
    let mut total = 0.0;
    let mut at = from;
    while total < length && out.len() < MAX_CHAIN {
        let Some(l) = graph.get(at) else { break };
        let next = match dir {
            Direction::Back => &l.predecessors,
            Direction::On => &l.successors,
        };
        let Some(n) = next
            .iter()
            .copied()
            .filter(|n| !members.contains(n) && !out.contains(n) && *n != from)
            .filter(|n| graph.get(*n).is_some())
            .min()
        else {
            break;
        };
        total += graph.get(n).map_or(0.0, |l| l.length());
        out.push(n);
        at = n;
    }
    if dir == Direction::Back {
        out.reverse();
    }
    out
}

/// The lanelets' centrelines joined (only the last `keep_last` m of them if given); None
/// for an empty or degenerate line.
fn centreline(graph: &LaneGraph, ids: &[LaneletId], keep_last: Option<f64>) -> Option<Polyline> {
    let mut pts: Vec<Point2<f64>> = Vec::new();
    for id in ids {
        let l = graph.get(*id)?;
        let p = l.centre.points();
        if pts.is_empty() {
            pts.extend_from_slice(p);
        } else {
            pts.extend_from_slice(p.get(1..).unwrap_or(&[]));
        }
    }
    let line = Polyline::new(pts).ok()?;
    let total = line.length();
    let from = keep_last.map_or(0.0, |m| (total - m).max(0.0));
    let to = total;
    if from <= 0.0 {
        return Some(line);
    }
    let mut cut: Vec<Point2<f64>> = vec![line.at(from).0];
    for (p, s) in line.points().iter().zip(line.stations()) {
        if *s > from + 1e-6 && *s < to - 1e-6 {
            cut.push(*p);
        }
    }
    cut.push(line.at(to).0);
    Polyline::new(cut).ok()
}

/// Arcs along `line` (from its start, or from the given pose), the shortest pieces needed to
/// come within [`FIT_TOLERANCE`]: start, heading, pieces and the largest distance left.
fn fit(line: &Polyline, from: Option<(Point2<f64>, f64)>) -> (Point2<f64>, f64, Vec<Piece>, f64) {
    let mut best: Option<(Point2<f64>, f64, Vec<Piece>, f64)> = None;
    for piece in PIECES {
        let (start, heading, arcs) = match from {
            Some((p, h)) => (p, h, arcs_from(line, piece, p, h)),
            None => fit_arcs(line, piece),
        };
        let pieces: Vec<Piece> = arcs
            .iter()
            .map(|&(length, curvature)| {
                if curvature == 0.0 {
                    Piece::Line { length }
                } else {
                    Piece::Arc { length, curvature }
                }
            })
            .collect();
        let path = Path::new(start, heading, pieces.clone());
        let err = line
            .points()
            .iter()
            .map(|q| path.project(q.x, q.y).offset.abs())
            .fold(0.0, f64::max);
        let done = err <= FIT_TOLERANCE;
        if best.as_ref().is_none_or(|b| err < b.3) {
            best = Some((start, heading, pieces, err));
        }
        if done {
            break;
        }
    }
    best.unwrap_or((line.first(), 0.0, Vec::new(), f64::INFINITY))
}

fn median(mut v: Vec<f64>) -> Option<f64> {
    v.retain(|x| x.is_finite());
    v.sort_by(f64::total_cmp);
    v.get(v.len() / 2).copied()
}
