//! Junctions whose vehicles follow fixed routes as 1-D paths: the paper's 4-way intersection
//! with one lane per direction (right-hand traffic, [`Intersection::new`]) and any junction of
//! a map ([`Intersection::from_routes`], built by the map module from a lane graph).
//!
//! A vehicle on a route is a point mass moving along its path. Two routes *conflict* where
//! their centre lines come closer than `conflict_distance`; the conflict zone is the station
//! interval on each route where that happens (shared approach lanes count: a follower can run
//! into its leader). Where the junction has rules, each pair of crossing routes also says who
//! gives way ([`Intersection::gives_way`]); the paper's intersection has none (the vehicles
//! settle the order among themselves).

use super::geometry::{Isometry2, Point2, Vector2};
use super::path::{Path, Piece};
use crate::error::GeometryError;
use serde::{Deserialize, Serialize};
use std::f64::consts::{FRAC_PI_2, PI};
use std::sync::Arc;

/// Where a vehicle enters from (it drives away from this side towards the centre).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Approach {
    South,
    West,
    North,
    East,
}

/// What a vehicle does at the centre.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Turn {
    Straight,
    Left,
    Right,
}

impl Approach {
    pub const ALL: [Approach; 4] = [
        Approach::South,
        Approach::West,
        Approach::North,
        Approach::East,
    ];
    /// Heading of a vehicle entering from this side, rad.
    fn heading_in(self) -> f64 {
        match self {
            Approach::South => FRAC_PI_2,
            Approach::West => 0.0,
            Approach::North => -FRAC_PI_2,
            Approach::East => PI,
        }
    }
    fn index(self) -> usize {
        self as usize
    }
    pub fn name(self) -> &'static str {
        match self {
            Approach::South => "south",
            Approach::West => "west",
            Approach::North => "north",
            Approach::East => "east",
        }
    }
}

impl Turn {
    pub const ALL: [Turn; 3] = [Turn::Straight, Turn::Left, Turn::Right];
    pub fn name(self) -> &'static str {
        match self {
            Turn::Straight => "straight",
            Turn::Left => "left",
            Turn::Right => "right",
        }
    }
}

/// Speed at or below which a vehicle that must give way counts as waiting, m/s.
pub const WAITING: f64 = 0.5;

/// A fixed route through the intersection.
#[derive(Debug, Clone, PartialEq)]
pub struct Route {
    index: usize,
    name: String,
    /// The approach lane, numbered within the intersection: routes with the same approach
    /// share their path up to `box_entry` (same start, same stations), so a vehicle on one
    /// can follow a vehicle on another.
    pub approach: usize,
    pub path: Path,
    /// Station where the route enters the intersection box, m.
    pub box_entry: f64,
    /// Station where it leaves the box, m.
    pub box_exit: f64,
}

impl Route {
    /// Stable index of this route within its intersection (on the paper's intersection
    /// approach-major: `approach * 3 + turn`).
    pub fn index(&self) -> usize {
        self.index
    }
    /// Name such as `south_left` (a map junction's: its lanelets, `101-205-310`).
    pub fn name(&self) -> String {
        self.name.clone()
    }
}

/// A route to build an intersection from ([`Intersection::from_routes`]).
#[derive(Debug, Clone, PartialEq)]
pub struct RouteSpec {
    pub name: String,
    /// Routes with equal `approach` must share their path up to `box_entry`.
    pub approach: usize,
    pub path: Path,
    /// Stations where the route enters and leaves the junction, m.
    pub box_entry: f64,
    pub box_exit: f64,
}

/// Who goes first where two routes cross, as a junction's rules say.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RightOfWay {
    /// The first route of the pair goes first; the second gives way.
    First,
    /// The second goes first.
    Second,
}

/// Where two routes come close: the station interval on each.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConflictZone {
    /// Interval on the first route, m.
    pub a: (f64, f64),
    /// Interval on the second route, m.
    pub b: (f64, f64),
}

impl ConflictZone {
    fn swapped(self) -> Self {
        Self {
            a: self.b,
            b: self.a,
        }
    }
}

/// Intersection geometry and its routes.
#[derive(Debug, Clone, PartialEq)]
pub struct Intersection {
    center: Point2<f64>,
    lane_width: f64,
    approach_length: f64,
    exit_length: f64,
    conflict_distance: f64,
    routes: Vec<Arc<Route>>,
    conflicts: Vec<Option<ConflictZone>>,
    /// `[a * n + b]`: whether route `a` gives way to route `b` (None: no rule between them).
    gives_way: Vec<Option<bool>>,
}

