//! The OpenDRIVE reader (ASAM OpenDRIVE 1.4 to 1.8, `.xodr`): roads are analytic reference
//! lines with lanes as width polynomials beside them; the lane graph wants sampled bounds, so
//! each drivable lane of each lane section becomes one lanelet whose bounds are sampled about
//! every metre along the reference line (and at every geometry, width and lane-offset record
//! boundary, where the shape changes).
//!
//! Parsed by hand over `roxmltree` with the checked helpers of [`crate::map::read`] rather than
//! through an OpenDRIVE crate: the `opendrive` crate (0.1) parses only (no geometry) over
//! `xml-rs` and loads fewer public files, and the `xodr` crate (0.8) bakes its own lane graph
//! in `f32` points and changes from week to week. The part that matters, evaluating the
//! reference lines and lane borders, would have to be checked here either way; the subset of
//! the format a lane graph needs is small.
//!
//! What is read:
//! - `planView` geometries: `line`, `arc`, `spiral`, `poly3`, `paramPoly3` (both `pRange`s);
//!   `laneOffset`; lane `width` records (and `border` records for lanes without widths);
//! - lane sections, lane `type` (kept: [`DRIVABLE_LANE_TYPES`] unless the options say
//!   otherwise), lane `link`s, lane `speed` and road `type/speed` (mph, km/h, m/s);
//! - road `link`s (to roads and junctions, with contact points) and junction `connection`s
//!   (with `connectingRoad`, or `linkedRoad` for direct junctions) and their `laneLink`s, and
//!   junction `priority` elements (which connecting road gives way to which);
//! - `signal`s, with stop lines for traffic lights, stop and give-way signs and stop-line
//!   markings; the `header`'s `geoReference` and `offset`.
//!
//! Not read: elevation, superelevation and lane heights (the lane graph is planar), road marks,
//! objects, `signalReference`s, controllers, OpenCRG surfaces.
//!
//! Direction of travel: right-hand traffic unless a road says `rule="LHT"`. In right-hand
//! traffic the right lanes (negative ids) run along the reference line and the left lanes
//! against it; in left-hand traffic the other way round.
//!
//! Lanelet ids: road number × 100 000 + section index × 100 + 50 + lane id, so road 12's
//! first section's lane −1 is lanelet 1 200 049. The road number is the road's id when every
//! road id of the file is an integer in 0..10^9, and otherwise the road's position in the file
//! (from 0), for every road; [`OpenDriveMap::roads`] keeps the mapping either way.

mod geometry;

pub use geometry::{Pose, Segment, Shape};

use super::graph::{LaneGraph, LaneletId, LaneletSpec, Neighbour, MAX_POINTS};
use super::read::{
    child, children, element_error, integer, line_of, number, parse_xml, required_attr,
    required_child, ReadError,
};
use crate::road::geometry::Point2;
use roxmltree::Node;
use std::collections::{BTreeSet, HashMap, HashSet};

const FORMAT: &str = "OpenDRIVE";

/// Lane types a lane graph keeps by default: the lanes vehicles drive in.
pub const DRIVABLE_LANE_TYPES: [&str; 6] = [
    "driving",
    "entry",
    "exit",
    "onRamp",
    "offRamp",
    "connectingRamp",
];

/// Largest lane id magnitude and most lane sections per road the lanelet-id scheme holds.
const MAX_LANE_ID: i64 = 49;
const MAX_SECTIONS: usize = 1000;
/// Largest road number the lanelet-id scheme holds.
const MAX_ROAD_NUMBER: i64 = 1_000_000_000;

/// How a file is sampled into a lane graph.
#[derive(Debug, Clone, PartialEq)]
pub struct OpenDriveOptions {
    /// Spacing of boundary points along the reference line, m (taken within 0.05..=100; a
    /// value that is not finite means 1).
    pub step: f64,
    /// Lane types that become lanelets.
    pub lane_types: Vec<String>,
    /// Whether stop lines are placed where traffic lights and stop or give-way signals stand.
    pub stop_lines: bool,
}

impl Default for OpenDriveOptions {
    fn default() -> Self {
        Self {
            step: 1.0,
            lane_types: DRIVABLE_LANE_TYPES.iter().map(|s| s.to_string()).collect(),
            stop_lines: true,
        }
    }
}

/// The `<offset>` of the header: the map's frame relative to the projection's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Offset {
    pub x: f64,
    pub y: f64,
    pub z: f64,
    pub hdg: f64,
}

/// What the header says about the map.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Header {
    pub rev_major: Option<i64>,
    pub rev_minor: Option<i64>,
    pub name: Option<String>,
    pub vendor: Option<String>,
    /// The projection (a PROJ string), as the file gives it.
    pub geo_reference: Option<String>,
    pub offset: Option<Offset>,
}

/// The side of the road traffic keeps to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TrafficRule {
    RightHand,
    LeftHand,
}

/// A road of the file.
#[derive(Debug, Clone, PartialEq)]
pub struct Road {
    /// The id as the file spells it.
    pub id: String,
    /// The number its lanelet ids are built from.
    pub number: i64,
    pub name: String,
    /// m.
    pub length: f64,
    /// The junction it belongs to, if it is a connecting road.
    pub junction: Option<String>,
    pub rule: TrafficRule,
    /// Start station of each lane section, m.
    pub sections: Vec<f64>,
    /// The reference line.
    pub geometry: Vec<Segment>,
    /// Line of the `<road>` element in the file.
    pub line: u32,
}

/// A junction of the file.
#[derive(Debug, Clone, PartialEq)]
pub struct Junction {
    pub id: String,
    pub name: String,
    pub connections: usize,
    /// Its `<priority>` elements as (high, low): traffic on the connecting road `low` gives
    /// way to traffic on the connecting road `high` (file ids). An element without both
    /// attributes states nothing and is left out.
    pub priorities: Vec<(String, String)>,
}

