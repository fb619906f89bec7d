//! From a decision to the actuators: the ego's planned path, the path-tracking law that
//! turns it into a steering command at the control rate, and the actuator a command-driven
//! vehicle applies it through.
//!
//! The game decides every decision period (0.5 s); one steering sample held for that long
//! is not a command a vehicle can follow (each correction overshoots the last). Instead the
//! decision becomes a path (the ego's equilibrium rollout, [`highway_path`]) and a tracking
//! law recomputes the steering from the latest state at the control rate (20 Hz).
//!
//! # Why pure pursuit
//! Pure pursuit (Coulter 1992) steers the rear axle onto the circle through a goal point one
//! lookahead ahead on the path. With the lookahead proportional to speed
//! (`L_d = lookahead_time * v`), its closed loop on a straight reference is
//! `e'' + (2/t_la) e' + (2/t_la^2) e = 0`: a bandwidth of `sqrt(2)/t_la` (1.4 rad/s for 1 s)
//! whatever the speed and the wheelbase. Stanley's heading term instead closes the yaw loop
//! at `v / wheelbase` (10 rad/s at 30 m/s with a 2.8 m wheelbase): with 100 ms of command
//! latency that loop keeps 15 deg of phase margin and rings, where pure pursuit loses 10 deg
//! of its 65. On a path it stays on (a circle through the vehicle, tangent to its heading)
//! pure pursuit commands exactly the path's curvature, so curves need no feed-forward.
//! For the kinematic bicycle referenced at the centre of mass ([`BicycleParams::step`]) the
//! rear axle's path curvature is `tan(delta) / (l_f + l_r)` exactly, so the law is exact for
//! the model the game plans with.
//!
//! The acceleration command is the decision's acceleration: the planned speed profile is
//! that constant acceleration, so a speed controller on it would command the same.

use std::collections::VecDeque;

use crate::game::{Action, ActionSpace, GameConfig};
use crate::road::geometry::{heading_vector, length, Point2};
use crate::road::Highway;
use crate::vehicle::{BicycleParams, LaneDriver, VehicleState};
use serde::{Deserialize, Serialize};

/// One point of a planned path: centre-of-mass position (m), body heading (rad), speed
/// (m/s), time from the decision (s).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct PathPoint {
    pub x: f64,
    pub y: f64,
    pub heading: f64,
    pub v: f64,
    pub t: f64,
}

impl PathPoint {
    /// Centre-of-mass position, m.
    #[inline]
    pub fn position(&self) -> Point2<f64> {
        Point2::new(self.x, self.y)
    }

    fn of(s: &VehicleState, t: f64) -> Self {
        Self {
            x: s.x,
            y: s.y,
            heading: s.phi,
            v: s.v,
            t,
        }
    }
}

/// The lane driver that executes `choice` from the state at lateral offset `d`, relative to
/// `origin` (the lane the choice is counted from) instead of the lane `d` lies in: a lane
/// change in progress continues to its target with `Keep` from the target lane.
pub fn lane_driver_from(road: &Highway, origin: i64, d: f64, action: &Action) -> LaneDriver {
    let target = origin + action.lane.delta();
    let center = road.lane_center(target);
    let holding = action.lane == crate::vehicle::LaneChoice::Keep && target == road.lane_of(d);
    let changing = if holding || (center - d).abs() <= 1e-9 {
        0
    } else if center > d {
        1
    } else {
        -1
    };
    LaneDriver {
        target_lane: target,
        changing,
        hint: Default::default(),
    }
}