impl Intersection {
    /// Builds the 12 routes and their pairwise conflict zones.
    ///
    /// `approach_length` is the length of each approach lane before the box (routes start
    /// there), `exit_length` the length after it; `conflict_distance` the centre-line distance
    /// below which two routes conflict (about a vehicle width plus margin).
    pub fn new(
        center: (f64, f64),
        lane_width: f64,
        approach_length: f64,
        exit_length: f64,
        conflict_distance: f64,
    ) -> Result<Self, GeometryError> {
        for (field, v) in [
            ("lane_width", lane_width),
            ("approach_length", approach_length),
            ("exit_length", exit_length),
            ("conflict_distance", conflict_distance),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(GeometryError::BadParameter {
                    field,
                    expected: "finite and > 0 m",
                    value: v,
                });
            }
        }
        for (field, v) in [("center.x", center.0), ("center.y", center.1)] {
            if !v.is_finite() {
                return Err(GeometryError::BadParameter {
                    field,
                    expected: "finite",
                    value: v,
                });
            }
        }
        let w = lane_width;
        let mut routes = Vec::with_capacity(12);
        for approach in Approach::ALL {
            for turn in Turn::ALL {
                // Built for the south approach (driving north), then rotated.
                let rot = approach.heading_in() - FRAC_PI_2;
                let south_start = Point2::new(w / 2.0, -w - approach_length);
                let frame = Isometry2::new(Vector2::new(center.0, center.1), rot);
                let start = frame * south_start;
                let (pieces, box_len) = match turn {
                    Turn::Straight => (
                        vec![Piece::Line {
                            length: approach_length + 2.0 * w + exit_length,
                        }],
                        2.0 * w,
                    ),
                    Turn::Right => {
                        let arc = PI * w / 4.0;
                        (
                            vec![
                                Piece::Line {
                                    length: approach_length,
                                },
                                Piece::Arc {
                                    length: arc,
                                    curvature: -2.0 / w,
                                },
                                Piece::Line {
                                    length: exit_length + w / 2.0,
                                },
                            ],
                            arc + w / 2.0,
                        )
                    }
                    Turn::Left => {
                        let arc = PI * 3.0 * w / 4.0;
                        (
                            vec![
                                Piece::Line {
                                    length: approach_length,
                                },
                                Piece::Arc {
                                    length: arc,
                                    curvature: 2.0 / (3.0 * w),
                                },
                                Piece::Line {
                                    length: exit_length,
                                },
                            ],
                            arc,
                        )
                    }
                };
                routes.push(RouteSpec {
                    name: format!("{}_{}", approach.name(), turn.name()),
                    approach: approach.index(),
                    path: Path::new(start, approach.heading_in(), pieces),
                    box_entry: approach_length,
                    box_exit: approach_length + box_len,
                });
            }
        }
        Self::from_routes(
            center,
            lane_width,
            approach_length,
            exit_length,
            conflict_distance,
            routes,
        )
    }

    /// An intersection of any routes: their pairwise conflict zones computed as for the
    /// paper's. `lane_width`, `approach_length` and `exit_length` describe it for drawing and
    /// for placing vehicles (the shortest approach and exit of its routes).
    pub fn from_routes(
        center: (f64, f64),
        lane_width: f64,
        approach_length: f64,
        exit_length: f64,
        conflict_distance: f64,
        specs: Vec<RouteSpec>,
    ) -> Result<Self, GeometryError> {
        if specs.is_empty() {
            return Err(GeometryError::BadParameter {
                field: "routes",
                expected: "at least one route",
                value: 0.0,
            });
        }
        for r in &specs {
            let len = r.path.length();
            if !(0.0 <= r.box_entry && r.box_entry <= r.box_exit && r.box_exit <= len) {
                return Err(GeometryError::BadParameter {
                    field: "routes.box_entry",
                    expected: "0 <= box entry <= box exit <= route length",
                    value: r.box_entry,
                });
            }
        }
        let routes: Vec<Arc<Route>> = specs
            .into_iter()
            .enumerate()
            .map(|(index, r)| {
                Arc::new(Route {
                    index,
                    name: r.name,
                    approach: r.approach,
                    path: r.path,
                    box_entry: r.box_entry,
                    box_exit: r.box_exit,
                })
            })
            .collect();
        let n = routes.len();
        let mut conflicts = vec![None; n * n];
        for a in 0..n {
            for b in a..n {
                let z = if a == b {
                    let len = routes[a].path.length();
                    Some(ConflictZone {
                        a: (0.0, len),
                        b: (0.0, len),
                    })
                } else {
                    zone(&routes[a].path, &routes[b].path, conflict_distance)
                };
                conflicts[a * n + b] = z;
                conflicts[b * n + a] = z.map(ConflictZone::swapped);
            }
        }
        Ok(Self {
            center: Point2::new(center.0, center.1),
            lane_width,
            approach_length,
            exit_length,
            conflict_distance,
            routes,
            conflicts,
            gives_way: vec![None; n * n],
        })
    }

    /// The same intersection with its rules: `(a, b, who)` for each pair of route indices
    /// whose order the rules fix. Pairs that do not conflict, or name an unknown route, are
    /// ignored (a rule about routes that never meet changes nothing).
    pub fn with_right_of_way(mut self, rules: &[(usize, usize, RightOfWay)]) -> Self {
        let n = self.routes.len();
        for &(a, b, who) in rules {
            if a >= n || b >= n || a == b || self.conflicts[a * n + b].is_none() {
                continue;
            }
            let a_yields = who == RightOfWay::Second;
            self.gives_way[a * n + b] = Some(a_yields);
            self.gives_way[b * n + a] = Some(!a_yields);
        }
        self
    }

    /// The same intersection with its routes renamed, `names[i]` for route `i` (e.g. a map
    /// junction's routes by compass side and turn, as the map module names them, so that a
    /// scenario written for the paper's intersection names them). Geometry,
    /// conflicts and rules are unchanged. Refuses a list of another length, an empty name or a
    /// name given twice.
    pub fn with_route_names(mut self, names: &[String]) -> Result<Self, GeometryError> {
        if names.len() != self.routes.len() {
            return Err(GeometryError::BadParameter {
                field: "routes.names",
                expected: "one name per route",
                value: names.len() as f64,
            });
        }
        let mut seen = std::collections::HashSet::new();
        for n in names {
            if n.is_empty() || !seen.insert(n.as_str()) {
                return Err(GeometryError::DuplicateRoute(n.clone()));
            }
        }
        for (r, n) in self.routes.iter_mut().zip(names) {
            Arc::make_mut(r).name = n.clone();
        }
        Ok(self)
    }

    /// Whether a vehicle on `a` must give way to one on `b` (Some(false): `b` gives way to
    /// it; None: the junction has no rule for them).
    pub fn gives_way(&self, a: &Route, b: &Route) -> Option<bool> {
        self.gives_way
            .get(a.index() * self.routes.len() + b.index())
            .copied()
            .flatten()
    }

    /// Whether of two vehicles, on `a` at station `sa` with speed `va` and on `b`, one must
    /// give way to the other and is waiting to: at most [`WAITING`] m/s, its centre before
    /// the conflict. Symmetric in the two vehicles.
    #[allow(clippy::too_many_arguments)]
    pub fn waits_to_give_way(
        &self,
        a: &Route,
        sa: f64,
        va: f64,
        b: &Route,
        sb: f64,
        vb: f64,
    ) -> bool {
        let Some(z) = self.conflict(a, b) else {
            return false;
        };
        match self.gives_way(a, b) {
            Some(true) => va <= WAITING && sa < z.a.0,
            Some(false) => vb <= WAITING && sb < z.b.0,
            None => false,
        }
    }

    /// Whether any pair of routes has a rule.
    pub fn has_rules(&self) -> bool {
        self.gives_way.iter().any(Option::is_some)
    }

    pub fn center(&self) -> (f64, f64) {
        (self.center.x, self.center.y)
    }
    pub fn lane_width(&self) -> f64 {
        self.lane_width
    }
    pub fn approach_length(&self) -> f64 {
        self.approach_length
    }
    pub fn exit_length(&self) -> f64 {
        self.exit_length
    }
    pub fn conflict_distance(&self) -> f64 {
        self.conflict_distance
    }
    pub fn routes(&self) -> &[Arc<Route>] {
        &self.routes
    }

    /// The paper intersection's route from `approach` turning `turn` (None on an
    /// intersection built otherwise).
    pub fn route(&self, approach: Approach, turn: Turn) -> Option<Arc<Route>> {
        self.route_by_name(&format!("{}_{}", approach.name(), turn.name()))
            .ok()
    }

    /// Looks a route up by name (`south_straight`, `east_left`, ...).
    pub fn route_by_name(&self, name: &str) -> Result<Arc<Route>, GeometryError> {
        self.routes
            .iter()
            .find(|r| r.name() == name)
            .cloned()
            .ok_or_else(|| GeometryError::UnknownRoute(name.to_string()))
    }

    /// Conflict zone between two routes of this intersection (symmetric: swapping the routes
    /// swaps the intervals).
    pub fn conflict(&self, a: &Route, b: &Route) -> Option<ConflictZone> {
        self.conflicts[a.index() * self.routes.len() + b.index()]
    }

    /// The symmetric conflict predicate of the paper's inverse-distance cost: the two vehicles'
    /// routes conflict and neither has yet cleared its conflict zone (by `clearance` m past its
    /// end), so their planned trajectories can still meet.
    pub fn in_conflict(&self, a: &Route, s_a: f64, b: &Route, s_b: f64, clearance: f64) -> bool {
        match self.conflict(a, b) {
            None => false,
            Some(z) => s_a <= z.a.1 + clearance && s_b <= z.b.1 + clearance,
        }
    }
}