/// What a signal asks of traffic, as far as a stop line is concerned.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SignalRole {
    /// A traffic light (`dynamic="yes"` with an OpenDRIVE `1000xxx` type).
    TrafficLight,
    /// A stop sign (German 206, US R1-1).
    Stop,
    /// A give-way sign (German 205, US R1-2).
    GiveWay,
    /// A stop-line marking (German 294).
    StopLine,
    Other,
}

/// A `<signal>` of a road.
#[derive(Debug, Clone, PartialEq)]
pub struct Signal {
    pub road: String,
    pub id: String,
    pub name: String,
    /// Station along the road's reference line, m.
    pub s: f64,
    /// Lateral offset from the reference line, m, positive to the left.
    pub t: f64,
    /// The `type` attribute (a country's sign code, or `-1`).
    pub kind: String,
    pub subtype: String,
    pub country: Option<String>,
    pub dynamic: bool,
    /// `+` (for traffic along the reference line), `-` (against it) or `none`.
    pub orientation: String,
    pub role: SignalRole,
    /// Where it stands in the map's plane.
    pub position: Point2<f64>,
    /// The lanelets it applies to: the kept lanes of its road's section at `s` that its
    /// orientation (and its `validity` lanes, if any) name.
    pub lanelets: Vec<LaneletId>,
}

/// Where a lanelet came from.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct LaneRef {
    pub road: String,
    pub section: usize,
    pub lane: i64,
    pub lane_type: String,
}

/// A read OpenDRIVE map: its lane graph and what else the file says.
#[derive(Debug, Clone)]
pub struct OpenDriveMap {
    pub graph: LaneGraph,
    pub header: Header,
    pub roads: Vec<Road>,
    pub junctions: Vec<Junction>,
    pub signals: Vec<Signal>,
    /// The road, section and lane of each lanelet.
    pub lanes: HashMap<LaneletId, LaneRef>,
}

/// The lanelet id of lane `lane` of section `section` of the road numbered `road_number`
/// (see the module documentation).
pub fn lanelet_id(road_number: i64, section: usize, lane: i64) -> LaneletId {
    LaneletId(road_number * 100_000 + section as i64 * 100 + 50 + lane)
}

impl OpenDriveMap {
    /// The road with file id `id`.
    pub fn road(&self, id: &str) -> Option<&Road> {
        self.roads.iter().find(|r| r.id == id)
    }

    /// The lanelet of lane `lane` of section `section` of road `road` (file id), if that
    /// lane became one.
    pub fn lanelet(&self, road: &str, section: usize, lane: i64) -> Option<LaneletId> {
        let id = lanelet_id(self.road(road)?.number, section, lane);
        self.lanes.contains_key(&id).then_some(id)
    }
}

/// A cubic record (`laneOffset`, `width`, `border`): value `a + b ds + c ds² + d ds³` from
/// station `s` on.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Cubic {
    s: f64,
    c: [f64; 4],
}

impl Cubic {
    fn read(node: Node, s_attr: &str) -> Result<Self, ReadError> {
        let attr = |name: &str| -> Result<f64, ReadError> {
            number(FORMAT, node, name, required_attr(FORMAT, node, name)?)
        };
        Ok(Self {
            s: attr(s_attr)?,
            c: [attr("a")?, attr("b")?, attr("c")?, attr("d")?],
        })
    }
}

/// The value of the record in force at `s` (the last starting at or before it; the first
/// before them all); `None` when there are no records.
fn cubic_at(records: &[Cubic], s: f64) -> Option<f64> {
    let k = records.partition_point(|r| r.s <= s + 1e-9);
    let r = records.get(k.saturating_sub(1))?;
    let ds = s - r.s;
    Some(r.c[0] + ds * (r.c[1] + ds * (r.c[2] + ds * r.c[3])))
}

/// Reads records and refuses them out of order.
fn cubics<'a, 'i: 'a>(
    parent: Node<'a, 'i>,
    name: &'a str,
    s_attr: &str,
) -> Result<Vec<Cubic>, ReadError> {
    let mut out: Vec<Cubic> = Vec::new();
    for n in children(parent, name) {
        let c = Cubic::read(n, s_attr)?;
        if out.last().is_some_and(|p| c.s < p.s) {
            return Err(element_error(
                FORMAT,
                n,
                format!("{s_attr} {} is before the previous record's", c.s),
            ));
        }
        out.push(c);
    }
    Ok(out)
}

/// A speed in m/s from a `max` and a `unit`; `None` for "no limit" or "undefined".
fn speed(node: Node) -> Result<Option<f64>, ReadError> {
    let max = required_attr(FORMAT, node, "max")?;
    if matches!(max.trim(), "no limit" | "undefined") {
        return Ok(None);
    }
    let v = number(FORMAT, node, "max", max)?;
    let factor = match node.attribute("unit").unwrap_or("m/s") {
        "m/s" => 1.0,
        "km/h" => 1.0 / 3.6,
        "mph" => 0.447_04,
        other => {
            return Err(element_error(
                FORMAT,
                node,
                format!("unknown speed unit `{other}`"),
            ))
        }
    };
    if v <= 0.0 {
        return Err(element_error(
            FORMAT,
            node,
            format!("speed {v} is not positive"),
        ));
    }
    Ok(Some(v * factor))
}

/// An end of a road or lane, in reference-line terms.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
enum End {
    Start,
    End,
}

fn contact(node: Node, value: &str) -> Result<End, ReadError> {
    match value {
        "start" => Ok(End::Start),
        "end" => Ok(End::End),
        other => Err(element_error(
            FORMAT,
            node,
            format!("contactPoint is `{other}`, not start or end"),
        )),
    }
}

