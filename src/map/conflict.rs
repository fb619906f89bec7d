//! Conflict areas: where lanelets of different routes overlap (a crossing) or run into the
//! same lanelet (a merge), the stretch of each lanelet that lies in the other, and which of
//! the two gives way there.
//!
//! The geometry is the map's own: a lanelet's cross-section (five points from its left to its
//! right bound, just inside them, every [`SAMPLE_STEP`] m of its centreline) is in conflict
//! with the other lanelet where one of those points lies inside the other's area (its left
//! bound, then its right bound reversed). Lanelets that follow each other, lie side by side
//! (neighbours share a bound, and touching is no overlap) or leave the same lanelet (a fork:
//! their vehicles are in sequence before it) are not in conflict.
//!
//! Who gives way is taken from the map's rules where it has them ([`Controls`]: posted signs,
//! Lanelet2 `right_of_way` elements, CommonRoad intersections' `isLeftOf`, traffic lights,
//! all-way stops, OpenDRIVE signals), looked up on each lanelet or the approach it comes from; else from the
//! rules of the road for uncontrolled junctions: a left turn gives way to oncoming traffic,
//! otherwise traffic from the right goes first, and lanes that merge at a shallow angle take
//! turns. [`Basis`] says which rule decided, so that a decision can be explained.

use super::commonroad::Scenario as CommonRoadScenario;
use super::lanelet2::{Lanelet2Map, RegulatoryElement};
use super::opendrive::{OpenDriveMap, SignalRole};
use super::{LaneGraph, Lanelet, LaneletId};
use crate::road::geometry::{heading_vector, wrap_angle, Point2, Vector2};
use std::collections::{HashMap, HashSet};
use std::f64::consts::PI;

/// Centreline spacing of the cross-sections a conflict is looked for at, m (longer lanelets
/// are sampled more coarsely so that a lanelet costs at most [`MAX_SAMPLES`] sections).
pub const SAMPLE_STEP: f64 = 0.5;
/// Most cross-sections per lanelet: bounds the work on a hostile map.
pub const MAX_SAMPLES: usize = 4000;
/// Most points of each bound in a lanelet's area (longer bounds are resampled to this many at
/// equal spacing): bounds the work of one membership test.
pub const MAX_AREA_POINTS: usize = 256;
/// Most lanelets whose boxes may meet one lanelet's: a denser map is refused
/// ([`ConflictError::TooDense`]) rather than compared pair by pair.
pub const MAX_NEARBY: usize = 512;
/// Fraction of the half width the outer sample points lie at: just inside the bounds, so that
/// lanelets that only touch (a shared bound) are not in conflict.
const INSIDE: f64 = 0.95;
/// Heading difference below which two merging lanes run side by side (they take turns), rad.
const SHALLOW_MERGE: f64 = 30.0 * PI / 180.0;
/// Heading difference beyond which two approaches are oncoming, rad.
const ONCOMING: f64 = 135.0 * PI / 180.0;
/// Heading change over a lanelet beyond which it turns left (or right), rad.
const TURN: f64 = 30.0 * PI / 180.0;
/// How many predecessors the approach of a junction lanelet is looked for over.
const APPROACH_STEPS: usize = 4;

/// What the map posts for traffic entering a junction from a lanelet.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Control {
    /// A priority road (or Lanelet2's `right_of_way` role): others give way to it.
    Priority,
    /// Give way (a yield sign, Lanelet2's `yield` role).
    Yield,
    /// Stop, then give way.
    Stop,
    /// Every approach stops and goes in order of arrival.
    AllWayStop,
    /// Traffic lights: the phase decides.
    Signal,
}

impl Control {
    /// Rank in a conflict between posted controls: a higher rank goes first.
    fn rank(control: Option<Control>) -> u8 {
        match control {
            Some(Control::Priority) => 2,
            None | Some(Control::AllWayStop) | Some(Control::Signal) => 1,
            Some(Control::Yield) | Some(Control::Stop) => 0,
        }
    }
}

/// The rules of a map, per lanelet: what is posted on it and whom it must give way to.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Controls {
    pub posted: HashMap<LaneletId, Control>,
    /// `(a, b)`: traffic from `a` gives way to traffic from `b` (Lanelet2's right of way,
    /// CommonRoad's `isLeftOf`). A pair stated both ways is left to the lights (or to the
    /// signs and the rules of the road).
    pub gives_way: HashSet<(LaneletId, LaneletId)>,
    /// `(a, b)`: traffic on the junction lanelet `a` gives way to traffic on the junction
    /// lanelet `b` (OpenDRIVE's junction `priority`). Unlike [`Controls::gives_way`] these
    /// name the lanelets inside the junction, not their approaches, so they do not stand in
    /// for the approaches' signs: a pair they do not name is decided by those.
    pub inside_junction: HashSet<(LaneletId, LaneletId)>,
}

