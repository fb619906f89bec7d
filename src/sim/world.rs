//! The closed-loop world: vehicles with behaviours on a highway or an intersection, stepped at
//! a fine step, re-deciding at every decision period (receding horizon).

use super::behaviour::{Behaviour, Decision, SolveCache};
use super::replay::{equivalent_steer, Trajectory};
use super::SimError;
use crate::game::{advance_1d, Action, AgentId, Environment, Game, Kinematics, Weights};
use crate::planner::control::{self, Actuator, PathPoint, PurePursuitParams};
use crate::planner::ego::{EgoPlanner, PlanSampling};
use crate::planner::stitch::{Start, StitchTolerance};
use crate::planner::{Observed, PlanError, PlannerConfig};
use crate::road::geometry::{self, Point2, Vector2};
use crate::road::{BoxDims, OrientedBox};
use crate::road::{Highway, Route};
use crate::solve::Status;
use crate::vehicle::{wrap_angle, BicycleParams, LaneChoice, LaneDriver, VehicleState};
use std::sync::Arc;

/// The ego driven only by commands: a kinematic bicycle (its own geometry and steering
/// limit) integrated at the simulation step, applying the latest command through an
/// [`Actuator`] (latency, clamps, steering rate limit) instead of the lane driver.
#[derive(Debug, Clone, PartialEq)]
pub struct CommandPlant {
    /// The vehicle's geometry and steering limit.
    pub bicycle: BicycleParams,
    pub actuator: Actuator,
    /// `Some`: the simulator's planner side runs the tracking law itself (the ego's planned
    /// path of each decision, pure pursuit every `control_steps` steps), as the ROS planner
    /// node does at its control rate. `None`: commands come from outside
    /// ([`World::command_ego`], the ROS traffic node).
    pub tracker: Option<Tracker>,
}

/// The planner side's tracking law in the simulator.
#[derive(Debug, Clone, PartialEq)]
pub struct Tracker {
    pub pursuit: PurePursuitParams,
    /// A command every this many integration steps (0.05 s steps: 1 = 20 Hz).
    pub control_steps: u64,
    /// The path of the last decision.
    path: Vec<PathPoint>,
}

impl CommandPlant {
    /// The simulator's command-driven ego: the plant of `bicycle` behind an actuator, with
    /// the tracking law run by the simulator every `control_steps` steps.
    pub fn tracking(
        bicycle: BicycleParams,
        actuator: control::ActuatorParams,
        pursuit: PurePursuitParams,
        control_steps: u64,
    ) -> Self {
        Self {
            bicycle,
            actuator: Actuator::new(actuator),
            tracker: Some(Tracker::new(pursuit, control_steps)),
        }
    }

    /// The plant of a ROS traffic node: commands from outside.
    pub fn external(bicycle: BicycleParams, actuator: control::ActuatorParams) -> Self {
        Self {
            bicycle,
            actuator: Actuator::new(actuator),
            tracker: None,
        }
    }
}

impl Tracker {
    pub fn new(pursuit: PurePursuitParams, control_steps: u64) -> Self {
        Self {
            pursuit,
            control_steps: control_steps.max(1),
            path: Vec::new(),
        }
    }
}

/// How a vehicle moves.
#[derive(Debug, Clone, PartialEq)]
pub enum Motion {
    /// Bicycle model on the highway, steered by its lane driver.
    Highway {
        state: VehicleState,
        driver: LaneDriver,
    },
    /// 1-D motion along a fixed route: station `s` (m), speed `v` (m/s).
    Route { route: Arc<Route>, s: f64, v: f64 },
}

impl Motion {
    /// Puts the motion where replayed `track` is at `t` (a highway motion in an intersection
    /// world is left as it is; the world's step refuses it).
    pub fn place_on(&mut self, env: &Environment, track: &Trajectory, t: f64) {
        match (env, self) {
            (Environment::Highway(road), Motion::Highway { state, driver }) => {
                (*state, *driver) = track.highway_state(road, t);
            }
            (_, Motion::Route { s, v, .. }) => {
                let q = track.at(t);
                (*s, *v) = (q.s, q.v);
            }
            (Environment::Intersection(_), Motion::Highway { .. }) => {}
        }
    }
}

