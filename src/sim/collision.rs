//! Collision detection between oriented vehicle boxes (separating-axis test).

pub use crate::game::BoxDims;
use crate::road::geometry::{heading_vector, left_normal, Isometry2, Point2};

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
        // A crossing car at right angles: its half length reaches 2.25 m, ours half width 1.0.
        assert!(car(0.0, 0.0, 0.0).overlaps(&car(0.0, 3.2, std::f64::consts::FRAC_PI_2)));
        assert!(!car(0.0, 0.0, 0.0).overlaps(&car(0.0, 3.3, std::f64::consts::FRAC_PI_2)));
        // Diagonal neighbours whose axis-aligned bounds overlap but the boxes do not.
        let a = car(0.0, 0.0, std::f64::consts::FRAC_PI_4);
        let b = car(2.6, -2.6, std::f64::consts::FRAC_PI_4);
        assert!(!a.overlaps(&b));
    }
}