impl Controls {
    /// The rules a Lanelet2 map's regulatory elements state: `right_of_way` (its yielding and
    /// right-of-way lanelets), traffic signs (`de205`/`yield` give way, `de206`/`stop_sign`/
    /// `stop` stop, `de306` priority road), traffic lights and all-way stops, on the lanelets
    /// that refer to them.
    pub fn from_lanelet2(map: &Lanelet2Map) -> Self {
        let mut c = Self::default();
        for element in &map.regulatory {
            match element {
                RegulatoryElement::RightOfWay {
                    right_of_way,
                    yield_to_others,
                    ..
                } => {
                    for &y in yield_to_others {
                        c.post(y, Control::Yield);
                        for &r in right_of_way {
                            c.gives_way.insert((y, r));
                        }
                    }
                    for &r in right_of_way {
                        c.post(r, Control::Priority);
                    }
                }
                RegulatoryElement::TrafficSign { sign, lanelets, .. } => {
                    if let Some(control) = sign.as_deref().and_then(sign_control) {
                        for &l in lanelets {
                            c.post(l, control);
                        }
                    }
                }
                RegulatoryElement::TrafficLight { lanelets, .. } => {
                    for &l in lanelets {
                        c.post(l, Control::Signal);
                    }
                }
                RegulatoryElement::AllWayStop {
                    yield_to_others, ..
                } => {
                    for &l in yield_to_others {
                        c.post(l, Control::AllWayStop);
                    }
                }
                _ => {}
            }
        }
        c
    }

    /// The rules of a CommonRoad scenario: the signs each lanelet references (German,
    /// US and the other national ids of give way, stop and priority road), the traffic
    /// lights it references, and its intersections' `isLeftOf` (the incoming on the left
    /// gives way to the one it names).
    pub fn from_commonroad(scenario: &CommonRoadScenario) -> Self {
        let mut c = Self::default();
        let signs: HashMap<i64, &super::commonroad::TrafficSign> =
            scenario.traffic_signs.iter().map(|s| (s.id, s)).collect();
        for (&lanelet, refs) in &scenario.lanelet_signs {
            for id in refs {
                let Some(sign) = signs.get(id) else { continue };
                for element in &sign.elements {
                    if let Some(control) = sign_control(&element.id) {
                        c.post(lanelet, control);
                    }
                }
            }
        }
        for (&lanelet, refs) in &scenario.lanelet_lights {
            if !refs.is_empty() {
                c.post(lanelet, Control::Signal);
            }
        }
        for intersection in &scenario.intersections {
            let by_id: HashMap<i64, &super::commonroad::Incoming> =
                intersection.incomings.iter().map(|i| (i.id, i)).collect();
            for incoming in &intersection.incomings {
                let Some(right) = incoming.is_left_of.and_then(|id| by_id.get(&id)) else {
                    continue;
                };
                for &a in &incoming.lanelets {
                    for &b in &right.lanelets {
                        c.gives_way.insert((a, b));
                    }
                }
            }
        }
        c
    }

    /// The rules an OpenDRIVE map's signals state on the lanelets they apply to: traffic
    /// lights, stop signs (206, R1-1), give-way signs (205, R1-2) and priority-road signs
    /// (306); and its junctions' `<priority>` elements: every lanelet of the connecting road
    /// `low` gives way to every lanelet of the connecting road `high`, an explicit relation of
    /// the map like Lanelet2's `right_of_way` ([`Controls::inside_junction`]).
    pub fn from_opendrive(map: &OpenDriveMap) -> Self {
        let mut c = Self::default();
        let lanelets_of = |road: &str| -> Vec<LaneletId> {
            let mut ids: Vec<LaneletId> = map
                .lanes
                .iter()
                .filter(|(_, r)| r.road == road)
                .map(|(&id, _)| id)
                .collect();
            ids.sort();
            ids
        };
        for junction in &map.junctions {
            for (high, low) in &junction.priorities {
                for a in lanelets_of(low) {
                    for b in lanelets_of(high) {
                        c.inside_junction.insert((a, b));
                    }
                }
            }
        }
        for signal in &map.signals {
            let control = match signal.role {
                SignalRole::TrafficLight => Some(Control::Signal),
                SignalRole::Stop => Some(Control::Stop),
                SignalRole::GiveWay => Some(Control::Yield),
                _ => sign_control(&signal.kind).filter(|c| *c == Control::Priority),
            };
            if let Some(control) = control {
                for &l in &signal.lanelets {
                    c.post(l, control);
                }
            }
        }
        c
    }

