//! The ego's planner: what the ego carries from one decision to the next besides tracks and
//! beliefs, and the order in which a decision uses it.
//!
//! 1. **Start**: the game starts from the ego's last plan while the measured state follows
//!    it within the stitching tolerance ([`super::stitch`]); otherwise from the measurement.
//!    The safety envelope always judges the measured state (it is applied when the game is
//!    built, before the start is replaced).
//! 2. **Shape**: stitched, the game starts where its own lane-change law has the ego and
//!    decides as freely as for the lane driver; re-planned from a measurement, a lane change
//!    in progress is held ([`super::manoeuvre`]): finished or aborted, never extended to a
//!    third lane.
//! 3. **Decide** through the decision core ([`super::decider::Decider`]).
//! 4. **Record**: the lane change the decision starts, continues or aborts, and the plan the
//!    next decision stitches to (the lane driver from where this decision started).
//!
//! The ROS planner node runs all four through [`EgoPlanner::decide`]. The simulator's ego
//! decides inside its world's behaviours, which share their solves between vehicles, so the
//! world calls the steps one by one: [`EgoPlanner::start`] and [`EgoPlanner::shape`] while
//! its behaviours decide, [`EgoPlanner::record`] once the decisions are applied.

use super::build::PlanError;
use super::config::PlannerConfig;
use super::decider::{DecideRequest, Decided, Decider};
use super::manoeuvre::{self, LaneChangeHold};
use super::scene::Observed;
use super::stitch::{Start, StitchTolerance, Stitcher};
use crate::game::{Action, AgentId, Environment, Game, GameConfig};
use crate::solve::Solver;
use crate::vehicle::VehicleState;

/// The ego's state between decisions: its last plan (for stitching) and its lane change in
/// progress.
#[derive(Debug, Clone, PartialEq)]
pub struct EgoPlanner {
    /// `None`: every decision starts from the measured state.
    stitcher: Option<Stitcher>,
    /// `None`: lane changes are not held between decisions (the simulator's lane driver
    /// executes a change itself; a plant driven by commands needs the hold).
    hold: Option<LaneChangeHold>,
}

impl Default for EgoPlanner {
    /// Stitching with the default tolerance and the lane-change hold, as the node plans.
    fn default() -> Self {
        Self::new(Some(StitchTolerance::default()), true)
    }
}

/// How the plan the next decision stitches to is sampled.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanSampling {
    /// \[s\] between samples (the node's control step, the simulator's integration step).
    pub step: f64,
    /// \[s\] how far ahead the plan is kept (two decision periods).
    pub span: f64,
}

/// One decision of the ego.
pub struct DecisionRequest<'a> {
    pub env: &'a Environment,
    pub cfg: &'a PlannerConfig,
    /// \[s\] the decision's time (the clock the ego's plans are stamped with).
    pub now: f64,
    pub me: AgentId,
    /// The ego's measured bicycle state (its start on a highway).
    pub measured: VehicleState,
    /// Every vehicle of the scene, the ego included, as its game should see them.
    pub vehicles: &'a [Observed],
    /// Whether a vehicle's desired speed came with its state (kept instead of the estimate).
    pub given: &'a dyn Fn(AgentId) -> bool,
    pub solver: &'a dyn Solver,
    pub sampling: PlanSampling,
}

/// A decision of the ego and the state its game started from.
#[derive(Debug, Clone)]
pub struct EgoDecided {
    pub decided: Decided,
    /// Where the game started: the stitched state, or the measurement.
    pub start: VehicleState,
}

impl EgoPlanner {
    /// With stitching at `stitching` (`None`: off) and, if `hold_lane_change`, the lane
    /// change in progress held between decisions.
    pub fn new(stitching: Option<StitchTolerance>, hold_lane_change: bool) -> Self {
        Self {
            stitcher: stitching.map(Stitcher::new),
            hold: hold_lane_change.then(LaneChangeHold::default),
        }
    }

    /// Switches trajectory stitching (`None`: off), forgetting the last plan.
    pub fn set_stitching(&mut self, tolerance: Option<StitchTolerance>) {
        self.stitcher = tolerance.map(Stitcher::new);
    }

