//! A multi-lane highway laid along a reference line (its right edge).
//!
//! Coordinates follow the paper: `y = 0` is the right road edge and the road spans
//! `0 <= d <= lanes * lane_width` to its left. Lanes are indexed from 0 (rightmost, the
//! paper's "lane 1"). On curved segments the station `s` runs along the right edge and
//! `d` is measured along the normal, so the paper's longitudinal/lateral distances become
//! station/offset differences.

use super::geometry::{left_normal, Point2};
use super::path::{Path, Piece, ProjectionHint};
use crate::error::GeometryError;
use serde::{Deserialize, Serialize};

/// One stretch of road: straight when `curvature == 0`, else a circular arc
/// (curvature in 1/m, positive turning left) of the right edge.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Segment {
    /// Length along the right edge, m.
    pub length: f64,
    /// Curvature of the right edge, 1/m (0 = straight, > 0 turns left).
    #[serde(default)]
    pub curvature: f64,
}

/// A pose expressed in the road frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrenetPose {
    /// Station along the right edge, m.
    pub s: f64,
    /// Lateral offset to the left of the right edge, m.
    pub d: f64,
    /// Road heading at `s`, rad.
    pub road_heading: f64,
    /// Curvature of the right edge at `s`, 1/m.
    pub curvature: f64,
}

/// Where one lane of a highway exists: an open station interval `[from, to]` along the right
/// edge (`from` may be `-inf`, `to` `+inf` where the lane runs past the road's ends). A lane
/// with no extents exists along the whole road, as every lane of the paper's roads does; a
/// map's carriageway gives extents to the lanes that start or end along it (an on-ramp's
/// acceleration lane, a lane drop).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LaneExtent {
    /// Lane index, 0 = rightmost.
    pub lane: usize,
    /// First station of the lane, m.
    pub from: f64,
    /// Last station of the lane, m: where it ends (a merge or a drop).
    pub to: f64,
}

/// A multi-lane highway.
#[derive(Debug, Clone, PartialEq)]
pub struct Highway {
    lanes: usize,
    lane_width: f64,
    edge: Path,
    /// Origin of the edge when it is one straight line along +x (fast projection).
    straight: Option<Point2<f64>>,
    /// Per lane, the station intervals where it exists, sorted; empty for a lane that runs
    /// the whole road (every lane unless [`Highway::with_lane_extents`] says otherwise).
    extents: Vec<Vec<(f64, f64)>>,
}

impl Highway {
    /// A straight highway along +x starting at the origin (the paper's lane-change road).
    pub fn straight(lanes: usize, lane_width: f64, length: f64) -> Result<Self, GeometryError> {
        Self::new(
            lanes,
            lane_width,
            (0.0, 0.0, 0.0),
            &[Segment {
                length,
                curvature: 0.0,
            }],
        )
    }

    /// A highway whose right edge starts at `origin = (x, y, heading)` and follows `segments`.
    pub fn new(
        lanes: usize,
        lane_width: f64,
        origin: (f64, f64, f64),
        segments: &[Segment],
    ) -> Result<Self, GeometryError> {
        if lanes == 0 {
            return Err(GeometryError::BadParameter {
                field: "lanes",
                expected: ">= 1",
                value: 0.0,
            });
        }
        if !(lane_width.is_finite() && lane_width > 0.0) {
            return Err(GeometryError::BadParameter {
                field: "lane_width",
                expected: "finite and > 0 m",
                value: lane_width,
            });
        }
        if segments.is_empty() {
            return Err(GeometryError::NoSegments);
        }
        let width = lanes as f64 * lane_width;
        let mut pieces = Vec::with_capacity(segments.len());
        for seg in segments {
            if !(seg.length.is_finite() && seg.length > 0.0) {
                return Err(GeometryError::BadParameter {
                    field: "segments.length",
                    expected: "finite and > 0 m",
                    value: seg.length,
                });
            }
            if !seg.curvature.is_finite() || seg.curvature * width >= 1.0 {
                // A left curve tighter than the road width would fold the left lanes.
                return Err(GeometryError::BadParameter {
                    field: "segments.curvature",
                    expected: "finite with curvature * road width < 1",
                    value: seg.curvature,
                });
            }
            pieces.push(if seg.curvature == 0.0 {
                Piece::Line { length: seg.length }
            } else {
                Piece::Arc {
                    length: seg.length,
                    curvature: seg.curvature,
                }
            });
        }
        let (x, y, h) = origin;
        for (name, v) in [("origin.x", x), ("origin.y", y), ("origin.heading", h)] {
            if !v.is_finite() {
                return Err(GeometryError::BadParameter {
                    field: name,
                    expected: "finite",
                    value: v,
                });
            }
        }
        let edge = Path::new(Point2::new(x, y), h, pieces);
        Ok(Self {
            lanes,
            lane_width,
            straight: edge.straight_x_origin(),
            edge,
            extents: vec![Vec::new(); lanes],
        })
    }

