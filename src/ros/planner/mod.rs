//! The planner node's adaptation of the library's ego planner to ROS: parameters
//! (`params`), messages to the planner's scene and back, and the status of each decision
//! (`status`). Every decision and command comes from the library
//! ([`crate::planner::ego::EgoPlanner`], [`crate::planner::decider::Decider`],
//! [`crate::planner::command::CommandShaper`]); the node (`planner_node`) only moves
//! messages and keeps time.
//!
//! One decision: the ego and the surrounding vehicles within `interaction_range` (validated
//! by [`crate::planner::input`]; the most relevant `max_agents` of them, by
//! [`crate::planner::scene::relevant_first`]) become the players of the game the library builds ([`crate::planner::build_game`], the same function `pgame
//! simulate` uses) on the configured highway or the scenario's road (highway or
//! intersection); the configured solver finds an equilibrium within the time budget
//! (anytime: past it, the best solution found so far, flagged); the ego's action becomes its
//! plan (the acceleration and the planned path) and the command, every agent's equilibrium
//! rollout a predicted trajectory. Between decisions the node's control loop calls
//! [`Planner::control_command`] with the latest ego state.
//!
//! On an intersection every vehicle names its route (`VehicleState.route`); its station
//! along the route is `VehicleState.station` when that agrees with `x, y`, else the
//! projection of `x, y` onto the route. Unknown routes and vehicles farther than
//! `route_tolerance` from their route are rejected and counted.

use std::collections::{HashMap, HashSet};
use std::path::Path;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use crate::game::{AgentId, Environment, Kinematics, TanhBox};
use crate::planner::command::{CommandShaper, ControlSettings, EgoCommand, EgoMeasurement};
use crate::planner::decider::Decider;
use crate::planner::ego::{DecisionRequest, EgoPlanner, PlanSampling};
use crate::planner::input::{self, Report};
use crate::planner::intentions::Intentions;
use crate::planner::predicted_path::PredictedPath;
use crate::planner::scene::nearest_first;
use crate::planner::{ActionKind, Observed, PlanError, PlannerConfig as SimPlannerConfig};
use crate::sim::scenario::{Scenario, SolverKind};
use crate::solve::{BestResponse, ContinuousPfo, ExactPfo, Solver};

use super::args::ArgsError;
use super::msgs::{self, PlannerStatus};

mod params;
mod status;
#[cfg(test)]
mod tests;

pub use crate::planner::command::EgoPlan;
pub use crate::planner::input::{
    normalized_heading, Rejection, MAX_BODY_LENGTH, MAX_BODY_WIDTH, MAX_FRAME_ID_BYTES,
    MAX_HEADING, MAX_ROUTE_BYTES, MIN_BODY_SIZE, OFF_ROAD_MARGIN, STATION_AGREEMENT,
};
pub use params::{
    apply_scenario_defaults, map_route, solver_kind, solver_names, PlannerConfig,
    MIN_FALLBACK_DECELERATION, MIN_PLAUSIBLE_SPEED_BOUND, PLANNER_PARAMS,
};
pub use status::{manoeuvre_name, status_name, vehicle_belief};

/// A message's vehicle as the library's input rules read it.
pub fn report(v: &msgs::VehicleState) -> Report<'_> {
    Report {
        id: v.id,
        x: v.x,
        y: v.y,
        speed: v.speed,
        phi: v.phi,
        beta: v.beta,
        length: v.length,
        width: v.width,
        desired_speed: v.desired_speed,
        lane: v.lane,
        route: &v.route,
        station: v.station,
        frame_id: &v.header.frame_id,
    }
}

/// Checks one vehicle's numbers ([`input::validate`]); the road-specific checks are
/// [`Planner::locate`]'s.
pub fn validate_vehicle(
    v: &msgs::VehicleState,
    cfg: &PlannerConfig,
) -> Result<(), (Rejection, String)> {
    input::validate(&report(v), cfg.max_speed)
}

fn model_state(v: &msgs::VehicleState) -> crate::vehicle::VehicleState {
    input::model_state(&report(v))
}

/// Result of validating one `/traffic/vehicles` message.
#[derive(Debug, Clone, Default)]
pub struct Screened {
    pub accepted: Vec<msgs::VehicleState>,
    pub rejected: Vec<(Rejection, String)>,
}

// ---------------------------------------------------------------------------------------
// Decisions

