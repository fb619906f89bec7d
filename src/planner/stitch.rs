//! Trajectory stitching: the ego's game starts from its own plan while the vehicle follows it.
//!
//! The game's potential can be nearly a step function of the ego's state (the tanh box pair
//! term is close to an indicator: in lane-change scenario 2 the potential of one action
//! jumps by 16 between lateral offsets 5 mm apart). A decision taken afresh from the
//! measured state then depends on millimetres of tracking error: the lane driver, a plant
//! integrated at another step, a latency or another wheelbase each put the ego a few
//! centimetres from the game's prediction, on either side of such a step, and the runs part
//! ways. Production planners stitch instead (Apollo's `TrajectoryStitcher`, with re-plan
//! thresholds of 0.5 m lateral and 2.5 m longitudinal; Autoware's planners likewise start
//! from the previous trajectory): while the measured state is within a tolerance of the
//! state the previous plan has at this instant, the new plan starts from that planned
//! state, so the decision is a function of the plan chain, not of the tracking error; beyond
//! the tolerance the vehicle is not following the plan and the new plan starts from the
//! measurement.
//!
//! The plan stitched to is the decision's action executed by the game's own lane driver and
//! bicycle at the control step (the tracked path, [`super::control::highway_path`], is the game's
//! rollout of the same action at the game's sub-step). The simulator's lane driver is that
//! computation at its integration step, so a lane-driver ego is always exactly on its plan
//! and decides exactly as without stitching (the paper's runs are unchanged), and a
//! command-driven ego within the tolerance decides from the very states the lane driver
//! would be in: the same decisions, whatever millimetres its plant is off.
//!
//! Only the game's start is stitched. Safety is judged on the measured state: the safety
//! envelope ([`crate::planner::envelope`]) restricts the ego's strategy set from the measured
//! state before the start is replaced ([`super::build_restricted_game`] runs
//! first, the stitched start is applied to the game it built), so a real deviation is never
//! hidden from it, and the tolerance bounds how far the game's picture of the ego can be from
//! the truth (under a third of a lane width laterally, half a car length along the road).
//! The tracking law steers the measured state onto the new path.
//!
//! The ego's planner (`ego::EgoPlanner`) keeps one [`Stitcher`], for the simulator's
//! ego (either plant) and the ROS planner node alike, with the same tolerance, so `pgame
//! simulate` and the runs over DDS decide from the same plan chain.

use crate::game::{Action, GameConfig};
use crate::road::Highway;
use crate::vehicle::VehicleState;

/// How far the measured state may be from the plan for the next decision to start from the
/// plan.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StitchTolerance {
    /// \[m\] across the road. Apollo re-plans beyond 0.5 m, for a tracking law that follows
    /// its own smooth trajectories within centimetres. The plan here is the paper's lane
    /// driver, whose turn-out is a steering step (-10 deg for one step) no rate-limited
    /// plant follows: pure pursuit is up to 1 m behind it laterally for a moment in every
    /// lane change (1.3 m with a 5 m wheelbase, in
    /// `tests/actuation.rs`'s plants), so 0.5 m would re-plan in the middle of each change,
    /// the very decision stitching is for. 1.5 m is less than a third of the paper's 5 m
    /// lane: the vehicle is still nearer the plan's lateral position than the next lane's
    /// centre.
    pub lateral: f64,
    /// \[m\] along the road (Apollo's 2.5 m): well below a car length.
    pub longitudinal: f64,
}

impl Default for StitchTolerance {
    fn default() -> Self {
        Self {
            lateral: 1.5,
            longitudinal: 2.5,
        }
    }
}

/// Where the next decision starts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Start {
    /// The state the game starts from.
    pub state: VehicleState,
    /// Whether it is the previous plan's state (`false`: the measurement).
    pub stitched: bool,
}

/// The ego's last plan, to stitch the next decision to: the lane driver's execution of the
/// decision from where the decision started, at the control step (the simulator's lane
/// driver is exactly this at its integration step, so a lane-driver ego is always on its
/// plan and decides as it did without stitching).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Stitcher {
    tolerance: StitchTolerance,
    /// The decision's time (s), the step (s) and the states every step from the decision.
    plan: Option<(f64, f64, Vec<VehicleState>)>,
}

impl Stitcher {
    pub fn new(tolerance: StitchTolerance) -> Self {
        Self {
            tolerance,
            plan: None,
        }
    }

    /// Remembers the plan decided at `time` (s) from `start`: `action` executed by the lane
    /// driver (choice counted from the lane `start` is in) and the bicycle of `game`,
    /// integrated every `step` seconds for `duration` seconds.
    #[allow(clippy::too_many_arguments)]
    pub fn record(
        &mut self,
        road: &Highway,
        game: &GameConfig,
        time: f64,
        start: &VehicleState,
        action: &Action,
        step: f64,
        duration: f64,
    ) {
        if !(step.is_finite() && step > 0.0 && duration.is_finite() && duration >= step) {
            self.plan = None;
            return;
        }
        let d = road.to_frenet_point(&start.position()).d;
        let mut driver = crate::vehicle::LaneDriver::start(road, d, action.lane);
        let n = (duration / step).ceil() as usize;
        let mut s = *start;
        let mut states = Vec::with_capacity(n + 1);
        states.push(s);
        for _ in 0..n {
            let steer = driver.steer(road, &game.bicycle, &game.steering, &s);
            s = game.bicycle.step(&s, action.accel, steer, step);
            states.push(s);
        }
        self.plan = Some((time, step, states));
    }

    /// Forgets the plan (a new episode, a reset vehicle, a fallback).
    pub fn clear(&mut self) {
        self.plan = None;
    }