/// The ego's planned path on a highway: the game's rollout of `action` from `state` (lane
/// driver and bicycle at the game's sub-step), every sub-step, the start included. Its
/// points at the ends of the planning steps are [`crate::game::Game::rollout`]'s when
/// `origin` is `None` (the lane the ego is in) and `cap` is the rollout's speed cap
/// ([`crate::game::Game::speed_cap`]: the desired speed with
/// [`GameConfig::saturate_at_desired`], else `None`).
pub fn highway_path(
    road: &Highway,
    game: &GameConfig,
    state: &VehicleState,
    action: &Action,
    origin: Option<i64>,
    cap: Option<f64>,
) -> Vec<PathPoint> {
    let h = game.horizon;
    let sub = h.dt / h.substeps as f64;
    let d0 = road.to_frenet(state.x, state.y).d;
    let mut driver = match origin {
        Some(o) => lane_driver_from(road, o, d0, action),
        None => LaneDriver::start(road, d0, action.lane),
    };
    let mut s = *state;
    let mut out = Vec::with_capacity(h.steps * h.substeps + 1);
    out.push(PathPoint::of(&s, 0.0));
    for k in 0..h.steps * h.substeps {
        let steer = driver.steer(road, &game.bicycle, &game.steering, &s);
        let accel = crate::game::capped_accel(s.v, action.accel, cap, sub);
        s = game.bicycle.step(&s, accel, steer, sub);
        out.push(PathPoint::of(&s, (k + 1) as f64 * sub));
    }
    out
}

/// \[m\] a vehicle farther than this from its lane's centre is between two lanes (a lane
/// change under way, see [`hold_lane_change`]). The lane driver's arrival tolerance is
/// 0.05 m; half a metre leaves a settled vehicle's small offsets alone.
pub const BETWEEN_LANES: f64 = 0.5;

/// A lane change in progress stays part of the state the next decision starts from: a
/// vehicle at lateral offset `d` between two lanes (more than [`BETWEEN_LANES`] from its
/// lane's centre) chooses between those two (finish or abort the change), not a lane beyond.
/// A real plant is slower or faster than the lane driver the game models; re-deciding
/// mid-change from the measured state would otherwise let a plan two lanes away look as
/// cheap as the one under way. Returns the restricted finite set, or `None` when nothing is
/// removed. Restricting one player's own set keeps the game an exact potential game.
pub fn hold_lane_change(road: &Highway, d: f64, space: &ActionSpace) -> Option<ActionSpace> {
    let lane = road.lane_of(d);
    let offset = d - road.lane_center(lane);
    if offset.abs() <= BETWEEN_LANES {
        return None;
    }
    let away = if offset > 0.0 {
        crate::vehicle::LaneChoice::Right
    } else {
        crate::vehicle::LaneChoice::Left
    };
    let ActionSpace::Finite(actions) = space else {
        return None;
    };
    let kept: Vec<Action> = actions.iter().copied().filter(|a| a.lane != away).collect();
    (!kept.is_empty() && kept.len() < actions.len()).then_some(ActionSpace::Finite(kept))
}

/// Pure-pursuit parameters (`control.*` in `params/planner.yaml`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PurePursuitParams {
    /// Lookahead time, s: `L_d = max(min_lookahead, lookahead_time * v)`. 1 s keeps the
    /// loop well below the bandwidth 100 ms of latency would destabilise, and still turns a
    /// 5 m lane change in within the 1.6 s the lane driver plans for it.
    pub lookahead_time: f64,
    /// Smallest lookahead, m (low speeds: the steering gain grows as `1 / L_d^2`).
    pub min_lookahead: f64,
}

impl Default for PurePursuitParams {
    fn default() -> Self {
        Self {
            lookahead_time: 1.0,
            min_lookahead: 6.0,
        }
    }
}

impl PurePursuitParams {
    /// The first field outside its range, with the reason.
    pub fn invalid_field(&self) -> Option<(&'static str, String)> {
        [
            ("lookahead_time", self.lookahead_time, 0.1, 5.0),
            ("min_lookahead", self.min_lookahead, 0.5, 100.0),
        ]
        .into_iter()
        .find_map(|(name, v, lo, hi)| {
            (!(v.is_finite() && (lo..=hi).contains(&v)))
                .then(|| (name, format!("{v} is outside [{lo}, {hi}]")))
        })
    }
}

/// Rear-axle position of a centre-of-mass point with body heading `heading`.
fn rear_axle(centre: Point2<f64>, heading: f64, lr: f64) -> Point2<f64> {
    centre - heading_vector(heading) * lr
}