/// The ego command of one decision.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Command {
    /// [m/s^2] within the action bounds.
    pub acceleration: f64,
    /// \[rad\] within the steering limit.
    pub steering_angle: f64,
    /// [m/s] expected speed after one decision period.
    pub speed: f64,
    pub lane_change: i8,
}

/// One planned decision (or fallback) ready to publish.
#[derive(Debug, Clone)]
pub struct Decision {
    pub command: Command,
    pub status: PlannerStatus,
    /// What the control loop tracks until the next decision.
    pub plan: EgoPlan,
}

impl From<EgoCommand> for Command {
    fn from(c: EgoCommand) -> Self {
        Command {
            acceleration: c.acceleration,
            steering_angle: c.steering_angle,
            speed: c.speed,
            lane_change: status::lane_code(c.lane),
        }
    }
}

pub struct Planner {
    pub cfg: PlannerConfig,
    env: Environment,
    sim_cfg: SimPlannerConfig,
    /// What the scenario says about individual vehicles, by id (empty without a scenario).
    scenario_vehicles: Arc<HashMap<u32, ScenarioVehicle>>,
    /// The solver a scenario names (pfo without one); `solver: ""` means this one.
    default_kind: SolverKind,
    kind: SolverKind,
    /// Tracks and beliefs, fed by [`Planner::observe`] as states arrive and updated at each
    /// decision; shared with the planner a reconfiguration builds.
    decider: Arc<Tracking>,
    /// The ego's last plan and its lane change in progress, from one decision to the next
    /// (shared with the planner a reconfiguration builds), as the simulator's ego keeps them.
    ego: Arc<Mutex<EgoPlanner>>,
    /// The control loop's settings (`control_rate`, `control.*`, `vehicle.max_steer_rate`).
    control: ControlSettings,
}

/// The decision core's state and the states that arrived since the last decision. Arrivals
/// are queued, not fed to the tracks at once: the decider is locked for a whole solve, and
/// the traffic reader must not wait for one. The queue is drained into the tracks at the
/// start of each decision.
struct Tracking {
    decider: Mutex<Decider>,
    arrivals: Mutex<std::collections::VecDeque<(f64, Observed)>>,
    /// The predicted paths (or their absence) of the newest scene's vehicles, and when the
    /// scene came: each scene replaces the last (a vehicle it lacks is not in the next
    /// decision's scene either), so at most `max_vehicles` entries.
    paths: Mutex<HashMap<u32, (f64, Option<PredictedPath>)>>,
}

/// Arrivals kept between two decisions: 50 Hz x 0.5 s x 320 vehicles. Past it the oldest
/// go first (the tracks only get sparser).
const MAX_ARRIVALS: usize = 8000;

/// Locks that survive a panic elsewhere: a poisoned lock's state is still usable.
fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
}

fn new_decider(intentions: bool) -> Arc<Tracking> {
    Arc::new(Tracking {
        decider: Mutex::new(Decider::new(intentions.then(Intentions::default))),
        arrivals: Mutex::default(),
        paths: Mutex::default(),
    })
}

/// A scenario's per-vehicle settings that shape the game the way `pgame simulate` plays it.
#[derive(Debug, Clone, Copy, PartialEq)]
struct ScenarioVehicle {
    /// Own speed-tracking and off-road weights (the pair weight is common: `weights.pair`).
    speed_weight: Option<f64>,
    off_road_weight: Option<f64>,
    /// As the ego: the speed weight it assumes for every other vehicle.
    assumed_others_speed_weight: Option<f64>,
}

/// Errors of one decision (answered with the fallback).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum DecideError {
    #[error("{0}")]
    Plan(#[from] PlanError),
    #[error("ego state rejected: {0}")]
    BadEgo(String),
}

