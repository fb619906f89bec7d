//! The small building blocks every part of a CommonRoad file is written in: points, exact or
//! interval values, time steps, shapes, and the line of an element found by binary search
//! (so that recording many dropped elements stays linear in the file's size).

use super::{GoalArea, Shape, FORMAT};
use crate::map::read::{child, children, element_error, integer, number, required_child};
use crate::map::ReadError;
use crate::road::geometry::Point2;
use roxmltree::Node;

/// Byte offsets of the line starts of a text, for the line of an element in O(log n).
pub(super) struct Lines(Vec<usize>);

impl Lines {
    pub(super) fn new(text: &str) -> Self {
        let mut starts = vec![0];
        starts.extend(text.match_indices('\n').map(|(k, _)| k + 1));
        Self(starts)
    }

    /// The line (from 1) `node` starts on.
    pub(super) fn of(&self, node: Node) -> u32 {
        let at = node.range().start;
        let line = self.0.partition_point(|&s| s <= at);
        u32::try_from(line).unwrap_or(u32::MAX)
    }
}

/// The text of `node`, trimmed.
pub(super) fn text<'a>(node: Node<'a, '_>) -> &'a str {
    node.text().unwrap_or("").trim()
}

/// A `<point>` (or `<center>`): `<x>`, `<y>`, an optional `<z>` ignored (the lane graph is
/// planar).
pub(super) fn point(node: Node) -> Result<Point2<f64>, ReadError> {
    let x = required_child(FORMAT, node, "x")?;
    let y = required_child(FORMAT, node, "y")?;
    Ok(Point2::new(
        number(FORMAT, x, "x", text(x))?,
        number(FORMAT, y, "y", text(y))?,
    ))
}

/// The `<point>` children of `node`.
pub(super) fn points(node: Node) -> Result<Vec<Point2<f64>>, ReadError> {
    children(node, "point").map(point).collect()
}

/// A number from the text of `node`.
pub(super) fn value(node: Node) -> Result<f64, ReadError> {
    number(FORMAT, node, node.tag_name().name(), text(node))
}

/// An `<exact>` value, or the interval `<intervalStart>`, `<intervalEnd>` of `node`.
pub(super) enum Value {
    Exact(f64),
    Interval(f64, f64),
}

impl Value {
    /// The value, or the midpoint of the interval (with `false`: not exact).
    pub(super) fn centre(&self) -> (f64, bool) {
        match *self {
            Value::Exact(v) => (v, true),
            Value::Interval(a, b) => ((a + b) / 2.0, false),
        }
    }

    /// The value as an interval (an exact value is an interval of width zero).
    pub(super) fn range(&self) -> (f64, f64) {
        match *self {
            Value::Exact(v) => (v, v),
            Value::Interval(a, b) => (a, b),
        }
    }
}

pub(super) fn exact_or_interval(node: Node) -> Result<Value, ReadError> {
    if let Some(e) = child(node, "exact") {
        return Ok(Value::Exact(value(e)?));
    }
    match (child(node, "intervalStart"), child(node, "intervalEnd")) {
        (Some(a), Some(b)) => {
            let (a, b) = (value(a)?, value(b)?);
            if a > b {
                return Err(element_error(
                    FORMAT,
                    node,
                    format!("interval starts at {a}, after its end {b}"),
                ));
            }
            Ok(Value::Interval(a, b))
        }
        _ => Err(element_error(
            FORMAT,
            node,
            "has neither <exact> nor <intervalStart> and <intervalEnd>",
        )),
    }
}

/// The optional child `name` of `node` as an exact or interval value.
pub(super) fn optional_value(node: Node, name: &str) -> Result<Option<Value>, ReadError> {
    child(node, name).map(exact_or_interval).transpose()
}

fn step(node: Node) -> Result<i64, ReadError> {
    integer(FORMAT, node, node.tag_name().name(), text(node))
}

/// An exact time step (`<time><exact>`).
pub(super) fn exact_time(node: Node) -> Result<i64, ReadError> {
    match child(node, "exact") {
        Some(e) => step(e),
        None => Err(element_error(
            FORMAT,
            node,
            "has no <exact> time step (a state's time must be exact)",
        )),
    }
}

/// A time interval (`<intervalStart>`, `<intervalEnd>`; an `<exact>` step is an interval of
/// one step).
pub(super) fn time_interval(node: Node) -> Result<(i64, i64), ReadError> {
    if let Some(e) = child(node, "exact") {
        let t = step(e)?;
        return Ok((t, t));
    }
    let a = step(required_child(FORMAT, node, "intervalStart")?)?;
    let b = step(required_child(FORMAT, node, "intervalEnd")?)?;
    if a > b {
        return Err(element_error(
            FORMAT,
            node,
            format!("time interval starts at step {a}, after its end {b}"),
        ));
    }
    Ok((a, b))
}

fn positive(node: Node, name: &str) -> Result<f64, ReadError> {
    let c = required_child(FORMAT, node, name)?;
    let v = value(c)?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(element_error(FORMAT, c, format!("{name} {v} is not > 0")))
    }
}

fn centre(node: Node) -> Result<Point2<f64>, ReadError> {
    child(node, "center").map_or(Ok(Point2::origin()), point)
}

/// A `<rectangle>`, `<circle>` or `<polygon>` element (centre and orientation default to 0,
/// as the format says).
pub(super) fn shape(node: Node) -> Result<Shape, ReadError> {
    match node.tag_name().name() {
        "rectangle" => {
            let orientation = child(node, "orientation").map_or(Ok(0.0), value)?;
            Ok(Shape::Rectangle {
                length: positive(node, "length")?,
                width: positive(node, "width")?,
                centre: centre(node)?,
                orientation,
            })
        }
        "circle" => Ok(Shape::Circle {
            radius: positive(node, "radius")?,
            centre: centre(node)?,
        }),
        "polygon" => {
            let pts = points(node)?;
            if pts.len() < 3 {
                return Err(element_error(
                    FORMAT,
                    node,
                    format!("has {} point(s); a polygon needs at least 3", pts.len()),
                ));
            }
            Ok(Shape::Polygon(pts))
        }
        other => Err(element_error(
            FORMAT,
            node,
            format!("unknown shape <{other}> (rectangle, circle or polygon)"),
        )),
    }
}

/// The one shape inside a `<shape>` element. A group of several shapes is refused: the
/// obstacle model has one outline.
pub(super) fn single_shape(node: Node) -> Result<Shape, ReadError> {
    let mut inner = node.children().filter(Node::is_element);
    let first = inner
        .next()
        .ok_or_else(|| element_error(FORMAT, node, "holds no rectangle, circle or polygon"))?;
    if let Some(second) = inner.next() {
        return Err(element_error(
            FORMAT,
            second,
            "a shape group (several shapes in one <shape>) is not read",
        ));
    }
    shape(first)
}

impl From<Shape> for GoalArea {
    fn from(s: Shape) -> Self {
        match s {
            Shape::Rectangle {
                length,
                width,
                centre,
                orientation,
            } => GoalArea::Rectangle {
                centre,
                length,
                width,
                orientation,
            },
            Shape::Circle { radius, centre } => GoalArea::Circle { centre, radius },
            Shape::Polygon(p) => GoalArea::Polygon(p),
        }
    }
}
