//! Polylines parameterised by arc length: a lanelet's bounds and centreline.
//!
//! Map boundaries are sampled lines, not analytic curves; a point's station along one is the
//! arc length to its nearest point, and its offset the signed distance to it (left positive),
//! which is what matching a vehicle to a lanelet needs.

use crate::road::geometry::{left_normal, length, Point2, Vector2};

/// A polyline with at least two points, finite coordinates and a positive length.
#[derive(Debug, Clone, PartialEq)]
pub struct Polyline {
    points: Vec<Point2<f64>>,
    /// Arc length at each point, from 0.
    stations: Vec<f64>,
}

/// Where a point lies relative to a polyline.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Projection {
    /// Arc length of the nearest point, m (0 to the polyline's length).
    pub s: f64,
    /// Signed distance, m: positive to the left of the direction of travel.
    pub offset: f64,
    /// Heading of the segment the nearest point lies on, rad.
    pub heading: f64,
}

/// Why points do not make a polyline.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PolylineError {
    TooFewPoints(usize),
    NotFinite { index: usize, x: f64, y: f64 },
    ZeroLength,
}

impl Polyline {
    /// A polyline through `points`; repeated consecutive points are dropped.
    pub fn new(points: Vec<Point2<f64>>) -> Result<Self, PolylineError> {
        if points.len() < 2 {
            return Err(PolylineError::TooFewPoints(points.len()));
        }
        if let Some((index, p)) = points
            .iter()
            .enumerate()
            .find(|(_, p)| !(p.x.is_finite() && p.y.is_finite()))
        {
            return Err(PolylineError::NotFinite {
                index,
                x: p.x,
                y: p.y,
            });
        }
        let mut kept: Vec<Point2<f64>> = Vec::with_capacity(points.len());
        let mut stations = Vec::with_capacity(points.len());
        for p in points {
            match kept.last() {
                None => {
                    kept.push(p);
                    stations.push(0.0);
                }
                Some(last) => {
                    let step = length(&(p - last));
                    if step > 0.0 {
                        stations.push(stations[stations.len() - 1] + step);
                        kept.push(p);
                    }
                }
            }
        }
        if kept.len() < 2 {
            return Err(PolylineError::ZeroLength);
        }
        Ok(Self {
            points: kept,
            stations,
        })
    }

    pub fn points(&self) -> &[Point2<f64>] {
        &self.points
    }

    /// Arc length at each point.
    pub fn stations(&self) -> &[f64] {
        &self.stations
    }

    pub fn length(&self) -> f64 {
        self.stations[self.stations.len() - 1]
    }

    pub fn first(&self) -> Point2<f64> {
        self.points[0]
    }

    pub fn last(&self) -> Point2<f64> {
        self.points[self.points.len() - 1]
    }

    /// Index of the segment holding station `s` (clamped to the polyline).
    fn segment_at(&self, s: f64) -> usize {
        let i = self.stations.partition_point(|&t| t <= s);
        i.clamp(1, self.points.len() - 1) - 1
    }

    /// Point and heading at station `s`; beyond the ends the end segments continue straight.
    pub fn at(&self, s: f64) -> (Point2<f64>, f64) {
        let i = self.segment_at(s);
        let (a, b) = (self.points[i], self.points[i + 1]);
        let d = b - a;
        let t = (s - self.stations[i]) / (self.stations[i + 1] - self.stations[i]);
        (a + d * t, d.y.atan2(d.x))
    }

    /// Heading of the segment at station `s`, rad.
    pub fn heading_at(&self, s: f64) -> f64 {
        self.at(s).1
    }

