//! The road network of a CommonRoad file: lanelets, traffic signs (whose speed limits the
//! lanelets referencing them take), traffic lights and intersections.

use super::values::{point, points, text, value, Lines};
use super::{
    CyclePhase, Dropped, Incoming, Intersection, SignElement, TrafficLight, TrafficSign, FORMAT,
};
use crate::map::read::{child, children, element_error, integer, required_attr, required_child};
use crate::map::{LaneletId, LaneletSpec, Neighbour, ReadError, MAX_LANELETS, MAX_POINTS};
use std::collections::{HashMap, HashSet};

/// The ids of the maximum speed sign in the countries CommonRoad knows (its
/// `TrafficSignID<Country>.MAX_SPEED`, and Germany's zone start 274.1). Scenarios of every
/// country also use the German 274. The value (`<additionalValue>`) is in m/s.
const MAX_SPEED_SIGNS: &[&str] = &[
    "274", "274.1", "R2-1", "r301", "3.24", "R15", "C43", "B14", "Ρ-32", "B31",
];

fn id_attr(node: roxmltree::Node, name: &str) -> Result<i64, ReadError> {
    integer(FORMAT, node, name, required_attr(FORMAT, node, name)?)
}

fn lanelet_ref(node: roxmltree::Node) -> Result<LaneletId, ReadError> {
    id_attr(node, "ref").map(LaneletId)
}

/// What the network elements give, before the graph is built.
pub(super) struct Network {
    pub specs: Vec<LaneletSpec>,
    pub signs: Vec<TrafficSign>,
    pub lights: Vec<TrafficLight>,
    pub intersections: Vec<Intersection>,
    /// The traffic signs and lights each lanelet references (known ids only), for the rules
    /// of its junctions.
    pub sign_refs: HashMap<LaneletId, Vec<i64>>,
    pub light_refs: HashMap<LaneletId, Vec<i64>>,
}

pub(super) fn read(
    root: roxmltree::Node,
    lines: &Lines,
    dropped: &mut Vec<Dropped>,
) -> Result<Network, ReadError> {
    // Counted before anything is built: a file of a million lanelets is refused at the first
    // one beyond the limit.
    if let Some(over) = children(root, "lanelet").nth(MAX_LANELETS) {
        return Err(element_error(
            FORMAT,
            over,
            format!("the file has more than {MAX_LANELETS} lanelets"),
        ));
    }
    let signs = children(root, "trafficSign")
        .map(traffic_sign)
        .collect::<Result<Vec<_>, _>>()?;
    let limits: HashMap<i64, f64> = signs
        .iter()
        .filter_map(|s| speed_limit_of(s).map(|v| (s.id, v)))
        .collect();
    let sign_ids: HashSet<i64> = signs.iter().map(|s| s.id).collect();
    let lights = children(root, "trafficLight")
        .map(traffic_light)
        .collect::<Result<Vec<_>, _>>()?;
    let light_ids: HashSet<i64> = lights.iter().map(|l| l.id).collect();

    let mut total_points = 0usize;
    let mut specs = Vec::new();
    let (mut lanelet_signs, mut lanelet_lights) = (HashMap::new(), HashMap::new());
    for node in children(root, "lanelet") {
        let refs = |name: &str, known: &HashSet<i64>, dropped: &mut Vec<Dropped>| {
            let mut out = Vec::new();
            for r in node.descendants().filter(|c| c.has_tag_name(name)) {
                let id = id_attr(r, "ref")?;
                if known.contains(&id) {
                    out.push(id);
                } else {
                    dropped.push(Dropped {
                        element: name.to_string(),
                        line: lines.of(r),
                        reason: format!("names {id}, which the file does not hold"),
                    });
                }
            }
            Ok::<_, ReadError>(out)
        };
        let sign_refs = refs("trafficSignRef", &sign_ids, dropped)?;
        let lights_here = refs("trafficLightRef", &light_ids, dropped)?;
        let mut spec = lanelet(node, &mut total_points)?;
        if !sign_refs.is_empty() {
            lanelet_signs.insert(spec.id, sign_refs.clone());
        }
        if !lights_here.is_empty() {
            lanelet_lights.insert(spec.id, lights_here);
        }
        // A 2018b lanelet carries its limit; a 2020a one takes the lowest of the maximum
        // speed signs it references.
        let from_signs = sign_refs
            .iter()
            .filter_map(|id| limits.get(id).copied())
            .reduce(f64::min);
        if spec.speed_limit.is_none() {
            spec.speed_limit = from_signs;
        }
        specs.push(spec);
    }
    let lanelet_ids: HashSet<LaneletId> = specs.iter().map(|s| s.id).collect();
    let intersections = children(root, "intersection")
        .map(|i| intersection(i, &lanelet_ids))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Network {
        specs,
        signs,
        lights,
        intersections,
        sign_refs: lanelet_signs,
        light_refs: lanelet_lights,
    })
}