/// One vehicle of the world.
#[derive(Debug, Clone, PartialEq)]
pub struct SimVehicle {
    pub id: AgentId,
    pub motion: Motion,
    /// Desired speed, m/s (common knowledge: every planner assumes it).
    pub desired_speed: f64,
    pub weights: Weights,
    pub dims: BoxDims,
    /// Action held since the last decision.
    pub action: Action,
    /// Command `(acceleration m/s^2, steering rad)` set from outside for
    /// [`Behaviour::External`] vehicles; applied directly at every step.
    pub external: Option<(f64, f64)>,
    /// Speed weight this vehicle's planner assumes for the others (`None`: their own).
    pub assumed_others_speed_weight: Option<f64>,
    /// The safety envelope this vehicle's planner applies to its own strategy set (`ne`
    /// vehicles; `None`: the paper's method).
    pub envelope: Option<crate::planner::envelope::EnvelopeParams>,
}

/// Pose of a vehicle: centre (m) and body heading (rad).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    pub x: f64,
    pub y: f64,
    pub heading: f64,
}

impl Pose {
    /// Centre, m.
    #[inline]
    pub fn position(&self) -> Point2<f64> {
        Point2::new(self.x, self.y)
    }
}

impl SimVehicle {
    pub fn speed(&self) -> f64 {
        match &self.motion {
            Motion::Highway { state, .. } => state.v,
            Motion::Route { v, .. } => *v,
        }
    }

    pub fn pose(&self) -> Pose {
        match &self.motion {
            Motion::Highway { state, .. } => Pose {
                x: state.x,
                y: state.y,
                heading: state.phi,
            },
            Motion::Route { route, s, .. } => {
                let p = route.path.pose(*s);
                Pose {
                    x: p.x,
                    y: p.y,
                    heading: p.heading,
                }
            }
        }
    }

    /// Velocity vector, m/s (direction of travel: heading plus slip on highways).
    pub fn velocity(&self) -> Vector2<f64> {
        match &self.motion {
            Motion::Highway { state, .. } => state.velocity(),
            Motion::Route { route, s, v } => route.path.pose_and_direction(*s).1 * *v,
        }
    }

    pub fn footprint(&self) -> OrientedBox {
        let p = self.pose();
        OrientedBox {
            x: p.x,
            y: p.y,
            heading: p.heading,
            dims: self.dims,
        }
    }

    /// The state as a game sees it.
    pub fn kinematics(&self) -> Kinematics {
        match &self.motion {
            Motion::Highway { state, .. } => Kinematics::Highway(*state),
            Motion::Route { route, s, v } => Kinematics::Route {
                route: route.clone(),
                s: *s,
                v: *v,
            },
        }
    }

    pub fn observed(&self) -> Observed {
        Observed {
            id: self.id,
            kinematics: self.kinematics(),
            desired_speed: self.desired_speed,
            weights: self.weights,
            dims: self.dims,
            believed_player: false,
            accel: Some(self.action.accel),
        }
    }
}

/// Timing of the closed loop and the planners' settings.
#[derive(Debug, Clone, PartialEq)]
pub struct WorldConfig {
    /// Integration step, s (default 0.05).
    pub sim_dt: f64,
    /// Every this many integration steps the behaviours decide (0.5 s / 0.05 s = 10).
    pub steps_per_decision: u64,
    /// Game settings of the `ne` planners.
    pub planner: PlannerConfig,
}

impl Default for WorldConfig {
    fn default() -> Self {
        Self {
            sim_dt: 0.05,
            steps_per_decision: 10,
            planner: PlannerConfig::default(),
        }
    }
}

impl WorldConfig {
    /// Decision period, s.
    pub fn decision_period(&self) -> f64 {
        self.sim_dt * self.steps_per_decision as f64
    }
}

/// Evidence of one planner decision.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanInfo {
    /// Wall time of the solve, ms (not deterministic; kept out of the reproducible outputs).
    pub solve_ms: f64,
    pub potential: f64,
    pub max_ne_gap: f64,
    pub status: Status,
    pub iterations: usize,
    /// Players of the game, in game order.
    pub players: Vec<AgentId>,
    /// The equilibrium profile (one action per player).
    pub profile: Vec<Action>,
    /// Best-response sweeps (empty for other solvers).
    pub trace: Vec<crate::solve::SweepRecord>,
    /// A planner with intentions: its belief about each other vehicle in the scene after
    /// this decision, and whether the game held it to a prediction (empty otherwise).
    pub beliefs: Vec<(crate::planner::intentions::BeliefReport, bool)>,
    /// The safety envelope's restriction of the decider's strategy set, when one applied.
    pub envelope: Option<crate::planner::envelope::Restriction>,
}