#[derive(Debug, Clone, Copy)]
enum LinkTarget<'a> {
    Road(&'a str, End),
    Junction(&'a str),
}

struct Link<'a, 'i> {
    target: LinkTarget<'a>,
    node: Node<'a, 'i>,
}

fn road_link<'a, 'i>(node: Node<'a, 'i>) -> Result<Link<'a, 'i>, ReadError> {
    let id = required_attr(FORMAT, node, "elementId")?;
    let target = match required_attr(FORMAT, node, "elementType")? {
        "road" => LinkTarget::Road(
            id,
            contact(node, required_attr(FORMAT, node, "contactPoint")?)?,
        ),
        "junction" => LinkTarget::Junction(id),
        other => {
            return Err(element_error(
                FORMAT,
                node,
                format!("elementType is `{other}`, not road or junction"),
            ))
        }
    };
    Ok(Link { target, node })
}

struct Lane<'a, 'i> {
    id: i64,
    kind: &'a str,
    widths: Vec<Cubic>,
    borders: Vec<Cubic>,
    predecessor: Option<(i64, Node<'a, 'i>)>,
    successor: Option<(i64, Node<'a, 'i>)>,
    speeds: Vec<Option<f64>>,
    node: Node<'a, 'i>,
}

struct Section<'a, 'i> {
    s: f64,
    end: f64,
    /// Right lanes from the centre out (-1, -2, ...), then left lanes from the centre out.
    right: Vec<Lane<'a, 'i>>,
    left: Vec<Lane<'a, 'i>>,
}

impl<'a, 'i> Section<'a, 'i> {
    fn lane(&self, id: i64) -> Option<&Lane<'a, 'i>> {
        let side = if id < 0 { &self.right } else { &self.left };
        let k = usize::try_from(id.unsigned_abs()).ok()?.checked_sub(1)?;
        side.get(k)
    }
}

struct RoadData<'a, 'i> {
    road: Road,
    offsets: Vec<Cubic>,
    sections: Vec<Section<'a, 'i>>,
    predecessor: Option<Link<'a, 'i>>,
    successor: Option<Link<'a, 'i>>,
    speeds: Vec<(f64, Option<f64>)>,
    node: Node<'a, 'i>,
}

fn read_lane<'a, 'i>(node: Node<'a, 'i>) -> Result<Lane<'a, 'i>, ReadError> {
    let id = integer(FORMAT, node, "id", required_attr(FORMAT, node, "id")?)?;
    if id == 0 || id.abs() > MAX_LANE_ID {
        return Err(element_error(
            FORMAT,
            node,
            format!("lane id {id} is not within ±1..={MAX_LANE_ID}"),
        ));
    }
    let kind = node.attribute("type").unwrap_or("none");
    let widths = cubics(node, "width", "sOffset")?;
    let borders = cubics(node, "border", "sOffset")?;
    let mut predecessor = None;
    let mut successor = None;
    if let Some(link) = child(node, "link") {
        for (name, slot) in [
            ("predecessor", &mut predecessor),
            ("successor", &mut successor),
        ] {
            if let Some(n) = child(link, name) {
                let to = integer(FORMAT, n, "id", required_attr(FORMAT, n, "id")?)?;
                *slot = Some((to, n));
            }
        }
    }
    let speeds = children(node, "speed")
        .map(speed)
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Lane {
        id,
        kind,
        widths,
        borders,
        predecessor,
        successor,
        speeds,
        node,
    })
}

fn read_geometry(node: Node) -> Result<Segment, ReadError> {
    let attr = |n: Node, name: &str| -> Result<f64, ReadError> {
        number(FORMAT, n, name, required_attr(FORMAT, n, name)?)
    };
    let length = attr(node, "length")?;
    if length < 0.0 {
        return Err(element_error(
            FORMAT,
            node,
            format!("length {length} is negative"),
        ));
    }
    let shape_node = node
        .children()
        .find(|c| c.is_element())
        .ok_or_else(|| element_error(FORMAT, node, "has no shape (line, arc, spiral, ...)"))?;
    let shape = match shape_node.tag_name().name() {
        "line" => Shape::Line,
        "arc" => Shape::Arc {
            curvature: attr(shape_node, "curvature")?,
        },
        "spiral" => Shape::Spiral {
            curv_start: attr(shape_node, "curvStart")?,
            curv_end: attr(shape_node, "curvEnd")?,
        },
        "poly3" => Shape::Poly3 {
            a: attr(shape_node, "a")?,
            b: attr(shape_node, "b")?,
            c: attr(shape_node, "c")?,
            d: attr(shape_node, "d")?,
        },
        "paramPoly3" => {
            let c = |p: &str| -> Result<[f64; 4], ReadError> {
                Ok([
                    attr(shape_node, &format!("a{p}"))?,
                    attr(shape_node, &format!("b{p}"))?,
                    attr(shape_node, &format!("c{p}"))?,
                    attr(shape_node, &format!("d{p}"))?,
                ])
            };
            let normalized = match shape_node.attribute("pRange").unwrap_or("normalized") {
                "normalized" => true,
                "arcLength" => false,
                other => {
                    return Err(element_error(
                        FORMAT,
                        shape_node,
                        format!("pRange is `{other}`, not arcLength or normalized"),
                    ))
                }
            };
            Shape::ParamPoly3 {
                u: c("U")?,
                v: c("V")?,
                normalized,
            }
        }
        other => {
            return Err(element_error(
                FORMAT,
                shape_node,
                format!("unknown geometry `{other}`"),
            ))
        }
    };
    Ok(Segment {
        s: attr(node, "s")?,
        start: Pose {
            x: attr(node, "x")?,
            y: attr(node, "y")?,
            hdg: attr(node, "hdg")?,
        },
        length,
        shape,
    })
}

