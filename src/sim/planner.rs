//! Deciding for one vehicle: build the game from that vehicle's point of view, solve it, take
//! its own component of the equilibrium, and turn it into a command.
//!
//! This is the function the simulator's `ne` behaviour uses and the one the ROS planner node
//! calls with the vehicles it perceives ([`plan`], then [`Plan::command`] at its own rate).

use super::SimError;
use crate::game::{
    Action, ActionSpace, AgentId, AgentSpec, BoxDims, Environment, Game, GameConfig,
    InverseDistance, Kinematics, PairTerm, TanhBox, Weights,
};
use crate::planner::envelope::{self, EnvelopeParams, Restriction};
use crate::solve::{Solution, Solver};
use crate::vehicle::{LaneDriver, VehicleState};
use serde::{Deserialize, Serialize};

/// What a planner knows about one vehicle (itself included).
#[derive(Debug, Clone, PartialEq)]
pub struct Observed {
    pub id: AgentId,
    /// Current state: bicycle state on a highway, station and speed on an intersection route.
    pub kinematics: Kinematics,
    /// Desired speed assumed for this vehicle, m/s.
    pub desired_speed: f64,
    /// Cost weights assumed for this vehicle.
    pub weights: Weights,
    /// Footprint (the vehicle's own length and width; defaults only where none is known).
    pub dims: BoxDims,
    /// Its observed behaviour has shown it to play the game: the decision core's beliefs
    /// make *player* its most likely kind, firmly ([`crate::planner::beliefs::Belief::trusted`]).
    /// Only then may the safety envelope assume it responds to the others
    /// ([`crate::planner::envelope::EnvelopeParams::players_accel_time`]). Always false
    /// without tracks and beliefs (the world's and the node's raw observations).
    pub believed_player: bool,
}

/// Finite (`21` lane-change actions / an acceleration list) or continuous (`[-3, 3]`) game.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum ActionKind {
    #[default]
    Finite,
    Continuous,
}

/// Strategy sets used when building a game (paper defaults).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ActionConfig {
    /// Finite or continuous accelerations.
    pub kind: ActionKind,
    /// Accelerations of the finite game, m/s^2 (paper: -3..3 in steps of 1).
    pub accelerations: Vec<f64>,
    /// Lower end of the continuous interval, m/s^2 (paper: -3).
    pub accel_min: f64,
    /// Upper end of the continuous interval, m/s^2 (paper: 3).
    pub accel_max: f64,
    /// Offer the left / keep / right lane choices on highways (paper: yes).
    pub lane_changes: bool,
}

impl Default for ActionConfig {
    fn default() -> Self {
        Self {
            kind: ActionKind::Finite,
            accelerations: crate::game::PAPER_ACCELERATIONS.to_vec(),
            accel_min: -3.0,
            accel_max: 3.0,
            lane_changes: true,
        }
    }
}

impl ActionConfig {
    /// The strategy set of a vehicle in `env`.
    pub fn space(&self, env: &Environment) -> ActionSpace {
        match (self.kind, env) {
            (ActionKind::Continuous, _) => ActionSpace::Interval {
                lo: self.accel_min,
                hi: self.accel_max,
            },
            (ActionKind::Finite, Environment::Highway(_)) if self.lane_changes => {
                ActionSpace::Finite(
                    self.accelerations
                        .iter()
                        .flat_map(|&a| {
                            crate::vehicle::LaneChoice::ALL.map(|lane| Action { accel: a, lane })
                        })
                        .collect(),
                )
            }
            (ActionKind::Finite, _) => ActionSpace::accelerations(&self.accelerations),
        }
    }
}

/// Everything a planner needs besides the vehicles and the solver.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PlannerConfig {
    /// Horizon, bicycle and steering parameters, off-road penalty, tie-break.
    pub game: GameConfig,
    /// Highway pair cost (paper eq. tanh_cost).
    pub tanh_box: TanhBox,
    /// Intersection pair cost (paper eq. cost_inverse).
    pub inverse_distance: InverseDistance,
    /// Strategy sets.
    pub actions: ActionConfig,
    /// Only vehicles within this distance (m) of the deciding vehicle take part in its game;
    /// `None` = all of them (the paper's 5-vehicle games).
    pub range: Option<f64>,
    /// Vehicles that do not play the game (an ego driven by a baseline controller, say): every
    /// other planner predicts them holding their current speed, as a single-strategy agent
    /// (acceleration 0), instead of assuming they play the equilibrium.
    pub non_strategic: Vec<AgentId>,
    /// Vehicles held to a prediction instead of playing: each is a single-strategy agent
    /// holding its action (set per decision from the beliefs, [`crate::planner::intentions`]).
    /// Fixing one agent's strategy keeps the game an exact potential game over the others
    /// (its pair terms become self terms of theirs).
    pub predicted: Vec<(AgentId, Action)>,
    /// The safety envelope restricting the deciding vehicle's own strategy set
    /// (`None`: the paper's method, unrestricted).
    pub envelope: Option<EnvelopeParams>,
}