fn speed_limit_of(sign: &TrafficSign) -> Option<f64> {
    sign.elements
        .iter()
        .filter(|e| MAX_SPEED_SIGNS.contains(&e.id.as_str()))
        .filter_map(|e| e.values.first()?.trim().parse::<f64>().ok())
        .filter(|v| v.is_finite() && *v > 0.0)
        .reduce(f64::min)
}

fn bound<'a, 'i>(
    node: roxmltree::Node<'a, 'i>,
    name: &str,
    total: &mut usize,
) -> Result<Vec<roxmltree::Node<'a, 'i>>, ReadError> {
    let b = required_child(FORMAT, node, name)?;
    let pts: Vec<_> = children(b, "point").collect();
    *total = total.saturating_add(pts.len());
    if *total > MAX_POINTS {
        return Err(element_error(
            FORMAT,
            b,
            format!("the lanelets have more than {MAX_POINTS} boundary points"),
        ));
    }
    if pts.len() < 2 {
        return Err(element_error(
            FORMAT,
            b,
            format!("has {} point(s); a bound needs at least 2", pts.len()),
        ));
    }
    Ok(pts)
}

fn neighbour(node: roxmltree::Node, name: &str) -> Result<Option<Neighbour>, ReadError> {
    let Some(a) = child(node, name) else {
        return Ok(None);
    };
    let id = lanelet_ref(a)?;
    let same_direction = match required_attr(FORMAT, a, "drivingDir")? {
        "same" => true,
        "opposite" => false,
        other => {
            return Err(element_error(
                FORMAT,
                a,
                format!("drivingDir `{other}` is neither `same` nor `opposite`"),
            ))
        }
    };
    Ok(Some(Neighbour { id, same_direction }))
}

fn lanelet(node: roxmltree::Node, total_points: &mut usize) -> Result<LaneletSpec, ReadError> {
    let id = id_attr(node, "id")?;
    let left = bound(node, "leftBound", total_points)?
        .into_iter()
        .map(point)
        .collect::<Result<Vec<_>, _>>()?;
    let right = bound(node, "rightBound", total_points)?
        .into_iter()
        .map(point)
        .collect::<Result<Vec<_>, _>>()?;
    let mut spec = LaneletSpec::new(id, left, right);
    spec.predecessors = children(node, "predecessor")
        .map(lanelet_ref)
        .collect::<Result<_, _>>()?;
    spec.successors = children(node, "successor")
        .map(lanelet_ref)
        .collect::<Result<_, _>>()?;
    spec.left_neighbour = neighbour(node, "adjacentLeft")?;
    spec.right_neighbour = neighbour(node, "adjacentRight")?;
    if let Some(s) = child(node, "speedLimit") {
        let v = value(s)?;
        if v <= 0.0 {
            return Err(element_error(
                FORMAT,
                s,
                format!("speed limit {v} is not > 0"),
            ));
        }
        spec.speed_limit = Some(v);
    }
    if let Some(s) = child(node, "stopLine") {
        let pts = points(s)?;
        spec.stop_line = match pts.as_slice() {
            [a, b] => Some([*a, *b]),
            // Without points the line is the lanelet's end, as the format defines.
            [] => match (spec.left.last(), spec.right.last()) {
                (Some(a), Some(b)) => Some([*a, *b]),
                _ => None,
            },
            _ => {
                return Err(element_error(
                    FORMAT,
                    s,
                    format!("has {} point(s); a stop line has 2 or none", pts.len()),
                ))
            }
        };
    }
    Ok(spec)
}