fn read_road<'a, 'i>(node: Node<'a, 'i>) -> Result<RoadData<'a, 'i>, ReadError> {
    let id = required_attr(FORMAT, node, "id")?.to_string();
    let length = number(
        FORMAT,
        node,
        "length",
        required_attr(FORMAT, node, "length")?,
    )?;
    if length <= 0.0 {
        return Err(element_error(
            FORMAT,
            node,
            format!("length {length} is not positive"),
        ));
    }
    let junction = node
        .attribute("junction")
        .map(str::trim)
        .filter(|j| *j != "-1" && !j.is_empty())
        .map(str::to_string);
    let rule = match node.attribute("rule") {
        None | Some("RHT") => TrafficRule::RightHand,
        Some("LHT") => TrafficRule::LeftHand,
        Some(other) => {
            return Err(element_error(
                FORMAT,
                node,
                format!("rule is `{other}`, not RHT or LHT"),
            ))
        }
    };
    let plan = required_child(FORMAT, node, "planView")?;
    let mut geometry: Vec<Segment> = Vec::new();
    for g in children(plan, "geometry") {
        let seg = read_geometry(g)?;
        if geometry.last().is_some_and(|p| seg.s < p.s) {
            return Err(element_error(
                FORMAT,
                g,
                format!("s {} is before the previous geometry's", seg.s),
            ));
        }
        geometry.push(seg);
    }
    if geometry.is_empty() {
        return Err(element_error(FORMAT, plan, "has no <geometry>"));
    }
    let lanes = required_child(FORMAT, node, "lanes")?;
    let offsets = cubics(lanes, "laneOffset", "s")?;
    let mut starts = Vec::new();
    for ls in children(lanes, "laneSection") {
        let s = number(FORMAT, ls, "s", required_attr(FORMAT, ls, "s")?)?;
        if starts.last().is_some_and(|&(p, _): &(f64, _)| s < p) {
            return Err(element_error(
                FORMAT,
                ls,
                format!("s {s} is before the previous lane section's"),
            ));
        }
        starts.push((s, ls));
    }
    if starts.is_empty() {
        return Err(element_error(FORMAT, lanes, "has no <laneSection>"));
    }
    if starts.len() > MAX_SECTIONS {
        return Err(element_error(
            FORMAT,
            lanes,
            format!("has more than {MAX_SECTIONS} lane sections"),
        ));
    }
    let mut sections = Vec::with_capacity(starts.len());
    for (k, &(s, ls)) in starts.iter().enumerate() {
        let end = starts.get(k + 1).map_or(length, |&(n, _)| n).max(s);
        let mut right = Vec::new();
        let mut left = Vec::new();
        for (side, sign, out) in [("right", -1, &mut right), ("left", 1, &mut left)] {
            let Some(group) = child(ls, side) else {
                continue;
            };
            let mut lanes = children(group, "lane")
                .map(read_lane)
                .collect::<Result<Vec<_>, _>>()?;
            if let Some(bad) = lanes.iter().find(|l| l.id.signum() != sign) {
                return Err(element_error(
                    FORMAT,
                    bad.node,
                    format!("lane {} is not a {side} lane", bad.id),
                ));
            }
            lanes.sort_by_key(|l| l.id.abs());
            for (k, l) in lanes.iter().enumerate() {
                if l.id.unsigned_abs() != k as u64 + 1 {
                    return Err(element_error(
                        FORMAT,
                        l.node,
                        format!(
                            "lane {}: the {side} lanes' ids are not 1, 2, ... from the centre out",
                            l.id
                        ),
                    ));
                }
            }
            *out = lanes;
        }
        sections.push(Section {
            s,
            end,
            right,
            left,
        });
    }
    let mut predecessor = None;
    let mut successor = None;
    if let Some(link) = child(node, "link") {
        if let Some(n) = child(link, "predecessor") {
            predecessor = Some(road_link(n)?);
        }
        if let Some(n) = child(link, "successor") {
            successor = Some(road_link(n)?);
        }
    }
    let mut speeds = Vec::new();
    for t in children(node, "type") {
        let s = number(FORMAT, t, "s", required_attr(FORMAT, t, "s")?)?;
        let v = match child(t, "speed") {
            Some(sp) => speed(sp)?,
            None => None,
        };
        speeds.push((s, v));
    }
    Ok(RoadData {
        road: Road {
            id,
            number: 0,
            name: node.attribute("name").unwrap_or("").to_string(),
            length,
            junction,
            rule,
            sections: starts.iter().map(|&(s, _)| s).collect(),
            geometry,
            line: line_of(node),
        },
        offsets,
        sections,
        predecessor,
        successor,
        speeds,
        node,
    })
}

/// The reference line's poses at increasing road stations.
fn reference_poses(geometry: &[Segment], stations: &[f64]) -> Vec<Pose> {
    let mut out = Vec::with_capacity(stations.len());
    let mut k = 0;
    while k < stations.len() {
        let s = stations.get(k).copied().unwrap_or(0.0);
        // The last segment starting at or before s (the first before them all).
        let g = geometry
            .partition_point(|seg| seg.s <= s + 1e-9)
            .saturating_sub(1);
        let Some(seg) = geometry.get(g) else {
            break;
        };
        let next = geometry.get(g + 1).map_or(f64::INFINITY, |n| n.s);
        let run = stations
            .get(k..)
            .unwrap_or(&[])
            .iter()
            .take_while(|&&t| t + 1e-9 < next || t <= s)
            .count()
            .max(1);
        let local: Vec<f64> = stations
            .get(k..k + run)
            .unwrap_or(&[])
            .iter()
            .map(|t| (t - seg.s).max(0.0))
            .collect();
        out.extend(seg.sample(&local));
        k += run;
    }
    out
}