    /// Posts `control` on `lanelet`; the stricter of two posted controls stands (a stop sign
    /// on a signalled approach still means stop when the lights are off).
    fn post(&mut self, lanelet: LaneletId, control: Control) {
        let strictness = |c: Control| match c {
            Control::Priority => 0,
            Control::Signal => 1,
            Control::Yield => 2,
            Control::AllWayStop => 3,
            Control::Stop => 4,
        };
        self.posted
            .entry(lanelet)
            .and_modify(|c| {
                if strictness(control) > strictness(*c) {
                    *c = control;
                }
            })
            .or_insert(control);
    }

    /// Every lanelet the rules name.
    fn ruled(&self) -> HashSet<LaneletId> {
        self.posted
            .keys()
            .copied()
            .chain(self.gives_way.iter().flat_map(|&(a, b)| [a, b]))
            .collect()
    }
}

/// The control a sign id stands for: Vienna-convention ids as CommonRoad and Lanelet2 write
/// them (`205`, `de205`), US MUTCD ids (`R1-1` stop, `R1-2` yield) and Lanelet2's names.
fn sign_control(id: &str) -> Option<Control> {
    let id = id.trim().to_ascii_lowercase();
    let national = id.trim_start_matches(|c: char| c.is_ascii_alphabetic());
    match (id.as_str(), national) {
        ("yield" | "give_way" | "r1-2", _) | (_, "205") => Some(Control::Yield),
        ("stop" | "stop_sign" | "r1-1", _) | (_, "206") => Some(Control::Stop),
        ("priority_road", _) | (_, "306") => Some(Control::Priority),
        _ => None,
    }
}

/// How two lanelets meet.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ConflictKind {
    /// Their areas overlap and they lead to different lanelets.
    Crossing,
    /// They lead into the same lanelet.
    Merge,
}

/// Who goes first in a conflict area, of its `lanelets[0]` and `lanelets[1]`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Precedence {
    /// `lanelets[0]` goes first; `lanelets[1]` gives way.
    First,
    /// `lanelets[1]` goes first; `lanelets[0]` gives way.
    Second,
    /// Traffic lights decide.
    Signal,
    /// All-way stop: first to arrive, first to go.
    ArrivalOrder,
    /// A shallow merge of equal lanes: they take turns (zip).
    Alternate,
}

/// Which rule decided a [`Precedence`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Basis {
    /// An explicit relation of the map (Lanelet2 `right_of_way`, CommonRoad `isLeftOf`).
    MapRelation,
    /// Posted signs of different rank (priority road, give way, stop).
    Posted,
    /// Traffic lights on an approach.
    Signal,
    /// An all-way stop.
    AllWayStop,
    /// Uncontrolled: a left turn gives way to oncoming traffic.
    LeftTurnYields,
    /// Uncontrolled: traffic from the right goes first.
    RightHandRule,
    /// Uncontrolled shallow merge: the lanes take turns.
    Zipper,
}

/// Where two lanelets of different routes meet.
#[derive(Debug, Clone, PartialEq)]
pub struct ConflictArea {
    pub lanelets: [LaneletId; 2],
    /// The stretch of each lanelet's centreline (from, to; m) whose cross-section lies in the
    /// other lanelet: a vehicle is in the area while its body overlaps that stretch.
    pub spans: [(f64, f64); 2],
    pub kind: ConflictKind,
    pub precedence: Precedence,
    pub basis: Basis,
    /// The approach lanelet whose rules were used for each side (the lanelet itself, or the
    /// predecessor it is entered from).
    pub approaches: [LaneletId; 2],
}

impl ConflictArea {
    /// Whether traffic on `lanelet` (one of the two) must give way here; None when the
    /// lights or the order of arrival decide, or for a lanelet not in the area.
    pub fn gives_way(&self, lanelet: LaneletId) -> Option<bool> {
        let side = self.lanelets.iter().position(|&l| l == lanelet)?;
        match self.precedence {
            Precedence::First => Some(side == 1),
            Precedence::Second => Some(side == 0),
            Precedence::Alternate => Some(false),
            Precedence::Signal | Precedence::ArrivalOrder => None,
        }
    }
}

/// Why a lane graph's conflict areas were not computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ConflictError {
    #[error("lanelet {0}'s box meets more than {MAX_NEARBY} other lanelets' boxes")]
    TooDense(LaneletId),
}