impl PlanInfo {
    /// The evidence of `solution`, a solve of the game with these `players`.
    pub fn of(solution: crate::solve::Solution, players: Vec<AgentId>) -> Self {
        Self {
            solve_ms: solution.elapsed.as_secs_f64() * 1e3,
            potential: solution.potential,
            max_ne_gap: solution.max_ne_gap(),
            status: solution.status,
            iterations: solution.iterations,
            players,
            profile: solution.profile,
            trace: solution.trace,
            beliefs: Vec::new(),
            envelope: None,
        }
    }
}

/// One decision of one vehicle.
#[derive(Debug, Clone, PartialEq)]
pub struct DecisionRecord {
    pub time: f64,
    pub id: AgentId,
    pub action: Action,
    pub plan: Option<PlanInfo>,
}

/// A collision: the first step at which two footprints overlap (one event per contact).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Collision {
    pub time: f64,
    pub a: AgentId,
    pub b: AgentId,
    /// Magnitude of the velocity difference, m/s.
    pub relative_speed: f64,
    pub speed_a: f64,
    pub speed_b: f64,
    /// Speed of the ego vehicle at that time, m/s.
    pub ego_speed: f64,
}

/// Log row of one vehicle: the state at `time` and the command applied over the next step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VehicleRecord {
    pub id: AgentId,
    pub x: f64,
    pub y: f64,
    pub v: f64,
    pub heading: f64,
    /// Slip angle, rad (0 on routes).
    pub beta: f64,
    /// Station along the road or route, m.
    pub s: f64,
    /// Lateral offset from the right road edge, m (0 on routes).
    pub d: f64,
    /// Lane index from 0 = rightmost (highways; -1 on routes).
    pub lane: i64,
    pub accel: f64,
    pub steer: f64,
    pub lane_choice: LaneChoice,
    pub off_road: bool,
}

/// Everything that happened in one integration step.
#[derive(Debug, Clone, PartialEq)]
pub struct StepRecord {
    /// Time at the start of the step, s.
    pub time: f64,
    pub vehicles: Vec<VehicleRecord>,
    pub decisions: Vec<DecisionRecord>,
    /// Collisions that began at the end of this step.
    pub collisions: Vec<Collision>,
}

/// The closed-loop world.
pub struct World {
    env: Environment,
    config: WorldConfig,
    vehicles: Vec<SimVehicle>,
    behaviours: Vec<Behaviour>,
    ego: AgentId,
    step: u64,
    contacts: Vec<bool>,
    cache: SolveCache,
    /// The ego's plant when it is command-driven (`None`: the lane driver).
    plant: Option<CommandPlant>,
    /// The ego's planner state between decisions (its last plan, its next game's start
    /// while it follows it, and, with a command plant the simulator tracks for, the lane
    /// change in progress), as the ROS planner node keeps it.
    ego_planner: EgoPlanner,
}

impl std::fmt::Debug for World {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("World")
            .field("time", &self.time())
            .field("vehicles", &self.vehicles)
            .finish_non_exhaustive()
    }
}

impl World {
    /// A world of `vehicles` (with one behaviour each, same order) in `env`. `ego` names the
    /// vehicle whose figures the summaries report.
    pub fn new(
        env: Environment,
        config: WorldConfig,
        mut vehicles: Vec<SimVehicle>,
        behaviours: Vec<Behaviour>,
        ego: AgentId,
    ) -> Result<Self, SimError> {
        if vehicles.len() != behaviours.len() {
            return Err(SimError::Setup(format!(
                "{} vehicles but {} behaviours",
                vehicles.len(),
                behaviours.len()
            )));
        }
        if !vehicles.iter().any(|v| v.id == ego) {
            return Err(SimError::UnknownVehicle { id: ego.0 });
        }
        if !(config.sim_dt.is_finite() && config.sim_dt > 0.0) || config.steps_per_decision == 0 {
            return Err(SimError::Setup(format!(
                "invalid timing: sim_dt {} s, {} steps per decision",
                config.sim_dt, config.steps_per_decision
            )));
        }
        // A replayed vehicle starts where its trajectory is at t = 0, whatever it was given.
        for (v, b) in vehicles.iter_mut().zip(&behaviours) {
            if let Behaviour::Replay(track) = b {
                v.motion.place_on(&env, track, 0.0);
            }
        }
        let n = vehicles.len();
        Ok(Self {
            env,
            config,
            vehicles,
            behaviours,
            ego,
            step: 0,
            contacts: vec![false; n * n],
            cache: SolveCache::default(),
            plant: None,
            ego_planner: EgoPlanner::new(Some(StitchTolerance::default()), false),
        })
    }