/// The reference-line pose at road station `s`.
fn pose_at(geometry: &[Segment], s: f64) -> Pose {
    reference_poses(geometry, &[s]).pop().unwrap_or(Pose {
        x: 0.0,
        y: 0.0,
        hdg: 0.0,
    })
}

fn place(p: &Pose, t: f64) -> Point2<f64> {
    let (sh, ch) = p.hdg.sin_cos();
    Point2::new(p.x - t * sh, p.y + t * ch)
}

impl<'a, 'i> RoadData<'a, 'i> {
    fn forward(&self, lane: i64) -> bool {
        (lane < 0) == (self.road.rule == TrafficRule::RightHand)
    }

    /// The t of every lane border of `section` at road station `s`: the centre lane's first,
    /// then each right lane's outer border from the centre out, then each left lane's.
    fn borders(&self, section: &Section, s: f64) -> Result<(Vec<f64>, Vec<f64>), ReadError> {
        let centre = cubic_at(&self.offsets, s).unwrap_or(0.0);
        let ds = s - section.s;
        let mut sides = (Vec::new(), Vec::new());
        for (lanes, sign, out) in [
            (&section.right, -1.0, &mut sides.0),
            (&section.left, 1.0, &mut sides.1),
        ] {
            let mut t = centre;
            out.reserve(lanes.len() + 1);
            out.push(t);
            for l in lanes {
                t = if let Some(w) = cubic_at(&l.widths, ds) {
                    t + sign * w
                } else if let Some(b) = cubic_at(&l.borders, ds) {
                    centre + b
                } else {
                    return Err(element_error(FORMAT, l.node, "has no <width> or <border>"));
                };
                out.push(t);
            }
        }
        Ok(sides)
    }
}

/// Lane key: road index, section index, lane id.
type Key = (usize, usize, i64);

fn signal_role(kind: &str, dynamic: bool) -> SignalRole {
    match kind {
        "206" | "R1-1" => SignalRole::Stop,
        "205" | "R1-2" => SignalRole::GiveWay,
        "294" => SignalRole::StopLine,
        k if dynamic && k.starts_with("1000") => SignalRole::TrafficLight,
        _ => SignalRole::Other,
    }
}