/// Every conflict area of `graph` under `controls`, each pair once (`lanelets[0] <
/// lanelets[1]`), ordered by that pair.
pub fn conflict_areas(
    graph: &LaneGraph,
    controls: &Controls,
) -> Result<Vec<ConflictArea>, ConflictError> {
    let mut out = Vec::new();
    let ruled = controls.ruled();
    // Each lanelet's approach, looked up once.
    let mut approach_of: HashMap<LaneletId, &Lanelet> = HashMap::new();
    for a in graph.lanelets() {
        let (lo, hi) = bounds(a);
        let nearby: Vec<&Lanelet> = graph.lanelets_in_box(lo, hi).take(MAX_NEARBY + 2).collect();
        if nearby.len() > MAX_NEARBY + 1 {
            return Err(ConflictError::TooDense(a.id));
        }
        for b in nearby {
            if b.id <= a.id || !may_conflict(a, b) {
                continue;
            }
            let (Some(span_a), Some(span_b)) = (span_in(a, b), span_in(b, a)) else {
                continue;
            };
            let kind = if a.successors.iter().any(|s| b.successors.contains(s)) {
                ConflictKind::Merge
            } else {
                ConflictKind::Crossing
            };
            let approaches = [a, b].map(|l| {
                *approach_of
                    .entry(l.id)
                    .or_insert_with(|| approach(graph, &ruled, l))
            });
            let (precedence, basis) = decide(controls, [a, b], approaches, kind);
            out.push(ConflictArea {
                lanelets: [a.id, b.id],
                spans: [span_a, span_b],
                kind,
                precedence,
                basis,
                approaches: approaches.map(|l| l.id),
            });
        }
    }
    out.sort_by_key(|c| c.lanelets);
    Ok(out)
}

fn bounds(l: &Lanelet) -> ([f64; 2], [f64; 2]) {
    let (a, b) = l.left.bounds();
    let (c, d) = l.right.bounds();
    (
        [a[0].min(c[0]), a[1].min(c[1])],
        [b[0].max(d[0]), b[1].max(d[1])],
    )
}

/// Lanelets that follow each other, lie side by side or fork from one lanelet do not conflict.
fn may_conflict(a: &Lanelet, b: &Lanelet) -> bool {
    let follows = a.successors.contains(&b.id) || b.successors.contains(&a.id);
    let beside = [a.left_neighbour, a.right_neighbour]
        .iter()
        .chain([b.left_neighbour, b.right_neighbour].iter())
        .flatten()
        .any(|n| n.id == a.id || n.id == b.id);
    let fork = a.predecessors.iter().any(|p| b.predecessors.contains(p));
    !(follows || beside || fork)
}

/// The stretch of `a`'s centreline whose cross-section has a point inside `b`'s area.
fn span_in(a: &Lanelet, b: &Lanelet) -> Option<(f64, f64)> {
    let bound = |p: &super::Polyline| {
        if p.points().len() > MAX_AREA_POINTS {
            p.resample(MAX_AREA_POINTS)
        } else {
            p.points().to_vec()
        }
    };
    let mut area = bound(&b.left);
    area.extend(bound(&b.right).into_iter().rev());
    let len = a.length();
    let n = ((len / SAMPLE_STEP).ceil() as usize).clamp(1, MAX_SAMPLES);
    let mut span: Option<(f64, f64)> = None;
    for k in 0..=n {
        let s = len * k as f64 / n as f64;
        let f = s / len;
        let (l, _) = a.left.at(f * a.left.length());
        let (r, _) = a.right.at(f * a.right.length());
        let mid = Point2::from((l.coords + r.coords) / 2.0);
        let half = (l - r) / 2.0 * INSIDE;
        let section = [
            mid + half,
            mid + half / 2.0,
            mid,
            mid - half / 2.0,
            mid - half,
        ];
        if section.iter().any(|p| inside(&area, p)) {
            span = Some(span.map_or((s, s), |(lo, _)| (lo, s)));
        }
    }
    span
}

/// Even-odd point-in-polygon test (the polygon closed from its last point to its first).
fn inside(poly: &[Point2<f64>], p: &Point2<f64>) -> bool {
    let mut odd = false;
    let mut j = poly.len() - 1;
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[j]);
        if (a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x {
            odd = !odd;
        }
        j = i;
    }
    odd
}

/// The lanelet whose rules apply to traffic on `l`: `l` itself if the map has rules for it,
/// else the first of its predecessors (up to [`APPROACH_STEPS`] back) that has; else `l`.
fn approach<'g>(graph: &'g LaneGraph, ruled: &HashSet<LaneletId>, l: &'g Lanelet) -> &'g Lanelet {
    let mut at = l;
    for _ in 0..=APPROACH_STEPS {
        if ruled.contains(&at.id) {
            return at;
        }
        match at.predecessors.first().and_then(|&p| graph.get(p)) {
            Some(p) => at = p,
            None => break,
        }
    }
    l
}

