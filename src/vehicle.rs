//! The kinematic bicycle model and the paper's lane-change / lane-centring steering laws.
//!
//! The paper (section V) writes the slip angle as an integrator,
//! `beta(t+1) = beta(t) + atan(l_r/(l_r+l_f) tan delta) dt`, which is dimensionally odd and
//! would let the slip grow without bound under constant steering. pgame uses the standard
//! kinematic bicycle (Rajamani; Kong et al. 2015), where the slip is an algebraic function
//! of the current steering, `beta = atan(l_r/(l_f+l_r) tan delta_f)`, and integrate
//! position, heading and speed by forward Euler as the paper does.

/// Angles are wrapped by the road geometry's rule, re-exported where vehicle code has used it.
pub use crate::road::geometry::wrap_angle;
use crate::road::geometry::{heading_vector, Isometry2, Point2, UnitComplex, Vector2};
use crate::road::{Highway, ProjectionHint};
use serde::{Deserialize, Serialize};

/// State of one vehicle: centre-of-mass position (m), speed (m/s), inertial heading (rad)
/// and slip angle of the velocity relative to the body axis (rad).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleState {
    pub x: f64,
    pub y: f64,
    pub v: f64,
    pub phi: f64,
    #[serde(default)]
    pub beta: f64,
}

impl VehicleState {
    /// Name of the first non-finite field, if any.
    pub fn non_finite_field(&self) -> Option<(&'static str, f64)> {
        [
            ("x", self.x),
            ("y", self.y),
            ("v", self.v),
            ("phi", self.phi),
            ("beta", self.beta),
        ]
        .into_iter()
        .find(|(_, v)| !v.is_finite())
    }

    /// Centre-of-mass position, m.
    #[inline]
    pub fn position(&self) -> Point2<f64> {
        Point2::new(self.x, self.y)
    }

    /// Body heading as a rotation (body frame to world frame).
    #[inline]
    pub fn heading_rotation(&self) -> UnitComplex<f64> {
        UnitComplex::new(self.phi)
    }

    /// The body frame: centre of mass and heading.
    #[inline]
    pub fn pose(&self) -> Isometry2<f64> {
        Isometry2::from_parts(self.position().coords.into(), self.heading_rotation())
    }

    /// Velocity, m/s: the speed along the course (heading plus slip).
    #[inline]
    pub fn velocity(&self) -> Vector2<f64> {
        heading_vector(self.phi + self.beta) * self.v
    }
}

/// Geometry and actuator limits of the bicycle model.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct BicycleParams {
    /// Centre of mass to front axle, m.
    pub lf: f64,
    /// Centre of mass to rear axle, m.
    pub lr: f64,
    /// Maximum front steering magnitude, rad (paper: 20 deg).
    pub max_steer: f64,
}

impl Default for BicycleParams {
    fn default() -> Self {
        Self {
            lf: 1.5,
            lr: 1.5,
            max_steer: 20f64.to_radians(),
        }
    }
}

impl BicycleParams {
    /// Slip angle produced by front steering `delta` (rad).
    pub fn slip_of_steer(&self, delta: f64) -> f64 {
        (self.lr / (self.lf + self.lr) * delta.tan()).atan()
    }

    /// Front steering that produces slip `beta` (rad), clamped to the steering limit.
    pub fn steer_for_slip(&self, beta: f64) -> f64 {
        ((self.lf + self.lr) / self.lr * beta.tan())
            .atan()
            .clamp(-self.max_steer, self.max_steer)
    }

    /// One forward-Euler step of length `dt` (s) under acceleration `accel` (m/s^2) and
    /// steering `steer` (rad, clamped to the limit). Speed never goes negative: a braking
    /// vehicle stops rather than reverses.
    pub fn step(&self, s: &VehicleState, accel: f64, steer: f64, dt: f64) -> VehicleState {
        let delta = steer.clamp(-self.max_steer, self.max_steer);
        let beta = self.slip_of_steer(delta);
        let p = s.position() + heading_vector(s.phi + beta) * s.v * dt;
        VehicleState {
            x: p.x,
            y: p.y,
            v: (s.v + accel * dt).max(0.0),
            phi: s.phi + s.v / self.lr * beta.sin() * dt,
            beta,
        }
    }
}

