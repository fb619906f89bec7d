//! The CommonRoad scenario format (XML, versions 2018b and 2020a): the road network as a
//! [`LaneGraph`], the obstacles with their recorded states, the planning problems, and the
//! 2020a traffic signs, traffic lights and intersections.
//!
//! The version is the root's `commonRoadVersion`; 2018b and 2020a are read, other versions
//! are refused (their elements differ: 2017a has no `<point>` bounds, later versions split
//! the file). Both versions' obstacle elements (2018b `<obstacle>` with a `<role>`, 2020a
//! `<staticObstacle>`, `<dynamicObstacle>`, `<environmentObstacle>`) and speed limits
//! (2018b `<speedLimit>`, 2020a maximum speed signs) are read in either version.
//!
//! What is read approximately, or not at all, is said where it happens and, for whole
//! elements, listed in [`Scenario::dropped`]:
//! - a state given as intervals or as an area (a rectangle or circle, as the BMW recordings
//!   give) is read as the midpoints and the area's centre, with [`State::exact`] false;
//! - set-based predictions (`<occupancySet>`, phantom obstacles) are not read: dropped;
//! - references to traffic signs or lights the file does not hold: dropped;
//! - line markings, lanelet types and users, signal states, location and tags: ignored.
//!
//! References between lanelets that name a lanelet the file does not hold are refused (by
//! [`LaneGraph::new`], as [`ReadError::Graph`]); none of CommonRoad's own test scenarios has
//! one. Adjacency is taken as the file gives it, mutual or not.

mod network;
mod obstacles;
mod problems;
mod values;

use super::read::{element_error, number, parse_xml, required_attr};
use super::{LaneGraph, LaneletId, ReadError};
use crate::road::geometry::Point2;
use std::collections::HashMap;
use values::Lines;

const FORMAT: &str = "CommonRoad";
/// Most obstacles a file may hold.
pub const MAX_OBSTACLES: usize = 100_000;
/// Most trajectory states over all obstacles (some 100 bytes of memory each).
pub const MAX_STATES: usize = 10_000_000;
/// The versions read.
pub const VERSIONS: &[&str] = &["2018b", "2020a"];

/// A CommonRoad scenario.
#[derive(Debug, Clone)]
pub struct Scenario {
    pub benchmark_id: String,
    /// `2018b` or `2020a`.
    pub version: String,
    /// Duration of one time step, s (`timeStepSize`).
    pub time_step: f64,
    pub graph: LaneGraph,
    /// Dynamic, static and environment obstacles, in file order.
    pub obstacles: Vec<Obstacle>,
    pub problems: Vec<PlanningProblem>,
    pub intersections: Vec<Intersection>,
    pub traffic_signs: Vec<TrafficSign>,
    pub traffic_lights: Vec<TrafficLight>,
    /// The traffic signs each lanelet references (`trafficSignRef`), by sign id.
    pub lanelet_signs: HashMap<LaneletId, Vec<i64>>,
    /// The traffic lights each lanelet references (`trafficLightRef`), by light id.
    pub lanelet_lights: HashMap<LaneletId, Vec<i64>>,
    /// The elements the file holds that were not read, each with its reason, so that a user
    /// sees what a scenario lost.
    pub dropped: Vec<Dropped>,
}

/// An element of the file that was not read.
#[derive(Debug, Clone, PartialEq)]
pub struct Dropped {
    pub element: String,
    pub line: u32,
    pub reason: String,
}

/// An obstacle: a vehicle, pedestrian, parked car, building, ...
#[derive(Debug, Clone, PartialEq)]
pub struct Obstacle {
    pub id: i64,
    /// The file's type: `car`, `truck`, `bus`, `pedestrian`, `parkedVehicle`, `building`, ...
    pub kind: String,
    pub dynamic: bool,
    /// The outline in the obstacle's own frame (centred on its position, along its
    /// orientation), as the file gives it.
    pub shape: Shape,
    /// The initial state first, then the trajectory, by strictly increasing time step. Empty
    /// for an environment obstacle (a building), which has only an outline.
    pub states: Vec<State>,
}

/// An outline (m, rad).
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    Rectangle {
        length: f64,
        width: f64,
        centre: Point2<f64>,
        orientation: f64,
    },
    Circle {
        radius: f64,
        centre: Point2<f64>,
    },
    Polygon(Vec<Point2<f64>>),
}