impl PlannerConfig {
    /// The paper's method, unrestricted: seven accelerations x {left, keep, right} each held
    /// for the whole horizon, the fixed 7 m x 4.5 m tanh box between centres at the 0.5 s
    /// samples, every vehicle a player, no safety envelope. Equal to `PlannerConfig::default()`
    /// (the `pfo_paper` column).
    pub fn paper() -> Self {
        Self::default()
    }

    /// Our highway planner (the `pfo` column), the paper's game with three changes:
    ///
    /// - the safety envelope ([`crate::planner::envelope::highway`]) restricts the deciding
    ///   vehicle's actions to those that are RSS-safe (`envelope:`
    ///   [`EnvelopeParams::highway`]);
    /// - the pair term uses each vehicle's own length and width and charges crossings between
    ///   samples (`tanh_box:` [`TanhBox::footprints`]);
    /// - positive accelerations stop at each vehicle's desired speed
    ///   (`game.saturate_at_desired`), so the ego can reach and hold its desired speed.
    ///
    /// Other settings (horizon, weights, range, `non_strategic`) are the caller's, as for
    /// [`PlannerConfig::paper`]; set `non_strategic` for vehicles known not to play (the
    /// envelope's guarantee does not depend on it: it assumes only RSS bounds of the others).
    ///
    /// In a simulated world the settings go where the world reads them: either the whole
    /// `WorldConfig::planner`, or, from a [`crate::sim::Scenario`], `scenario.game` and
    /// `scenario.tanh_box` from this config and `envelope` on the ego's vehicle entry only
    /// (so that only the ego's own set is restricted; the others' predicted games are the
    /// same either way).
    pub fn highway_safe() -> Self {
        Self {
            game: GameConfig {
                saturate_at_desired: true,
                ..GameConfig::default()
            },
            tanh_box: TanhBox::footprints(),
            envelope: Some(EnvelopeParams::highway()),
            ..Self::default()
        }
    }

    fn pair_term(&self, env: &Environment) -> PairTerm {
        match env {
            Environment::Highway(_) => PairTerm::TanhBox(self.tanh_box),
            Environment::Intersection(_) => PairTerm::InverseDistance(self.inverse_distance),
        }
    }
}

/// Position (x, y) of an observed vehicle.
pub fn position(k: &Kinematics) -> (f64, f64) {
    match k {
        Kinematics::Highway(s) => (s.x, s.y),
        Kinematics::Route { route, s, .. } => {
            let p = route.path.pose(*s);
            (p.x, p.y)
        }
    }
}

/// The game vehicle `me` plays, as it sees it: every observed vehicle within
/// [`PlannerConfig::range`] is a player with its assumed desired speed and weights; agents are
/// ordered by id so every vehicle that sees the same traffic builds the same game.
pub fn build_game(
    env: &Environment,
    me: AgentId,
    vehicles: &[Observed],
    cfg: &PlannerConfig,
) -> Result<Game, SimError> {
    build_restricted_game(env, me, vehicles, cfg).map(|(game, _)| game)
}

