//! Planning problems: the ego vehicle's exact initial state and its goal states (a time
//! window, and optionally areas or lanelets, a velocity and an orientation interval).

use super::obstacles::state;
use super::values::{exact_or_interval, shape, time_interval};
use super::{Goal, GoalArea, PlanningProblem, FORMAT};
use crate::map::read::{child, children, element_error, integer, required_attr, required_child};
use crate::map::{LaneGraph, LaneletId, ReadError};
use roxmltree::Node;

/// Most planning problems and goal states read (a file holds a few).
const MAX_GOALS: usize = 10_000;

pub(super) fn read(root: Node, graph: &LaneGraph) -> Result<Vec<PlanningProblem>, ReadError> {
    if let Some(over) = children(root, "planningProblem").nth(MAX_GOALS) {
        return Err(element_error(
            FORMAT,
            over,
            format!("the file has more than {MAX_GOALS} planning problems"),
        ));
    }
    children(root, "planningProblem")
        .map(|p| problem(p, graph))
        .collect()
}

fn problem(node: Node, graph: &LaneGraph) -> Result<PlanningProblem, ReadError> {
    let id = integer(FORMAT, node, "id", required_attr(FORMAT, node, "id")?)?;
    let init = required_child(FORMAT, node, "initialState")?;
    let initial = state(init)?;
    if !initial.exact {
        return Err(element_error(
            FORMAT,
            init,
            "a planning problem's initial state must be exact (a point and exact values)",
        ));
    }
    if initial.velocity.is_none() {
        return Err(element_error(FORMAT, init, "has no <velocity>"));
    }
    if let Some(over) = children(node, "goalState").nth(MAX_GOALS) {
        return Err(element_error(
            FORMAT,
            over,
            format!("more than {MAX_GOALS} goal states"),
        ));
    }
    let goals = children(node, "goalState")
        .map(|g| goal(g, graph))
        .collect::<Result<Vec<_>, _>>()?;
    if goals.is_empty() {
        return Err(element_error(FORMAT, node, "has no <goalState>"));
    }
    Ok(PlanningProblem { id, initial, goals })
}

fn goal(node: Node, graph: &LaneGraph) -> Result<Goal, ReadError> {
    let time_steps = time_interval(required_child(FORMAT, node, "time")?)?;
    let mut areas = Vec::new();
    if let Some(p) = child(node, "position") {
        let mut lanelets = Vec::new();
        for c in p.children().filter(Node::is_element) {
            if c.has_tag_name("lanelet") {
                let id = LaneletId(integer(FORMAT, c, "ref", required_attr(FORMAT, c, "ref")?)?);
                if graph.get(id).is_none() {
                    return Err(element_error(
                        FORMAT,
                        c,
                        format!("names lanelet {id}, which the file does not hold"),
                    ));
                }
                lanelets.push(id);
            } else {
                areas.push(GoalArea::from(shape(c)?));
            }
        }
        if !lanelets.is_empty() {
            areas.push(GoalArea::Lanelets(lanelets));
        }
        if areas.is_empty() {
            return Err(element_error(FORMAT, p, "holds no area and no lanelet"));
        }
    }
    let range = |name: &str| -> Result<Option<(f64, f64)>, ReadError> {
        child(node, name)
            .map(|c| exact_or_interval(c).map(|v| v.range()))
            .transpose()
    };
    Ok(Goal {
        time_steps,
        areas,
        velocity: range("velocity")?,
        orientation: range("orientation")?,
    })
}