    /// Switches the lane-change hold on or off (on keeps a change already remembered).
    pub fn set_lane_change_hold(&mut self, on: bool) {
        match (on, self.hold.is_some()) {
            (true, false) => self.hold = Some(LaneChangeHold::default()),
            (false, true) => self.hold = None,
            _ => {}
        }
    }

    /// The lane change in progress, when changes are held.
    pub fn lane_change(&self) -> Option<&LaneChangeHold> {
        self.hold.as_ref()
    }

    /// Forgets the last plan: the ego no longer follows it (a fallback was published).
    pub fn forget_plan(&mut self) {
        if let Some(s) = &mut self.stitcher {
            s.clear();
        }
    }

    /// Forgets the last plan and the lane change in progress (a new episode).
    pub fn reset(&mut self) {
        self.forget_plan();
        if let Some(h) = &mut self.hold {
            h.clear();
        }
    }

    /// Where the ego's game starts at `now` on a highway: with stitching on, its last
    /// plan's state while `measured` follows that plan within the tolerance; `measured`
    /// otherwise. `None` off the highway (route vehicles are not stitched).
    pub fn start(&self, env: &Environment, now: f64, measured: &VehicleState) -> Option<Start> {
        let Environment::Highway(road) = env else {
            return None;
        };
        Some(match &self.stitcher {
            Some(stitcher) => stitcher.start(road, now, measured),
            None => Start {
                state: *measured,
                stitched: false,
            },
        })
    }

    /// `game` (the ego's, `me`) as the ego's decision sees itself from `start`: started
    /// from its stitched state, or with its own strategy set restricted by the lane change
    /// in progress. `None`: nothing changed.
    pub fn shape(
        &self,
        env: &Environment,
        me: AgentId,
        start: Option<&Start>,
        game: &Game,
    ) -> Result<Option<Game>, PlanError> {
        let (Environment::Highway(road), Some(start)) = (env, start) else {
            return Ok(None);
        };
        let err = |source| PlanError::Game { id: me.0, source };
        if start.stitched {
            return manoeuvre::with_own_start(game, me, start.state)
                .map(Some)
                .map_err(err);
        }
        let (Some(hold), Some(k)) = (&self.hold, game.index_of(me)) else {
            return Ok(None);
        };
        match hold.restrict(road, &start.state, &game.agents()[k].actions) {
            Some(held) => manoeuvre::with_own_actions(game, me, held)
                .map(Some)
                .map_err(err),
            None => Ok(None),
        }
    }

    /// After a decision that started from `start` with `action` at `now`: remembers the
    /// lane change it starts, continues or aborts, and the plan the next decision stitches
    /// to (the game's lane driver from `start`, sampled as `sampling` says). Highways only.
    pub fn record(
        &mut self,
        env: &Environment,
        game: &GameConfig,
        now: f64,
        start: &VehicleState,
        action: &Action,
        sampling: PlanSampling,
    ) {
        let Environment::Highway(road) = env else {
            return;
        };
        self.record_lane_change(env, start, action);
        if let Some(stitcher) = &mut self.stitcher {
            stitcher.record(road, game, now, start, action, sampling.step, sampling.span);
        }
    }

    /// Remembers the lane change `action` starts, continues or aborts from `state` (when
    /// changes are held; highways only).
    pub fn record_lane_change(&mut self, env: &Environment, state: &VehicleState, action: &Action) {
        if let (Environment::Highway(road), Some(hold)) = (env, &mut self.hold) {
            hold.record(road, state, action);
        }
    }

    /// One decision: start, shape, decide through `decider`, record (module documentation).
    pub fn decide(
        &mut self,
        decider: &mut Decider,
        req: DecisionRequest<'_>,
    ) -> Result<EgoDecided, PlanError> {
        let start = self.start(req.env, req.now, &req.measured);
        let decided = decider.decide(&DecideRequest {
            given: req.given,
            shape: &|game| {
                Ok(self
                    .shape(req.env, req.me, start.as_ref(), &game)?
                    .unwrap_or(game))
            },
            ..DecideRequest::new(req.env, req.cfg, req.now, req.me, req.vehicles, req.solver)
        })?;
        let from = start.map_or(req.measured, |s| s.state);
        self.record(
            req.env,
            &req.cfg.game,
            req.now,
            &from,
            &decided.plan.action,
            req.sampling,
        );
        Ok(EgoDecided {
            decided,
            start: from,
        })
    }
}