fn optional_position(
    node: roxmltree::Node,
) -> Result<Option<crate::road::geometry::Point2<f64>>, ReadError> {
    child(node, "position")
        .map(|p| point(required_child(FORMAT, p, "point")?))
        .transpose()
}

fn traffic_sign(node: roxmltree::Node) -> Result<TrafficSign, ReadError> {
    let elements = children(node, "trafficSignElement")
        .map(|e| {
            Ok(SignElement {
                id: text(required_child(FORMAT, e, "trafficSignID")?).to_string(),
                values: children(e, "additionalValue")
                    .map(|v| text(v).to_string())
                    .collect(),
            })
        })
        .collect::<Result<Vec<_>, ReadError>>()?;
    Ok(TrafficSign {
        id: id_attr(node, "id")?,
        position: optional_position(node)?,
        elements,
        is_virtual: child(node, "virtual").is_some_and(|v| text(v) == "true"),
    })
}

fn traffic_light(node: roxmltree::Node) -> Result<TrafficLight, ReadError> {
    let mut cycle = Vec::new();
    let mut time_offset = 0;
    if let Some(c) = child(node, "cycle") {
        for e in children(c, "cycleElement") {
            let d = required_child(FORMAT, e, "duration")?;
            let duration = integer(FORMAT, d, "duration", text(d))?;
            if duration <= 0 {
                return Err(element_error(
                    FORMAT,
                    d,
                    format!("duration {duration} is not > 0"),
                ));
            }
            cycle.push(CyclePhase {
                colour: text(required_child(FORMAT, e, "color")?).to_string(),
                duration,
            });
        }
        if let Some(t) = child(c, "timeOffset") {
            time_offset = integer(FORMAT, t, "timeOffset", text(t))?;
        }
    }
    Ok(TrafficLight {
        id: id_attr(node, "id")?,
        position: optional_position(node)?,
        cycle,
        time_offset,
        direction: child(node, "direction").map(|d| text(d).to_string()),
        active: child(node, "active").is_none_or(|a| text(a) != "false"),
    })
}

fn intersection(
    node: roxmltree::Node,
    lanelets: &HashSet<LaneletId>,
) -> Result<Intersection, ReadError> {
    let refs = |n: roxmltree::Node, name: &str| -> Result<Vec<LaneletId>, ReadError> {
        children(n, name)
            .map(|r| {
                let id = lanelet_ref(r)?;
                if lanelets.contains(&id) {
                    Ok(id)
                } else {
                    Err(element_error(
                        FORMAT,
                        r,
                        format!("names lanelet {id}, which the file does not hold"),
                    ))
                }
            })
            .collect()
    };
    let incomings = children(node, "incoming")
        .map(|i| {
            Ok(Incoming {
                id: id_attr(i, "id")?,
                lanelets: refs(i, "incomingLanelet")?,
                successors_right: refs(i, "successorsRight")?,
                successors_straight: refs(i, "successorsStraight")?,
                successors_left: refs(i, "successorsLeft")?,
                is_left_of: child(i, "isLeftOf")
                    .map(|l| id_attr(l, "ref"))
                    .transpose()?,
            })
        })
        .collect::<Result<Vec<_>, ReadError>>()?;
    let mut crossings = Vec::new();
    for c in children(node, "crossing") {
        crossings.extend(refs(c, "crossingLanelet")?);
    }
    Ok(Intersection {
        id: id_attr(node, "id")?,
        incomings,
        crossings,
    })
}