    pub fn env(&self) -> &Environment {
        &self.env
    }
    pub fn config(&self) -> &WorldConfig {
        &self.config
    }
    pub fn vehicles(&self) -> &[SimVehicle] {
        &self.vehicles
    }
    pub fn ego(&self) -> AgentId {
        self.ego
    }
    pub fn index_of(&self, id: AgentId) -> Option<usize> {
        self.vehicles.iter().position(|v| v.id == id)
    }
    /// Simulated time, s.
    pub fn time(&self) -> f64 {
        self.step as f64 * self.config.sim_dt
    }
    pub fn step_index(&self) -> u64 {
        self.step
    }
    /// Every vehicle as a planner observes it.
    pub fn observed(&self) -> Vec<Observed> {
        self.vehicles.iter().map(SimVehicle::observed).collect()
    }
    /// The behaviour of vehicle `id` (None while the behaviours decide, inside [`World::step`]).
    pub fn behaviour(&self, id: AgentId) -> Option<&Behaviour> {
        self.index_of(id).and_then(|i| self.behaviours.get(i))
    }
    /// Replaces the behaviour of vehicle `id` (e.g. to plug in a baseline controller). A
    /// replay moves the vehicle to where its trajectory is now, so that its log stays the
    /// trajectory's.
    pub fn set_behaviour(&mut self, id: AgentId, behaviour: Behaviour) -> Result<(), SimError> {
        let i = self
            .index_of(id)
            .ok_or(SimError::UnknownVehicle { id: id.0 })?;
        if let Behaviour::Replay(track) = &behaviour {
            let t = self.time();
            self.vehicles[i].motion.place_on(&self.env, track, t);
        }
        self.behaviours[i] = behaviour;
        Ok(())
    }

    /// Sets the command `(acceleration m/s^2, front steering rad)` an externally driven
    /// vehicle applies from now on (see [`Behaviour::External`]). Non-finite values are refused.
    pub fn set_external_command(
        &mut self,
        id: AgentId,
        accel: f64,
        steer: f64,
    ) -> Result<(), SimError> {
        let i = self
            .index_of(id)
            .ok_or(SimError::UnknownVehicle { id: id.0 })?;
        if !(accel.is_finite() && steer.is_finite()) {
            return Err(SimError::Controller {
                id: id.0,
                reason: format!("non-finite external command ({accel}, {steer})"),
            });
        }
        self.vehicles[i].external = Some((accel, steer));
        Ok(())
    }

    /// Drives the ego with `plant` from now on (highway ego: a bicycle applying commands;
    /// route ego: the commanded acceleration through the actuator).
    pub fn set_ego_plant(&mut self, plant: CommandPlant) {
        // The planner side holds lane changes for a plant it tracks, as the node does.
        self.ego_planner
            .set_lane_change_hold(plant.tracker.is_some());
        self.plant = Some(plant);
    }

    /// The ego's command plant, if it has one.
    pub fn ego_plant(&self) -> Option<&CommandPlant> {
        self.plant.as_ref()
    }

    /// Trajectory stitching for the ego's decisions ([`crate::planner::stitch`]): on by
    /// default with `tolerance`; `None` decides every time from the measured state.
    pub fn set_ego_stitching(&mut self, tolerance: Option<StitchTolerance>) {
        self.ego_planner.set_stitching(tolerance);
    }

    /// The ego's planner state between decisions.
    pub fn ego_planner(&self) -> &EgoPlanner {
        &self.ego_planner
    }

    /// Where the ego's game now starts, when the ego is a highway vehicle: with stitching
    /// on, its last plan's state while it follows that plan within the tolerance; its
    /// measured state otherwise.
    pub fn ego_start(&self) -> Option<Start> {
        let i = self.index_of(self.ego)?;
        let Motion::Highway { state, .. } = &self.vehicles[i].motion else {
            return None;
        };
        self.ego_planner.start(&self.env, self.time(), state)
    }