/// Lane decision of the finite lane-change game.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LaneChoice {
    Left,
    Keep,
    Right,
}

impl LaneChoice {
    pub const ALL: [LaneChoice; 3] = [LaneChoice::Left, LaneChoice::Keep, LaneChoice::Right];
    /// Lane index change (+1 = one lane to the left).
    pub fn delta(self) -> i64 {
        match self {
            LaneChoice::Left => 1,
            LaneChoice::Keep => 0,
            LaneChoice::Right => -1,
        }
    }
}

/// Parameters of the lane-change and lane-centring steering laws (paper, section V-A).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SteeringParams {
    /// Constant steering added during a lane change, rad (paper: 0.9 deg).
    pub lane_change_steer: f64,
    /// Lateral-offset gain of the centring law, 1/s: the heading target is
    /// `-atan(gain * offset / v)`. The paper's centring law only removes the heading error;
    /// without this small term an overshoot after a lane change would never be corrected.
    pub centring_gain: f64,
    /// Distance to the target lane centre at which a lane change counts as complete, m.
    pub arrive_tolerance: f64,
}

impl Default for SteeringParams {
    fn default() -> Self {
        Self {
            lane_change_steer: 0.9f64.to_radians(),
            centring_gain: 0.5,
            arrive_tolerance: 0.05,
        }
    }
}

/// The steering state machine of one vehicle on a highway: changing towards a target lane
/// with the constant extra steering, then centring on it.
#[derive(Debug, Clone, Copy)]
pub struct LaneDriver {
    /// Target lane index (may lie off the road; the off-road cost then punishes it).
    pub target_lane: i64,
    /// +1 / -1 while a lane change is under way, 0 once centring.
    pub changing: i8,
    /// Where the vehicle's last projection onto the road landed: saves work on a map's
    /// corridor, never changes a result (so drivers compare by their mode alone).
    pub hint: ProjectionHint,
}

impl PartialEq for LaneDriver {
    fn eq(&self, other: &Self) -> bool {
        self.target_lane == other.target_lane && self.changing == other.changing
    }
}

impl LaneDriver {
    /// Starts executing `choice` from the lane the vehicle is in now.
    pub fn start(road: &Highway, d: f64, choice: LaneChoice) -> Self {
        let current = road.lane_of(d).clamp(0, road.lanes() as i64 - 1);
        let target = current + choice.delta();
        let center = road.lane_center(target);
        let changing = if choice == LaneChoice::Keep || (center - d).abs() <= 1e-9 {
            0
        } else if center > d {
            1
        } else {
            -1
        };
        Self {
            target_lane: target,
            changing,
            hint: ProjectionHint::default(),
        }
    }

    /// Steering for the current state; updates the mode when the target centre is reached.
    ///
    /// Road-following feed-forward: on a curve the vehicle needs slip `asin(l_r * kappa)`
    /// for path curvature `kappa` (yaw rate `v/l_r sin beta = v kappa`). During a change the
    /// paper's constant +-0.9 deg is added; once centred, the paper's law sets the slip to
    /// `-(phi - phi_r)/2` (here with the offset-correcting heading target described on
    /// [`SteeringParams::centring_gain`]).
    pub fn steer(
        &mut self,
        road: &Highway,
        bike: &BicycleParams,
        sp: &SteeringParams,
        state: &VehicleState,
    ) -> f64 {
        let f = road.to_frenet_hinted(state.x, state.y, &mut self.hint);
        self.steer_at(road, bike, sp, state, &f)
    }

