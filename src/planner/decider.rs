//! The decision core: one deciding vehicle's pipeline from observed states to its plan,
//! shared by the simulator's `ne` behaviour with intentions and the ROS planner node, so
//! every stage is testable without DDS (docs/architecture.md, "Data flow"):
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
//! ([`DecideRequest::shape`]).

use super::build::{build_game_holding, solve_for, Plan, PlanError};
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

    /// Records the predicted path a perception stack gave with the state of `id` observed
    /// at `t` (s), or that it came without one ([`Intentions::expect`]). Without intentions
    /// nothing is kept: the paper's planner has no beliefs for a path to weigh in.
    pub fn expect(
        &mut self,
        id: AgentId,
        t: f64,
        path: Option<super::predicted_path::PredictedPath>,
    ) {
        if let Some(i) = &mut self.intentions {
            i.expect(id, t, path);
        }
    }

    /// Forgets every track and belief (a new episode: time went backwards).
    pub fn reset(&mut self) {
        if let Some(i) = &mut self.intentions {
            i.clear();
        }
    }

    /// One decision (see [`DecideRequest`]): update the beliefs from what each vehicle did
    /// since the last decision, build the game with the envelope and the predictions (the
    /// configured ones and this decision's), let `shape` adjust it, solve, and record what
    /// each hypothesis predicts for the next decision.
    pub fn decide(&mut self, req: &DecideRequest<'_>) -> Result<Decided, PlanError> {
        let DecideRequest {
            env,
            cfg,
            now,
            me,
            vehicles,
            given,
            shape,
            solver,
        } = *req;
        // Where a vehicle's exit is still unknown, the game predicts the prior route
        // (the envelope guards against every route it may take).
        let hidden: Vec<Observed>;
        let vehicles = match (env, &cfg.envelope) {
            (Environment::Intersection(ix), Some(p)) if p.route_hypotheses => {
                hidden = vehicles
                    .iter()
                    .map(|v| {
                        if v.id == me {
                            v.clone()
                        } else {
                            crate::planner::envelope::intersection::route_prior(ix, v, p)
                        }
                    })
                    .collect();
                &hidden[..]
            }
            _ => vehicles,
        };
        let Some(intentions) = &mut self.intentions else {
            let (game, restriction) = build_game_holding(env, me, vehicles, cfg, &cfg.predicted)?;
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
        let horizon = cfg.game.horizon.dt * cfg.game.horizon.steps as f64;
        let prepared = intentions.prepare(now, env, me, vehicles, given, horizon);
        let mut predicted = cfg.predicted.clone();
        for p in &prepared.predicted {
            if !predicted.iter().any(|(id, _)| *id == p.0) {
                predicted.push(*p);
            }
        }
        let (game, restriction) = build_game_holding(env, me, &prepared.vehicles, cfg, &predicted)?;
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
            &predicted,
            &cfg.actions.space(env),
        );
        Ok(Decided {
            game,
            plan,
            vehicles: prepared.vehicles,
            predicted,
            beliefs: intentions.reports(me),
        })
    }
}

/// What one decision is asked: who decides, when, among whom, with what.
#[derive(Clone, Copy)]
pub struct DecideRequest<'a> {
    pub env: &'a Environment,
    pub cfg: &'a PlannerConfig,
    /// \[s\] the decision's time (tracks and beliefs are stamped with it).
    pub now: f64,
    /// The deciding vehicle.
    pub me: AgentId,
    /// Every vehicle of the scene, `me` included.
    pub vehicles: &'a [Observed],
    /// Whether a vehicle's desired speed came with its state and is kept instead of the
    /// beliefs' estimate ([`everyone`]: all of them, as in the simulator).
    pub given: &'a dyn Fn(AgentId) -> bool,
    /// Adjusts the built game before the solve (the ego's stitched start and lane-change
    /// hold; [`unshaped`]: none).
    pub shape: &'a dyn Fn(Game) -> Result<Game, PlanError>,
    pub solver: &'a dyn Solver,
}

impl<'a> DecideRequest<'a> {
    /// `me` deciding at `now` among `vehicles`, every desired speed given, the game unshaped.
    pub fn new(
        env: &'a Environment,
        cfg: &'a PlannerConfig,
        now: f64,
        me: AgentId,
        vehicles: &'a [Observed],
        solver: &'a dyn Solver,
    ) -> Self {
        Self {
            env,
            cfg,
            now,
            me,
            vehicles,
            given: &everyone,
            shape: &unshaped,
            solver,
        }
    }
}

/// Every vehicle's desired speed came with its state.
pub fn everyone(_: AgentId) -> bool {
    true
}