/// [`build_game`], with `me`'s strategy set restricted by the safety envelope when
/// [`PlannerConfig::envelope`] is set (the restriction is returned beside the game). The
/// envelope sees every observed vehicle, not only those within [`PlannerConfig::range`].
pub fn build_restricted_game(
    env: &Environment,
    me: AgentId,
    vehicles: &[Observed],
    cfg: &PlannerConfig,
) -> Result<(Game, Option<Restriction>), SimError> {
    let mine = vehicles
        .iter()
        .find(|v| v.id == me)
        .ok_or(SimError::UnknownVehicle { id: me.0 })?;
    let origin = position(&mine.kinematics);
    let actions = cfg.actions.space(env);
    let restriction = cfg.envelope.as_ref().map(|p| {
        let others: Vec<&Observed> = vehicles.iter().filter(|v| v.id != me).collect();
        envelope::restrict(env, mine, &others, &actions, &cfg.game, p)
    });
    let pair_term = cfg.pair_term(env);
    let mut agents: Vec<AgentSpec> = vehicles
        .iter()
        .filter(|v| {
            v.id == me
                || cfg.range.is_none_or(|r| {
                    let p = position(&v.kinematics);
                    (p.0 - origin.0).hypot(p.1 - origin.1) <= r
                })
        })
        .map(|v| AgentSpec {
            id: v.id,
            kinematics: v.kinematics.clone(),
            desired_speed: v.desired_speed,
            weights: v.weights,
            actions: if v.id == me {
                restriction
                    .as_ref()
                    .map_or_else(|| actions.clone(), |r| r.actions.clone())
            } else if let Some((_, a)) = cfg.predicted.iter().find(|(id, _)| *id == v.id) {
                match actions {
                    ActionSpace::Finite(_) => ActionSpace::Finite(vec![*a]),
                    ActionSpace::Interval { .. } => ActionSpace::Interval {
                        lo: a.accel,
                        hi: a.accel,
                    },
                }
            } else if cfg.non_strategic.contains(&v.id) {
                match actions {
                    ActionSpace::Finite(_) => ActionSpace::Finite(vec![Action::keep(0.0)]),
                    ActionSpace::Interval { .. } => ActionSpace::Interval { lo: 0.0, hi: 0.0 },
                }
            } else {
                actions.clone()
            },
            pair_term: pair_term.clone(),
            dims: v.dims,
        })
        .collect();
    agents.sort_by_key(|a| a.id);
    // An envelope ego at an intersection plays crossing strategies: its envelope lets it
    // clear a crossing first by accelerating, which the paper's 4 s held accelerations
    // score as accelerating far beyond the crossing ([`GameConfig::return_after_box`]). The
    // study's envelope egos, `pgame simulate` and the node decide alike through here.
    let mut game_cfg = cfg.game;
    if cfg.envelope.is_some() && matches!(env, Environment::Intersection(_)) {
        game_cfg.return_after_box = true;
    }
    let game = Game::new(env.clone(), agents, game_cfg)
        .map_err(|source| SimError::Game { id: me.0, source })?;
    Ok((game, restriction))
}

/// The outcome of one decision.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// The deciding vehicle's own command over the first planning step: its component of the
    /// equilibrium as executed when held ([`Game::executed`]: a strategy that saturates at the
    /// desired speed within the step becomes its mean acceleration over the step). The
    /// strategy itself is `solution.profile`'s.
    pub action: Action,
    /// The whole solution (profile, potential, NE gaps, status, trace, time).
    pub solution: Solution,
    /// Ids of the game's players, in game order.
    pub players: Vec<AgentId>,
    /// The safety envelope's restriction of the deciding vehicle's set, when one was applied.
    pub envelope: Option<Restriction>,
}

impl Plan {
    /// Acceleration (m/s^2) and steering (rad) to apply now for a highway vehicle in state
    /// `state`, with `driver` the lane driver started by [`Plan::driver`] at decision time
    /// (kept by the caller between decisions, as the simulator does).
    pub fn command(
        &self,
        env: &Environment,
        cfg: &PlannerConfig,
        driver: &mut LaneDriver,
        state: &VehicleState,
    ) -> (f64, f64) {
        match env {
            Environment::Highway(road) => {
                let steer = driver.steer(road, &cfg.game.bicycle, &cfg.game.steering, state);
                (self.action.accel, steer)
            }
            Environment::Intersection(_) => (self.action.accel, 0.0),
        }
    }

    /// The lane driver executing this plan's lane choice from `state` (highways only).
    pub fn driver(&self, env: &Environment, state: &VehicleState) -> Option<LaneDriver> {
        match env {
            Environment::Highway(road) => {
                let f = road.to_frenet(state.x, state.y);
                Some(LaneDriver::start(road, f.d, self.action.lane))
            }
            Environment::Intersection(_) => None,
        }
    }
}

/// Decides for vehicle `me`: builds its game ([`build_game`]), solves it with `solver` and
/// returns its own component.
pub fn plan(
    env: &Environment,
    me: AgentId,
    vehicles: &[Observed],
    cfg: &PlannerConfig,
    solver: &dyn Solver,
) -> Result<Plan, SimError> {
    let (game, restriction) = build_restricted_game(env, me, vehicles, cfg)?;
    let mut plan = solve_for(&game, me, solver)?;
    plan.envelope = restriction;
    Ok(plan)
}

/// Solves a built game and extracts `me`'s component.
pub fn solve_for(game: &Game, me: AgentId, solver: &dyn Solver) -> Result<Plan, SimError> {
    let solution = solver
        .solve(game)
        .map_err(|source| SimError::Solve { id: me.0, source })?;
    let k = game
        .index_of(me)
        .ok_or(SimError::UnknownVehicle { id: me.0 })?;
    let strategy = *solution
        .profile
        .get(k)
        .ok_or_else(|| SimError::Controller {
            id: me.0,
            reason: format!(
                "solver returned {} actions for {} players",
                solution.profile.len(),
                game.n()
            ),
        })?;
    Ok(Plan {
        action: game.executed(k, &strategy),
        players: game.agents().iter().map(|a| a.id).collect(),
        solution,
        envelope: None,
    })
}