    /// The road with lanes that exist only over `extents` (each lane named there exists over
    /// the union of its intervals; the others along the whole road).
    pub fn with_lane_extents(mut self, extents: &[LaneExtent]) -> Result<Self, GeometryError> {
        for e in extents {
            if e.lane >= self.lanes {
                return Err(GeometryError::BadParameter {
                    field: "lane_extents.lane",
                    expected: "below the lane count",
                    value: e.lane as f64,
                });
            }
            if e.from.is_nan() || e.to.is_nan() || e.from > e.to {
                return Err(GeometryError::BadParameter {
                    field: "lane_extents",
                    expected: "from <= to",
                    value: e.to - e.from,
                });
            }
            self.extents[e.lane].push((e.from, e.to));
        }
        for spans in &mut self.extents {
            spans.sort_by(|a, b| a.0.total_cmp(&b.0));
        }
        Ok(self)
    }

    /// The lanes that do not run the whole road, with where they exist.
    pub fn lane_extents(&self) -> Vec<LaneExtent> {
        self.extents
            .iter()
            .enumerate()
            .flat_map(|(lane, spans)| {
                spans
                    .iter()
                    .map(move |&(from, to)| LaneExtent { lane, from, to })
            })
            .collect()
    }

    /// True when some lane starts or ends along the road.
    pub fn has_lane_extents(&self) -> bool {
        self.extents.iter().any(|e| !e.is_empty())
    }

    /// Whether lane `lane` exists at station `s` (never for an index outside the road).
    pub fn lane_exists(&self, lane: i64, s: f64) -> bool {
        let Some(spans) = usize::try_from(lane).ok().and_then(|l| self.extents.get(l)) else {
            return false;
        };
        spans.is_empty() || spans.iter().any(|&(a, b)| a <= s && s <= b)
    }

    /// Where lane `lane`, which exists at `s`, ends ahead of `s` (None when it runs on past the
    /// road's end, or does not exist at `s`).
    pub fn lane_end(&self, lane: i64, s: f64) -> Option<f64> {
        let spans = usize::try_from(lane)
            .ok()
            .and_then(|l| self.extents.get(l))?;
        spans
            .iter()
            .find(|&&(a, b)| a <= s && s <= b)
            .map(|&(_, b)| b)
            .filter(|b| b.is_finite())
    }

    pub fn lanes(&self) -> usize {
        self.lanes
    }
    pub fn lane_width(&self) -> f64 {
        self.lane_width
    }
    /// Total road width `W_d`, m.
    pub fn width(&self) -> f64 {
        self.lanes as f64 * self.lane_width
    }
    /// Length of the modelled road along its right edge, m (beyond it the last piece is extended).
    pub fn length(&self) -> f64 {
        self.edge.length()
    }
    /// True when the road has no curved segment (lets rollouts skip projections).
    pub fn is_straight_x(&self) -> bool {
        self.edge.is_straight_x()
    }

    /// Lateral offset of lane `lane`'s centre line (lane may lie outside the road, for targets
    /// such as "left of the leftmost lane", which the off-road cost then punishes).
    pub fn lane_center(&self, lane: i64) -> f64 {
        (lane as f64 + 0.5) * self.lane_width
    }

    /// Index of the lane containing offset `d` (may be < 0 or >= lanes off the road).
    pub fn lane_of(&self, d: f64) -> i64 {
        (d / self.lane_width).floor() as i64
    }

    /// The road-departure test of the paper: the centre is outside `0 <= d <= W_d`.
    pub fn is_off_road(&self, d: f64) -> bool {
        d < 0.0 || d > self.width()
    }

    /// [`Highway::is_off_road`] where lanes start and end: also off the road in a lane that
    /// does not exist at station `s` (past the end of an on-ramp's acceleration lane).
    pub fn is_off_road_at(&self, s: f64, d: f64) -> bool {
        self.is_off_road(d) || !self.lane_exists(self.lane_of(d).min(self.lanes as i64 - 1), s)
    }

    /// Road frame of a global position.
    pub fn to_frenet(&self, x: f64, y: f64) -> FrenetPose {
        // Straight roads along +x (the lane-change study's): the projection is a subtraction,
        // bit-identical to the general projection, and rollouts call this every sub-step.
        if let Some(o) = self.straight {
            return FrenetPose {
                s: x - o.x,
                d: y - o.y,
                road_heading: 0.0,
                curvature: 0.0,
            };
        }
        let p = self.edge.project(x, y);
        FrenetPose {
            s: p.s,
            d: p.offset,
            road_heading: p.heading,
            curvature: p.curvature,
        }
    }

    /// [`Highway::to_frenet`] of a vehicle whose previous projection left `hint` (see
    /// [`Path::project_point_hinted`]): the same pose, found faster on a map's corridor.
    pub fn to_frenet_hinted(&self, x: f64, y: f64, hint: &mut ProjectionHint) -> FrenetPose {
        if self.straight.is_some() {
            return self.to_frenet(x, y);
        }
        let p = self.edge.project_point_hinted(&Point2::new(x, y), hint);
        FrenetPose {
            s: p.s,
            d: p.offset,
            road_heading: p.heading,
            curvature: p.curvature,
        }
    }

