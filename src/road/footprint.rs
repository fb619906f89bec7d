//! Vehicle footprints: the rectangle of a vehicle's body ([`BoxDims`]) and its placement in
//! the plane ([`OrientedBox`]), with the separating-axis overlap test the simulator's
//! collision detection and the safety envelope share.

use super::geometry::{heading_vector, left_normal, Isometry2, Point2};
use serde::{Deserialize, Serialize};

/// Footprint of a vehicle: a rectangle centred on the centre of mass, aligned with the body axis.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct BoxDims {
    /// Length along the body axis, m (default 4.5; the paper's axle distances are
    /// `l_f = l_r = 1.5 m`, so 4.5 m leaves 0.75 m of overhang at each end).
    pub length: f64,
    /// Width, m (default 2.0).
    pub width: f64,
}

impl Default for BoxDims {
    fn default() -> Self {
        Self {
            length: 4.5,
            width: 2.0,
        }
    }
}

impl BoxDims {
    /// Radius of each of the three discs that cover the box along its axis.
    pub fn disc_radius(&self) -> f64 {
        let (a, b) = (self.length / 6.0, self.width / 2.0);
        (a * a + b * b).sqrt()
    }
}

/// An oriented box in the plane: centre (m), heading of the length axis (rad) and dimensions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrientedBox {
    pub x: f64,
    pub y: f64,
    pub heading: f64,
    pub dims: BoxDims,
}

impl OrientedBox {
    /// Centre, m.
    #[inline]
    pub fn centre(&self) -> Point2<f64> {
        Point2::new(self.x, self.y)
    }

    /// The box's frame: centre and the rotation of its length axis.
    #[inline]
    pub fn frame(&self) -> Isometry2<f64> {
        Isometry2::new(self.centre().coords, self.heading)
    }

    /// The four corners, counter-clockwise from front-left.
    pub fn corners(&self) -> [(f64, f64); 4] {
        self.corner_points().map(|p| (p.x, p.y))
    }

    /// [`OrientedBox::corners`] as points.
    pub fn corner_points(&self) -> [Point2<f64>; 4] {
        let frame = self.frame();
        let (hl, hw) = (self.dims.length / 2.0, self.dims.width / 2.0);
        [(hl, hw), (-hl, hw), (-hl, -hw), (hl, -hw)].map(|(a, b)| frame * Point2::new(a, b))
    }

    /// True when the two boxes overlap (touching counts as overlap).
    pub fn overlaps(&self, other: &OrientedBox) -> bool {
        let (ca, cb) = (self.corner_points(), other.corner_points());
        for heading in [self.heading, other.heading] {
            let along = heading_vector(heading);
            // The two edge normals of this box.
            for axis in [along, left_normal(&along)] {
                let proj = |c: &[Point2<f64>; 4]| {
                    c.iter()
                        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                            let d = p.coords.dot(&axis);
                            (lo.min(d), hi.max(d))
                        })
                };
                let (a0, a1) = proj(&ca);
                let (b0, b1) = proj(&cb);
                if a1 < b0 || b1 < a0 {
                    return false;
                }
            }
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn car(x: f64, y: f64, heading: f64) -> OrientedBox {
        OrientedBox {
            x,
            y,
            heading,
            dims: BoxDims::default(),
        }
    }

    #[test]
    fn aligned_boxes_overlap_only_within_their_length() {
        assert!(car(0.0, 0.0, 0.0).overlaps(&car(4.4, 0.0, 0.0)));
        assert!(!car(0.0, 0.0, 0.0).overlaps(&car(4.6, 0.0, 0.0)));
        assert!(car(0.0, 0.0, 0.0).overlaps(&car(0.0, 1.9, 0.0)));
        assert!(!car(0.0, 0.0, 0.0).overlaps(&car(0.0, 2.1, 0.0)));
    }

    #[test]
    fn rotated_boxes_use_their_own_axes() {
        // A crossing car at right angles: its half length reaches 2.25 m, the first car's half
        // width 1.0.
        assert!(car(0.0, 0.0, 0.0).overlaps(&car(0.0, 3.2, std::f64::consts::FRAC_PI_2)));
        assert!(!car(0.0, 0.0, 0.0).overlaps(&car(0.0, 3.3, std::f64::consts::FRAC_PI_2)));
        // Diagonal neighbours whose axis-aligned bounds overlap but the boxes do not.
        let a = car(0.0, 0.0, std::f64::consts::FRAC_PI_4);
        let b = car(2.6, -2.6, std::f64::consts::FRAC_PI_4);
        assert!(!a.overlaps(&b));
    }
}