    /// [`LaneDriver::steer`] where the caller has `state`'s road frame `f` already
    /// (`road.to_frenet` of its position), which spares the projection.
    pub fn steer_at(
        &mut self,
        road: &Highway,
        bike: &BicycleParams,
        sp: &SteeringParams,
        state: &VehicleState,
        f: &crate::road::FrenetPose,
    ) -> f64 {
        let center = road.lane_center(self.target_lane);
        let kappa = Highway::curvature_at_offset(f.curvature, center);
        // Straight road: asin(0) and the slip-to-steer map of 0 are exactly 0; skipping the
        // three transcendental calls keeps rollouts (the cost of table building) cheap.
        let (beta_ff, delta_ff) = if kappa == 0.0 {
            (0.0, 0.0)
        } else {
            let b = (bike.lr * kappa).clamp(-1.0, 1.0).asin();
            (b, bike.steer_for_slip(b))
        };
        if self.changing != 0 {
            let err = center - f.d;
            let arrived = err.abs() <= sp.arrive_tolerance || err.signum() as i8 != self.changing;
            if !arrived {
                return (delta_ff + self.changing as f64 * sp.lane_change_steer)
                    .clamp(-bike.max_steer, bike.max_steer);
            }
            self.changing = 0;
        }
        let offset = f.d - center;
        let heading_target = -(sp.centring_gain * offset / state.v.max(1.0)).atan();
        // Course error (heading plus the feed-forward slip) so that on a curve the fixed
        // point is exactly the feed-forward slip; on a straight road this is the paper's law.
        let rel_course = wrap_angle(state.phi + beta_ff - f.road_heading);
        let beta = beta_ff - 0.5 * (rel_course - heading_target);
        bike.steer_for_slip(beta)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::Segment;

    fn drive(road: &Highway, mut s: VehicleState, choice: LaneChoice, secs: f64) -> VehicleState {
        let bike = BicycleParams::default();
        let sp = SteeringParams::default();
        let f = road.to_frenet(s.x, s.y);
        let mut drv = LaneDriver::start(road, f.d, choice);
        let dt = 0.01;
        for _ in 0..(secs / dt) as usize {
            let steer = drv.steer(road, &bike, &sp, &s);
            s = bike.step(&s, 0.0, steer, dt);
        }
        s
    }

    #[test]
    fn straight_motion_and_no_reversing() {
        let bike = BicycleParams::default();
        let s = VehicleState {
            x: 0.0,
            y: 2.5,
            v: 10.0,
            phi: 0.0,
            beta: 0.0,
        };
        let n = bike.step(&s, -3.0, 0.0, 0.5);
        assert!((n.x - 5.0).abs() < 1e-12 && (n.v - 8.5).abs() < 1e-12);
        let slow = VehicleState { v: 1.0, ..s };
        assert_eq!(bike.step(&slow, -3.0, 0.0, 0.5).v, 0.0);
        assert!(bike.steer_for_slip(1.0) <= bike.max_steer);
    }

    #[test]
    fn lane_change_reaches_the_next_lane_centre() {
        let road = Highway::straight(3, 5.0, 2000.0).unwrap();
        let s = VehicleState {
            x: 0.0,
            y: 2.5,
            v: 27.0,
            phi: 0.0,
            beta: 0.0,
        };
        let end = drive(&road, s, LaneChoice::Left, 6.0);
        assert!((end.y - 7.5).abs() < 0.05, "y = {}", end.y);
        assert!(end.phi.abs() < 0.01);
        let end = drive(&road, s, LaneChoice::Right, 6.0);
        assert!(end.y < 0.0, "right of the rightmost lane leaves the road");
    }

    #[test]
    fn keeps_the_lane_on_a_curve() {
        let road = Highway::new(
            3,
            5.0,
            (0.0, 0.0, 0.0),
            &[Segment {
                length: 2000.0,
                curvature: 1.0 / 500.0,
            }],
        )
        .unwrap();
        let s = VehicleState {
            x: 0.0,
            y: 7.5,
            v: 25.0,
            phi: 0.0,
            beta: 0.0,
        };
        let end = drive(&road, s, LaneChoice::Keep, 20.0);
        let f = road.to_frenet(end.x, end.y);
        assert!((f.d - 7.5).abs() < 0.1, "d = {}", f.d);
        assert!(f.s > 450.0);
    }
}
