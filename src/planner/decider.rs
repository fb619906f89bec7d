//! The decision core: one deciding vehicle's pipeline from observed states to its plan,
//! shared by the simulator's `ne` behaviour with intentions and the ROS planner node, so
//! every stage is testable without DDS (DESIGN.md, "Layers and data flow"):
//!
//! observed states ─► tracks per id ─► beliefs ─► game (non-players held to their
//! predictions, the deciding vehicle's set restricted by the safety envelope) ─► solve ─►
//! plan, and the predictions each hypothesis makes for the next decision.
//!
//! Holding a vehicle to a single predicted action keeps the game an exact potential game
//! over the remaining players: a one-action strategy set is still a strategy set, the
//! potential `F` is the same function restricted to a smaller product set, and its
//! minimiser is a Nash equilibrium of the restricted game (the held vehicle has no
//! unilateral deviation at all). The same argument covers the envelope's restriction of
//! the deciding vehicle's own set.
//!
//! The edges differ only in what they do around it: the simulator feeds it the world's
//! states at decision instants; the node feeds it every accepted state as it arrives
//! ([`Decider::observe`]) and shapes the game with its lane-change hold
//! ([`Decider::decide`]'s `shape`).

use super::build::{build_restricted_game, solve_for, Plan, PlanError};
use super::config::PlannerConfig;
use super::intentions::{BeliefReport, Intentions};
use super::scene::Observed;
use super::tracks::TrackError;
use crate::game::{Action, AgentId, Environment, Game};
use crate::solve::Solver;

/// Tracks and beliefs of one deciding vehicle, or none (the paper's planner: every other
/// vehicle is a player with the desired speed it announces).
#[derive(Debug, Clone, Default)]
pub struct Decider {
    intentions: Option<Intentions>,
}

/// One decision's outcome with its evidence.
#[derive(Debug, Clone)]
pub struct Decided {
    /// The game that was solved (after `shape`).
    pub game: Game,
    /// The deciding vehicle's plan (its executed action, the solution, the envelope's
    /// restriction when one applied).
    pub plan: Plan,
    /// The scene as the game saw it (estimated desired speeds where unknown).
    pub vehicles: Vec<Observed>,
    /// Vehicles held to a prediction (believed not to play), with that prediction.
    pub predicted: Vec<(AgentId, Action)>,
    /// The belief about every other tracked vehicle after this decision's update.
    pub beliefs: Vec<BeliefReport>,
}

impl Decided {
    /// Whether `id` was held to a prediction in this decision.
    pub fn is_predicted(&self, id: AgentId) -> bool {
        self.predicted.iter().any(|(p, _)| *p == id)
    }
}

impl Decider {
    /// With tracks and beliefs (`Some`), or the paper's planner (`None`).
    pub fn new(intentions: Option<Intentions>) -> Self {
        Self { intentions }
    }

    /// Whether this decider keeps tracks and beliefs.
    pub fn has_intentions(&self) -> bool {
        self.intentions.is_some()
    }

    /// The tracks and beliefs, if kept.
    pub fn intentions(&self) -> Option<&Intentions> {
        self.intentions.as_ref()
    }

    /// Records an observed state of `v` at time `t` (s). Without intentions nothing is kept.
    /// A sample that does not advance the vehicle's track in time is refused.
    pub fn observe(&mut self, t: f64, env: &Environment, v: &Observed) -> Result<(), TrackError> {
        match &mut self.intentions {
            Some(i) => i.observe(t, env, v),
            None => Ok(()),
        }
    }

    /// Forgets every track and belief (a new episode: time went backwards).
    pub fn reset(&mut self) {
        if let Some(i) = &mut self.intentions {
            i.clear();
        }
    }

    /// One decision of `me` at time `now` (s) among `vehicles` (`me` included): update the
    /// beliefs from what each vehicle did since the last decision, build the game with the
    /// envelope and the predictions (`cfg.predicted` is extended with this decision's),
    /// let `shape` adjust it (e.g. the node's lane-change hold), solve with `solver`, and
    /// record what each hypothesis predicts for the next decision. `given(id)` says that
    /// `id`'s desired speed came with its state and is kept instead of the estimate.
    #[allow(clippy::too_many_arguments)]
    pub fn decide(
        &mut self,
        env: &Environment,
        cfg: &PlannerConfig,
        now: f64,
        me: AgentId,
        vehicles: &[Observed],
        given: &dyn Fn(AgentId) -> bool,
        shape: &dyn Fn(Game) -> Result<Game, PlanError>,
        solver: &dyn Solver,
    ) -> Result<Decided, PlanError> {
        let Some(intentions) = &mut self.intentions else {
            let (game, restriction) = build_restricted_game(env, me, vehicles, cfg)?;
            let game = shape(game)?;
            let mut plan = solve_for(&game, me, solver)?;
            plan.envelope = restriction;
            return Ok(Decided {
                game,
                plan,
                vehicles: vehicles.to_vec(),
                predicted: cfg.predicted.clone(),
                beliefs: Vec::new(),
            });
        };
        let prepared = intentions.prepare(now, env, me, vehicles, given);
        let mut predicted = cfg.predicted.clone();
        for p in &prepared.predicted {
            if !predicted.iter().any(|(id, _)| *id == p.0) {
                predicted.push(*p);
            }
        }
        let cfg = PlannerConfig {
            predicted,
            ..cfg.clone()
        };
        let (game, restriction) = build_restricted_game(env, me, &prepared.vehicles, &cfg)?;
        let game = shape(game)?;
        let mut plan = solve_for(&game, me, solver)?;
        plan.envelope = restriction;
        intentions.record(
            now,
            env,
            me,
            &prepared.vehicles,
            &game,
            &plan.solution.profile,
            &cfg.predicted,
            &cfg.actions.space(env),
        );
        Ok(Decided {
            game,
            plan,
            vehicles: prepared.vehicles,
            predicted: cfg.predicted,
            beliefs: intentions.reports(me),
        })
    }
}
