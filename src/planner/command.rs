//! From a decision to commands a vehicle can follow: the ego's planned path (the game's own
//! rollout of its chosen strategy), the command that starts the decision, and the tracking
//! command at control rate between decisions (pure pursuit on the path, steering rate
//! limited). The ROS planner node publishes these; the simulator's command-driven ego
//! tracks the same path with the same law ([`super::control`]).

use super::config::{ActionKind, PlannerConfig};
use super::control::{self, PathPoint, PurePursuitParams};
use crate::game::{advance_1d, advance_1d_capped, capped_accel, Action, Environment, Kinematics};
use crate::road::Highway;
use crate::vehicle::{LaneChoice, LaneDriver, VehicleState};

/// The ego as measured when a command is computed: its bicycle state (position, speed,
/// heading, slip) and where the game places it (the highway state, or its route and station).
#[derive(Debug, Clone, PartialEq)]
pub struct EgoMeasurement {
    pub state: VehicleState,
    pub kinematics: Kinematics,
    /// \[m/s\] where positive accelerations stop (the desired speed when the game's
    /// strategies saturate there, [`crate::game::GameConfig::saturate_at_desired`]).
    pub speed_cap: Option<f64>,
}

/// One command to apply now.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EgoCommand {
    /// \[m/s^2\] within [`CommandShaper::accel_bounds`].
    pub acceleration: f64,
    /// \[rad\] within the steering limit.
    pub steering_angle: f64,
    /// \[m/s\] expected speed after one planning step.
    pub speed: f64,
    /// The lane choice the command executes.
    pub lane: LaneChoice,
}

/// The ego's plan between two decisions: its path and acceleration.
#[derive(Debug, Clone, PartialEq)]
pub struct EgoPlan {
    /// The planned path, every game sub-step from the decision's state (highway: the lane
    /// driver's rollout of the decision; route: poses along the route). Empty when the ego
    /// state was unusable.
    pub path: Vec<PathPoint>,
    /// \[m/s^2\] within the action bounds.
    pub acceleration: f64,
    pub lane: LaneChoice,
    /// \[m/s\] where positive accelerations stop, so the commands between decisions do what
    /// the game predicted: accelerate to the desired speed, then hold it.
    pub speed_cap: Option<f64>,
}

impl EgoPlan {
    /// The acceleration to command at measured speed `v` for the next `dt` seconds: the
    /// plan's, a positive one reduced so the speed stops at [`EgoPlan::speed_cap`] (as the
    /// game's rollout does at each sub-step).
    pub fn acceleration_at(&self, v: f64, dt: f64) -> f64 {
        if v.is_finite() && dt > 0.0 {
            capped_accel(v, self.acceleration, self.speed_cap, dt)
        } else {
            self.acceleration
        }
    }

    /// \[m/s\] the speed expected `dt` seconds from now at measured speed `v`, holding the
    /// plan's acceleration up to the cap.
    pub fn speed_after(&self, v: f64, dt: f64) -> f64 {
        advance_1d_capped(0.0, v.max(0.0), self.acceleration, self.speed_cap, dt).1
    }
}

/// The control loop's settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControlSettings {
    /// \[Hz\] commands per second between decisions.
    pub control_rate: f64,
    pub pursuit: PurePursuitParams,
    /// \[rad/s\] consecutive commands differ by at most this times their interval.
    pub max_steer_rate: f64,
}

/// Turns decisions into commands for one ego in one environment, with the game's model of
/// the ego (`cfg.game`) and its action bounds.
#[derive(Debug, Clone, Copy)]
pub struct CommandShaper<'a> {
    pub env: &'a Environment,
    pub cfg: &'a PlannerConfig,
    pub control: &'a ControlSettings,
}