impl Planner {
    /// From the parameters; with `scenario` set, the road, game, strategy sets and solver
    /// come from that scenario file, exactly as `pgame simulate` plans.
    pub fn new(cfg: PlannerConfig) -> Result<Planner, ArgsError> {
        let bad = |name: &str, reason: String| ArgsError::BadParameter {
            name: name.into(),
            reason,
        };
        let map_road = match cfg.map_road() {
            Some(road) => Some(road.map_err(|e| bad("map", e))?),
            None => None,
        };
        let (env, sim_cfg, default_kind, vehicles) = if cfg.scenario.is_empty() {
            let road = match map_road {
                Some(road) => road,
                None => cfg.highway().map_err(|e| bad("road", e.to_string()))?,
            };
            let mut sim_cfg = SimPlannerConfig::default();
            sim_cfg.game.horizon.dt = cfg.decision_period;
            (
                Environment::Highway(Arc::new(road)),
                sim_cfg,
                SolverKind::Pfo,
                HashMap::new(),
            )
        } else {
            let sc = Scenario::load(Path::new(&cfg.scenario))
                .map_err(|e| bad("scenario", e.to_string()))?;
            let env = sc
                .environment()
                .map_err(|e| bad("scenario", e.to_string()))?;
            let vehicles = sc
                .vehicles
                .iter()
                .map(|v| {
                    (
                        v.id,
                        ScenarioVehicle {
                            speed_weight: v.weights.map(|w| w.speed),
                            off_road_weight: v.weights.map(|w| w.off_road),
                            assumed_others_speed_weight: v.assumed_others_speed_weight,
                        },
                    )
                })
                .collect();
            (env, sc.planner_config(), sc.solver, vehicles)
        };
        let decider = new_decider(cfg.intentions);
        Self::with(cfg, env, sim_cfg, default_kind, Arc::new(vehicles), decider)
    }

    fn with(
        cfg: PlannerConfig,
        env: Environment,
        mut sim_cfg: SimPlannerConfig,
        default_kind: SolverKind,
        scenario_vehicles: Arc<HashMap<u32, ScenarioVehicle>>,
        decider: Arc<Tracking>,
    ) -> Result<Planner, ArgsError> {
        let kind =
            solver_kind(&cfg.solver, default_kind).ok_or_else(|| ArgsError::BadParameter {
                name: "solver".into(),
                reason: format!("unknown solver `{}`", cfg.solver),
            })?;
        if cfg.scenario.is_empty() {
            sim_cfg.game.horizon.steps = cfg.horizon_steps;
            // Without a scenario the node is the highway planner (the study's `pfo`,
            // `SimPlannerConfig::highway_safe`) whenever its envelope is on: real footprints
            // checked between samples, and accelerations that stop at the desired speed. With
            // `envelope.enabled: false` it is the paper's method (the fixed box at the
            // samples), as a scenario without `envelope:` is. Decided here, not in `new`, so a
            // live `envelope.enabled` write switches both together.
            let ours = cfg.envelope.is_some();
            sim_cfg.game.saturate_at_desired = ours;
            sim_cfg.tanh_box = if ours {
                TanhBox::footprints()
            } else {
                TanhBox::default()
            };
        }
        // The game's bicycle is the ego's (`vehicle.*`; the model is common to all agents).
        sim_cfg.game.bicycle = cfg.bicycle;
        sim_cfg.envelope = cfg.envelope;
        // The node passes every vehicle within interaction_range (the envelope checks them
        // all); the library picks the max_agents players by relevance.
        sim_cfg.range = None;
        sim_cfg.max_players = Some(cfg.max_agents);
        Ok(Planner {
            env,
            sim_cfg,
            scenario_vehicles,
            default_kind,
            kind,
            decider,
            control: ControlSettings {
                control_rate: cfg.control_rate,
                pursuit: cfg.pursuit,
                max_steer_rate: cfg.max_steer_rate,
            },
            cfg,
            ego: Arc::default(),
        })
    }

    /// The same road and scenario with new (validated) parameters. Fails, naming the
    /// parameter, when they cannot apply (a read-only one changed, an unknown solver).
    pub fn reconfigure(&self, cfg: PlannerConfig) -> Result<Planner, ArgsError> {
        for (name, same) in [
            (
                "decision_period",
                cfg.decision_period == self.cfg.decision_period,
            ),
            ("scenario", cfg.scenario == self.cfg.scenario),
            (
                "road",
                (cfg.lanes, cfg.lane_width, cfg.road_length)
                    == (self.cfg.lanes, self.cfg.lane_width, self.cfg.road_length),
            ),
        ] {
            if !same {
                return Err(ArgsError::BadParameter {
                    name: name.into(),
                    reason: "cannot change while the node runs".into(),
                });
            }
        }
        // Switching intentions on starts from no tracks; switching off drops them.
        let decider = if cfg.intentions == self.cfg.intentions {
            Arc::clone(&self.decider)
        } else {
            new_decider(cfg.intentions)
        };
        let mut p = Self::with(
            cfg,
            self.env.clone(),
            self.sim_cfg.clone(),
            self.default_kind,
            self.scenario_vehicles.clone(),
            decider,
        )?;
        p.ego = Arc::clone(&self.ego);
        Ok(p)
    }