    /// The previous plan's state at `time`: its state at the nearest step when `time` is
    /// within a thousandth of a step of it (the simulator decides on its steps), linearly
    /// interpolated otherwise; `None` without a plan or outside it.
    pub fn planned_at(&self, time: f64) -> Option<VehicleState> {
        let (t0, step, states) = self.plan.as_ref()?;
        let k = (time - t0) / step;
        let last = (states.len() - 1) as f64;
        if !(k >= -1e-3 && k <= last + 1e-3) {
            return None;
        }
        let near = k.round();
        if (k - near).abs() <= 1e-3 {
            return states.get(near.clamp(0.0, last) as usize).copied();
        }
        let i = k.floor() as usize;
        let (a, b, w) = (states[i], states[i + 1], k - k.floor());
        // Not `Point2::lerp` (`a (1 - w) + b w`), which rounds differently from the plan's
        // own formula.
        let at = a.position() + (b.position() - a.position()) * w;
        Some(VehicleState {
            x: at.x,
            y: at.y,
            v: a.v + w * (b.v - a.v),
            phi: a.phi + w * crate::vehicle::wrap_angle(b.phi - a.phi),
            beta: a.beta + w * (b.beta - a.beta),
        })
    }

    /// The state the decision at `time` starts from for a vehicle measured in `measured`:
    /// the plan's state when the measurement is within the tolerance of it, the measurement
    /// otherwise.
    pub fn start(&self, road: &Highway, time: f64, measured: &VehicleState) -> Start {
        let replan = Start {
            state: *measured,
            stitched: false,
        };
        let Some(p) = self.planned_at(time) else {
            return replan;
        };
        let (m, q) = (
            road.to_frenet_point(&measured.position()),
            road.to_frenet_point(&p.position()),
        );
        let within = (m.d - q.d).abs() <= self.tolerance.lateral
            && (m.s - q.s).abs() <= self.tolerance.longitudinal;
        if within {
            Start {
                state: p,
                stitched: true,
            }
        } else {
            replan
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn road() -> Highway {
        Highway::straight(3, 5.0, 3000.0).expect("road")
    }

    fn at(x: f64, y: f64) -> VehicleState {
        VehicleState {
            x,
            y,
            v: 27.0,
            phi: 0.0,
            beta: 0.0,
        }
    }

    const LEFT: Action = Action {
        accel: 0.0,
        lane: crate::vehicle::LaneChoice::Left,
    };

    /// The lane driver's change from lane 0, every 0.05 s for 1 s (as the simulator
    /// integrates it).
    fn lane_driver(from: VehicleState, steps: usize) -> Vec<VehicleState> {
        let (road, game) = (road(), GameConfig::default());
        let mut driver = crate::vehicle::LaneDriver::start(&road, from.y, LEFT.lane);
        let mut s = from;
        let mut out = vec![s];
        for _ in 0..steps {
            let steer = driver.steer(&road, &game.bicycle, &game.steering, &s);
            s = game.bicycle.step(&s, 0.0, steer, 0.05);
            out.push(s);
        }
        out
    }

    #[test]
    fn a_vehicle_on_its_plan_starts_from_exactly_where_it_is() {
        let mut st = Stitcher::default();
        let from = at(0.0, 2.5);
        st.record(
            &road(),
            &GameConfig::default(),
            10.0,
            &from,
            &LEFT,
            0.05,
            1.0,
        );
        let truth = lane_driver(from, 10);
        let s = st.start(&road(), 10.0 + 10.0 * 0.05, &truth[10]);
        assert!(s.stitched);
        assert_eq!(s.state, truth[10], "bit for bit");
        assert!(truth[10].y > 2.6, "it is changing lanes");
    }

    #[test]
    fn within_the_tolerance_the_decision_starts_from_the_plan() {
        let mut st = Stitcher::default();
        let from = at(0.0, 2.5);
        st.record(
            &road(),
            &GameConfig::default(),
            10.0,
            &from,
            &LEFT,
            0.05,
            1.0,
        );
        let truth = lane_driver(from, 20);
        // Between two steps: interpolated.
        let p = st.planned_at(10.525).expect("within the plan");
        assert!(p.x > truth[10].x && p.x < truth[11].x);
        // 1.4 m to the right of the plan, 2 m behind: still the plan.
        let off = at(truth[10].x - 2.0, truth[10].y - 1.4);
        let s = st.start(&road(), 10.5, &off);
        assert!(s.stitched);
        assert_eq!(s.state, truth[10]);
    }

    #[test]
    fn beyond_the_tolerance_or_the_plan_it_starts_from_the_measurement() {
        let mut st = Stitcher::default();
        let from = at(0.0, 2.5);
        let truth = lane_driver(from, 20);
        assert!(!st.start(&road(), 10.5, &truth[10]).stitched, "no plan yet");
        st.record(
            &road(),
            &GameConfig::default(),
            10.0,
            &from,
            &LEFT,
            0.05,
            1.0,
        );
        let p = truth[10];
        for (m, why) in [
            (at(p.x, p.y + 1.6), "1.6 m across the road"),
            (at(p.x - 3.0, p.y), "3 m along it"),
        ] {
            let s = st.start(&road(), 10.5, &m);
            assert!(!s.stitched, "{why}");
            assert_eq!(s.state, m);
        }
        assert!(
            !st.start(&road(), 11.2, &truth[20]).stitched,
            "after the plan"
        );
        assert!(!st.start(&road(), 9.9, &from).stitched, "before it");
        st.clear();
        assert!(!st.start(&road(), 10.5, &p).stitched);
    }
}