    /// `game` (vehicle `id`'s) as the ego's decision sees itself, when `id` is the ego:
    /// started from its stitched state ([`crate::planner::stitch`]; the game was built,
    /// and its safety envelope applied, from the measured state), and, with a command plant
    /// the simulator tracks for, its own strategy set restricted by the lane change it has
    /// in progress ([`crate::planner::manoeuvre::LaneChangeHold::restrict`], the planner side remembering the change
    /// from decision to decision as the ROS planner node does). `None`: nothing changed.
    pub fn shape_ego_game(&self, id: AgentId, game: &Game) -> Result<Option<Game>, PlanError> {
        if id != self.ego {
            return Ok(None);
        }
        self.ego_planner
            .shape(&self.env, id, self.ego_start().as_ref(), game)
    }

    /// A command for the command-driven ego, stamped `stamp` (s of simulated time): takes
    /// effect `latency` after the stamp. Refused without a command plant or when non-finite.
    pub fn command_ego(&mut self, stamp: f64, accel: f64, steer: f64) -> Result<(), SimError> {
        let id = self.ego.0;
        let plant = self.plant.as_mut().ok_or_else(|| SimError::Controller {
            id,
            reason: "the ego has no command plant".into(),
        })?;
        if plant.actuator.command(stamp, accel, steer) {
            Ok(())
        } else {
            Err(SimError::Controller {
                id,
                reason: format!("non-finite command ({accel}, {steer})"),
            })
        }
    }

    /// Is vehicle `i` off the road (highway: centre outside `[0, W]`, as in the paper's cost)?
    fn off_road(&self, v: &SimVehicle) -> bool {
        match (&self.env, &v.motion) {
            (Environment::Highway(road), Motion::Highway { state, .. }) => {
                let f = road.to_frenet(state.x, state.y);
                road.is_off_road_at(f.s, f.d)
            }
            _ => false,
        }
    }