/// Reads an OpenDRIVE file into a lane graph (see the module documentation for what is read
/// and how lanelets are numbered).
pub fn parse(text: &str, options: &OpenDriveOptions) -> Result<OpenDriveMap, ReadError> {
    let step = if options.step.is_finite() {
        options.step.clamp(0.05, 100.0)
    } else {
        1.0
    };
    let doc = parse_xml(FORMAT, text)?;
    let root = doc.root_element();
    if root.tag_name().name() != "OpenDRIVE" {
        return Err(element_error(FORMAT, root, "is not <OpenDRIVE>"));
    }
    let header = read_header(root)?;

    let mut roads = Vec::new();
    for n in children(root, "road") {
        roads.push(read_road(n)?);
    }
    // Road numbers: the ids themselves when they all are small non-negative integers.
    let numeric: Option<Vec<i64>> = roads
        .iter()
        .map(|r| {
            r.road
                .id
                .trim()
                .parse::<i64>()
                .ok()
                .filter(|v| (0..MAX_ROAD_NUMBER).contains(v))
        })
        .collect();
    let numbers: Vec<i64> = match numeric {
        Some(v) => v,
        None => (0..roads.len() as i64).collect(),
    };
    for (r, n) in roads.iter_mut().zip(&numbers) {
        r.road.number = *n;
    }
    let mut by_id: HashMap<&str, usize> = HashMap::with_capacity(roads.len());
    for (k, r) in roads.iter().enumerate() {
        if by_id.insert(r.road.id.as_str(), k).is_some() {
            return Err(element_error(
                FORMAT,
                r.node,
                format!("road id `{}` is used twice", r.road.id),
            ));
        }
    }
    if roads.len() as i64 > MAX_ROAD_NUMBER {
        return Err(element_error(FORMAT, root, "has too many roads"));
    }
    let kept_type = |t: &str| options.lane_types.iter().any(|k| k == t);

    // Stations of each section, checked against the point budget before any is sampled.
    let mut budget = 0usize;
    let mut road_stations: Vec<Vec<Vec<f64>>> = Vec::with_capacity(roads.len());
    for r in &roads {
        let mut per_section = Vec::with_capacity(r.sections.len());
        for sec in &r.sections {
            let kept = sec
                .right
                .iter()
                .chain(&sec.left)
                .filter(|l| kept_type(l.kind))
                .count();
            let span = sec.end - sec.s;
            let records = r.road.geometry.len()
                + r.offsets.len()
                + sec
                    .right
                    .iter()
                    .chain(&sec.left)
                    .map(|l| l.widths.len() + l.borders.len())
                    .sum::<usize>();
            let estimate = (span / step).ceil() + records as f64 + 2.0;
            budget = budget.saturating_add(2 * kept * (estimate as usize).max(2));
            if budget > MAX_POINTS || !estimate.is_finite() {
                return Err(element_error(
                    FORMAT,
                    r.node,
                    format!(
                        "the map's lanes would take more than {MAX_POINTS} boundary points at a {step} m step"
                    ),
                ));
            }
            if kept == 0 {
                per_section.push(Vec::new());
                continue;
            }
            let mut st: Vec<f64> = Vec::with_capacity(estimate as usize);
            let n = (span / step).ceil() as usize;
            for i in 0..=n {
                st.push((sec.s + i as f64 * step).min(sec.end));
            }
            let inside = |v: f64| v > sec.s && v < sec.end;
            st.extend(r.road.geometry.iter().map(|g| g.s).filter(|&v| inside(v)));
            st.extend(r.offsets.iter().map(|o| o.s).filter(|&v| inside(v)));
            for l in sec.right.iter().chain(&sec.left) {
                st.extend(
                    l.widths
                        .iter()
                        .chain(&l.borders)
                        .map(|w| sec.s + w.s)
                        .filter(|&v| inside(v)),
                );
            }
            st.push(sec.end);
            st.sort_by(f64::total_cmp);
            st.dedup_by(|a, b| (*a - *b).abs() < 1e-6);
            per_section.push(st);
        }
        road_stations.push(per_section);
    }

    // Lanelets with their bounds.
    let mut specs: Vec<LaneletSpec> = Vec::new();
    let mut index: HashMap<Key, usize> = HashMap::new();
    let mut lanes = HashMap::new();
    for (ri, r) in roads.iter().enumerate() {
        for (si, sec) in r.sections.iter().enumerate() {
            let Some(st) = road_stations.get(ri).and_then(|v| v.get(si)) else {
                continue;
            };
            if st.len() < 2 || sec.end - sec.s < 1e-6 {
                continue;
            }
            let poses = reference_poses(&r.road.geometry, st);
            let mut right_t = Vec::with_capacity(st.len());
            let mut left_t = Vec::with_capacity(st.len());
            for &s in st {
                let (a, b) = r.borders(sec, s)?;
                right_t.push(a);
                left_t.push(b);
            }
            for (lanes_side, ts, sign) in [(&sec.right, &right_t, -1i64), (&sec.left, &left_t, 1)] {
                for (k, l) in lanes_side.iter().enumerate() {
                    if !kept_type(l.kind) {
                        continue;
                    }
                    let border = |j: usize| -> Vec<Point2<f64>> {
                        poses
                            .iter()
                            .zip(ts.iter())
                            .map(|(p, t)| place(p, t.get(j).copied().unwrap_or(0.0)))
                            .collect()
                    };
                    let (inner, outer) = (border(k), border(k + 1));
                    // Higher t is to the left when travelling along the reference line.
                    let (hi, lo) = if sign < 0 {
                        (inner, outer)
                    } else {
                        (outer, inner)
                    };
                    let (left, right) = if r.forward(l.id) {
                        (hi, lo)
                    } else {
                        let mut lo = lo;
                        let mut hi = hi;
                        lo.reverse();
                        hi.reverse();
                        (lo, hi)
                    };
                    let id = lanelet_id(r.road.number, si, l.id);
                    let mut spec = LaneletSpec::new(id.0, left, right);
                    spec.speed_limit = lane_speed(r, sec, l);
                    index.insert((ri, si, l.id), specs.len());
                    specs.push(spec);
                    lanes.insert(
                        id,
                        LaneRef {
                            road: r.road.id.clone(),
                            section: si,
                            lane: l.id,
                            lane_type: l.kind.to_string(),
                        },
                    );
                }
            }
        }
    }

    // Neighbours within a section.
    let ids: Vec<Key> = index.keys().copied().collect();
    for &(ri, si, lane) in &ids {
        let Some(r) = roads.get(ri) else { continue };
        let step_id = |d: i64| {
            let n = lane + d;
            if n == 0 {
                n + d
            } else {
                n
            }
        };
        let higher = (ri, si, step_id(1));
        let lower = (ri, si, step_id(-1));
        let fwd = r.forward(lane);
        let (left, right) = if fwd {
            (higher, lower)
        } else {
            (lower, higher)
        };
        let neighbour = |key: Key| {
            index.get(&key).and_then(|&k| {
                specs.get(k).map(|s| Neighbour {
                    id: s.id,
                    same_direction: r.forward(key.2) == fwd,
                })
            })
        };
        let (ln, rn) = (neighbour(left), neighbour(right));
        if let Some(spec) = index.get(&(ri, si, lane)).and_then(|&k| specs.get_mut(k)) {
            spec.left_neighbour = ln;
            spec.right_neighbour = rn;
        }
    }

    // Lane ends that touch: within roads, across road links, through junctions.
    let mut touches: Vec<(Key, End, Key, End)> = Vec::new();
    let section_at = |r: &RoadData, end: End| match end {
        End::Start => 0,
        End::End => r.sections.len().saturating_sub(1),
    };
    let find_lane = |ri: usize, si: usize, lane: i64, at: Node| -> Result<Key, ReadError> {
        let r = roads.get(ri);
        match r
            .and_then(|r| r.sections.get(si))
            .and_then(|s| s.lane(lane))
        {
            Some(_) => Ok((ri, si, lane)),
            None => Err(element_error(
                FORMAT,
                at,
                format!(
                    "names lane {lane} of road `{}` section {si}, which has no such lane",
                    r.map_or("?", |r| r.road.id.as_str())
                ),
            )),
        }
    };
    let road_index = |id: &str, at: Node| -> Result<usize, ReadError> {
        by_id.get(id.trim()).copied().ok_or_else(|| {
            element_error(
                FORMAT,
                at,
                format!("names road `{id}`, which the map does not have"),
            )
        })
    };
    let junction_ids: HashSet<&str> = children(root, "junction")
        .filter_map(|j| j.attribute("id"))
        .collect();
    for (ri, r) in roads.iter().enumerate() {
        let last = r.sections.len().saturating_sub(1);
        for (si, sec) in r.sections.iter().enumerate() {
            for l in sec.right.iter().chain(&sec.left) {
                if let Some((to, n)) = l.successor {
                    if si < last {
                        let b = find_lane(ri, si + 1, to, n)?;
                        touches.push(((ri, si, l.id), End::End, b, End::Start));
                    } else if let Some(Link {
                        target: LinkTarget::Road(other, end),
                        node,
                    }) = &r.successor
                    {
                        let oi = road_index(other, *node)?;
                        let os = roads.get(oi).map_or(0, |o| section_at(o, *end));
                        let b = find_lane(oi, os, to, n)?;
                        touches.push(((ri, si, l.id), End::End, b, *end));
                    }
                }
                if let Some((from, n)) = l.predecessor {
                    if si > 0 {
                        let b = find_lane(ri, si - 1, from, n)?;
                        touches.push(((ri, si, l.id), End::Start, b, End::End));
                    } else if let Some(Link {
                        target: LinkTarget::Road(other, end),
                        node,
                    }) = &r.predecessor
                    {
                        let oi = road_index(other, *node)?;
                        let os = roads.get(oi).map_or(0, |o| section_at(o, *end));
                        let b = find_lane(oi, os, from, n)?;
                        touches.push(((ri, si, l.id), End::Start, b, *end));
                    }
                }
            }
        }
        for link in [&r.predecessor, &r.successor].into_iter().flatten() {
            match link.target {
                LinkTarget::Road(other, _) => {
                    road_index(other, link.node)?;
                }
                LinkTarget::Junction(j) => {
                    if !junction_ids.contains(j) {
                        return Err(element_error(
                            FORMAT,
                            link.node,
                            format!("names junction `{j}`, which the map does not have"),
                        ));
                    }
                }
            }
        }
    }
    let mut junctions = Vec::new();
    for j in children(root, "junction") {
        let jid = required_attr(FORMAT, j, "id")?;
        let mut count = 0;
        for c in children(j, "connection") {
            count += 1;
            let incoming = road_index(required_attr(FORMAT, c, "incomingRoad")?, c)?;
            let connecting = match c.attribute("connectingRoad") {
                Some(id) => road_index(id, c)?,
                None => road_index(required_attr(FORMAT, c, "linkedRoad")?, c)?,
            };
            let cp = contact(c, required_attr(FORMAT, c, "contactPoint")?)?;
            let (Some(inc), Some(con)) = (roads.get(incoming), roads.get(connecting)) else {
                continue;
            };
            let at_junction = |l: &Option<Link>| matches!(l, Some(Link { target: LinkTarget::Junction(id), .. }) if *id == jid);
            let inc_end = match (at_junction(&inc.predecessor), at_junction(&inc.successor)) {
                (true, false) => End::Start,
                (false, true) => End::End,
                _ => {
                    // Not (or twice) linked to this junction: the end nearer the connecting road's.
                    let there = pose_at(&con.road.geometry, end_station(con, cp));
                    let d = |e: End| {
                        let p = pose_at(&inc.road.geometry, end_station(inc, e));
                        (p.x - there.x).hypot(p.y - there.y)
                    };
                    if d(End::Start) <= d(End::End) {
                        End::Start
                    } else {
                        End::End
                    }
                }
            };
            for ll in children(c, "laneLink") {
                let from = integer(FORMAT, ll, "from", required_attr(FORMAT, ll, "from")?)?;
                let to = integer(FORMAT, ll, "to", required_attr(FORMAT, ll, "to")?)?;
                let a = find_lane(incoming, section_at(inc, inc_end), from, ll)?;
                let b = find_lane(connecting, section_at(con, cp), to, ll)?;
                touches.push((a, inc_end, b, cp));
            }
        }
        let mut priorities = Vec::new();
        for pr in children(j, "priority") {
            let (Some(high), Some(low)) = (pr.attribute("high"), pr.attribute("low")) else {
                continue;
            };
            for id in [high, low] {
                road_index(id, pr)?;
            }
            priorities.push((high.trim().to_string(), low.trim().to_string()));
        }
        junctions.push(Junction {
            id: jid.to_string(),
            name: j.attribute("name").unwrap_or("").to_string(),
            connections: count,
            priorities,
        });
    }
    let mut seen = BTreeSet::new();
    for (a, ea, b, eb) in touches {
        let (Some(&ka), Some(&kb)) = (index.get(&a), index.get(&b)) else {
            continue;
        };
        let exit = |k: &Key, e: End| {
            let fwd = roads.get(k.0).is_some_and(|r| r.forward(k.2));
            fwd == (e == End::End)
        };
        let (from, to) = match (exit(&a, ea), exit(&b, eb)) {
            (true, false) => (ka, kb),
            (false, true) => (kb, ka),
            // Both lanes leave (or both enter) there: opposite directions, no connection.
            _ => continue,
        };
        if !seen.insert((from, to)) {
            continue;
        }
        let (Some(fid), Some(tid)) = (specs.get(from).map(|s| s.id), specs.get(to).map(|s| s.id))
        else {
            continue;
        };
        if let Some(s) = specs.get_mut(from) {
            s.successors.push(tid);
        }
        if let Some(s) = specs.get_mut(to) {
            s.predecessors.push(fid);
        }
    }

    // Signals, and stop lines where they ask traffic to stop.
    let mut signals = Vec::new();
    for (ri, r) in roads.iter().enumerate() {
        let Some(group) = child(r.node, "signals") else {
            continue;
        };
        for n in children(group, "signal") {
            let mut sig = read_signal(r, n)?;
            let line = options.stop_lines && sig.role != SignalRole::Other;
            sig.lanelets = apply_signal(r, ri, &sig, n, &index, &mut specs, line)?;
            signals.push(sig);
        }
    }

    let graph = LaneGraph::new(specs).map_err(|source| ReadError::Graph {
        format: FORMAT,
        source,
    })?;
    Ok(OpenDriveMap {
        graph,
        header,
        roads: roads.into_iter().map(|r| r.road).collect(),
        junctions,
        signals,
        lanes,
    })
}

