//! A 4-way intersection with one lane per direction (right-hand traffic) and fixed routes.
//!
//! Each approach offers three routes (straight, left, right); a vehicle on a route is a 1-D
//! point mass moving along its path. Two routes *conflict* where their centre lines come
//! closer than `conflict_distance`; the conflict zone is the station interval on each route
//! where that happens (shared approach lanes count: a follower can run into its leader).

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
    fn index(self) -> usize {
        self as usize
    }
    pub fn name(self) -> &'static str {
        match self {
            Turn::Straight => "straight",
            Turn::Left => "left",
            Turn::Right => "right",
        }
    }
}

/// A fixed route through the intersection.
#[derive(Debug, Clone, PartialEq)]
pub struct Route {
    pub approach: Approach,
    pub turn: Turn,
    pub path: Path,
    /// Station where the route enters the intersection box, m.
    pub box_entry: f64,
    /// Station where it leaves the box, m.
    pub box_exit: f64,
}

impl Route {
    /// Stable index of this route within its intersection (approach-major).
    pub fn index(&self) -> usize {
        self.approach.index() * 3 + self.turn.index()
    }
    /// Name such as `south_left`.
    pub fn name(&self) -> String {
        format!("{}_{}", self.approach.name(), self.turn.name())
    }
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
                routes.push(Arc::new(Route {
                    approach,
                    turn,
                    path: Path::new(start, approach.heading_in(), pieces),
                    box_entry: approach_length,
                    box_exit: approach_length + box_len,
                }));
            }
        }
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
        })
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

    pub fn route(&self, approach: Approach, turn: Turn) -> Arc<Route> {
        self.routes[approach.index() * 3 + turn.index()].clone()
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

    /// Centre of the central box, m.
    pub fn center_point(&self) -> Point2<f64> {
        self.center
    }

    /// True when `(x, y)` lies inside the central box.
    pub fn in_box(&self, x: f64, y: f64) -> bool {
        let off = Point2::new(x, y) - self.center;
        off.x.abs() <= self.lane_width && off.y.abs() <= self.lane_width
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
        let r = ix.route(Approach::South, Turn::Right);
        let end = r.path.pose(r.path.length());
        assert!((end.y - -2.5).abs() < 1e-9 && end.x > 40.0, "{end:?}");
        let l = ix.route(Approach::South, Turn::Left);
        let end = l.path.pose(l.path.length());
        assert!((end.y - 2.5).abs() < 1e-9 && end.x < -40.0, "{end:?}");
        let w = ix.route(Approach::West, Turn::Straight);
        let start = w.path.pose(0.0);
        assert!((start.y - -2.5).abs() < 1e-9 && (start.x - -45.0).abs() < 1e-9);
    }

    #[test]
    fn conflicts_are_symmetric_and_sensible() {
        let ix = default();
        let s = ix.route(Approach::South, Turn::Straight);
        let n = ix.route(Approach::North, Turn::Straight);
        let w = ix.route(Approach::West, Turn::Straight);
        let sl = ix.route(Approach::South, Turn::Left);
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