/// Station intervals where two paths come within `dist` of each other.
fn zone(a: &Path, b: &Path, dist: f64) -> Option<ConflictZone> {
    const STEP: f64 = 0.25;
    let sample = |p: &Path| -> Vec<(f64, Point2<f64>)> {
        let n = (p.length() / STEP).ceil() as usize;
        (0..=n)
            .map(|k| {
                let s = (k as f64 * STEP).min(p.length());
                (s, p.pose(s).position())
            })
            .collect()
    };
    let (sa, sb) = (sample(a), sample(b));
    let mut za = (f64::INFINITY, f64::NEG_INFINITY);
    let mut zb = (f64::INFINITY, f64::NEG_INFINITY);
    let d2 = dist * dist;
    for &(s1, p1) in &sa {
        for &(s2, p2) in &sb {
            if (p1 - p2).norm_squared() < d2 {
                za = (za.0.min(s1), za.1.max(s1));
                zb = (zb.0.min(s2), zb.1.max(s2));
            }
        }
    }
    (za.0 <= za.1).then_some(ConflictZone { a: za, b: zb })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn default() -> Intersection {
        Intersection::new((0.0, 0.0), 5.0, 40.0, 40.0, 2.5).unwrap()
    }

    #[test]
    fn routes_end_in_the_right_lanes() {
        let ix = default();
        let r = ix.route(Approach::South, Turn::Right).unwrap();
        let end = r.path.pose(r.path.length());
        assert!((end.y - -2.5).abs() < 1e-9 && end.x > 40.0, "{end:?}");
        let l = ix.route(Approach::South, Turn::Left).unwrap();
        let end = l.path.pose(l.path.length());
        assert!((end.y - 2.5).abs() < 1e-9 && end.x < -40.0, "{end:?}");
        let w = ix.route(Approach::West, Turn::Straight).unwrap();
        let start = w.path.pose(0.0);
        assert!((start.y - -2.5).abs() < 1e-9 && (start.x - -45.0).abs() < 1e-9);
    }

    #[test]
    fn conflicts_are_symmetric_and_sensible() {
        let ix = default();
        let s = ix.route(Approach::South, Turn::Straight).unwrap();
        let n = ix.route(Approach::North, Turn::Straight).unwrap();
        let w = ix.route(Approach::West, Turn::Straight).unwrap();
        let sl = ix.route(Approach::South, Turn::Left).unwrap();
        assert!(
            ix.conflict(&s, &n).is_none(),
            "opposite straights do not meet"
        );
        let z = ix.conflict(&s, &w).unwrap();
        let zr = ix.conflict(&w, &s).unwrap();
        assert_eq!(z.a, zr.b);
        assert!(z.a.0 >= 39.0 && z.a.1 <= 46.0, "{z:?}");
        assert!(
            ix.conflict(&sl, &n).is_some(),
            "left turn crosses the oncoming straight"
        );
        assert!(ix.conflict(&s, &sl).is_some(), "shared approach lane");
        assert!(ix.route_by_name("south_sideways").is_err());
    }
}