impl CommandShaper<'_> {
    fn road(&self) -> Option<&Highway> {
        match self.env {
            Environment::Highway(r) => Some(r),
            Environment::Intersection(_) => None,
        }
    }

    /// \[m/s^2\] the action bounds: the strategy set's, within the paper's \[-3, 3\], widened
    /// to the envelope's minimal-risk brake when an envelope is on (a command must be able
    /// to carry it, or the guarantee would not hold on the vehicle).
    pub fn accel_bounds(&self) -> (f64, f64) {
        let a = &self.cfg.actions;
        let (lo, hi) = match a.kind {
            ActionKind::Continuous => (a.accel_min, a.accel_max),
            ActionKind::Finite => a
                .accelerations
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &x| {
                    (l.min(x), h.max(x))
                }),
        };
        let (lo, hi) = (lo.max(-3.0), hi.min(3.0));
        let (lo, hi) = if lo <= hi { (lo, hi) } else { (-3.0, 3.0) };
        match &self.cfg.envelope {
            Some(e) => (lo.min(-e.ego_brake), hi),
            None => (lo, hi),
        }
    }

    /// The command that starts `action` from `ego`'s state now: its acceleration (clamped
    /// to the action bounds) and the steering the lane driver gives at this instant, or on
    /// a route the steering that follows the route's curvature here (the kinematic
    /// bicycle's slip `asin(l_r kappa)`, as the lane driver's feed-forward on curved roads).
    pub fn command_for(&self, ego: &EgoMeasurement, action: &Action) -> EgoCommand {
        let s = ego.state;
        let game = &self.cfg.game;
        let bike = &game.bicycle;
        let steer = match (self.road(), &ego.kinematics) {
            (Some(road), _) => {
                let f = road.to_frenet(s.x, s.y);
                let mut driver = LaneDriver::start(road, f.d, action.lane);
                driver.steer(road, bike, &game.steering, &s)
            }
            (None, Kinematics::Route { route, s, .. }) => {
                let kappa = route.path.pose(*s).curvature;
                if kappa == 0.0 {
                    0.0
                } else {
                    bike.steer_for_slip((bike.lr * kappa).clamp(-1.0, 1.0).asin())
                }
            }
            (None, Kinematics::Highway(_)) => 0.0,
        };
        let (lo, hi) = self.accel_bounds();
        let accel = if action.accel.is_finite() {
            action.accel.clamp(lo, hi)
        } else {
            lo
        };
        let (_, speed) = advance_1d(0.0, s.v.max(0.0), accel, game.horizon.dt);
        EgoCommand {
            acceleration: accel,
            steering_angle: if steer.is_finite() {
                steer.clamp(-bike.max_steer, bike.max_steer)
            } else {
                0.0
            },
            speed,
            lane: action.lane,
        }
    }

    /// The ego's planned path for `action` from `start`: on a highway the game's rollout
    /// at its sub-step (what the game predicted for the ego, densely); on a route the poses
    /// along the route at the same instants.
    pub fn path_for(&self, start: &EgoMeasurement, action: &Action) -> Vec<PathPoint> {
        let game = &self.cfg.game;
        match (self.road(), &start.kinematics) {
            (Some(road), _) => {
                control::highway_path(road, game, &start.state, action, None, start.speed_cap)
            }
            (None, Kinematics::Route { route, s, v }) => {
                let h = game.horizon;
                let sub = h.dt / h.substeps as f64;
                let (mut s, mut v) = (*s, *v);
                let mut out = Vec::with_capacity(h.steps * h.substeps + 1);
                for k in 0..=h.steps * h.substeps {
                    if k > 0 {
                        (s, v) = advance_1d(s, v, action.accel, sub);
                    }
                    let p = route.path.pose(s);
                    out.push(PathPoint {
                        x: p.x,
                        y: p.y,
                        heading: p.heading,
                        v,
                        t: k as f64 * sub,
                    });
                }
                out
            }
            (None, Kinematics::Highway(_)) => Vec::new(),
        }
    }

    /// The command of a decision and the plan the control loop then tracks: `ego` as
    /// measured (the command's steering tracks the plan from it), `start` where the
    /// decision started (the path starts there).
    pub fn plan_for(
        &self,
        ego: &EgoMeasurement,
        start: &EgoMeasurement,
        action: &Action,
    ) -> (EgoCommand, EgoPlan) {
        let mut command = self.command_for(ego, action);
        let plan = EgoPlan {
            path: self.path_for(start, action),
            acceleration: command.acceleration,
            lane: command.lane,
            speed_cap: ego.speed_cap,
        };
        let v = ego.state.v;
        command.acceleration = plan.acceleration_at(v, 1.0 / self.control.control_rate);
        command.speed = plan.speed_after(v, self.cfg.game.horizon.dt);
        if self.road().is_some() {
            if let Some(steer) = self.track(&plan, ego) {
                command.steering_angle = steer;
            }
        }
        (command, plan)
    }

    /// Highway: the steering (rad) that tracks `plan` from the ego state now (pure pursuit,
    /// [`super::control`]); route: the steering that follows the route's curvature at the
    /// ego's station. `None` when the plan has no path to track.
    pub fn track(&self, plan: &EgoPlan, ego: &EgoMeasurement) -> Option<f64> {
        let bike = &self.cfg.game.bicycle;
        match self.env {
            Environment::Highway(_) => {
                control::pure_pursuit(&plan.path, &ego.state, bike, &self.control.pursuit)
            }
            Environment::Intersection(_) => Some(
                self.command_for(ego, &Action::keep(plan.acceleration))
                    .steering_angle,
            ),
        }
    }

    /// The command at a control tick between decisions: the plan's acceleration, the
    /// tracking steering from the latest ego state, at most `max_steer_rate * dt` away from
    /// the previous command's steering. `None` when nothing can be tracked.
    pub fn control_command(
        &self,
        plan: &EgoPlan,
        ego: &EgoMeasurement,
        previous_steer: f64,
        dt: f64,
    ) -> Option<EgoCommand> {
        let steer = self.track(plan, ego)?;
        let step = self.control.max_steer_rate * dt;
        let steer = previous_steer + (steer - previous_steer).clamp(-step, step);
        let v = ego.state.v;
        Some(EgoCommand {
            acceleration: plan.acceleration_at(v, dt),
            steering_angle: steer,
            speed: plan.speed_after(v, self.cfg.game.horizon.dt),
            lane: plan.lane,
        })
    }

    /// The safe fallback's command and plan: brake at `deceleration` (m/s^2, positive),
    /// steering to hold the current lane or route; straight ahead at the lower action bound
    /// when the ego is unknown or unusable (`None`).
    pub fn fallback(
        &self,
        ego: Option<&EgoMeasurement>,
        deceleration: f64,
    ) -> (EgoCommand, EgoPlan) {
        let action = Action::keep(-deceleration);
        match ego {
            Some(e) => self.plan_for(e, e, &action),
            None => {
                let accel = action.accel.max(self.accel_bounds().0);
                (
                    EgoCommand {
                        acceleration: accel,
                        steering_angle: 0.0,
                        speed: 0.0,
                        lane: LaneChoice::Keep,
                    },
                    EgoPlan {
                        path: Vec::new(),
                        acceleration: accel,
                        lane: LaneChoice::Keep,
                        speed_cap: None,
                    },
                )
            }
        }
    }

    /// The lane the action drives to (highway; `None` beyond the road's lane indices) or the
    /// ego's route (intersection).
    pub fn target_of(&self, start: &EgoMeasurement, action: &Action) -> Target {
        match (self.road(), &start.kinematics) {
            (Some(road), _) => {
                let d = road.to_frenet(start.state.x, start.state.y).d;
                let current = road.lane_of(d).clamp(0, road.lanes() as i64 - 1);
                Target::Lane(current + action.lane.delta())
            }
            (None, Kinematics::Route { route, .. }) => Target::Route(route.name()),
            (None, Kinematics::Highway(_)) => Target::None,
        }
    }
}

/// Where a decision drives the ego.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Target {
    /// A lane index of the highway (may lie beyond the road when the game offered it).
    Lane(i64),
    /// The route the ego follows.
    Route(String),
    None,
}