    /// Advances the world by one integration step: decisions first when one is due (all from
    /// the same snapshot), then motion, then collision detection.
    pub fn step(&mut self) -> Result<StepRecord, SimError> {
        let time = self.time();
        let mut decisions = Vec::new();
        if self.step.is_multiple_of(self.config.steps_per_decision) {
            let mut behaviours = std::mem::take(&mut self.behaviours);
            let mut cache = std::mem::take(&mut self.cache);
            let mut out = Vec::with_capacity(self.vehicles.len());
            let mut result = Ok(());
            for (i, b) in behaviours.iter_mut().enumerate() {
                match b.decide(self, i, &mut cache) {
                    Ok(d) => out.push(d),
                    Err(e) => {
                        result = Err(e);
                        break;
                    }
                }
            }
            self.behaviours = behaviours;
            self.cache = cache;
            result?;
            // The state the ego's decision started from (as in its game), before its plan
            // is replaced.
            let ego_start = self.ego_start();
            for (v, Decision { action, plan }) in self.vehicles.iter_mut().zip(out) {
                v.action = action;
                // Only a decision of a game (it has a plan) is stitched to.
                let start = ego_start.filter(|_| v.id == self.ego && plan.is_some());
                if let (Environment::Highway(road), Motion::Highway { state, driver }) =
                    (&self.env, &mut v.motion)
                {
                    let d = road.to_frenet(state.x, state.y).d;
                    // The lane choice counts from the lane the game started in (a stitched
                    // start may lie across a lane line from the measurement).
                    let lane = |d: f64| road.lane_of(d).clamp(0, road.lanes() as i64 - 1);
                    let origin = start.map(|st| lane(road.to_frenet(st.state.x, st.state.y).d));
                    *driver = match origin {
                        Some(o) if o != lane(d) => control::lane_driver_from(road, o, d, &action),
                        _ => LaneDriver::start(road, d, action.lane),
                    };
                }
                if let (Some(st), Environment::Highway(road)) = (start, &self.env) {
                    // The plan the next decision stitches to: the game's lane driver from
                    // where this decision started, at the integration step (a lane-driver
                    // ego is exactly on it).
                    let game = &self.config.planner.game;
                    let sampling = PlanSampling {
                        step: self.config.sim_dt,
                        span: 2.0 * self.config.decision_period(),
                    };
                    self.ego_planner
                        .record(&self.env, game, time, &st.state, &action, sampling);
                    if let Some(plant) = &mut self.plant {
                        if let Some(tr) = &mut plant.tracker {
                            // The path to track, from where the decision started (the
                            // tracking law brings the plant onto it), with the plant's
                            // geometry as the node's vehicle.* give it.
                            let game = crate::game::GameConfig {
                                bicycle: plant.bicycle,
                                ..*game
                            };
                            tr.path =
                                control::highway_path(road, &game, &st.state, &action, None, None);
                        }
                    }
                } else if let (
                    Some(CommandPlant {
                        bicycle,
                        tracker: Some(tr),
                        ..
                    }),
                    Environment::Highway(road),
                    Motion::Highway { state, .. },
                    true,
                ) = (&mut self.plant, &self.env, &v.motion, v.id == self.ego)
                {
                    let game = crate::game::GameConfig {
                        bicycle: *bicycle,
                        ..self.config.planner.game
                    };
                    tr.path = control::highway_path(road, &game, state, &action, None, None);
                    self.ego_planner
                        .record_lane_change(&self.env, state, &action);
                }
                decisions.push(DecisionRecord {
                    time,
                    id: v.id,
                    action,
                    plan,
                });
            }
        }
        let dt = self.config.sim_dt;
        let game = &self.config.planner.game;
        let mut rows = Vec::with_capacity(self.vehicles.len());
        let step = self.step;
        for k in 0..self.vehicles.len() {
            let off_road = self.off_road(&self.vehicles[k]);
            // A replayed vehicle's state is its trajectory's, not an integrated action's
            // (ego plant or not).
            if let Behaviour::Replay(track) = &self.behaviours[k] {
                let v = &mut self.vehicles[k];
                rows.push(replay_step(
                    &self.env,
                    track,
                    v,
                    time,
                    dt,
                    &game.bicycle,
                    off_road,
                )?);
                continue;
            }
            let external = matches!(self.behaviours[k], Behaviour::External);
            let is_ego = self.vehicles[k].id == self.ego;
            let v = &mut self.vehicles[k];
            let (mut accel, mut steer_cmd) = match (external, v.external) {
                (true, Some((a, st))) => (a, Some(st)),
                _ => (v.action.accel, None),
            };
            let mut bicycle = game.bicycle;
            if let (true, Some(plant)) = (is_ego, self.plant.as_mut()) {
                if let Some(tr) = &plant.tracker {
                    if step.is_multiple_of(tr.control_steps) {
                        let steer = match &v.motion {
                            Motion::Highway { state, .. } => {
                                control::pure_pursuit(&tr.path, state, &plant.bicycle, &tr.pursuit)
                                    .unwrap_or(0.0)
                            }
                            Motion::Route { .. } => 0.0,
                        };
                        plant.actuator.command(time, v.action.accel, steer);
                    }
                }
                let (a, st) = plant.actuator.apply(time, dt, &plant.bicycle);
                (accel, steer_cmd, bicycle) = (a, Some(st), plant.bicycle);
            }
            let row = match (&self.env, &mut v.motion) {
                (Environment::Highway(road), Motion::Highway { state, driver }) => {
                    let steer = steer_cmd.unwrap_or_else(|| {
                        driver.steer(road, &game.bicycle, &game.steering, state)
                    });
                    let row =
                        highway_record(v.id, road, state, (accel, steer), v.action.lane, off_road);
                    *state = bicycle.step(state, accel, steer, dt);
                    row
                }
                (_, Motion::Route { route, s, v: speed }) => {
                    let row = route_record(v.id, route, *s, *speed, accel, off_road);
                    (*s, *speed) = advance_1d(*s, *speed, accel, dt);
                    row
                }
                (Environment::Intersection(_), Motion::Highway { .. }) => {
                    return Err(SimError::Setup(format!(
                        "vehicle {} is a highway vehicle in an intersection world",
                        v.id.0
                    )))
                }
            };
            rows.push(row);
        }
        self.step += 1;
        let collisions = self.detect_collisions();
        Ok(StepRecord {
            time,
            vehicles: rows,
            decisions,
            collisions,
        })
    }