/// The built game, solved as it is.
pub fn unshaped(game: Game) -> Result<Game, PlanError> {
    Ok(game)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::game::{ActionSpace, BoxDims, Kinematics, Weights};
    use crate::planner::beliefs::BeliefParams;
    use crate::planner::build::plan;
    use crate::planner::manoeuvre::with_own_actions;
    use crate::planner::tracks::TrackParams;
    use crate::road::Highway;
    use crate::solve::ExactPfo;
    use crate::vehicle::VehicleState;

    const EGO: AgentId = AgentId(0);
    const CAR: AgentId = AgentId(1);

    fn road() -> Environment {
        Environment::Highway(Highway::straight(3, 5.0, 10_000.0).expect("road").into())
    }

    fn vehicle(id: AgentId, x: f64, lane: usize, speed: f64, desired: f64) -> Observed {
        Observed {
            id,
            kinematics: Kinematics::Highway(VehicleState {
                x,
                y: (lane as f64 + 0.5) * 5.0,
                v: speed,
                phi: 0.0,
                beta: 0.0,
            }),
            desired_speed: desired,
            weights: Weights::default(),
            dims: BoxDims::default(),
            believed_player: false,
            accel: None,
        }
    }

    /// The ego at 25 m/s in lane 0 and, at time `t`, a car that keeps 20 m/s in lane 1 while
    /// announcing 25 m/s (the paper's game asks it to speed up).
    fn scene(t: f64) -> Vec<Observed> {
        vec![
            vehicle(EGO, 25.0 * t, 0, 25.0, 25.0),
            vehicle(CAR, 30.0 + 20.0 * t, 1, 20.0, 25.0),
        ]
    }

    fn tracking() -> Decider {
        Decider::new(Some(Intentions::new(
            TrackParams::default(),
            BeliefParams::default(),
        )))
    }

    #[test]
    fn without_intentions_a_decision_is_the_plain_plan() {
        let (env, cfg, solver) = (road(), PlannerConfig::paper(), ExactPfo::default());
        let vehicles = scene(0.0);
        let decided = Decider::new(None)
            .decide(&DecideRequest::new(
                &env, &cfg, 0.0, EGO, &vehicles, &solver,
            ))
            .expect("decision");
        let planned = plan(&env, EGO, &vehicles, &cfg, &solver).expect("plan");
        assert_eq!(decided.plan.action, planned.action);
        assert_eq!(decided.plan.players, planned.players);
        assert_eq!(decided.plan.solution.profile, planned.solution.profile);
        assert_eq!(decided.vehicles, vehicles);
        assert!(decided.predicted.is_empty() && decided.beliefs.is_empty());
    }

    #[test]
    fn the_shape_hook_adjusts_the_game_that_is_solved() {
        let (env, cfg, solver) = (road(), PlannerConfig::paper(), ExactPfo::default());
        let vehicles = scene(0.0);
        let only = Action::keep(-2.0);
        let shape = |g: Game| -> Result<Game, PlanError> {
            with_own_actions(&g, EGO, ActionSpace::Finite(vec![only]))
                .map_err(|source| PlanError::Game { id: EGO.0, source })
        };
        for mut decider in [Decider::new(None), tracking()] {
            let decided = decider
                .decide(&DecideRequest {
                    shape: &shape,
                    ..DecideRequest::new(&env, &cfg, 0.0, EGO, &vehicles, &solver)
                })
                .expect("decision");
            let k = decided.game.index_of(EGO).expect("ego plays");
            assert_eq!(
                decided.game.agents()[k].actions,
                ActionSpace::Finite(vec![only])
            );
            assert_eq!(decided.plan.action, only);
        }
    }

    /// Decisions every 0.5 s over `decisions` periods, with the states observed at 20 Hz in
    /// between; `given` as in the request.
    fn run(decider: &mut Decider, decisions: usize, given: &dyn Fn(AgentId) -> bool) -> Decided {
        let (env, cfg, solver) = (road(), PlannerConfig::paper(), ExactPfo::default());
        let mut last = None;
        for k in 0..decisions {
            for s in 0..10 {
                let t = 0.5 * k as f64 + 0.05 * s as f64;
                for v in scene(t) {
                    decider.observe(t, &env, &v).expect("time advances");
                }
            }
            let now = 0.5 * k as f64 + 0.45;
            let vehicles = scene(now);
            let decided = decider
                .decide(&DecideRequest {
                    given,
                    ..DecideRequest::new(&env, &cfg, now, EGO, &vehicles, &solver)
                })
                .expect("decision");
            if k == 0 {
                assert!(!decided.is_predicted(CAR), "the prior leans to a player");
            }
            last = Some(decided);
        }
        last.expect("at least one decision")
    }

    #[test]
    fn intentions_hold_a_car_that_keeps_its_speed_to_its_prediction() {
        let decided = run(&mut tracking(), 8, &everyone);
        assert!(decided.is_predicted(CAR), "{:?}", decided.beliefs);
        assert!(decided.predicted.contains(&(CAR, Action::keep(0.0))));
        let k = decided.game.index_of(CAR).expect("in the game");
        assert_eq!(
            decided.game.agents()[k].actions,
            ActionSpace::Finite(vec![Action::keep(0.0)]),
            "held to one action"
        );
        let belief = decided
            .beliefs
            .iter()
            .find(|b| b.id == CAR)
            .expect("belief");
        assert_eq!(
            belief.most_likely,
            crate::planner::beliefs::DriverKind::ConstantSpeed
        );
    }

    #[test]
    fn an_announced_desired_speed_is_kept_only_where_given() {
        let desired = |d: &Decided| {
            d.vehicles
                .iter()
                .find(|v| v.id == CAR)
                .expect("car")
                .desired_speed
        };
        let kept = run(&mut tracking(), 4, &everyone);
        assert_eq!(desired(&kept), 25.0);
        let estimated = run(&mut tracking(), 4, &|id| id != CAR);
        assert!(
            (desired(&estimated) - 25.0).abs() > 0.5,
            "the estimate replaces what was not given: {}",
            desired(&estimated)
        );
    }

    /// A car braking at 2 m/s^2 comes with a predicted path that brakes so: the beliefs
    /// come to hold it to the path's action, the braking the game then plans around.
    #[test]
    fn a_car_that_follows_its_predicted_path_is_held_to_it() {
        use crate::planner::beliefs::DriverKind;
        use crate::planner::predicted_path::PredictedPath;
        let (env, cfg, solver) = (road(), PlannerConfig::paper(), ExactPfo::default());
        let car_at = |t: f64| {
            let v = 20.0 - 2.0 * t;
            vehicle(CAR, 30.0 + 20.0 * t - t * t, 1, v, 25.0)
        };
        let path_at = |t: f64| {
            let points = (0..=8)
                .map(|k| {
                    let tk = t + 0.5 * k as f64;
                    (30.0 + 20.0 * tk - tk * tk, 7.5)
                })
                .collect();
            PredictedPath::new(points, 0.5, 0.7).expect("valid")
        };
        let mut decider = tracking();
        let mut last = None;
        for k in 0..6 {
            for s in 0..10 {
                let t = 0.5 * k as f64 + 0.05 * s as f64;
                decider
                    .observe(t, &env, &vehicle(EGO, 25.0 * t, 0, 25.0, 25.0))
                    .expect("time advances");
                decider.observe(t, &env, &car_at(t)).expect("time advances");
                decider.expect(CAR, t, Some(path_at(t)));
            }
            let now = 0.5 * k as f64 + 0.45;
            let vehicles = vec![vehicle(EGO, 25.0 * now, 0, 25.0, 25.0), car_at(now)];
            let decided = decider
                .decide(&DecideRequest::new(
                    &env, &cfg, now, EGO, &vehicles, &solver,
                ))
                .expect("decision");
            last = Some(decided);
        }
        let decided = last.expect("decisions");
        let belief = decided
            .beliefs
            .iter()
            .find(|b| b.id == CAR)
            .expect("belief");
        assert_eq!(belief.most_likely, DriverKind::PredictedPath, "{belief:?}");
        let held = decided
            .predicted
            .iter()
            .find(|(id, _)| *id == CAR)
            .map(|(_, a)| *a)
            .expect("held to the path");
        assert!((held.accel + 2.0).abs() < 1e-6, "{held:?}");
        // The paths stop: the hypothesis leaves play at the next decision.
        decider.expect(CAR, 3.0, None);
        let now = 3.45;
        let vehicles = vec![vehicle(EGO, 25.0 * now, 0, 25.0, 25.0), car_at(now)];
        let decided = decider
            .decide(&DecideRequest::new(
                &env, &cfg, now, EGO, &vehicles, &solver,
            ))
            .expect("decision");
        let belief = decided
            .beliefs
            .iter()
            .find(|b| b.id == CAR)
            .expect("belief");
        assert_eq!(belief.belief.p_predicted_path, 0.0, "{belief:?}");
        assert_ne!(belief.most_likely, DriverKind::PredictedPath);
    }
}