    /// Queues accepted states that arrived at `t` seconds (node clock) for the tracks (no-op
    /// without intentions); the next decision records them. A state that does not advance
    /// its vehicle's track is refused there.
    pub fn observe(&self, vehicles: &[msgs::VehicleState], t: f64) {
        if !self.cfg.intentions || !t.is_finite() {
            return;
        }
        let seen: Vec<(f64, Observed)> = vehicles
            .iter()
            .filter_map(|v| {
                let k = self.locate(v).ok()?;
                Some((t, self.observed(v, k, self.cfg.default_desired_speed)))
            })
            .collect();
        let mut queue = lock(&self.decider.arrivals);
        queue.extend(seen);
        let excess = queue.len().saturating_sub(MAX_ARRIVALS);
        queue.drain(..excess);
    }

    /// Keeps, per vehicle of a scene that came at `t` seconds (node clock), the predicted
    /// path that came with its state, or its absence, for the beliefs (no-op without
    /// intentions): the next decision reads those of the newest scene.
    pub fn expect_paths(
        &self,
        paths: impl IntoIterator<Item = (u32, Option<PredictedPath>)>,
        t: f64,
    ) {
        if !self.cfg.intentions || !t.is_finite() {
            return;
        }
        *lock(&self.decider.paths) = paths.into_iter().map(|(id, p)| (id, (t, p))).collect();
    }

    /// Forgets what earlier decisions carry over, every track and belief and the lane change
    /// in progress (a new episode: the clock went backwards).
    pub fn reset_episode(&self) {
        lock(&self.decider.arrivals).clear();
        lock(&self.decider.paths).clear();
        lock(&self.decider.decider).reset();
        lock(&self.ego).reset();
    }