    /// Road frame of a global point: see [`Highway::to_frenet`].
    pub fn to_frenet_point(&self, p: &Point2<f64>) -> FrenetPose {
        self.to_frenet(p.x, p.y)
    }

    /// Global position and road heading of the road-frame point `(s, d)`.
    pub fn to_global(&self, s: f64, d: f64) -> (f64, f64, f64) {
        let (p, heading) = self.to_global_point(s, d);
        (p.x, p.y, heading)
    }

    /// [`Highway::to_global`] as a point: the edge point at `s` moved `d` along the road's
    /// left normal there.
    pub fn to_global_point(&self, s: f64, d: f64) -> (Point2<f64>, f64) {
        let (p, dir) = self.edge.pose_and_direction(s);
        (p.position() + left_normal(&dir) * d, p.heading)
    }

    /// Curvature of the right edge at station `s`, 1/m (0 beyond the ends, where the road is
    /// extended straight): what turns a station rate into a speed along an offset lane.
    pub fn curvature_at(&self, s: f64) -> f64 {
        self.edge.pose(s).curvature
    }

    /// Curvature of the path at offset `d` from the edge, where the edge has curvature `k`:
    /// a lane further left on a left curve is tighter (`k / (1 - k d)`).
    pub fn curvature_at_offset(k: f64, d: f64) -> f64 {
        if k == 0.0 {
            0.0
        } else {
            k / (1.0 - k * d)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn straight_road_frame_is_identity() {
        let h = Highway::straight(3, 5.0, 1000.0).unwrap();
        let f = h.to_frenet(123.0, 7.0);
        assert!((f.s - 123.0).abs() < 1e-12 && (f.d - 7.0).abs() < 1e-12);
        assert_eq!(h.lane_of(7.0), 1);
        assert!(h.is_off_road(15.1) && h.is_off_road(-0.1) && !h.is_off_road(14.9));
    }

    #[test]
    fn curved_road_round_trips() {
        let h = Highway::new(
            3,
            5.0,
            (0.0, 0.0, 0.0),
            &[
                Segment {
                    length: 100.0,
                    curvature: 0.0,
                },
                Segment {
                    length: 200.0,
                    curvature: 1.0 / 300.0,
                },
                Segment {
                    length: 100.0,
                    curvature: -1.0 / 250.0,
                },
            ],
        )
        .unwrap();
        for &(s, d) in &[
            (50.0, 2.5),
            (150.0, 7.5),
            (280.0, 12.5),
            (350.0, 1.0),
            (450.0, 4.0),
        ] {
            let (x, y, _) = h.to_global(s, d);
            let f = h.to_frenet(x, y);
            assert!((f.s - s).abs() < 1e-6, "s {s} -> {}", f.s);
            assert!((f.d - d).abs() < 1e-6, "d {d} -> {}", f.d);
        }
    }

    #[test]
    fn lanes_with_extents_start_and_end() {
        let h = Highway::straight(3, 4.0, 1000.0)
            .unwrap()
            .with_lane_extents(&[LaneExtent {
                lane: 0,
                from: 100.0,
                to: 350.0,
            }])
            .unwrap();
        assert!(h.has_lane_extents());
        assert!(!h.lane_exists(0, 50.0) && h.lane_exists(0, 200.0) && !h.lane_exists(0, 351.0));
        assert!(h.lane_exists(1, 50.0) && h.lane_exists(2, 999.0) && !h.lane_exists(3, 10.0));
        assert_eq!(h.lane_end(0, 200.0), Some(350.0));
        assert_eq!(h.lane_end(1, 200.0), None);
        assert_eq!(h.lane_end(0, 400.0), None);
        // Off the road in the acceleration lane past its end, on it before; the left edge
        // counts as the leftmost lane's.
        assert!(h.is_off_road_at(400.0, 2.0) && !h.is_off_road_at(300.0, 2.0));
        assert!(!h.is_off_road_at(400.0, 12.0) && h.is_off_road_at(400.0, 12.1));
        assert_eq!(h.lane_extents().len(), 1);
        let bad = |lane, from, to| {
            Highway::straight(3, 4.0, 100.0)
                .unwrap()
                .with_lane_extents(&[LaneExtent { lane, from, to }])
                .is_err()
        };
        assert!(bad(3, 0.0, 10.0) && bad(0, 10.0, 5.0) && bad(0, f64::NAN, 10.0));
    }

    #[test]
    fn bad_geometry_is_refused() {
        assert!(Highway::straight(0, 5.0, 100.0).is_err());
        assert!(Highway::straight(3, -1.0, 100.0).is_err());
        assert!(Highway::straight(3, 5.0, f64::NAN).is_err());
        let tight = Highway::new(
            3,
            5.0,
            (0.0, 0.0, 0.0),
            &[Segment {
                length: 10.0,
                curvature: 0.1,
            }],
        );
        assert!(tight.is_err());
    }
}