/// Direction of travel at the start of a lanelet, and its heading change to the end.
fn start_direction(l: &Lanelet) -> Vector2<f64> {
    heading_vector(l.centre.heading_at(0.0))
}

fn turn_of(l: &Lanelet) -> f64 {
    wrap_angle(l.centre.heading_at(l.length()) - l.centre.heading_at(0.0))
}

/// Who goes first between `a` and `b` by a map's give-way relation `(yields, to)`: None
/// when it states neither way or both.
fn stated(
    relation: &HashSet<(LaneletId, LaneletId)>,
    a: LaneletId,
    b: LaneletId,
) -> Option<Precedence> {
    match (relation.contains(&(a, b)), relation.contains(&(b, a))) {
        (true, false) => Some(Precedence::Second),
        (false, true) => Some(Precedence::First),
        _ => None,
    }
}

fn decide(
    controls: &Controls,
    lanelets: [&Lanelet; 2],
    approaches: [&Lanelet; 2],
    kind: ConflictKind,
) -> (Precedence, Basis) {
    let [la, lb] = lanelets.map(|l| l.id);
    if let Some(p) = stated(&controls.inside_junction, la, lb) {
        return (p, Basis::MapRelation);
    }
    let [pa, pb] = approaches.map(|l| l.id);
    let posted = [pa, pb].map(|id| controls.posted.get(&id).copied());
    // Relations both ways (Autoware's maps state one per signal phase) leave it to the
    // lights, or else to the signs and rules below.
    if let Some(p) = stated(&controls.gives_way, pa, pb) {
        return (p, Basis::MapRelation);
    }
    if posted.contains(&Some(Control::Signal)) {
        return (Precedence::Signal, Basis::Signal);
    }
    let (ra, rb) = (Control::rank(posted[0]), Control::rank(posted[1]));
    if ra != rb {
        let p = if ra > rb {
            Precedence::First
        } else {
            Precedence::Second
        };
        return (p, Basis::Posted);
    }
    if posted.iter().all(|c| *c == Some(Control::AllWayStop)) {
        return (Precedence::ArrivalOrder, Basis::AllWayStop);
    }
    // Uncontrolled, or the same rank on both sides: the rules of the road. Directions are the
    // approaches' as they enter (the lanelet in the junction's own where it has no approach).
    let dir = |l: &Lanelet| start_direction(l);
    let (da, db) = (dir(approaches[0]), dir(approaches[1]));
    let between = da.dot(&db).clamp(-1.0, 1.0).acos();
    if kind == ConflictKind::Merge && between < SHALLOW_MERGE {
        return (Precedence::Alternate, Basis::Zipper);
    }
    if between > ONCOMING {
        let left = |l: &Lanelet| turn_of(l) > TURN;
        match (left(lanelets[0]), left(lanelets[1])) {
            (true, false) => return (Precedence::Second, Basis::LeftTurnYields),
            (false, true) => return (Precedence::First, Basis::LeftTurnYields),
            _ => {}
        }
    }
    // b comes from a's right when it moves to a's left: cross(da, db) > 0.
    let cross = da.x * db.y - da.y * db.x;
    let p = if cross > 0.0 {
        Precedence::Second
    } else {
        Precedence::First
    };
    (p, Basis::RightHandRule)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sign_ids_of_several_conventions() {
        assert_eq!(sign_control("205"), Some(Control::Yield));
        assert_eq!(sign_control("de205"), Some(Control::Yield));
        assert_eq!(sign_control("DE206"), Some(Control::Stop));
        assert_eq!(sign_control("R1-1"), Some(Control::Stop));
        assert_eq!(sign_control("r1-2"), Some(Control::Yield));
        assert_eq!(sign_control("stop_sign"), Some(Control::Stop));
        assert_eq!(sign_control("306"), Some(Control::Priority));
        assert_eq!(sign_control("274"), None);
        assert_eq!(sign_control("de274"), None);
    }

    #[test]
    fn even_odd_membership() {
        let square = [
            Point2::new(0.0, 0.0),
            Point2::new(2.0, 0.0),
            Point2::new(2.0, 2.0),
            Point2::new(0.0, 2.0),
        ];
        assert!(inside(&square, &Point2::new(1.0, 1.0)));
        assert!(!inside(&square, &Point2::new(3.0, 1.0)));
        assert!(!inside(&square, &Point2::new(1.0, -0.1)));
    }
}