    /// New contacts between footprints (a pair in contact counts once until it separates).
    fn detect_collisions(&mut self) -> Vec<Collision> {
        let n = self.vehicles.len();
        let boxes: Vec<_> = self.vehicles.iter().map(SimVehicle::footprint).collect();
        let ego_speed = self
            .index_of(self.ego)
            .map_or(0.0, |i| self.vehicles[i].speed());
        let mut out = Vec::new();
        for i in 0..n {
            for j in (i + 1)..n {
                let touching = boxes[i].overlaps(&boxes[j]);
                if touching && !self.contacts[i * n + j] {
                    let (a, b) = (&self.vehicles[i], &self.vehicles[j]);
                    let (va, vb) = (a.velocity(), b.velocity());
                    out.push(Collision {
                        time: self.time(),
                        a: a.id,
                        b: b.id,
                        relative_speed: geometry::length(&(va - vb)),
                        speed_a: a.speed(),
                        speed_b: b.speed(),
                        ego_speed,
                    });
                }
                self.contacts[i * n + j] = touching;
            }
        }
        out
    }

    /// Pairs of vehicles whose footprints overlap now.
    pub fn overlapping_pairs(&self) -> Vec<(AgentId, AgentId)> {
        let boxes: Vec<_> = self.vehicles.iter().map(SimVehicle::footprint).collect();
        let mut out = Vec::new();
        for i in 0..boxes.len() {
            for j in (i + 1)..boxes.len() {
                if boxes[i].overlaps(&boxes[j]) {
                    out.push((self.vehicles[i].id, self.vehicles[j].id));
                }
            }
        }
        out
    }

    /// Runs `steps` integration steps, collecting their records.
    pub fn run(&mut self, steps: u64) -> Result<Vec<StepRecord>, SimError> {
        (0..steps).map(|_| self.step()).collect()
    }
}

/// The log row of a vehicle in bicycle `state` on the highway `road`, applying the command
/// `(accel, steer)` with `lane_choice` over the next step.
fn highway_record(
    id: AgentId,
    road: &Highway,
    state: &VehicleState,
    (accel, steer): (f64, f64),
    lane_choice: LaneChoice,
    off_road: bool,
) -> VehicleRecord {
    let f = road.to_frenet(state.x, state.y);
    VehicleRecord {
        id,
        x: state.x,
        y: state.y,
        v: state.v,
        heading: state.phi,
        beta: state.beta,
        s: f.s,
        d: f.d,
        lane: road.lane_of(f.d),
        accel,
        steer,
        lane_choice,
        off_road,
    }
}

/// The log row of a vehicle at station `s` (m) and `speed` (m/s) on `route`, applying
/// `accel` over the next step.
fn route_record(
    id: AgentId,
    route: &Route,
    s: f64,
    speed: f64,
    accel: f64,
    off_road: bool,
) -> VehicleRecord {
    let p = route.path.pose(s);
    VehicleRecord {
        id,
        x: p.x,
        y: p.y,
        v: speed,
        heading: p.heading,
        beta: 0.0,
        s,
        d: 0.0,
        lane: -1,
        accel,
        steer: 0.0,
        lane_choice: LaneChoice::Keep,
        off_road,
    }
}

/// One integration step `[time, time + dt]` of the replayed vehicle `v`: the log row of its
/// state at `time`, with the trajectory's acceleration over the step (a finite difference)
/// and the steering a bicycle of the game's geometry needs for its turn as the command, then
/// its state at `time + dt`.
fn replay_step(
    env: &Environment,
    track: &Trajectory,
    v: &mut SimVehicle,
    time: f64,
    dt: f64,
    bicycle: &BicycleParams,
    off_road: bool,
) -> Result<VehicleRecord, SimError> {
    let next = time + dt;
    let accel = (track.at(next).v - v.speed()) / dt;
    let id = v.id;
    Ok(match (env, &mut v.motion) {
        (Environment::Highway(road), Motion::Highway { state, driver }) => {
            let (after, after_driver) = track.highway_state(road, next);
            let yaw_rate = wrap_angle(after.phi - state.phi) / dt;
            let steer = equivalent_steer(bicycle, state.v, yaw_rate);
            let row = highway_record(
                id,
                road,
                state,
                (accel, steer),
                track.lane_choice(road, time),
                off_road,
            );
            (*state, *driver) = (after, after_driver);
            row
        }
        (_, Motion::Route { route, s, v: speed }) => {
            let row = route_record(id, route, *s, *speed, accel, off_road);
            let q = track.at(next);
            (*s, *speed) = (q.s, q.v);
            row
        }
        (Environment::Intersection(_), Motion::Highway { .. }) => {
            return Err(SimError::Setup(format!(
                "vehicle {} is a highway vehicle in an intersection world",
                id.0
            )))
        }
    })
}