/// A state of an obstacle or of the ego vehicle (SI units: m, rad, m/s, m/s², rad/s).
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    pub time_step: i64,
    pub position: Point2<f64>,
    pub orientation: f64,
    /// Optional in the format: CommonRoad's own feature files leave it out; every recorded
    /// state of the test scenarios has it.
    pub velocity: Option<f64>,
    pub acceleration: Option<f64>,
    pub yaw_rate: Option<f64>,
    pub slip_angle: Option<f64>,
    /// False when the file gave intervals or an area, read as their midpoints and centre.
    pub exact: bool,
}

/// An ego vehicle's task: from its initial state reach any of the goals.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanningProblem {
    pub id: i64,
    pub initial: State,
    /// Alternatives: reaching one is enough.
    pub goals: Vec<Goal>,
}

/// A goal state: the time window, and what else must hold then.
#[derive(Debug, Clone, PartialEq)]
pub struct Goal {
    /// First and last time step, inclusive.
    pub time_steps: (i64, i64),
    /// The union of these; empty: anywhere.
    pub areas: Vec<GoalArea>,
    /// m/s, inclusive.
    pub velocity: Option<(f64, f64)>,
    /// rad, inclusive.
    pub orientation: Option<(f64, f64)>,
}

/// A goal area (m, rad).
#[derive(Debug, Clone, PartialEq)]
pub enum GoalArea {
    Rectangle {
        centre: Point2<f64>,
        length: f64,
        width: f64,
        orientation: f64,
    },
    Circle {
        centre: Point2<f64>,
        radius: f64,
    },
    Polygon(Vec<Point2<f64>>),
    /// Any of these lanelets.
    Lanelets(Vec<LaneletId>),
}

/// A 2020a intersection.
#[derive(Debug, Clone, PartialEq)]
pub struct Intersection {
    pub id: i64,
    pub incomings: Vec<Incoming>,
    /// Lanelets crossing it (crosswalks).
    pub crossings: Vec<LaneletId>,
}

/// One approach into an intersection.
#[derive(Debug, Clone, PartialEq)]
pub struct Incoming {
    pub id: i64,
    pub lanelets: Vec<LaneletId>,
    pub successors_right: Vec<LaneletId>,
    pub successors_straight: Vec<LaneletId>,
    pub successors_left: Vec<LaneletId>,
    /// The incoming this one is to the left of (its traffic yields to this one's under the
    /// right-before-left rule).
    pub is_left_of: Option<i64>,
}

/// A traffic sign (2020a).
#[derive(Debug, Clone, PartialEq)]
pub struct TrafficSign {
    pub id: i64,
    pub position: Option<Point2<f64>>,
    pub elements: Vec<SignElement>,
    /// A sign that stands for a rule but not on the road (`<virtual>`).
    pub is_virtual: bool,
}

/// One sign on a post: its national id (`274`, `R2-1`, ...) and values (a maximum speed's in
/// m/s).
#[derive(Debug, Clone, PartialEq)]
pub struct SignElement {
    pub id: String,
    pub values: Vec<String>,
}

/// A traffic light (2020a).
#[derive(Debug, Clone, PartialEq)]
pub struct TrafficLight {
    pub id: i64,
    pub position: Option<Point2<f64>>,
    /// The phases in order, repeated.
    pub cycle: Vec<CyclePhase>,
    /// Time steps the cycle is shifted by.
    pub time_offset: i64,
    /// `right`, `straight`, `left`, `leftStraight`, `straightRight`, `leftRight`, `all`.
    pub direction: Option<String>,
    pub active: bool,
}

/// One phase of a traffic light's cycle.
#[derive(Debug, Clone, PartialEq)]
pub struct CyclePhase {
    /// `red`, `redYellow`, `yellow`, `green`, `inactive`.
    pub colour: String,
    /// Time steps.
    pub duration: i64,
}

impl Scenario {
    /// The time of step `step`, s.
    pub fn time_of(&self, step: i64) -> f64 {
        step as f64 * self.time_step
    }
}

impl Goal {
    /// Whether `p` lies in one of the goal's areas or on one of its lanelets (any point does
    /// when the goal names none). Time, velocity and orientation are the caller's to check.
    pub fn contains(&self, graph: &LaneGraph, p: Point2<f64>) -> bool {
        self.areas.is_empty() || self.areas.iter().any(|a| a.contains(graph, p))
    }
}

impl GoalArea {
    /// Whether `p` lies inside (boundary included).
    pub fn contains(&self, graph: &LaneGraph, p: Point2<f64>) -> bool {
        match self {
            GoalArea::Rectangle {
                centre,
                length,
                width,
                orientation,
            } => {
                let d = p - centre;
                let (s, c) = orientation.sin_cos();
                let along = d.x * c + d.y * s;
                let across = -d.x * s + d.y * c;
                along.abs() <= length / 2.0 && across.abs() <= width / 2.0
            }
            GoalArea::Circle { centre, radius } => (p - centre).norm() <= *radius,
            GoalArea::Polygon(ring) => in_polygon(ring.iter(), p),
            GoalArea::Lanelets(ids) => ids.iter().filter_map(|id| graph.get(*id)).any(|l| {
                let left = l.left.points().iter();
                let right = l.right.points().iter().rev();
                in_polygon(left.chain(right), p)
            }),
        }
    }
}

