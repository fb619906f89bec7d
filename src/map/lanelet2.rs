//! The reader of Lanelet2 maps: OSM XML as Lanelet2 and Autoware write it.
//!
//! A Lanelet2 map is OSM data. Nodes are points; ways are linestrings (lane markings, curbs,
//! stop lines, signs); relations tagged `type=lanelet` are lanelets, each between a `left`
//! and a `right` way; relations tagged `type=regulatory_element` are traffic rules (right of
//! way, traffic lights, signs, speed limits) that lanelets refer to through members with the
//! role `regulatory_element`.
//!
//! What the reader derives, since Lanelet2 stores no topology:
//!
//! * **Direction.** Lanelet2 lets a lanelet use a way in either direction and orients the
//!   bounds when it loads a map: the left way is turned around when the right bound's middle
//!   point does not lie to its right, the right way when the left bound's middle point does
//!   not lie to its left. The reader does the same, so the lanelet runs the way its bounds
//!   put left on the left.
//! * **Successors.** Lanelet `b` follows lanelet `a` when `a`'s left and right bounds end
//!   where `b`'s left and right bounds start: at the same nodes, or at points within
//!   [`JOIN_TOLERANCE`] of each other. Predecessors are the converse.
//! * **Neighbours.** Two lanelets are neighbours when they share a bound way: `a`'s left way
//!   is `b`'s right way run the same way (a neighbour in the same direction), or `a`'s left
//!   way is `b`'s left way run the other way (oncoming traffic). A same-direction neighbour is
//!   preferred when a way has both.
//! * **Two-way lanelets** (`one_way=no`) are one lanelet in the file and two in the graph: the
//!   file's id runs in the bounds' direction, and a twin, with both bounds reversed, runs the
//!   other way. The twin's id is the file id negated when every lanelet id in the file is
//!   positive (as in every map Lanelet2 or Autoware saves), else one past the largest lanelet
//!   id and counting up in file order; [`Lanelet2Map::reversed`] maps each twin to its lanelet.
//! * **Speed limits** come from the lanelet's `speed_limit` tag, overridden by a speed-limit
//!   regulatory element that applies to it; a value without unit is in km/h (Lanelet2's
//!   default), `mph`, `m/s` and `mps` are understood too.
//! * **Stop lines** come from the `ref_line` of a traffic light the lanelet refers to, of a
//!   right-of-way element that lists it as `yield`, of an all-way stop listing it, or of a
//!   stop or give-way sign it refers to; of several ref lines the one nearest the lanelet's
//!   end is taken, and of several elements the first in the file that has a ref line. A stop line is given only
//!   to the lanelet in its bounds' direction (not to a two-way lanelet's twin).
//!
//! Only lanelets vehicles drive on become lanes of the graph: the subtypes in
//! [`Lanelet2Options::drivable_subtypes`] (by default `road`, `highway`, `play_street`,
//! `bus_lane`; a lanelet without subtype is a road). Crosswalks, walkways, bicycle lanes,
//! rails, road shoulders and areas (`type=multipolygon`) are left out.
//!
//! Coordinates: nodes with `local_x`/`local_y` tags (Autoware's metric frame) are used as
//! they are. Otherwise latitude and longitude are projected to a local east-north-up frame
//! at [`Lanelet2Options::origin`], or at the first node when no origin is given (see
//! [`LocalEnu`]). A file is read in one frame: when its first node has `local_x`, every
//! node must. Elevations are ignored; the map is planar.

use super::graph::{LaneGraph, LaneletId, LaneletSpec, Neighbour, MAX_LANELETS, MAX_POINTS};
use super::polyline::Polyline;
use super::read::{children, element_error, integer, number, parse_xml, required_attr, ReadError};
use crate::road::geometry::{length, Point2};
use roxmltree::Node;
use std::collections::{BTreeMap, HashMap, HashSet};

/// The format's name in errors.
pub const FORMAT: &str = "Lanelet2";
/// Most nodes a map may have (a country's Lanelet2 map has some 10^6); a file with more is
/// refused before any of them is stored.
pub const MAX_NODES: usize = 10_000_000;
/// How close the ends of two lanelets' bounds must be for one to follow the other, m.
pub const JOIN_TOLERANCE: f64 = 0.01;

/// How to read a map.
#[derive(Debug, Clone, PartialEq)]
pub struct Lanelet2Options {
    /// Origin (latitude, longitude in degrees) of the local frame latitude and longitude are
    /// projected into; the first node's position when `None`. Unused for maps with
    /// `local_x`/`local_y`.
    pub origin: Option<(f64, f64)>,
    /// Lanelet subtypes that become lanes of the graph.
    pub drivable_subtypes: Vec<String>,
}

impl Default for Lanelet2Options {
    fn default() -> Self {
        Self {
            origin: None,
            drivable_subtypes: ["road", "highway", "play_street", "bus_lane"]
                .into_iter()
                .map(String::from)
                .collect(),
        }
    }
}

/// A stop or reference line, as its first and last point.
pub type RefLine = [Point2<f64>; 2];