fn end_station(r: &RoadData, e: End) -> f64 {
    match e {
        End::Start => 0.0,
        End::End => r.road.length,
    }
}

/// The lowest limit that applies in the section: the lane's own records, else the road's
/// `type` records in force over it.
fn lane_speed(r: &RoadData, sec: &Section, l: &Lane) -> Option<f64> {
    let min = |it: &mut dyn Iterator<Item = f64>| it.reduce(f64::min);
    if !l.speeds.is_empty() {
        return min(&mut l.speeds.iter().flatten().copied());
    }
    let k = r.speeds.partition_point(|(s, _)| *s <= sec.s + 1e-9);
    let first = k.saturating_sub(1);
    min(&mut r
        .speeds
        .iter()
        .enumerate()
        .filter(|(j, (s, _))| *j >= first && (*j == first || *s < sec.end))
        .filter_map(|(_, (_, v))| *v))
}

fn read_header(root: Node) -> Result<Header, ReadError> {
    let Some(h) = child(root, "header") else {
        return Ok(Header::default());
    };
    let int = |name: &str| -> Result<Option<i64>, ReadError> {
        h.attribute(name)
            .map(|v| integer(FORMAT, h, name, v))
            .transpose()
    };
    let offset = match child(h, "offset") {
        Some(o) => {
            let a = |name: &str| -> Result<f64, ReadError> {
                o.attribute(name)
                    .map_or(Ok(0.0), |v| number(FORMAT, o, name, v))
            };
            Some(Offset {
                x: a("x")?,
                y: a("y")?,
                z: a("z")?,
                hdg: a("hdg")?,
            })
        }
        None => None,
    };
    Ok(Header {
        rev_major: int("revMajor")?,
        rev_minor: int("revMinor")?,
        name: h.attribute("name").map(str::to_string),
        vendor: h.attribute("vendor").map(str::to_string),
        geo_reference: child(h, "geoReference")
            .map(|g| {
                g.children()
                    .filter_map(|c| c.text())
                    .collect::<String>()
                    .trim()
                    .to_string()
            })
            .filter(|g| !g.is_empty()),
        offset,
    })
}

