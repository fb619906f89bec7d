//! Deciding for one vehicle: build the game from that vehicle's point of view, solve it and
//! take its own component of the equilibrium. The simulator's `ne` behaviour, the study's
//! egos and the ego's planner (`ego::EgoPlanner`) all decide through here.

use super::config::PlannerConfig;
use super::envelope::{self, Restriction};
use super::scene::{position, relevant_first, Observed};
use crate::error::{GameError, SolveError};
use crate::game::{Action, ActionSpace, AgentId, AgentSpec, Environment, Game};
use crate::solve::{Solution, Solver};
use crate::vehicle::{LaneDriver, VehicleState};
use thiserror::Error;

/// Why a decision could not be made (the node answers with its fallback, the simulator stops).
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum PlanError {
    #[error("vehicle {id}: cannot build its game: {source}")]
    Game { id: u32, source: GameError },
    #[error("vehicle {id}: solver failed: {source}")]
    Solve { id: u32, source: SolveError },
    #[error("vehicle {id}: controller failed: {reason}")]
    Controller { id: u32, reason: String },
    #[error("no vehicle with id {id}")]
    UnknownVehicle { id: u32 },
}

/// The game vehicle `me` plays, as it sees it: every observed vehicle within
/// [`PlannerConfig::range`] is a player with its assumed desired speed and weights; agents are
/// ordered by id so every vehicle that sees the same traffic builds the same game.
pub fn build_game(
    env: &Environment,
    me: AgentId,
    vehicles: &[Observed],
    cfg: &PlannerConfig,
) -> Result<Game, PlanError> {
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
) -> Result<(Game, Option<Restriction>), PlanError> {
    build_game_holding(env, me, vehicles, cfg, &cfg.predicted)
}

/// [`build_restricted_game`], with the vehicles in `held` held to their predicted actions
/// instead of [`PlannerConfig::predicted`] (the decision core adds its beliefs'
/// predictions to the configured ones without copying the configuration).
pub fn build_game_holding(
    env: &Environment,
    me: AgentId,
    vehicles: &[Observed],
    cfg: &PlannerConfig,
    held: &[(AgentId, Action)],
) -> Result<(Game, Option<Restriction>), PlanError> {
    let mine = vehicles
        .iter()
        .find(|v| v.id == me)
        .ok_or(PlanError::UnknownVehicle { id: me.0 })?;
    let origin = position(&mine.kinematics);
    let actions = cfg.actions.space(env);
    let restriction = cfg.envelope.as_ref().map(|p| {
        let others: Vec<&Observed> = vehicles.iter().filter(|v| v.id != me).collect();
        envelope::restrict(env, mine, &others, &actions, &cfg.game, p)
    });
    let pair_term = cfg.pair_term(env);
    let mut players: Vec<&Observed> = vehicles
        .iter()
        .filter(|v| {
            v.id != me
                && cfg.range.is_none_or(|r| {
                    let p = position(&v.kinematics);
                    (p.0 - origin.0).hypot(p.1 - origin.1) <= r
                })
        })
        .collect();
    if let Some(n) = cfg.max_players {
        players = relevant_first(env, mine, &players);
        players.truncate(n.saturating_sub(1));
    }
    // On a lane that ends ahead the ego aims at a gap it can merge into
    // ([`super::merge`]); the game itself is unchanged.
    let merge_speed = match (env, cfg.envelope.as_ref()) {
        (Environment::Highway(road), Some(p)) if road.has_lane_extents() => {
            let others: Vec<&Observed> = vehicles.iter().filter(|v| v.id != me).collect();
            super::merge::merge_speed(road, mine, &others, p, &cfg.game, mine.desired_speed)
        }
        _ => None,
    };
    let mut agents: Vec<AgentSpec> = std::iter::once(mine)
        .chain(players)
        .map(|v| AgentSpec {
            id: v.id,
            kinematics: v.kinematics.clone(),
            desired_speed: if v.id == me {
                merge_speed.unwrap_or(v.desired_speed)
            } else {
                v.desired_speed
            },
            weights: v.weights,
            actions: if v.id == me {
                restriction
                    .as_ref()
                    .map_or_else(|| actions.clone(), |r| r.actions.clone())
            } else if let Some((_, a)) = held.iter().find(|(id, _)| *id == v.id) {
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
        .map_err(|source| PlanError::Game { id: me.0, source })?;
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
) -> Result<Plan, PlanError> {
    let (game, restriction) = build_restricted_game(env, me, vehicles, cfg)?;
    let mut plan = solve_for(&game, me, solver)?;
    plan.envelope = restriction;
    Ok(plan)
}

/// Solves a built game and extracts `me`'s component.
pub fn solve_for(game: &Game, me: AgentId, solver: &dyn Solver) -> Result<Plan, PlanError> {
    let solution = solver
        .solve(game)
        .map_err(|source| PlanError::Solve { id: me.0, source })?;
    let k = game
        .index_of(me)
        .ok_or(PlanError::UnknownVehicle { id: me.0 })?;
    let strategy = *solution
        .profile
        .get(k)
        .ok_or_else(|| PlanError::Controller {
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