    /// Name of the solver in use (`pfo`, `brd`).
    pub fn solver_name(&self) -> &'static str {
        self.kind.name()
    }

    /// Whether the game is played on an intersection (route vehicles).
    pub fn is_intersection(&self) -> bool {
        matches!(self.env, Environment::Intersection(_))
    }

    /// The configured solver with an optional wall-clock budget (every solver is anytime).
    fn solver(&self, budget: Option<Duration>) -> Box<dyn Solver> {
        let exact = ExactPfo {
            time_budget: budget,
            ..ExactPfo::default()
        };
        match (self.kind, self.sim_cfg.actions.kind) {
            (SolverKind::Pfo, ActionKind::Finite) => Box::new(exact),
            (SolverKind::Pfo, ActionKind::Continuous) => Box::new(ContinuousPfo {
                exact,
                time_budget: budget,
                ..ContinuousPfo::default()
            }),
            (SolverKind::Brd, _) => Box::new(BestResponse {
                time_budget: budget,
                ..BestResponse::default()
            }),
        }
    }

    /// The library's command shaping for this ego and road.
    fn shaper(&self) -> CommandShaper<'_> {
        CommandShaper {
            env: &self.env,
            cfg: &self.sim_cfg,
            control: &self.control,
        }
    }

    /// The vehicle's state as the game sees it ([`input::locate`]).
    pub fn locate(&self, v: &msgs::VehicleState) -> Result<Kinematics, (Rejection, String)> {
        input::locate(&self.env, &report(v), self.cfg.route_tolerance)
    }

    /// Validates one vehicle completely: numbers, then road (route, station).
    pub fn check(&self, v: &msgs::VehicleState) -> Result<(), (Rejection, String)> {
        validate_vehicle(v, &self.cfg)?;
        self.locate(v).map(|_| ())
    }

    /// Validates a traffic array: an array longer than `max_vehicles` is rejected whole;
    /// each vehicle is checked ([`Planner::check`]); the second and later vehicles with an
    /// id already seen (or the ego's id) are rejected.
    pub fn screen(&self, vehicles: &[msgs::VehicleState], ego_id: Option<u32>) -> Screened {
        let mut out = Screened::default();
        if vehicles.len() > self.cfg.max_vehicles {
            out.rejected = vehicles
                .iter()
                .map(|v| {
                    (
                        Rejection::Oversized,
                        format!(
                            "vehicle {}: array of {} exceeds max_vehicles {}",
                            v.id,
                            vehicles.len(),
                            self.cfg.max_vehicles
                        ),
                    )
                })
                .collect();
            return out;
        }
        let mut seen: HashSet<u32> = HashSet::new();
        if let Some(e) = ego_id {
            seen.insert(e);
        }
        for v in vehicles {
            if let Err(r) = self.check(v) {
                out.rejected.push(r);
            } else if !seen.insert(v.id) {
                out.rejected.push((
                    Rejection::DuplicateId,
                    format!("vehicle {}: id already used in this scene", v.id),
                ));
            } else {
                out.accepted.push(v.clone());
            }
        }
        out
    }

    /// The game's view of a vehicle: the `weights.*` parameters, except the speed and
    /// off-road weights a scenario gives this vehicle id (the pair weight is common).
    /// The ego's speed cap in its own rollouts: its desired speed (as the game assumes it)
    /// when the strategies saturate there, else none.
    fn ego_speed_cap(&self, ego: &msgs::VehicleState) -> Option<f64> {
        self.sim_cfg.game.saturate_at_desired.then(|| {
            ego.known_desired_speed()
                .unwrap_or(self.cfg.ego_desired_speed)
        })
    }

    fn observed(&self, v: &msgs::VehicleState, kinematics: Kinematics, desired: f64) -> Observed {
        let mut weights = self.cfg.weights;
        if let Some(sv) = self.scenario_vehicles.get(&v.id) {
            weights.speed = sv.speed_weight.unwrap_or(weights.speed);
            weights.off_road = sv.off_road_weight.unwrap_or(weights.off_road);
        }
        Observed {
            id: AgentId(v.id),
            kinematics,
            desired_speed: v.known_desired_speed().unwrap_or(desired),
            weights,
            dims: v.footprint(),
            believed_player: false,
            accel: None,
        }
    }

    /// One decision at `now` (s, node clock) for `ego` among the (validated) `others`,
    /// through the library's decision core ([`Decider::decide`]): beliefs updated, vehicles
    /// believed not to play held to their predictions, the envelope applied, the lane-change
    /// hold, the configured solver. With a `deadline`, the solver stops there and returns
    /// the best solution found so far (flagged `budget_exceeded`).
    pub fn decide(
        &self,
        ego: &msgs::VehicleState,
        others: &[msgs::VehicleState],
        now: f64,
        deadline: Option<Instant>,
    ) -> Result<Decision, DecideError> {
        validate_vehicle(ego, &self.cfg).map_err(|(_, why)| DecideError::BadEgo(why))?;
        let ego_kin = self
            .locate(ego)
            .map_err(|(_, why)| DecideError::BadEgo(why))?;
        let near = nearest_first(
            (ego.x, ego.y),
            others.iter().filter(|o| o.id != ego.id),
            |o| (o.x, o.y, o.id),
            self.cfg.interaction_range,
            self.cfg.max_vehicles,
        );
        let mut me_observed = self.observed(ego, ego_kin.clone(), self.cfg.ego_desired_speed);
        me_observed.dims = self.cfg.ego_dims;
        let reference_speed = me_observed.desired_speed;
        let mut observed = vec![me_observed];
        let mut announced: HashSet<AgentId> = HashSet::new();
        for v in near {
            // Screened on arrival; a vehicle the current parameters refuse is left out.
            if let Ok(k) = self.locate(v) {
                observed.push(self.observed(v, k, self.cfg.default_desired_speed));
                if v.known_desired_speed().is_some() {
                    announced.insert(AgentId(v.id));
                }
            }
        }
        // An ego with a belief about the others (a scenario's `assumed_others_speed_weight`)
        // plays the game it believes in, as its `ne` behaviour in the simulator does.
        if let Some(w) = self
            .scenario_vehicles
            .get(&ego.id)
            .and_then(|sv| sv.assumed_others_speed_weight)
        {
            for o in observed.iter_mut().skip(1) {
                o.weights.speed = w;
            }
        }
        let budget = deadline.map(|d| d.saturating_duration_since(Instant::now()));
        let solver = self.solver(budget);
        let arrived = std::mem::take(&mut *lock(&self.decider.arrivals));
        let paths = std::mem::take(&mut *lock(&self.decider.paths));
        let mut decider = lock(&self.decider.decider);
        for (t, o) in &arrived {
            // A refused sample (time did not advance) leaves the track as it was.
            let _ = decider.observe(*t, &self.env, o);
        }
        for (id, (t, p)) in paths {
            decider.expect(AgentId(id), t, p);
        }
        let request = DecisionRequest {
            env: &self.env,
            cfg: &self.sim_cfg,
            now,
            me: AgentId(ego.id),
            measured: model_state(ego),
            vehicles: &observed,
            // An announced desired speed is kept; the others' are estimated from the tracks.
            given: &|id| announced.contains(&id),
            solver: solver.as_ref(),
            // The plan the next decision stitches to: at the control step, for two periods.
            sampling: PlanSampling {
                step: 1.0 / self.cfg.control_rate,
                span: 2.0 * self.cfg.decision_period,
            },
        };
        let ego_decided = lock(&self.ego).decide(&mut decider, request)?;
        let decided = &ego_decided.decided;
        let measured = self.measurement(ego, ego_kin);
        let start = EgoMeasurement {
            state: ego_decided.start,
            ..measured.clone()
        };
        let plan = &decided.plan;
        let (command, ego_plan) = self.shaper().plan_for(&measured, &start, &plan.action);
        let target = self.shaper().target_of(&start, &plan.action);
        let mut status = status::decision_status(
            &decided.game,
            plan,
            ego.id,
            &command,
            target,
            &status::Context {
                solver: self.solver_name(),
                dt: self.sim_cfg.game.horizon.dt,
                on_route: self.is_intersection(),
            },
        );
        status.reference_speed = reference_speed;
        status.beliefs = status::belief_messages(decided);
        Ok(Decision {
            command: command.into(),
            status,
            plan: ego_plan,
        })
    }

    /// The ego as the command shaping sees it: its bicycle state, where the game places
    /// it, and its speed cap.
    fn measurement(&self, ego: &msgs::VehicleState, kinematics: Kinematics) -> EgoMeasurement {
        EgoMeasurement {
            state: model_state(ego),
            kinematics,
            speed_cap: self.ego_speed_cap(ego),
        }
    }

    /// The ego for tracking between decisions: validated; on a highway its bicycle state
    /// as it is (no road check: a plant drifting off the road still gets steering back),
    /// on a route located on it.
    fn tracked(&self, ego: &msgs::VehicleState) -> Option<EgoMeasurement> {
        validate_vehicle(ego, &self.cfg).ok()?;
        let kinematics = match &self.env {
            Environment::Highway(_) => Kinematics::Highway(model_state(ego)),
            Environment::Intersection(_) => self.locate(ego).ok()?,
        };
        Some(self.measurement(ego, kinematics))
    }

    /// The ego's planned path for `action` from its state ([`CommandShaper::path_for`]).
    pub fn path_for(
        &self,
        ego: &msgs::VehicleState,
        kinematics: &Kinematics,
        action: &crate::game::Action,
    ) -> Vec<crate::planner::control::PathPoint> {
        self.shaper()
            .path_for(&self.measurement(ego, kinematics.clone()), action)
    }

    /// The steering (rad) that tracks `plan` from the ego state now
    /// ([`CommandShaper::track`]); `None` when the state is unusable or the plan has no path.
    pub fn track(&self, plan: &EgoPlan, ego: &msgs::VehicleState) -> Option<f64> {
        self.shaper().track(plan, &self.tracked(ego)?)
    }

    /// The command at a control tick between decisions ([`CommandShaper::control_command`]).
    /// `None` when nothing can be tracked.
    pub fn control_command(
        &self,
        plan: &EgoPlan,
        ego: &msgs::VehicleState,
        previous_steer: f64,
        dt: f64,
    ) -> Option<Command> {
        self.shaper()
            .control_command(plan, &self.tracked(ego)?, previous_steer, dt)
            .map(Command::from)
    }

    /// The command that starts `action` from `ego`'s state now ([`CommandShaper::command_for`]).
    pub fn command_for(
        &self,
        ego: &msgs::VehicleState,
        kinematics: &Kinematics,
        action: &crate::game::Action,
    ) -> Command {
        self.shaper()
            .command_for(&self.measurement(ego, kinematics.clone()), action)
            .into()
    }

    /// \[m/s^2\] the action bounds ([`CommandShaper::accel_bounds`]).
    pub fn accel_bounds(&self) -> (f64, f64) {
        self.shaper().accel_bounds()
    }

    /// The safe fallback: brake at `fallback_deceleration`, steer to hold the current lane
    /// or route (straight ahead if the ego state is unknown or unusable).
    pub fn fallback(&self, ego: Option<&msgs::VehicleState>, reason: &str) -> Decision {
        // The ego no longer follows the last plan: the next decision starts afresh.
        lock(&self.ego).forget_plan();
        let located = ego.and_then(|e| {
            validate_vehicle(e, &self.cfg).ok()?;
            self.locate(e).ok().map(|k| self.measurement(e, k))
        });
        let (command, plan) = self
            .shaper()
            .fallback(located.as_ref(), self.cfg.fallback_deceleration);
        Decision {
            command: command.into(),
            plan,
            status: status::fallback_status(&command, self.solver_name(), reason),
        }
    }
}