fn read_signal(r: &RoadData, n: Node) -> Result<Signal, ReadError> {
    let attr = |name: &str| -> Result<f64, ReadError> {
        number(FORMAT, n, name, required_attr(FORMAT, n, name)?)
    };
    let s = attr("s")?;
    let t = attr("t")?;
    let kind = n.attribute("type").unwrap_or("-1").to_string();
    let dynamic = n.attribute("dynamic") == Some("yes");
    let pose = pose_at(&r.road.geometry, s.clamp(0.0, r.road.length));
    Ok(Signal {
        road: r.road.id.clone(),
        id: required_attr(FORMAT, n, "id")?.to_string(),
        name: n.attribute("name").unwrap_or("").to_string(),
        s,
        t,
        role: signal_role(&kind, dynamic),
        kind,
        subtype: n.attribute("subtype").unwrap_or("-1").to_string(),
        country: n.attribute("country").map(str::to_string),
        dynamic,
        orientation: n.attribute("orientation").unwrap_or("none").to_string(),
        position: place(&pose, t),
        lanelets: Vec::new(),
    })
}

/// The kept lanes the signal applies to (its orientation, and its `validity` lanes if it has
/// any) at its station; with `place_line`, a stop line across each of them there.
fn apply_signal(
    r: &RoadData,
    ri: usize,
    sig: &Signal,
    n: Node,
    index: &HashMap<Key, usize>,
    specs: &mut [LaneletSpec],
    place_line: bool,
) -> Result<Vec<LaneletId>, ReadError> {
    let mut applied = Vec::new();
    let s = sig.s.clamp(0.0, r.road.length);
    let si = r
        .sections
        .partition_point(|sec| sec.s <= s + 1e-9)
        .saturating_sub(1);
    let Some(sec) = r.sections.get(si) else {
        return Ok(applied);
    };
    let mut valid = Vec::new();
    for v in children(n, "validity") {
        let a = |name: &str| -> Result<i64, ReadError> {
            integer(FORMAT, v, name, required_attr(FORMAT, v, name)?)
        };
        let (x, y) = (a("fromLane")?, a("toLane")?);
        valid.push((x.min(y), x.max(y)));
    }
    let pose = pose_at(&r.road.geometry, s);
    let (right_t, left_t) = r.borders(sec, s)?;
    for (lanes, ts, sign) in [(&sec.right, &right_t, -1i64), (&sec.left, &left_t, 1)] {
        for (k, l) in lanes.iter().enumerate() {
            let fwd = r.forward(l.id);
            let applies = match sig.orientation.as_str() {
                "+" => fwd,
                "-" => !fwd,
                _ => true,
            } && (valid.is_empty()
                || valid.iter().any(|&(a, b)| (a..=b).contains(&l.id)));
            let Some(spec) = index.get(&(ri, si, l.id)).and_then(|&j| specs.get_mut(j)) else {
                continue;
            };
            if !applies {
                continue;
            }
            applied.push(spec.id);
            if !place_line || spec.stop_line.is_some() {
                continue;
            }
            let inner = place(&pose, ts.get(k).copied().unwrap_or(0.0));
            let outer = place(&pose, ts.get(k + 1).copied().unwrap_or(0.0));
            let (hi, lo) = if sign < 0 {
                (inner, outer)
            } else {
                (outer, inner)
            };
            spec.stop_line = Some(if fwd { [hi, lo] } else { [lo, hi] });
        }
    }
    Ok(applied)
}
