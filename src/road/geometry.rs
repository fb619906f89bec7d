//! The planar geometry types (nalgebra) that positions, displacements, headings and frame
//! changes are written in, and three small helpers.
//!
//! Positions are [`Point2`], displacements and velocities [`Vector2`], headings and frame
//! changes [`UnitComplex`] / [`Isometry2`]. Public structs that are serialised or cross the
//! ROS edge keep their scalar fields (`x`, `y`, `phi`, ...) and offer accessors returning
//! these types, so file and message formats do not change.
//!
//! The helpers exist so that results stay bit-identical to the scalar formulas they
//! replaced (the simulator's logs and the studies are compared byte for byte): nalgebra's
//! `UnitComplex * v`, `dot` and `norm_squared` evaluate the same products and sums in the
//! same order, but `norm()` is `sqrt(x^2 + y^2)`, which rounds differently from `hypot`.

pub use nalgebra::{Isometry2, Point2, UnitComplex, Vector2};

/// Unit vector of heading `angle` (rad, counter-clockwise from +x): `(cos, sin)` of the
/// rotation by `angle`.
#[inline]
pub fn heading_vector(angle: f64) -> Vector2<f64> {
    let r = UnitComplex::new(angle);
    Vector2::new(r.cos_angle(), r.sin_angle())
}

/// `v` turned a quarter turn to the left, exactly (no trigonometry: `cos(pi/2)` is not 0 in
/// floating point).
#[inline]
pub fn left_normal(v: &Vector2<f64>) -> Vector2<f64> {
    Vector2::new(-v.y, v.x)
}

/// Euclidean length by `hypot` (no overflow or underflow of the squares), as every distance
/// here was computed before nalgebra; `v.norm()` would round differently.
#[inline]
pub fn length(v: &Vector2<f64>) -> f64 {
    v.x.hypot(v.y)
}

/// Wraps an angle to (-pi, pi].
pub fn wrap_angle(a: f64) -> f64 {
    // Already wrapped (the common case in rollouts): the remainder below would return `a`
    // unchanged, so skip the division.
    if a > -std::f64::consts::PI && a <= std::f64::consts::PI {
        return a;
    }
    let two_pi = 2.0 * std::f64::consts::PI;
    let mut a = a % two_pi;
    if a > std::f64::consts::PI {
        a -= two_pi;
    } else if a <= -std::f64::consts::PI {
        a += two_pi;
    }
    a
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn heading_vector_is_the_rotated_x_axis() {
        for a in [-3.0, -1.0, 0.0, 0.4, 2.5] {
            let v = heading_vector(a);
            let r = UnitComplex::new(a) * Vector2::x();
            assert_eq!((v.x, v.y), (a.cos(), a.sin()));
            assert!((v - r).norm() < 1e-15);
        }
        let n = left_normal(&heading_vector(0.3));
        assert!((n - heading_vector(0.3 + std::f64::consts::FRAC_PI_2)).norm() < 1e-15);
        assert_eq!(length(&Vector2::new(3.0, 4.0)), 5.0);
    }
}