    /// The nearest point of the polyline to `p` (first of equals), as station, signed offset
    /// and heading.
    pub fn project(&self, p: &Point2<f64>) -> Projection {
        let mut best = (f64::INFINITY, 0usize, 0.0f64);
        for i in 0..self.points.len() - 1 {
            let (a, b) = (self.points[i], self.points[i + 1]);
            let d: Vector2<f64> = b - a;
            let seg = self.stations[i + 1] - self.stations[i];
            let t = ((p - a).dot(&d) / (seg * seg)).clamp(0.0, 1.0);
            let q = a + d * t;
            let dist = length(&(p - q));
            if dist < best.0 {
                best = (dist, i, t);
            }
        }
        let (dist, i, t) = best;
        let (a, b) = (self.points[i], self.points[i + 1]);
        let d = b - a;
        let side = left_normal(&d).dot(&(p - a));
        Projection {
            s: self.stations[i] + t * (self.stations[i + 1] - self.stations[i]),
            offset: if side < 0.0 { -dist } else { dist },
            heading: d.y.atan2(d.x),
        }
    }

    /// `n >= 2` points at equal fractions of the length, ends included.
    pub fn resample(&self, n: usize) -> Vec<Point2<f64>> {
        let n = n.max(2);
        let len = self.length();
        (0..n)
            .map(|k| self.at(len * k as f64 / (n - 1) as f64).0)
            .collect()
    }

    /// The polyline traversed the other way.
    pub fn reversed(&self) -> Self {
        let mut points = self.points.clone();
        points.reverse();
        let len = self.length();
        let stations = self.stations.iter().rev().map(|s| len - s).collect();
        Self { points, stations }
    }

    /// Smallest axis-aligned box holding every point: `([min_x, min_y], [max_x, max_y])`.
    pub fn bounds(&self) -> ([f64; 2], [f64; 2]) {
        let mut lo = [f64::INFINITY; 2];
        let mut hi = [f64::NEG_INFINITY; 2];
        for p in &self.points {
            lo = [lo[0].min(p.x), lo[1].min(p.y)];
            hi = [hi[0].max(p.x), hi[1].max(p.y)];
        }
        (lo, hi)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line() -> Polyline {
        Polyline::new(vec![
            Point2::new(0.0, 0.0),
            Point2::new(10.0, 0.0),
            Point2::new(10.0, 0.0),
            Point2::new(10.0, 10.0),
        ])
        .unwrap()
    }

    #[test]
    fn stations_skip_repeated_points_and_projection_is_signed() {
        let l = line();
        assert_eq!(l.points().len(), 3);
        assert_eq!(l.length(), 20.0);
        let p = l.project(&Point2::new(5.0, 2.0));
        assert_eq!((p.s, p.offset), (5.0, 2.0));
        let p = l.project(&Point2::new(12.0, 15.0));
        assert_eq!((p.s, p.offset), (25.0_f64.min(20.0), -(5.0f64.hypot(2.0))));
        let (q, h) = l.at(15.0);
        assert_eq!((q.x, q.y), (10.0, 5.0));
        assert!((h - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    }

    #[test]
    fn bad_points_are_refused() {
        assert_eq!(
            Polyline::new(vec![Point2::new(0.0, 0.0)]),
            Err(PolylineError::TooFewPoints(1))
        );
        assert_eq!(
            Polyline::new(vec![Point2::new(1.0, 1.0), Point2::new(1.0, 1.0)]),
            Err(PolylineError::ZeroLength)
        );
        assert!(matches!(
            Polyline::new(vec![Point2::new(0.0, 0.0), Point2::new(f64::NAN, 1.0)]),
            Err(PolylineError::NotFinite { index: 1, .. })
        ));
    }

    #[test]
    fn resampling_and_reversal_keep_the_ends() {
        let l = line();
        let r = l.resample(5);
        assert_eq!(r.len(), 5);
        assert_eq!((r[2].x, r[2].y), (10.0, 0.0));
        let back = l.reversed();
        assert_eq!(back.first(), l.last());
        assert_eq!(back.length(), l.length());
        assert_eq!(back.project(&Point2::new(5.0, 2.0)).offset, -2.0);
    }
}
