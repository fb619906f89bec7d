//! A perception stack's prediction of where a vehicle goes (Autoware's
//! `autoware_perception_msgs/PredictedPath`: positions at a fixed time step, with a
//! confidence), expressed the way the game's models are: as the one action, an
//! acceleration held over the horizon and on a highway a lane choice, whose rollout best
//! reproduces the path. The beliefs weigh that action as one more hypothesis about the
//! vehicle (the *predicted path* driver kind) beside the planner's own.
//!
//! Paths come from outside and are bounded and checked here: at most [`MAX_PATHS`] per
//! vehicle and [`MAX_PATH_POINTS`] positions per path, a positive time step, finite
//! positions and a confidence within [0, 1]; anything else is a [`PathError`] (the node
//! counts it and keeps the vehicle without a path).

use crate::game::{Action, Environment, Kinematics};
use crate::vehicle::LaneChoice;

/// Most predicted paths read per vehicle (Autoware's prediction publishes a handful).
pub const MAX_PATHS: usize = 16;
/// Most positions per path: 50 s at Autoware's 0.1 s step, far beyond any horizon.
pub const MAX_PATH_POINTS: usize = 500;
/// \[m/s^2\] the accelerations a path is fitted within: the bounds of the game's action set,
/// which the follower prediction also keeps to.
pub const ACCEL_BOUNDS: (f64, f64) = (-3.0, 3.0);

/// Why a predicted path is not read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PathError {
    #[error("time_step {0} s is not a positive duration")]
    BadTimeStep(f64),
    #[error("confidence {0} is not within [0, 1]")]
    BadConfidence(f64),
    #[error("{0} position(s): a path needs at least 2")]
    TooShort(usize),
    #[error("{0} positions: more than {MAX_PATH_POINTS}")]
    TooLong(usize),
    #[error("position {0} is not finite")]
    NonFinite(usize),
    #[error("{0} predicted paths: more than {MAX_PATHS}")]
    TooMany(usize),
}

/// One checked predicted path: positions (x, y) in the planner's frame, the first at the
/// time of the vehicle's state, then one every `time_step` seconds.
#[derive(Debug, Clone, PartialEq)]
pub struct PredictedPath {
    points: Vec<(f64, f64)>,
    time_step: f64,
    confidence: f64,
}

impl PredictedPath {
    /// A path, checked (see the module documentation).
    pub fn new(
        points: Vec<(f64, f64)>,
        time_step: f64,
        confidence: f64,
    ) -> Result<Self, PathError> {
        if !(time_step.is_finite() && time_step > 0.0) {
            return Err(PathError::BadTimeStep(time_step));
        }
        if !(0.0..=1.0).contains(&confidence) {
            return Err(PathError::BadConfidence(confidence));
        }
        if points.len() < 2 {
            return Err(PathError::TooShort(points.len()));
        }
        if points.len() > MAX_PATH_POINTS {
            return Err(PathError::TooLong(points.len()));
        }
        if let Some(k) = points
            .iter()
            .position(|(x, y)| !(x.is_finite() && y.is_finite()))
        {
            return Err(PathError::NonFinite(k));
        }
        Ok(Self {
            points,
            time_step,
            confidence,
        })
    }

    pub fn confidence(&self) -> f64 {
        self.confidence
    }

    /// The most confident of `paths` (the first of equals), or none when there are none.
    /// More than [`MAX_PATHS`] is an error: the count is the sender's, not a choice to make
    /// for it by dropping some.
    pub fn most_confident(paths: Vec<PredictedPath>) -> Result<Option<PredictedPath>, PathError> {
        if paths.len() > MAX_PATHS {
            return Err(PathError::TooMany(paths.len()));
        }
        let mut best: Option<PredictedPath> = None;
        for p in paths {
            if best.as_ref().is_none_or(|b| p.confidence > b.confidence) {
                best = Some(p);
            }
        }
        Ok(best)
    }