/// Pure-pursuit front steering (rad, within the steering limit) that brings the vehicle in
/// `state` onto `path` (the vehicle's own planned path, centre-of-mass points). The rear axle
/// is projected onto the path's rear-axle polyline; the goal is one lookahead further along
/// it (beyond the end, along the last heading). `None` for a path of fewer than two points.
pub fn pure_pursuit(
    path: &[PathPoint],
    state: &VehicleState,
    bike: &BicycleParams,
    params: &PurePursuitParams,
) -> Option<f64> {
    if path.len() < 2 {
        return None;
    }
    let lr = bike.lr;
    let pts: Vec<Point2<f64>> = path
        .iter()
        .map(|p| rear_axle(p.position(), p.heading, lr))
        .collect();
    let rear = rear_axle(state.position(), state.phi, lr);
    // Nearest point on the polyline: segment index and fraction.
    let mut best = (f64::INFINITY, 0usize, 0.0);
    for (i, w) in pts.windows(2).enumerate() {
        let a = w[0];
        let d = w[1] - a;
        let len2 = d.norm_squared();
        let u = if len2 > 0.0 {
            ((rear - a).dot(&d) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let dist2 = (a + d * u - rear).norm_squared();
        if dist2 < best.0 {
            best = (dist2, i, u);
        }
    }
    let lookahead = (params.lookahead_time * state.v).max(params.min_lookahead);
    // Walk `lookahead` of arc length from the projection.
    let (_, mut i, u) = best;
    let seg = |i: usize| {
        let (a, b) = (pts[i], pts[i + 1]);
        (length(&(b - a)), a, b)
    };
    let (len, a, b) = seg(i);
    let mut left = lookahead + u * len;
    let mut goal = None;
    let (mut a, mut b, mut len) = (a, b, len);
    loop {
        if left <= len && len > 0.0 {
            goal = Some(a + (b - a) * (left / len));
            break;
        }
        left -= len;
        if i + 2 >= pts.len() {
            break;
        }
        i += 1;
        (len, a, b) = seg(i);
    }
    let goal = goal.unwrap_or_else(|| {
        let last = path[path.len() - 1];
        pts[pts.len() - 1] + heading_vector(last.heading) * left
    });
    // The arc through the goal: its lateral coordinate in the body frame and its distance.
    let to_goal = goal - rear;
    let lateral = state
        .heading_rotation()
        .inverse_transform_vector(&to_goal)
        .y;
    let dist2 = to_goal.norm_squared();
    let curvature = 2.0 * lateral / dist2;
    let delta = ((bike.lf + bike.lr) * curvature).atan();
    Some(if delta.is_finite() {
        delta.clamp(-bike.max_steer, bike.max_steer)
    } else {
        0.0
    })
}

/// What a command-driven vehicle applies: limits and the delay between a command's stamp and
/// its effect.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ActuatorParams {
    /// Delay from a command's stamp to its effect, s.
    pub latency: f64,
    /// Largest steering rate, rad/s.
    pub max_steer_rate: f64,
    /// Largest acceleration, m/s^2 (the paper's action bound).
    pub max_accel: f64,
    /// Strongest braking, m/s^2 (> 0; applied as `-max_brake`): a passenger car's sure
    /// braking, the value the highway safety envelope's minimal-risk action commands
    /// (`EnvelopeParams::highway().ego_brake`), beyond the game's -3.
    pub max_brake: f64,
}

impl Default for ActuatorParams {
    fn default() -> Self {
        Self {
            latency: 0.0,
            // A passenger car's steering actuator: about 30 deg/s at the road wheel.
            max_steer_rate: 0.5,
            max_accel: 3.0,
            max_brake: 6.0,
        }
    }
}

impl ActuatorParams {
    /// The first field outside its range, with the reason.
    pub fn invalid_field(&self) -> Option<(&'static str, String)> {
        [
            ("latency", self.latency, 0.0, 1.0),
            ("max_steer_rate", self.max_steer_rate, 0.01, 10.0),
            ("max_accel", self.max_accel, 0.0, 15.0),
            ("max_brake", self.max_brake, 0.1, 15.0),
        ]
        .into_iter()
        .find_map(|(name, v, lo, hi)| {
            (!(v.is_finite() && (lo..=hi).contains(&v)))
                .then(|| (name, format!("{v} is outside [{lo}, {hi}]")))
        })
    }
}

/// The actuator of a command-driven vehicle: commands take effect `latency` after their
/// stamp (the latest one due is applied, as received), acceleration clamped to its bounds,
/// steering clamped to the limit and rate-limited.
#[derive(Debug, Clone, PartialEq)]
pub struct Actuator {
    pub params: ActuatorParams,
    /// Commands not yet in effect: `(time due, acceleration, steering)`, in arrival order.
    pending: VecDeque<(f64, f64, f64)>,
    /// The command in effect: acceleration and target steering.
    target: (f64, f64),
    /// The steering angle the wheels are at, rad.
    steer: f64,
}

impl Actuator {
    /// An actuator with no command yet (coasting, wheels straight).
    pub fn new(params: ActuatorParams) -> Self {
        Self {
            params,
            pending: VecDeque::new(),
            target: (0.0, 0.0),
            steer: 0.0,
        }
    }

    /// A command stamped `stamp` (s): takes effect at `stamp + latency`. Non-finite commands
    /// are refused (false).
    pub fn command(&mut self, stamp: f64, accel: f64, steer: f64) -> bool {
        if !(stamp.is_finite() && accel.is_finite() && steer.is_finite()) {
            return false;
        }
        self.pending
            .push_back((stamp + self.params.latency, accel, steer));
        true
    }

    /// The steering angle the wheels are at, rad.
    pub fn steering(&self) -> f64 {
        self.steer
    }

    /// The acceleration and steering to apply over the step `[t, t + dt]`: every command due
    /// by `t` is taken in order (the last one wins), then the steering moves towards it by at
    /// most `max_steer_rate * dt`.
    pub fn apply(&mut self, t: f64, dt: f64, bike: &BicycleParams) -> (f64, f64) {
        while let Some(&(due, a, s)) = self.pending.front() {
            if due > t + 1e-9 {
                break;
            }
            self.target = (a, s);
            self.pending.pop_front();
        }
        let want = self.target.1.clamp(-bike.max_steer, bike.max_steer);
        let step = self.params.max_steer_rate * dt;
        self.steer = (self.steer + (want - self.steer).clamp(-step, step))
            .clamp(-bike.max_steer, bike.max_steer);
        let accel = self
            .target
            .0
            .clamp(-self.params.max_brake, self.params.max_accel);
        (accel, self.steer)
    }
}

/// Steering that holds a circle of curvature `kappa` (the road's, at the vehicle's offset)
/// in steady state, rad: the tracking law's value while holding a lane on a curve, the zero
/// against which its sign changes count.
pub fn steady_steer(bike: &BicycleParams, kappa: f64) -> f64 {
    ((bike.lf + bike.lr) * kappa).atan()
}

/// Number of sign changes of `values`, ignoring samples within `deadband` of zero.
pub fn sign_changes(values: impl IntoIterator<Item = f64>, deadband: f64) -> usize {
    let mut last = 0.0f64;
    let mut n = 0;
    for v in values {
        if v.abs() <= deadband {
            continue;
        }
        if last != 0.0 && v.signum() != last {
            n += 1;
        }
        last = v.signum();
    }
    n
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::Segment;
    use crate::vehicle::{wrap_angle, LaneChoice};

    /// What one closed-loop run showed.
    #[derive(Debug)]
    struct Run {
        max_heading_err_deg: f64,
        max_steer: f64,
        off_road: usize,
        /// Sign changes of `steer - steady steer` during the change / after it settled.
        changes_during: usize,
        changes_after: usize,
        changes_before: usize,
        final_offset: f64,
    }

    const DEADBAND: f64 = 0.001; // rad (0.06 deg)

    /// A lane change from lane 0 to lane 1 at `t = 2 s`: decisions every 0.5 s (the choice
    /// counted from the lane the ego is in, as the game does), the path of each decision,
    /// pure pursuit at 20 Hz through the actuator with `latency`, the bicycle at 10 ms.
    fn lane_change(road: &Highway, lf: f64, lr: f64, latency: f64, v: f64) -> Run {
        let bike = BicycleParams {
            lf,
            lr,
            ..BicycleParams::default()
        };
        let game = GameConfig {
            bicycle: bike,
            ..GameConfig::default()
        };
        let pp = PurePursuitParams::default();
        let mut act = Actuator::new(ActuatorParams {
            latency,
            ..ActuatorParams::default()
        });
        let start = road.to_global(10.0, road.lane_center(0));
        let mut s = VehicleState {
            x: start.0,
            y: start.1,
            v,
            phi: start.2,
            beta: 0.0,
        };
        let dt = 0.01;
        let mut path = Vec::new();
        let mut rows = Vec::new();
        let mut settled_at = None;
        for k in 0..1400usize {
            let t = k as f64 * dt;
            let f = road.to_frenet(s.x, s.y);
            if k % 50 == 0 {
                let lane = road.lane_of(f.d);
                let choice = if t >= 2.0 && lane < 1 {
                    LaneChoice::Left
                } else {
                    LaneChoice::Keep
                };
                let action = Action {
                    accel: 0.0,
                    lane: choice,
                };
                path = highway_path(road, &game, &s, &action, None, None);
            }
            if k % 5 == 0 {
                let steer = pure_pursuit(&path, &s, &bike, &pp).expect("path");
                assert!(act.command(t, 0.0, steer));
            }
            let (a, steer) = act.apply(t, dt, &bike);
            let kappa = Highway::curvature_at_offset(f.curvature, f.d);
            let err = (f.d - road.lane_center(1)).abs();
            if t > 2.0 && settled_at.is_none() && err < 0.1 {
                settled_at = Some(t + 2.0);
            }
            rows.push((
                t,
                steer - steady_steer(&bike, kappa),
                steer,
                wrap_angle(s.phi - f.road_heading),
                road.is_off_road(f.d),
            ));
            s = bike.step(&s, a, steer, dt);
        }
        let settled = settled_at.expect("the lane change settles");
        let f = road.to_frenet(s.x, s.y);
        let during = rows
            .iter()
            .filter(|r| r.0 >= 2.0 && r.0 < settled)
            .map(|r| r.1);
        let after = rows.iter().filter(|r| r.0 >= settled).map(|r| r.1);
        let before = rows.iter().filter(|r| r.0 >= 0.5 && r.0 < 2.0).map(|r| r.1);
        Run {
            max_heading_err_deg: rows
                .iter()
                .map(|r| r.3.abs())
                .fold(0.0, f64::max)
                .to_degrees(),
            max_steer: rows.iter().map(|r| r.2.abs()).fold(0.0, f64::max),
            off_road: rows.iter().filter(|r| r.4).count(),
            changes_during: sign_changes(during, DEADBAND),
            changes_after: sign_changes(after, DEADBAND),
            changes_before: sign_changes(before, DEADBAND),
            final_offset: f.d - road.lane_center(1),
        }
    }

    /// `offset_tolerance`: the lane offset left 12 s after the change, m. On a curve the path is
    /// rolled out from the measured state by the lane driver, whose lane centring is slow
    /// (0.5 1/s); the tracked vehicle settles about 0.18 m outside the centre of a 500 m curve.
    fn check(road: &Highway, v: f64, offset_tolerance: f64) {
        for (lf, lr) in [(1.2, 1.6), (2.5, 2.5)] {
            for latency in [0.0, 0.05, 0.1] {
                let r = lane_change(road, lf, lr, latency, v);
                let what = format!("lf/lr {lf}/{lr}, latency {latency} s, {v} m/s: {r:?}");
                eprintln!("{what}");
                assert_eq!(r.off_road, 0, "{what}");
                assert!(r.max_heading_err_deg < 15.0, "{what}");
                assert!(
                    r.max_steer < 0.9 * BicycleParams::default().max_steer,
                    "{what}"
                );
                assert!(r.changes_during <= 2, "{what}");
                assert_eq!(r.changes_after, 0, "{what}");
                assert_eq!(r.changes_before, 0, "{what}");
                assert!(r.final_offset.abs() < offset_tolerance, "{what}");
            }
        }
    }

    #[test]
    fn a_lane_change_on_a_straight_road_is_tracked_without_ringing() {
        let road = Highway::straight(3, 5.0, 3000.0).expect("road");
        check(&road, 27.0, 0.05);
        check(&road, 15.0, 0.05);
    }

    #[test]
    fn a_lane_change_on_a_curve_is_tracked_without_ringing() {
        let road = Highway::new(
            3,
            5.0,
            (0.0, 0.0, 0.0),
            &[Segment {
                length: 3000.0,
                curvature: 0.002,
            }],
        )
        .expect("road");
        check(&road, 27.0, 0.25);
    }

    #[test]
    fn the_path_is_the_games_rollout() {
        use crate::game::{ActionSpace, AgentId, AgentSpec, Environment, Game, Kinematics};
        use std::sync::Arc;
        let road = Arc::new(Highway::straight(3, 5.0, 3000.0).expect("road"));
        let state = VehicleState {
            x: 5.0,
            y: 3.1,
            v: 24.0,
            phi: 0.02,
            beta: 0.0,
        };
        let action = Action {
            accel: 1.0,
            lane: LaneChoice::Left,
        };
        let cfg = GameConfig::default();
        let game = Game::new(
            Environment::Highway(road.clone()),
            vec![AgentSpec {
                id: AgentId(0),
                kinematics: Kinematics::Highway(state),
                desired_speed: 25.0,
                weights: Default::default(),
                actions: ActionSpace::lane_change(),
                pair_term: crate::game::PairTerm::TanhBox(Default::default()),
                dims: Default::default(),
            }],
            cfg,
        )
        .expect("game");
        let rollout = game.rollout(0, &action);
        let path = highway_path(&road, &cfg, &state, &action, None, None);
        assert_eq!(path.len(), 41);
        for (k, p) in rollout.iter().enumerate() {
            let q = path[(k + 1) * cfg.horizon.substeps];
            assert_eq!((q.x, q.y, q.v), (p.x, p.y, p.v));
        }
        // Counted from lane 1 (a change to it in progress), Keep continues to lane 1.
        let from_target = highway_path(&road, &cfg, &state, &Action::keep(1.0), Some(1), None);
        let end = from_target.last().expect("points");
        assert!((end.y - 7.5).abs() < 0.5, "{end:?}");
    }

    #[test]
    fn the_actuator_delays_clamps_and_rate_limits() {
        let bike = BicycleParams::default();
        let mut a = Actuator::new(ActuatorParams {
            latency: 0.1,
            max_steer_rate: 0.5,
            ..ActuatorParams::default()
        });
        assert!(!a.command(0.0, f64::NAN, 0.0));
        assert!(a.command(0.0, 5.0, 1.0));
        assert_eq!(a.apply(0.05, 0.05, &bike), (0.0, 0.0), "not yet due");
        let (acc, steer) = a.apply(0.1, 0.05, &bike);
        assert_eq!(acc, 3.0);
        assert!((steer - 0.025).abs() < 1e-12, "{steer}");
        for k in 0..40 {
            a.apply(0.15 + 0.05 * k as f64, 0.05, &bike);
        }
        assert_eq!(a.steering(), bike.max_steer);
    }

    #[test]
    fn a_vehicle_between_two_lanes_chooses_between_them() {
        let road = Highway::straight(3, 5.0, 3000.0).expect("road");
        let all = ActionSpace::lane_change();
        assert_eq!(hold_lane_change(&road, 7.4, &all), None, "settled");
        // Just over the boundary into lane 1 from lane 0: finish (keep) or abort (right).
        let Some(ActionSpace::Finite(a)) = hold_lane_change(&road, 5.3, &all) else {
            panic!("restricted")
        };
        assert!(a.iter().all(|x| x.lane != LaneChoice::Left) && !a.is_empty());
        let Some(ActionSpace::Finite(a)) = hold_lane_change(&road, 9.0, &all) else {
            panic!("restricted")
        };
        assert!(a.iter().all(|x| x.lane != LaneChoice::Right));
        assert_eq!(
            hold_lane_change(&road, 5.3, &ActionSpace::paper_interval()),
            None
        );
    }

    #[test]
    fn sign_changes_skip_the_deadband() {
        assert_eq!(sign_changes([0.0, 1.0, 0.0001, -1.0, 2.0], 0.001), 2);
        assert_eq!(sign_changes([0.0005, -0.0005, 0.0], 0.001), 0);
    }
}
