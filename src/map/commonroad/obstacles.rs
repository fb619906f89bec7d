//! Obstacles: 2018b `<obstacle>` (with `<role>`), 2020a `<staticObstacle>`,
//! `<dynamicObstacle>` and `<environmentObstacle>`; their states, initial first, then the
//! recorded trajectory.

use super::values::{
    exact_or_interval, exact_time, optional_value, point, shape, single_shape, text, Lines,
};
use super::{Dropped, Obstacle, State, FORMAT, MAX_OBSTACLES, MAX_STATES};
use crate::map::read::{child, children, element_error, integer, required_attr, required_child};
use crate::map::ReadError;
use crate::road::geometry::Point2;
use roxmltree::Node;

const KINDS: &[&str] = &[
    "obstacle",
    "staticObstacle",
    "dynamicObstacle",
    "environmentObstacle",
    "phantomObstacle",
];

/// A state's position: a point, or (an uncertain position, as some recorded scenarios give)
/// a single rectangle or circle, read as its centre. Polygons and lanelet references are no
/// position of an obstacle's state.
fn position(node: Node) -> Result<(Point2<f64>, bool), ReadError> {
    let inner: Vec<Node> = node.children().filter(Node::is_element).collect();
    match inner.as_slice() {
        [p] if p.has_tag_name("point") => Ok((point(*p)?, true)),
        [s] if s.has_tag_name("rectangle") || s.has_tag_name("circle") => match shape(*s)? {
            super::Shape::Rectangle { centre, .. } | super::Shape::Circle { centre, .. } => {
                Ok((centre, false))
            }
            super::Shape::Polygon(_) => Err(element_error(FORMAT, *s, "not a point")),
        },
        [] => Err(element_error(FORMAT, node, "holds no <point>")),
        [first, ..] => Err(element_error(
            FORMAT,
            *first,
            "an obstacle's position must be one <point> (or one rectangle or circle, read as \
             its centre)",
        )),
    }
}

/// A state (`<initialState>` or a trajectory's `<state>`): intervals are read as their
/// midpoints, an area as its centre, and the state is then marked not exact.
pub(super) fn state(node: Node) -> Result<State, ReadError> {
    let (position, mut exact) = position(required_child(FORMAT, node, "position")?)?;
    let (orientation, e) =
        exact_or_interval(required_child(FORMAT, node, "orientation")?)?.centre();
    exact &= e;
    let time_step = exact_time(required_child(FORMAT, node, "time")?)?;
    let mut optional = |name: &str| -> Result<Option<f64>, ReadError> {
        Ok(optional_value(node, name)?.map(|v| {
            let (v, e) = v.centre();
            exact &= e;
            v
        }))
    };
    let velocity = optional("velocity")?;
    let acceleration = optional("acceleration")?;
    let yaw_rate = optional("yawRate")?;
    let slip_angle = optional("slipAngle")?;
    Ok(State {
        time_step,
        position,
        orientation,
        velocity,
        acceleration,
        yaw_rate,
        slip_angle,
        exact,
    })
}

pub(super) fn read(
    root: Node,
    lines: &Lines,
    dropped: &mut Vec<Dropped>,
) -> Result<Vec<Obstacle>, ReadError> {
    let nodes = || {
        root.children()
            .filter(|c| c.is_element() && KINDS.contains(&c.tag_name().name()))
    };
    if let Some(over) = nodes().nth(MAX_OBSTACLES) {
        return Err(element_error(
            FORMAT,
            over,
            format!("the file has more than {MAX_OBSTACLES} obstacles"),
        ));
    }
    let mut states = 0usize;
    for o in nodes() {
        for t in children(o, "trajectory") {
            states = states.saturating_add(children(t, "state").count());
            if states > MAX_STATES {
                return Err(element_error(
                    FORMAT,
                    t,
                    format!("the obstacles have more than {MAX_STATES} states"),
                ));
            }
        }
    }
    let mut out = Vec::new();
    for o in nodes() {
        if let Some(obstacle) = obstacle(o, lines, dropped)? {
            out.push(obstacle);
        }
    }
    Ok(out)
}

fn kind(node: Node) -> Result<String, ReadError> {
    let t = child(node, "type")
        .or_else(|| child(node, "obstacleType"))
        .ok_or_else(|| element_error(FORMAT, node, "has no <type>"))?;
    Ok(text(t).to_string())
}

fn obstacle(
    node: Node,
    lines: &Lines,
    dropped: &mut Vec<Dropped>,
) -> Result<Option<Obstacle>, ReadError> {
    let name = node.tag_name().name();
    let id = integer(FORMAT, node, "id", required_attr(FORMAT, node, "id")?)?;
    let dynamic = match name {
        "obstacle" => {
            let role = required_child(FORMAT, node, "role")?;
            match text(role) {
                "dynamic" => true,
                "static" => false,
                other => {
                    return Err(element_error(
                        FORMAT,
                        role,
                        format!("role `{other}` is neither `static` nor `dynamic`"),
                    ))
                }
            }
        }
        "dynamicObstacle" => true,
        "staticObstacle" | "environmentObstacle" => false,
        _ => {
            dropped.push(Dropped {
                element: name.to_string(),
                line: lines.of(node),
                reason: format!(
                    "phantom obstacle {id}: it has only a set-based prediction, which is not read"
                ),
            });
            return Ok(None);
        }
    };
    let kind = kind(node)?;
    let shape = single_shape(required_child(FORMAT, node, "shape")?)?;
    if name == "environmentObstacle" {
        // Buildings and the like: an outline, no states.
        return Ok(Some(Obstacle {
            id,
            kind,
            dynamic,
            shape,
            states: Vec::new(),
        }));
    }
    let mut states = vec![state(required_child(FORMAT, node, "initialState")?)?];
    if let Some(t) = child(node, "trajectory") {
        for s in children(t, "state") {
            let st = state(s)?;
            let last = states.last().map_or(i64::MIN, |p: &State| p.time_step);
            if st.time_step <= last {
                return Err(element_error(
                    FORMAT,
                    s,
                    format!(
                        "time step {} does not follow the previous state's {last}",
                        st.time_step
                    ),
                ));
            }
            states.push(st);
        }
    }
    if let Some(set) = child(node, "occupancySet") {
        dropped.push(Dropped {
            element: "occupancySet".into(),
            line: lines.of(set),
            reason: format!(
                "obstacle {id}: its {} occupancies (a set-based prediction) are not read",
                children(set, "occupancy").count()
            ),
        });
    }
    Ok(Some(Obstacle {
        id,
        kind,
        dynamic,
        shape,
        states,
    }))
}