/// Even-odd rule over the closed ring of `ring`'s points.
fn in_polygon<'a>(ring: impl Iterator<Item = &'a Point2<f64>> + Clone, p: Point2<f64>) -> bool {
    let mut inside = false;
    let next = ring.clone().skip(1).chain(ring.clone().take(1));
    for (a, b) in ring.zip(next) {
        if (a.y > p.y) != (b.y > p.y) {
            let x = a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x);
            if p.x < x {
                inside = !inside;
            }
        }
    }
    inside
}

/// Reads a CommonRoad 2018b or 2020a scenario.
pub fn parse(text: &str) -> Result<Scenario, ReadError> {
    let doc = parse_xml(FORMAT, text)?;
    let root = doc.root_element();
    if !root.has_tag_name("commonRoad") {
        return Err(element_error(
            FORMAT,
            root,
            "the root element is not <commonRoad>",
        ));
    }
    let version = required_attr(FORMAT, root, "commonRoadVersion")?;
    if !VERSIONS.contains(&version) {
        return Err(element_error(
            FORMAT,
            root,
            format!(
                "commonRoadVersion `{version}` is not read (versions read: {})",
                VERSIONS.join(", ")
            ),
        ));
    }
    let time_step = number(
        FORMAT,
        root,
        "timeStepSize",
        required_attr(FORMAT, root, "timeStepSize")?,
    )?;
    if time_step <= 0.0 {
        return Err(element_error(
            FORMAT,
            root,
            format!("timeStepSize {time_step} is not > 0"),
        ));
    }
    let benchmark_id = root.attribute("benchmarkID").unwrap_or("").to_string();
    let lines = Lines::new(text);
    let mut dropped = Vec::new();
    let net = network::read(root, &lines, &mut dropped)?;
    let obstacles = obstacles::read(root, &lines, &mut dropped)?;
    let graph = LaneGraph::new(net.specs).map_err(|source| ReadError::Graph {
        format: FORMAT,
        source,
    })?;
    let problems = problems::read(root, &graph)?;
    Ok(Scenario {
        benchmark_id,
        version: version.to_string(),
        time_step,
        graph,
        obstacles,
        problems,
        intersections: net.intersections,
        traffic_signs: net.signs,
        traffic_lights: net.lights,
        lanelet_signs: net.sign_refs,
        lanelet_lights: net.light_refs,
        dropped,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polygon_and_rectangle_membership() {
        let sq = [
            Point2::new(0.0, 0.0),
            Point2::new(2.0, 0.0),
            Point2::new(2.0, 2.0),
            Point2::new(0.0, 2.0),
        ];
        assert!(in_polygon(sq.iter(), Point2::new(1.0, 1.0)));
        assert!(!in_polygon(sq.iter(), Point2::new(3.0, 1.0)));
        let rect = GoalArea::Rectangle {
            centre: Point2::new(10.0, 0.0),
            length: 4.0,
            width: 2.0,
            orientation: std::f64::consts::FRAC_PI_2,
        };
        let g = LaneGraph::new(vec![crate::map::LaneletSpec::new(
            1,
            vec![Point2::new(0.0, 1.0), Point2::new(5.0, 1.0)],
            vec![Point2::new(0.0, -1.0), Point2::new(5.0, -1.0)],
        )])
        .unwrap();
        // Turned a quarter: 4 m along y, 2 m along x.
        assert!(rect.contains(&g, Point2::new(10.5, 1.9)));
        assert!(!rect.contains(&g, Point2::new(11.5, 0.0)));
        let lane = GoalArea::Lanelets(vec![LaneletId(1)]);
        assert!(lane.contains(&g, Point2::new(2.0, 0.5)));
        assert!(!lane.contains(&g, Point2::new(2.0, 1.5)));
    }

    #[test]
    fn lines_are_found_by_offset() {
        let text = "<a>\n<b/>\n\n<c/></a>";
        let doc = roxmltree::Document::parse(text).unwrap();
        let lines = Lines::new(text);
        let c = doc.descendants().find(|n| n.has_tag_name("c")).unwrap();
        assert_eq!(lines.of(c), 4);
        assert_eq!(lines.of(doc.root_element()), 1);
    }
}