/// A traffic rule of the map, as Lanelet2 models it. `lanelets` are the ids of the lanelet
/// relations (of any subtype) that refer to the element, in file order; they are file ids and
/// need not be lanes of the graph (a crosswalk may refer to a traffic light).
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum RegulatoryElement {
    /// Lanelets in `yield_to_others` must give way to those in `right_of_way`, stopping at a
    /// `ref_lines` line when there is one.
    RightOfWay {
        id: i64,
        right_of_way: Vec<LaneletId>,
        yield_to_others: Vec<LaneletId>,
        ref_lines: Vec<RefLine>,
        lanelets: Vec<LaneletId>,
    },
    /// A rule posted by signs: `sign` is the subtype of the first sign it refers to (e.g.
    /// `de205` give way, `de206` stop, `stop_sign`), or its `sign_type` tag.
    TrafficSign {
        id: i64,
        sign: Option<String>,
        ref_lines: Vec<RefLine>,
        lanelets: Vec<LaneletId>,
    },
    /// Traffic lights (the ways in `refers`), with the stop line(s) in `ref_lines`.
    TrafficLight {
        id: i64,
        refers: Vec<i64>,
        ref_lines: Vec<RefLine>,
        lanelets: Vec<LaneletId>,
    },
    /// A speed limit, m/s, when its sign or tag could be read.
    SpeedLimit {
        id: i64,
        limit: Option<f64>,
        sign: Option<String>,
        lanelets: Vec<LaneletId>,
    },
    /// Every lanelet in `yield_to_others` stops (at its ref line, if given) and goes in order
    /// of arrival.
    AllWayStop {
        id: i64,
        yield_to_others: Vec<LaneletId>,
        ref_lines: Vec<RefLine>,
        lanelets: Vec<LaneletId>,
    },
    /// Any other subtype (road markings, detection areas and the like), kept by name.
    Other {
        id: i64,
        subtype: String,
        lanelets: Vec<LaneletId>,
    },
}

impl RegulatoryElement {
    /// The element's relation id.
    pub fn id(&self) -> i64 {
        match self {
            Self::RightOfWay { id, .. }
            | Self::TrafficSign { id, .. }
            | Self::TrafficLight { id, .. }
            | Self::SpeedLimit { id, .. }
            | Self::AllWayStop { id, .. }
            | Self::Other { id, .. } => *id,
        }
    }

    /// The lanelet relations that refer to the element.
    pub fn lanelets(&self) -> &[LaneletId] {
        match self {
            Self::RightOfWay { lanelets, .. }
            | Self::TrafficSign { lanelets, .. }
            | Self::TrafficLight { lanelets, .. }
            | Self::SpeedLimit { lanelets, .. }
            | Self::AllWayStop { lanelets, .. }
            | Self::Other { lanelets, .. } => lanelets,
        }
    }
}

/// A Lanelet2 map read into a lane graph.
#[derive(Debug, Clone)]
pub struct Lanelet2Map {
    pub graph: LaneGraph,
    /// Every regulatory element of the file, in file order.
    pub regulatory: Vec<RegulatoryElement>,
    /// The origin (latitude, longitude) latitude and longitude were projected about; `None`
    /// when the file gave `local_x`/`local_y`.
    pub origin: Option<(f64, f64)>,
    /// Each reversed twin of a two-way lanelet, and the lanelet it reverses.
    pub reversed: BTreeMap<LaneletId, LaneletId>,
}

/// WGS 84 semi-major axis, m.
const WGS84_A: f64 = 6_378_137.0;
/// WGS 84 flattening.
const WGS84_F: f64 = 1.0 / 298.257_223_563;

/// A local east-north-up frame on the WGS 84 ellipsoid: a point at latitude `lat`, longitude
/// `lon` (elevation 0) is taken to earth-centred coordinates,
///
/// `N = a / sqrt(1 - e² sin² lat)`, `X = N cos lat cos lon`, `Y = N cos lat sin lon`,
/// `Z = N (1 - e²) sin lat`,
///
/// and its offset from the origin's is rotated into the origin's tangent plane:
///
/// `x (east) = -sin lon0 dX + cos lon0 dY`,
/// `y (north) = -sin lat0 cos lon0 dX - sin lat0 sin lon0 dY + cos lat0 dZ`.
///
/// The frame is the orthogonal projection onto the tangent plane, so a point at ground
/// distance `d` from the origin lies short of it by about `d³ / (6 R²)` (`R` = 6371 km):
/// 0.004 mm at 1 km, 0.5 mm at 5 km, 4 mm at 10 km, under 1 cm up to 13 km. Directions are
/// true north, not a UTM grid's (which differs by the meridian convergence).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LocalEnu {
    origin: [f64; 3],
    sin_lat0: f64,
    cos_lat0: f64,
    sin_lon0: f64,
    cos_lon0: f64,
}

impl LocalEnu {
    /// The frame at latitude `lat0`, longitude `lon0`, degrees.
    pub fn new(lat0: f64, lon0: f64) -> Self {
        let (sin_lat0, cos_lat0) = lat0.to_radians().sin_cos();
        let (sin_lon0, cos_lon0) = lon0.to_radians().sin_cos();
        Self {
            origin: ecef(lat0, lon0),
            sin_lat0,
            cos_lat0,
            sin_lon0,
            cos_lon0,
        }
    }