    /// The points within `horizon` seconds (at least the first step's), with their times.
    fn within(&self, horizon: f64) -> impl Iterator<Item = (f64, (f64, f64))> + '_ {
        let last =
            ((horizon / self.time_step + 1e-9).floor() as usize).clamp(1, self.points.len() - 1);
        self.points[..=last]
            .iter()
            .enumerate()
            .map(move |(k, p)| (k as f64 * self.time_step, *p))
    }

    /// The acceleration which, held from speed `v0`, best reproduces the distance travelled
    /// along the path over `horizon` seconds (least squares on the distance at each point:
    /// `s_k ~ v0 t_k + a t_k^2 / 2`), within [`ACCEL_BOUNDS`].
    pub fn fitted_accel(&self, v0: f64, horizon: f64) -> f64 {
        let (mut num, mut den, mut s) = (0.0, 0.0, 0.0);
        let mut prev: Option<(f64, f64)> = None;
        for (t, p) in self.within(horizon) {
            if let Some(q) = prev {
                s += (p.0 - q.0).hypot(p.1 - q.1);
            }
            prev = Some(p);
            let h = 0.5 * t * t;
            num += (s - v0 * t) * h;
            den += h * h;
        }
        if den <= 0.0 {
            return 0.0;
        }
        (num / den).clamp(ACCEL_BOUNDS.0, ACCEL_BOUNDS.1)
    }

    /// The path as the game's action for the vehicle in state `k`: [`Self::fitted_accel`]
    /// from its speed and, on a highway, the lane the path ends in within the horizon
    /// (one lane left or right of the vehicle's, or its own; a path leaving the road keeps
    /// the lane). The path's displacement is what counts, so a path given for another
    /// reference point of the body (the pose rather than the footprint's centre) reads the
    /// same.
    pub fn as_action(&self, env: &Environment, k: &Kinematics, horizon: f64) -> Action {
        let (v0, lane) = match (env, k) {
            (Environment::Highway(road), Kinematics::Highway(s)) => {
                let (first, last) = (
                    self.points[0],
                    self.within(horizon)
                        .last()
                        .map_or(self.points[0], |(_, p)| p),
                );
                let d_now = road.to_frenet(s.x, s.y).d;
                let shift = road.to_frenet(last.0, last.1).d - road.to_frenet(first.0, first.1).d;
                let (now, then) = (road.lane_of(d_now), road.lane_of(d_now + shift));
                let on_road = (0..road.lanes() as i64).contains(&then);
                let lane = match then - now {
                    1.. if on_road => LaneChoice::Left,
                    ..=-1 if on_road => LaneChoice::Right,
                    _ => LaneChoice::Keep,
                };
                (s.v, lane)
            }
            (_, Kinematics::Route { v, .. }) => (*v, LaneChoice::Keep),
            (_, Kinematics::Highway(s)) => (s.v, LaneChoice::Keep),
        };
        Action {
            accel: self.fitted_accel(v0, horizon),
            lane,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::Highway;
    use crate::vehicle::VehicleState;
    use std::sync::Arc;

    /// Positions of a vehicle starting at (x0, y0) with speed v0 and acceleration a
    /// (stopping at 0), moving sideways by `dy` over `n` steps of `dt`.
    fn path(x0: f64, y0: f64, v0: f64, a: f64, dy: f64, n: usize, dt: f64) -> Vec<(f64, f64)> {
        (0..=n)
            .map(|k| {
                let t = k as f64 * dt;
                let t_stop = if a < 0.0 { (-v0 / a).min(t) } else { t };
                let s = v0 * t_stop + 0.5 * a * t_stop * t_stop;
                (x0 + s, y0 + dy * k as f64 / n as f64)
            })
            .collect()
    }

    fn highway() -> Environment {
        Environment::Highway(Arc::new(Highway::straight(3, 5.0, 10_000.0).expect("road")))
    }

    fn at(x: f64, y: f64, v: f64) -> Kinematics {
        Kinematics::Highway(VehicleState {
            x,
            y,
            v,
            phi: 0.0,
            beta: 0.0,
        })
    }

    #[test]
    fn a_path_of_constant_acceleration_is_that_acceleration() {
        for a in [-2.0, -0.5, 0.0, 1.5] {
            let p =
                PredictedPath::new(path(0.0, 7.5, 20.0, a, 0.0, 20, 0.5), 0.5, 0.9).expect("valid");
            let got = p.as_action(&highway(), &at(0.0, 7.5, 20.0), 4.0);
            assert!((got.accel - a).abs() < 1e-9, "{a}: {got:?}");
            assert_eq!(got.lane, LaneChoice::Keep);
        }
        // Beyond the action set's bounds, the bound.
        let p = PredictedPath::new(path(0.0, 7.5, 20.0, 5.0, 0.0, 8, 0.5), 0.5, 1.0).expect("ok");
        assert_eq!(p.fitted_accel(20.0, 4.0), ACCEL_BOUNDS.1);
    }

    #[test]
    fn a_path_into_the_next_lane_is_a_lane_change() {
        let road = highway();
        let left =
            PredictedPath::new(path(0.0, 7.5, 20.0, 0.0, 5.0, 8, 0.5), 0.5, 1.0).expect("ok");
        assert_eq!(
            left.as_action(&road, &at(0.0, 7.5, 20.0), 4.0).lane,
            LaneChoice::Left
        );
        let right =
            PredictedPath::new(path(0.0, 7.5, 20.0, 0.0, -5.0, 8, 0.5), 0.5, 1.0).expect("ok");
        assert_eq!(
            right.as_action(&road, &at(0.0, 7.5, 20.0), 4.0).lane,
            LaneChoice::Right
        );
        // Only the horizon counts: a change after it is not this decision's.
        let late =
            PredictedPath::new(path(0.0, 7.5, 20.0, 0.0, 5.0, 16, 0.5), 0.5, 1.0).expect("ok");
        assert_eq!(
            late.as_action(&road, &at(0.0, 7.5, 20.0), 1.0).lane,
            LaneChoice::Keep
        );
        // Off the road is no lane to change to.
        let off =
            PredictedPath::new(path(0.0, 12.5, 20.0, 0.0, 5.0, 8, 0.5), 0.5, 1.0).expect("ok");
        assert_eq!(
            off.as_action(&road, &at(0.0, 12.5, 20.0), 4.0).lane,
            LaneChoice::Keep
        );
    }

    #[test]
    fn bad_paths_are_typed_errors() {
        let ok = path(0.0, 0.0, 10.0, 0.0, 0.0, 4, 0.5);
        for dt in [0.0, -0.5, f64::NAN, f64::INFINITY] {
            assert!(matches!(
                PredictedPath::new(ok.clone(), dt, 1.0),
                Err(PathError::BadTimeStep(_))
            ));
        }
        for c in [-0.1, 1.5, f64::NAN] {
            assert!(matches!(
                PredictedPath::new(ok.clone(), 0.5, c),
                Err(PathError::BadConfidence(_))
            ));
        }
        assert_eq!(
            PredictedPath::new(vec![(0.0, 0.0)], 0.5, 1.0),
            Err(PathError::TooShort(1))
        );
        assert_eq!(
            PredictedPath::new(vec![(0.0, 0.0); MAX_PATH_POINTS + 1], 0.5, 1.0),
            Err(PathError::TooLong(MAX_PATH_POINTS + 1))
        );
        let mut nan = ok.clone();
        nan[2].1 = f64::NAN;
        assert_eq!(
            PredictedPath::new(nan, 0.5, 1.0),
            Err(PathError::NonFinite(2))
        );
        let one = PredictedPath::new(ok, 0.5, 1.0).expect("valid");
        assert_eq!(
            PredictedPath::most_confident(vec![one.clone(); MAX_PATHS + 1]),
            Err(PathError::TooMany(MAX_PATHS + 1))
        );
        assert_eq!(PredictedPath::most_confident(Vec::new()), Ok(None));
    }

    #[test]
    fn the_most_confident_path_is_the_one_read() {
        let mk = |a: f64, c: f64| {
            PredictedPath::new(path(0.0, 7.5, 20.0, a, 0.0, 8, 0.5), 0.5, c).expect("ok")
        };
        let best = PredictedPath::most_confident(vec![mk(0.0, 0.3), mk(-2.0, 0.6), mk(1.0, 0.6)])
            .expect("bounded")
            .expect("some");
        assert!((best.fitted_accel(20.0, 4.0) + 2.0).abs() < 1e-9);
    }
}