    /// East and north of the origin, m, of the point at `lat`, `lon` (degrees).
    pub fn forward(&self, lat: f64, lon: f64) -> Point2<f64> {
        let p = ecef(lat, lon);
        let (dx, dy, dz) = (
            p[0] - self.origin[0],
            p[1] - self.origin[1],
            p[2] - self.origin[2],
        );
        let east = -self.sin_lon0 * dx + self.cos_lon0 * dy;
        let north = -self.sin_lat0 * self.cos_lon0 * dx - self.sin_lat0 * self.sin_lon0 * dy
            + self.cos_lat0 * dz;
        Point2::new(east, north)
    }
}

fn ecef(lat: f64, lon: f64) -> [f64; 3] {
    let e2 = WGS84_F * (2.0 - WGS84_F);
    let (sl, cl) = lat.to_radians().sin_cos();
    let (so, co) = lon.to_radians().sin_cos();
    let n = WGS84_A / (1.0 - e2 * sl * sl).sqrt();
    [n * cl * co, n * cl * so, n * (1.0 - e2) * sl]
}

/// A speed as Lanelet2 writes it ("50", "50 km/h", "30 mph", "13.9 m/s"), in m/s; `None`
/// when the text is not such a speed or not positive.
pub fn parse_speed(text: &str) -> Option<f64> {
    let t = text.trim();
    let split = t
        .find(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-' || c == '+'))
        .unwrap_or(t.len());
    let (value, unit) = t.split_at(split);
    let v: f64 = value.trim().parse().ok()?;
    let unit: String = unit
        .chars()
        .filter(|c| !c.is_whitespace())
        .collect::<String>()
        .to_ascii_lowercase();
    let factor = match unit.as_str() {
        "" | "km/h" | "kmh" | "kph" | "kmph" => 1.0 / 3.6,
        "mph" => 0.447_04,
        "m/s" | "mps" => 1.0,
        _ => return None,
    };
    let mps = v * factor;
    (mps.is_finite() && mps > 0.0).then_some(mps)
}

/// The speed limit of a sign subtype Lanelet2 maps use: German `de274-<n>` or `de274_<n>`
/// (n km/h, n >= 5), `de274.1`/`de274_1` (the 30 km/h zone); else none.
fn sign_speed(sign: &str) -> Option<f64> {
    let rest = sign.trim().strip_prefix("de274")?;
    if rest == ".1" || rest == "_1" {
        return Some(30.0 / 3.6);
    }
    let n: f64 = rest.strip_prefix(['-', '_'])?.parse().ok()?;
    (n >= 5.0 && n.is_finite()).then_some(n / 3.6)
}

/// Whether a sign makes traffic stop or give way (German `de205`/`de206`, US `R1-1`/`R1-2`,
/// Autoware's `stop_sign`, or any name with "stop" or "yield").
fn is_stop_sign(sign: &str) -> bool {
    let s = sign.to_ascii_lowercase();
    s.starts_with("de205")
        || s.starts_with("de206")
        || s.contains("r1-1")
        || s.contains("r1-2")
        || s.contains("stop")
        || s.contains("yield")
        || s.contains("give_way")
}

/// The value of tag `key` of an OSM element.
fn tag<'a>(node: Node<'a, '_>, key: &str) -> Result<Option<&'a str>, ReadError> {
    for t in children(node, "tag") {
        if t.attribute("k") == Some(key) {
            return required_attr(FORMAT, t, "v").map(Some);
        }
    }
    Ok(None)
}

fn id_of(node: Node) -> Result<i64, ReadError> {
    integer(FORMAT, node, "id", required_attr(FORMAT, node, "id")?)
}

/// Whether JOSM marked the element deleted (kept in the file until uploaded).
fn deleted(node: Node) -> bool {
    node.attribute("action") == Some("delete")
}

struct Way<'a, 'input> {
    node: Node<'a, 'input>,
    nodes: Vec<i64>,
}

/// A member of a relation: its type, ref and role.
struct Member<'a, 'input> {
    node: Node<'a, 'input>,
    kind: &'a str,
    id: i64,
    role: &'a str,
}

fn members<'a, 'input>(rel: Node<'a, 'input>) -> Result<Vec<Member<'a, 'input>>, ReadError> {
    children(rel, "member")
        .map(|m| {
            Ok(Member {
                node: m,
                kind: required_attr(FORMAT, m, "type")?,
                id: integer(FORMAT, m, "ref", required_attr(FORMAT, m, "ref")?)?,
                role: m.attribute("role").unwrap_or(""),
            })
        })
        .collect()
}

/// The one way member of `rel` with role `role`.
fn bound_way(rel: Node, members: &[Member], role: &str) -> Result<i64, ReadError> {
    let mut found = members.iter().filter(|m| m.role == role);
    let first = found
        .next()
        .ok_or_else(|| element_error(FORMAT, rel, format!("lanelet has no `{role}` member")))?;
    if found.next().is_some() {
        return Err(element_error(
            FORMAT,
            rel,
            format!("lanelet has more than one `{role}` member"),
        ));
    }
    if first.kind != "way" {
        return Err(element_error(
            FORMAT,
            first.node,
            format!("the `{role}` bound is a {}, not a way", first.kind),
        ));
    }
    Ok(first.id)
}

/// A lanelet of the file, its bounds oriented.
struct FileLanelet {
    id: LaneletId,
    line: u32,
    left: Vec<Point2<f64>>,
    right: Vec<Point2<f64>>,
    /// Bound way ids and whether each runs in the way's own direction.
    left_way: (i64, bool),
    right_way: (i64, bool),
    two_way: bool,
    speed_limit: Option<f64>,
}

/// A lanelet of the graph: a file lanelet, or a two-way lanelet's reversed twin.
struct Directed {
    id: LaneletId,
    file: usize,
    twin_of: Option<usize>,
    left: Vec<Point2<f64>>,
    right: Vec<Point2<f64>>,
    left_way: (i64, bool),
    right_way: (i64, bool),
}

/// The middle point of a bound as Lanelet2 takes it for orienting bounds: the middle vertex,
/// or halfway between the ends of a two-point bound.
fn middle(points: &[Point2<f64>]) -> Option<Point2<f64>> {
    if points.len() > 2 {
        points.get(points.len() / 2).copied()
    } else {
        let (a, b) = (points.first()?, points.last()?);
        Some(Point2::from((a.coords + b.coords) / 2.0))
    }
}

/// Signed distance of `p` from `line` (positive on its left), if the line has length.
fn side_of(line: &[Point2<f64>], p: Point2<f64>) -> Option<f64> {
    Polyline::new(line.to_vec())
        .ok()
        .map(|l| l.project(&p).offset)
}

/// Reads a Lanelet2 OSM map.
pub fn parse(text: &str, options: &Lanelet2Options) -> Result<Lanelet2Map, ReadError> {
    let doc = parse_xml(FORMAT, text)?;
    let root = doc.root_element();
    if root.tag_name().name() != "osm" {
        return Err(element_error(FORMAT, root, "the root element is not <osm>"));
    }
    let node_count = children(root, "node").count();
    if node_count > MAX_NODES {
        return Err(element_error(
            FORMAT,
            root,
            format!("the map has {node_count} nodes, more than the {MAX_NODES} it may have"),
        ));
    }
    let mut lanelet_count = 0usize;
    for rel in children(root, "relation") {
        if tag(rel, "type")? == Some("lanelet") {
            lanelet_count += 1;
        }
    }
    if lanelet_count > MAX_LANELETS {
        return Err(element_error(
            FORMAT,
            root,
            format!(
                "the map has {lanelet_count} lanelets, more than the {MAX_LANELETS} a lane graph holds"
            ),
        ));
    }

    let (points, origin) = read_nodes(root, node_count, options)?;
    let ways = read_ways(root, &points)?;
    let point_of = |id: &i64| points.get(id).copied();
    let way_points =
        |w: &Way| -> Vec<Point2<f64>> { w.nodes.iter().filter_map(point_of).collect() };

    // Lanelets and regulatory elements.
    let mut file_lanelets: Vec<FileLanelet> = Vec::new();
    let mut referring: HashMap<i64, Vec<LaneletId>> = HashMap::new();
    let mut regulatory_nodes = Vec::new();
    let mut seen_relations = HashSet::new();
    let mut bound_points = 0usize;
    for rel in children(root, "relation") {
        if deleted(rel) {
            continue;
        }
        let id = id_of(rel)?;
        if !seen_relations.insert(id) {
            return Err(element_error(
                FORMAT,
                rel,
                format!("relation {id} is defined twice"),
            ));
        }
        match tag(rel, "type")? {
            Some("lanelet") => {}
            Some("regulatory_element") => {
                regulatory_nodes.push(rel);
                continue;
            }
            _ => continue,
        }
        let ms = members(rel)?;
        for m in ms.iter().filter(|m| m.role == "regulatory_element") {
            referring.entry(m.id).or_default().push(LaneletId(id));
        }
        let subtype = tag(rel, "subtype")?.unwrap_or("road");
        if !options.drivable_subtypes.iter().any(|s| s == subtype) {
            continue;
        }
        let left_id = bound_way(rel, &ms, "left")?;
        let right_id = bound_way(rel, &ms, "right")?;
        let get = |wid: i64| {
            ways.get(&wid).ok_or_else(|| {
                element_error(
                    FORMAT,
                    rel,
                    format!("lanelet {id} names way {wid}, which the map does not hold"),
                )
            })
        };
        let (lw, rw) = (get(left_id)?, get(right_id)?);
        bound_points += lw.nodes.len() + rw.nodes.len();
        if bound_points > MAX_POINTS {
            return Err(element_error(
                FORMAT,
                rel,
                format!("the lanelets' bounds have more than the {MAX_POINTS} points a lane graph holds"),
            ));
        }
        let mut left = way_points(lw);
        let mut right = way_points(rw);
        if left.len() < 2 || right.len() < 2 {
            return Err(element_error(
                FORMAT,
                rel,
                format!("lanelet {id} has a bound of fewer than 2 nodes"),
            ));
        }
        // Orient the bounds as Lanelet2 does: the right bound to the right of the left one
        // and the left bound to the left of the right one.
        let (mut lf, mut rf) = (true, true);
        if let (Some(mr), Some(ml)) = (middle(&right), middle(&left)) {
            if side_of(&left, mr).is_some_and(|d| d >= 0.0) {
                left.reverse();
                lf = false;
            }
            if side_of(&right, ml).is_some_and(|d| d <= 0.0) {
                right.reverse();
                rf = false;
            }
        }
        let two_way = match tag(rel, "one_way")? {
            None | Some("yes") | Some("true") => false,
            Some("no") | Some("false") => true,
            Some(other) => {
                return Err(element_error(
                    FORMAT,
                    rel,
                    format!("lanelet {id}: one_way is `{other}`, neither yes nor no"),
                ))
            }
        };
        let speed_limit = match tag(rel, "speed_limit")? {
            None => None,
            Some(v) => Some(parse_speed(v).ok_or_else(|| {
                element_error(
                    FORMAT,
                    rel,
                    format!("lanelet {id}: speed_limit `{v}` is not a positive speed"),
                )
            })?),
        };
        file_lanelets.push(FileLanelet {
            id: LaneletId(id),
            line: super::read::line_of(rel),
            left,
            right,
            left_way: (left_id, lf),
            right_way: (right_id, rf),
            two_way,
            speed_limit,
        });
    }

    // Regulatory elements.
    let ref_line = |m: &Member| -> Result<RefLine, ReadError> {
        let w = ways.get(&m.id).ok_or_else(|| {
            element_error(
                FORMAT,
                m.node,
                format!(
                    "the ref_line names way {}, which the map does not hold",
                    m.id
                ),
            )
        })?;
        let pts = way_points(w);
        match (pts.first(), pts.last()) {
            (Some(a), Some(b)) if pts.len() >= 2 => Ok([*a, *b]),
            _ => Err(element_error(
                FORMAT,
                m.node,
                format!("the ref_line way {} has fewer than 2 nodes", m.id),
            )),
        }
    };
    let sign_of = |ms: &[Member], rel: Node| -> Result<Option<String>, ReadError> {
        if let Some(s) = tag(rel, "sign_type")? {
            return Ok(Some(s.to_string()));
        }
        for m in ms.iter().filter(|m| m.role == "refers" && m.kind == "way") {
            if let Some(w) = ways.get(&m.id) {
                if let Some(s) = tag(w.node, "subtype")? {
                    return Ok(Some(s.to_string()));
                }
            }
        }
        Ok(None)
    };
    let mut regulatory = Vec::with_capacity(regulatory_nodes.len());
    for rel in regulatory_nodes {
        let id = id_of(rel)?;
        let ms = members(rel)?;
        let lanelets = referring.get(&id).cloned().unwrap_or_default();
        let lanelet_role = |role: &str| -> Vec<LaneletId> {
            ms.iter()
                .filter(|m| m.role == role && m.kind == "relation")
                .map(|m| LaneletId(m.id))
                .collect()
        };
        let ref_lines = ms
            .iter()
            .filter(|m| m.role == "ref_line" && m.kind == "way")
            .map(ref_line)
            .collect::<Result<Vec<_>, _>>()?;
        let subtype = tag(rel, "subtype")?.unwrap_or("");
        regulatory.push(match subtype {
            "right_of_way" => RegulatoryElement::RightOfWay {
                id,
                right_of_way: lanelet_role("right_of_way"),
                yield_to_others: lanelet_role("yield"),
                ref_lines,
                lanelets,
            },
            "traffic_sign" => RegulatoryElement::TrafficSign {
                id,
                sign: sign_of(&ms, rel)?,
                ref_lines,
                lanelets,
            },
            "traffic_light" => RegulatoryElement::TrafficLight {
                id,
                refers: ms
                    .iter()
                    .filter(|m| m.role == "refers")
                    .map(|m| m.id)
                    .collect(),
                ref_lines,
                lanelets,
            },
            "speed_limit" => {
                let sign = sign_of(&ms, rel)?;
                let limit = match tag(rel, "speed_limit")? {
                    Some(v) => parse_speed(v),
                    None => sign
                        .as_deref()
                        .and_then(|s| parse_speed(s).or_else(|| sign_speed(s))),
                };
                RegulatoryElement::SpeedLimit {
                    id,
                    limit,
                    sign,
                    lanelets,
                }
            }
            "all_way_stop" => RegulatoryElement::AllWayStop {
                id,
                yield_to_others: lanelet_role("yield"),
                ref_lines,
                lanelets,
            },
            other => RegulatoryElement::Other {
                id,
                subtype: other.to_string(),
                lanelets,
            },
        });
    }

    let specs = build_specs(&file_lanelets, &regulatory)?;
    let reversed = specs
        .1
        .iter()
        .map(|(twin, of)| (*twin, *of))
        .collect::<BTreeMap<_, _>>();
    let graph = LaneGraph::new(specs.0).map_err(|source| ReadError::Graph {
        format: FORMAT,
        source,
    })?;
    Ok(Lanelet2Map {
        graph,
        regulatory,
        origin,
        reversed,
    })
}

type Points = HashMap<i64, Point2<f64>>;

/// The nodes' positions, in the file's local frame or projected, and the projection's origin.
fn read_nodes(
    root: Node,
    count: usize,
    options: &Lanelet2Options,
) -> Result<(Points, Option<(f64, f64)>), ReadError> {
    let mut points = HashMap::with_capacity(count);
    let mut local: Option<bool> = None;
    let mut enu: Option<(LocalEnu, (f64, f64))> = None;
    for n in children(root, "node") {
        if deleted(n) {
            continue;
        }
        let id = id_of(n)?;
        let has_local = tag(n, "local_x")?.is_some();
        let is_local = *local.get_or_insert(has_local);
        let p = if is_local {
            let (Some(x), Some(y)) = (tag(n, "local_x")?, tag(n, "local_y")?) else {
                return Err(element_error(
                    FORMAT,
                    n,
                    format!("node {id} lacks local_x or local_y, which the map's first node has"),
                ));
            };
            Point2::new(
                number(FORMAT, n, "local_x", x)?,
                number(FORMAT, n, "local_y", y)?,
            )
        } else {
            let lat = number(FORMAT, n, "lat", required_attr(FORMAT, n, "lat")?)?;
            let lon = number(FORMAT, n, "lon", required_attr(FORMAT, n, "lon")?)?;
            if lat.abs() > 90.0 || lon.abs() > 360.0 {
                return Err(element_error(
                    FORMAT,
                    n,
                    format!("node {id}: ({lat}, {lon}) is not a latitude and longitude"),
                ));
            }
            let (frame, _) = match enu {
                Some(e) => e,
                None => {
                    let o = match options.origin {
                        Some((la, lo)) if la.is_finite() && lo.is_finite() && la.abs() <= 90.0 => {
                            (la, lo)
                        }
                        Some((la, lo)) => {
                            return Err(element_error(
                                FORMAT,
                                n,
                                format!("the origin ({la}, {lo}) is not a latitude and longitude"),
                            ))
                        }
                        None => (lat, lon),
                    };
                    let e = (LocalEnu::new(o.0, o.1), o);
                    enu = Some(e);
                    e
                }
            };
            frame.forward(lat, lon)
        };
        if points.insert(id, p).is_some() {
            return Err(element_error(
                FORMAT,
                n,
                format!("node {id} is defined twice"),
            ));
        }
    }
    Ok((points, enu.map(|(_, o)| o)))
}

/// The ways, each a list of node ids that exist.
fn read_ways<'a, 'input>(
    root: Node<'a, 'input>,
    points: &Points,
) -> Result<HashMap<i64, Way<'a, 'input>>, ReadError> {
    let mut ways = HashMap::with_capacity(children(root, "way").count());
    for w in children(root, "way") {
        if deleted(w) {
            continue;
        }
        let id = id_of(w)?;
        let mut nodes = Vec::new();
        for nd in children(w, "nd") {
            let r = integer(FORMAT, nd, "ref", required_attr(FORMAT, nd, "ref")?)?;
            if !points.contains_key(&r) {
                return Err(element_error(
                    FORMAT,
                    w,
                    format!("way {id} names node {r}, which the map does not hold"),
                ));
            }
            nodes.push(r);
        }
        if ways.insert(id, Way { node: w, nodes }).is_some() {
            return Err(element_error(
                FORMAT,
                w,
                format!("way {id} is defined twice"),
            ));
        }
    }
    Ok(ways)
}

/// Each reversed twin and the two-way lanelet it reverses.
type Twins = Vec<(LaneletId, LaneletId)>;

/// Lanelets of the graph (with twins), their topology and rules; and the twins.
fn build_specs(
    file: &[FileLanelet],
    regulatory: &[RegulatoryElement],
) -> Result<(Vec<LaneletSpec>, Twins), ReadError> {
    // Directed lanelets: each file lanelet, then the twins of the two-way ones.
    let all_positive = file.iter().all(|l| l.id.0 > 0);
    let mut next_id = file.iter().map(|l| l.id.0).max().unwrap_or(0);
    let mut directed: Vec<Directed> = file
        .iter()
        .enumerate()
        .map(|(k, l)| Directed {
            id: l.id,
            file: k,
            twin_of: None,
            left: l.left.clone(),
            right: l.right.clone(),
            left_way: l.left_way,
            right_way: l.right_way,
        })
        .collect();
    let mut twins = Vec::new();
    for (k, l) in file.iter().enumerate().filter(|(_, l)| l.two_way) {
        let id = if all_positive {
            LaneletId(-l.id.0)
        } else {
            next_id = next_id.checked_add(1).ok_or_else(|| ReadError::Element {
                format: FORMAT,
                line: l.line,
                element: "relation".into(),
                reason: "no id is left for the reversed twin of a two-way lanelet".into(),
            })?;
            LaneletId(next_id)
        };
        let mut left = l.right.clone();
        left.reverse();
        let mut right = l.left.clone();
        right.reverse();
        twins.push((id, l.id));
        directed.push(Directed {
            id,
            file: k,
            twin_of: Some(k),
            left,
            right,
            left_way: (l.right_way.0, !l.right_way.1),
            right_way: (l.left_way.0, !l.left_way.1),
        });
    }
    if directed.len() > MAX_LANELETS {
        return Err(ReadError::Graph {
            format: FORMAT,
            source: super::MapError::TooManyLanelets {
                count: directed.len(),
                limit: MAX_LANELETS,
            },
        });
    }
    let pair = |a: usize, b: usize| directed[a].file == directed[b].file;

    // Successors: bounds' ends meet the next lanelet's bounds' starts.
    let cell = |p: &Point2<f64>| {
        (
            (p.x / JOIN_TOLERANCE).floor() as i64,
            (p.y / JOIN_TOLERANCE).floor() as i64,
        )
    };
    let mut starts: HashMap<(i64, i64), Vec<usize>> = HashMap::new();
    for (k, d) in directed.iter().enumerate() {
        if let Some(p) = d.left.first() {
            starts.entry(cell(p)).or_default().push(k);
        }
    }
    let near = |a: Option<&Point2<f64>>, b: Option<&Point2<f64>>| match (a, b) {
        (Some(a), Some(b)) => length(&(a - b)) <= JOIN_TOLERANCE,
        _ => false,
    };
    let mut successors: Vec<Vec<usize>> = vec![Vec::new(); directed.len()];
    for (k, d) in directed.iter().enumerate() {
        let Some(end) = d.left.last() else { continue };
        let (cx, cy) = cell(end);
        let mut found = Vec::new();
        for dx in -1..=1 {
            for dy in -1..=1 {
                for &j in starts.get(&(cx + dx, cy + dy)).into_iter().flatten() {
                    let m = &directed[j];
                    if j != k
                        && !pair(j, k)
                        && near(Some(end), m.left.first())
                        && near(d.right.last(), m.right.first())
                    {
                        found.push(j);
                    }
                }
            }
        }
        found.sort_unstable();
        found.dedup();
        successors[k] = found;
    }
    let mut predecessors: Vec<Vec<usize>> = vec![Vec::new(); directed.len()];
    for (k, s) in successors.iter().enumerate() {
        for &j in s {
            predecessors[j].push(k);
        }
    }

    // Neighbours: lanelets sharing a bound way.
    #[derive(Clone, Copy, PartialEq)]
    enum S {
        L,
        R,
    }
    let mut by_way: HashMap<i64, Vec<(usize, S, bool)>> = HashMap::new();
    for (k, d) in directed.iter().enumerate() {
        by_way
            .entry(d.left_way.0)
            .or_default()
            .push((k, S::L, d.left_way.1));
        by_way
            .entry(d.right_way.0)
            .or_default()
            .push((k, S::R, d.right_way.1));
    }
    let neighbour = |k: usize, side: S| -> Option<Neighbour> {
        let d = &directed[k];
        let (way, fwd) = if side == S::L {
            d.left_way
        } else {
            d.right_way
        };
        let other = if side == S::L { S::R } else { S::L };
        let cands = by_way.get(&way)?;
        let pick = |want_side: S, want_fwd: bool| {
            cands
                .iter()
                .filter(|(j, s, f)| *j != k && !pair(*j, k) && *s == want_side && *f == want_fwd)
                .map(|(j, _, _)| *j)
                .min_by_key(|j| directed[*j].id)
        };
        if let Some(j) = pick(other, fwd) {
            return Some(Neighbour {
                id: directed[j].id,
                same_direction: true,
            });
        }
        pick(side, !fwd).map(|j| Neighbour {
            id: directed[j].id,
            same_direction: false,
        })
    };

    // Rules: the lanelet (file id) each speed limit and stop line applies to.
    let mut limit_of: HashMap<LaneletId, f64> = HashMap::new();
    let mut lines_of: HashMap<LaneletId, Vec<RefLine>> = HashMap::new();
    // The first element that gives a lanelet a line decides; one without lines (a traffic
    // light or right of way whose stop line is the lanelet's end) leaves it to the next.
    let mut add_lines = |l: LaneletId, lines: &[RefLine]| {
        if !lines.is_empty() {
            lines_of.entry(l).or_insert_with(|| lines.to_vec());
        }
    };
    for r in regulatory {
        match r {
            RegulatoryElement::SpeedLimit {
                limit: Some(v),
                lanelets,
                ..
            } => {
                for l in lanelets {
                    limit_of.entry(*l).or_insert(*v);
                }
            }
            RegulatoryElement::TrafficLight {
                ref_lines,
                lanelets,
                ..
            } => {
                for l in lanelets {
                    add_lines(*l, ref_lines);
                }
            }
            RegulatoryElement::RightOfWay {
                yield_to_others,
                ref_lines,
                ..
            }
            | RegulatoryElement::AllWayStop {
                yield_to_others,
                ref_lines,
                ..
            } => {
                for l in yield_to_others {
                    add_lines(*l, ref_lines);
                }
            }
            RegulatoryElement::TrafficSign {
                sign: Some(sign),
                ref_lines,
                lanelets,
                ..
            } if is_stop_sign(sign) => {
                for l in lanelets {
                    add_lines(*l, ref_lines);
                }
            }
            _ => {}
        }
    }
    // Of a lanelet's candidate lines, the one nearest its end.
    let stop_line = |d: &Directed| -> Option<RefLine> {
        let lines = lines_of.get(&d.id)?;
        let end = match (d.left.last(), d.right.last()) {
            (Some(a), Some(b)) => Point2::from((a.coords + b.coords) / 2.0),
            _ => return None,
        };
        lines
            .iter()
            .min_by(|a, b| {
                let da = length(&(Point2::from((a[0].coords + a[1].coords) / 2.0) - end));
                let db = length(&(Point2::from((b[0].coords + b[1].coords) / 2.0) - end));
                da.total_cmp(&db)
            })
            .copied()
    };

    let specs = directed
        .iter()
        .enumerate()
        .map(|(k, d)| {
            let f = &file[d.file];
            let file_id = f.id;
            LaneletSpec {
                id: d.id,
                left: d.left.clone(),
                right: d.right.clone(),
                predecessors: predecessors[k].iter().map(|&j| directed[j].id).collect(),
                successors: successors[k].iter().map(|&j| directed[j].id).collect(),
                left_neighbour: neighbour(k, S::L),
                right_neighbour: neighbour(k, S::R),
                speed_limit: limit_of.get(&file_id).copied().or(f.speed_limit),
                stop_line: if d.twin_of.is_none() {
                    stop_line(d)
                } else {
                    None
                },
            }
        })
        .collect();
    Ok((specs, twins))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn speeds_are_read_in_their_units() {
        let close = |a: Option<f64>, b: f64| a.is_some_and(|a| (a - b).abs() < 1e-9);
        assert!(close(parse_speed("50"), 50.0 / 3.6));
        assert!(close(parse_speed("50 km/h"), 50.0 / 3.6));
        assert!(close(parse_speed("30mph"), 30.0 * 0.44704));
        assert!(close(parse_speed(" 13.5 m/s"), 13.5));
        assert_eq!(parse_speed("fast"), None);
        assert_eq!(parse_speed("0"), None);
        assert_eq!(parse_speed("50 furlongs"), None);
        assert!(close(sign_speed("de274_1"), 30.0 / 3.6));
        assert!(close(sign_speed("de274-60"), 60.0 / 3.6));
        assert_eq!(sign_speed("de205"), None);
    }

    #[test]
    fn the_local_frame_keeps_distances_to_a_millimetre_over_kilometres() {
        // One minute of latitude at 49 N is 1853.3 m on WGS 84 (meridian arc).
        let f = LocalEnu::new(49.0, 8.4);
        let p = f.forward(49.0 + 1.0 / 60.0, 8.4);
        assert!(p.x.abs() < 1e-6, "{p}");
        assert!((p.y - 1853.3).abs() < 0.2, "{p}");
        assert!(f.forward(49.0, 8.4).coords.norm() < 1e-9);
        // East: one minute of longitude is a * cos(lat) / sqrt(1 - e2 sin2 lat) * pi/10800.
        let q = f.forward(49.0, 8.4 + 1.0 / 60.0);
        let e2 = WGS84_F * (2.0 - WGS84_F);
        let s = 49f64.to_radians().sin();
        let expected = WGS84_A * 49f64.to_radians().cos() / (1.0 - e2 * s * s).sqrt()
            * (1.0 / 60.0f64).to_radians();
        assert!(
            (length(&q.coords) - expected).abs() < 1e-3,
            "{q} {expected}"
        );
    }

    const SMALL: &str = r#"<?xml version="1.0"?>
<osm>
  <node id="1"><tag k="local_x" v="0"/><tag k="local_y" v="0"/></node>
  <node id="2"><tag k="local_x" v="10"/><tag k="local_y" v="0"/></node>
  <node id="3"><tag k="local_x" v="0"/><tag k="local_y" v="3"/></node>
  <node id="4"><tag k="local_x" v="10"/><tag k="local_y" v="3"/></node>
  <way id="10"><nd ref="2"/><nd ref="1"/></way>
  <way id="11"><nd ref="3"/><nd ref="4"/></way>
  <relation id="100">
    <member type="way" ref="10" role="right"/>
    <member type="way" ref="11" role="left"/>
    <tag k="type" v="lanelet"/><tag k="subtype" v="road"/>
    <tag k="one_way" v="no"/><tag k="speed_limit" v="36 km/h"/>
  </relation>
</osm>"#;

    #[test]
    fn a_reversed_bound_is_turned_and_a_two_way_lanelet_gets_a_twin() {
        let m = parse(SMALL, &Lanelet2Options::default()).unwrap();
        assert_eq!(m.graph.lanelets().len(), 2);
        let l = m.graph.get(LaneletId(100)).unwrap();
        assert_eq!(l.right.first(), Point2::new(0.0, 0.0));
        assert_eq!(l.left.first(), Point2::new(0.0, 3.0));
        assert!((l.speed_limit.unwrap() - 10.0).abs() < 1e-12);
        let t = m.graph.get(LaneletId(-100)).unwrap();
        assert_eq!(t.left.first(), Point2::new(10.0, 0.0));
        assert_eq!(m.reversed.get(&LaneletId(-100)), Some(&LaneletId(100)));
        assert_eq!(m.origin, None);
    }

    #[test]
    fn broken_files_are_refused_with_the_element_and_line() {
        let missing = SMALL.replace(r#"<nd ref="4"/>"#, r#"<nd ref="9"/>"#);
        let e = parse(&missing, &Lanelet2Options::default()).unwrap_err();
        assert_eq!(
            e.to_string(),
            "Lanelet2: line 8: <way>: way 11 names node 9, which the map does not hold"
        );
        let no_way = SMALL.replace(r#"ref="11" role="left""#, r#"ref="12" role="left""#);
        let e = parse(&no_way, &Lanelet2Options::default()).unwrap_err();
        assert!(matches!(e, ReadError::Element { line: 9, .. }), "{e}");
        let speed = SMALL.replace("36 km/h", "brisk");
        assert!(parse(&speed, &Lanelet2Options::default()).is_err());
        let mixed = SMALL.replace(
            r#"<node id="2"><tag k="local_x" v="10"/><tag k="local_y" v="0"/></node>"#,
            r#"<node id="2" lat="1" lon="2"/>"#,
        );
        assert!(parse(&mixed, &Lanelet2Options::default()).is_err());
        let not_osm = "<map/>";
        assert!(parse(not_osm, &Lanelet2Options::default()).is_err());
    }
}
