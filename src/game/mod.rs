//! A driving game as data: agents, their strategy sets, self terms and symmetric pair terms.
//!
//! The potential (Theorems 3 and 6) is derived from the same data:
//! `F = sum_i self_i + sum_{i<j} th3 * V_ij`, and each agent's cost is
//! `V_i = self_i + sum_{j != i} th3 * V_ij`. Building a game checks the two conditions the
//! theorems need: every pair term is symmetric, and the pair weight is common to both
//! agents of a pair.

pub mod checker;
pub mod cost;

use crate::error::GameError;
pub use crate::road::BoxDims;
use crate::road::{Highway, Intersection, Route};
use crate::vehicle::{BicycleParams, LaneChoice, LaneDriver, SteeringParams, VehicleState};
pub use cost::{CustomPair, InverseDistance, PairTerm, TanhBox, TrajPoint};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// Identity of an agent (vehicle id, as on the topics and in scenario files).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct AgentId(pub u32);

/// One action, held for the whole horizon (the paper's simplified strategy space).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Action {
    /// Longitudinal acceleration, m/s^2.
    pub accel: f64,
    /// Lane decision (always `Keep` on intersection routes).
    pub lane: LaneChoice,
}

impl Action {
    pub fn keep(accel: f64) -> Self {
        Self {
            accel,
            lane: LaneChoice::Keep,
        }
    }
}

/// Cost of a trajectory point in a lane that ends ahead, as a fraction of one off the road
/// (see [`Game::self_cost`]).
pub const ENDING_LANE_BIAS: f64 = 0.01;

/// The paper's seven accelerations, m/s^2.
pub const PAPER_ACCELERATIONS: [f64; 7] = [-3.0, -2.0, -1.0, 0.0, 1.0, 2.0, 3.0];

/// A strategy set: finitely many actions, or an acceleration interval (continuous game).
#[derive(Debug, Clone, PartialEq)]
pub enum ActionSpace {
    Finite(Vec<Action>),
    Interval { lo: f64, hi: f64 },
}

impl ActionSpace {
    /// The lane-change game's 21 actions: 7 accelerations x {left, keep, right}.
    pub fn lane_change() -> Self {
        ActionSpace::Finite(
            PAPER_ACCELERATIONS
                .iter()
                .flat_map(|&a| LaneChoice::ALL.map(|lane| Action { accel: a, lane }))
                .collect(),
        )
    }
    /// Accelerations only, keeping the lane or route (finite intersection game).
    pub fn accelerations(values: &[f64]) -> Self {
        ActionSpace::Finite(values.iter().map(|&a| Action::keep(a)).collect())
    }
    /// The paper's continuous acceleration box `[-3, 3]`.
    pub fn paper_interval() -> Self {
        ActionSpace::Interval { lo: -3.0, hi: 3.0 }
    }
    pub fn kind(&self) -> &'static str {
        match self {
            ActionSpace::Finite(_) => "finite",
            ActionSpace::Interval { .. } => "continuous",
        }
    }
    /// Number of actions of a finite set (None for intervals).
    pub fn len(&self) -> Option<usize> {
        match self {
            ActionSpace::Finite(a) => Some(a.len()),
            ActionSpace::Interval { .. } => None,
        }
    }
    pub fn is_empty(&self) -> bool {
        self.len() == Some(0)
    }
}

/// Cost weights `theta` of one agent.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Weights {
    /// `theta_1`: speed tracking.
    pub speed: f64,
    /// `theta_2`: off-road indicator.
    pub off_road: f64,
    /// `theta_3`: pair cost; must be common to both agents of an interacting pair.
    pub pair: f64,
}

impl Default for Weights {
    /// The lane-change study's weights `(1, 1, 4)`.
    fn default() -> Self {
        Self {
            speed: 1.0,
            off_road: 1.0,
            pair: 4.0,
        }
    }
}

/// How an agent moves.
#[derive(Debug, Clone, PartialEq)]
pub enum Kinematics {
    /// A bicycle-model vehicle on the game's highway.
    Highway(VehicleState),
    /// A point moving along a fixed intersection route: station `s` (m) and speed `v` (m/s).
    Route { route: Arc<Route>, s: f64, v: f64 },
}

/// One agent of a game.
#[derive(Debug, Clone, PartialEq)]
pub struct AgentSpec {
    pub id: AgentId,
    pub kinematics: Kinematics,
    /// Desired speed `v_d`, m/s (> 0).
    pub desired_speed: f64,
    pub weights: Weights,
    pub actions: ActionSpace,
    /// The pair cost this agent uses; both agents of a pair must use the same one.
    pub pair_term: PairTerm,
    /// Footprint (length, width) of this vehicle, read by pair terms with real footprints.
    pub dims: BoxDims,
}

/// Where the game is played.
#[derive(Debug, Clone, PartialEq)]
pub enum Environment {
    Highway(Arc<Highway>),
    Intersection(Arc<Intersection>),
}

/// Planning horizon: `steps` decisions of `dt` seconds, each integrated in `substeps` parts.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Horizon {
    /// Planning step, s (paper: 0.5).
    pub dt: f64,
    /// Number of steps `T` (paper: 8, i.e. 4 s).
    pub steps: usize,
    /// Integration sub-steps per planning step (the lane-centring law runs at 10 Hz in the
    /// paper, hence 5 by default).
    pub substeps: usize,
}

impl Default for Horizon {
    fn default() -> Self {
        Self {
            dt: 0.5,
            steps: 8,
            substeps: 5,
        }
    }
}

/// Settings shared by all agents of a game.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GameConfig {
    pub horizon: Horizon,
    pub bicycle: BicycleParams,
    pub steering: SteeringParams,
    /// Off-road penalty `gamma` per predicted step (paper: 1000).
    pub off_road_penalty: f64,
    /// Amplitude of the tie-breaking term `varpi_i` of eq. cost_2 (a tiny, smooth, per-agent
    /// tilt of the self cost; being a self term it keeps the potential exact).
    pub tie_break: f64,
    /// Seed of the tie-breaking term.
    pub tie_break_seed: u64,
    /// Speed-tracking strategies: a positive acceleration is held only until the agent's
    /// desired speed is reached, then the speed is held (an agent at or above its desired
    /// speed holds it); braking is never capped, so every agent can still slow below its
    /// desired speed behind a slower leader. One acceleration held for the whole 4 s cannot
    /// otherwise end at the desired speed (the paper's setting: off). Each strategy is still
    /// one fixed trajectory of its agent alone, so the finite game stays exact; it lives here,
    /// not in the strategy set, because the game's rollout and the safety envelope's must agree.
    pub saturate_at_desired: bool,
    /// Crossing strategies (intersection): a route vehicle holds its acceleration `a` until
    /// its footprint has left the intersection box, then returns to its desired speed at
    /// `|a|` (and holds it there). The paper's strategy (off) holds `a` for the whole 4 s,
    /// so "accelerate to clear the crossing first" is scored as if the vehicle kept
    /// accelerating long after the crossing (+3 m/s^2 held from 5 m/s ends at 17 m/s), and a
    /// game with a speed-tracking cost never chooses it. The first planning step always holds
    /// `a` (what is executed, and what the safety envelope checks, is unchanged); each
    /// strategy is still one fixed trajectory of its agent alone, so the game stays exact.
    pub return_after_box: bool,
}

impl Default for GameConfig {
    fn default() -> Self {
        Self {
            horizon: Horizon::default(),
            bicycle: BicycleParams::default(),
            steering: SteeringParams::default(),
            off_road_penalty: 1000.0,
            tie_break: 1e-6,
            tie_break_seed: 0,
            saturate_at_desired: false,
            return_after_box: false,
        }
    }
}

/// Whether the strategy sets are finite or continuous.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GameKind {
    Finite,
    Continuous,
}

/// A validated game whose cost design is an exact potential game.
#[derive(Debug, Clone)]
pub struct Game {
    env: Environment,
    agents: Vec<AgentSpec>,
    config: GameConfig,
    kind: GameKind,
    /// Row-major `n x n`: does the pair term apply between i and j at all?
    active: Vec<bool>,
    /// Per agent `(slope, lane offsets)` of the tie-breaking term.
    tie: Vec<(f64, [f64; 3])>,
    /// Per agent, its current state as a trajectory point (where each swept pair segment of
    /// the first step starts).
    start: Vec<TrajPoint>,
}

fn splitmix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

fn unit(z: u64) -> f64 {
    (splitmix(z) >> 11) as f64 / (1u64 << 53) as f64
}

impl Game {
    /// Validates and builds a game.
    pub fn new(
        env: Environment,
        agents: Vec<AgentSpec>,
        config: GameConfig,
    ) -> Result<Self, GameError> {
        let first = agents.first().ok_or(GameError::EmptyGame)?;
        let kind = match first.actions {
            ActionSpace::Finite(_) => GameKind::Finite,
            ActionSpace::Interval { .. } => GameKind::Continuous,
        };
        for (idx, a) in agents.iter().enumerate() {
            validate_agent(&env, a)?;
            if let PairTerm::TanhBox(t) = &a.pair_term {
                if let Some((field, value)) = t.invalid_field() {
                    return Err(GameError::NegativeWeight {
                        agent: a.id.0,
                        field,
                        value,
                    });
                }
            }
            if a.actions.kind() != first.actions.kind() {
                return Err(GameError::MixedStrategyKinds {
                    first: first.id.0,
                    first_kind: first.actions.kind(),
                    other: a.id.0,
                    other_kind: a.actions.kind(),
                });
            }
            if agents[..idx].iter().any(|b| b.id == a.id) {
                return Err(GameError::DuplicateAgent { agent: a.id.0 });
            }
        }
        let n = agents.len();
        let mut active = vec![false; n * n];
        for i in 0..n {
            for j in (i + 1)..n {
                let (a, b) = (&agents[i], &agents[j]);
                if a.pair_term != b.pair_term {
                    return Err(GameError::AsymmetricPairTerm {
                        i: a.id.0,
                        j: b.id.0,
                        term: a.pair_term.name(),
                        detail: format!(
                            "agent {} uses {:?} but agent {} uses {:?}",
                            a.id.0, a.pair_term, b.id.0, b.pair_term
                        ),
                    });
                }
                if a.weights.pair != b.weights.pair {
                    return Err(GameError::PairWeightMismatch {
                        i: a.id.0,
                        j: b.id.0,
                        term: a.pair_term.name(),
                        wi: a.weights.pair,
                        wj: b.weights.pair,
                    });
                }
                let on = a.weights.pair != 0.0 && pair_gate(&env, a, b);
                active[i * n + j] = on;
                active[j * n + i] = on;
            }
        }
        for f in [config.off_road_penalty, config.tie_break] {
            if !f.is_finite() || f < 0.0 {
                return Err(GameError::NegativeWeight {
                    agent: first.id.0,
                    field: "game config penalty",
                    value: f,
                });
            }
        }
        let h = config.horizon;
        if !(h.dt.is_finite() && h.dt > 0.0) || h.steps == 0 || h.substeps == 0 {
            return Err(GameError::IncompatibleAgent {
                agent: first.id.0,
                reason: format!("invalid horizon {h:?}"),
            });
        }
        let tie = agents
            .iter()
            .map(|a| {
                let base = config.tie_break_seed ^ (u64::from(a.id.0) << 20);
                // Lane offsets: keeping the lane is always the cheapest of the three, so an
                // agent indifferent between lanes stays where it is (otherwise the random
                // offsets alone make it wander between equally good lanes).
                (
                    2.0 * unit(base) - 1.0,
                    [
                        0.5 + 0.5 * unit(base + 1),
                        0.5 * unit(base + 2),
                        0.5 + 0.5 * unit(base + 3),
                    ],
                )
            })
            .collect();
        let start = agents.iter().map(|a| start_point(&env, a)).collect();
        let game = Self {
            env,
            agents,
            config,
            kind,
            active,
            tie,
            start,
        };
        game.check_custom_symmetry()?;
        Ok(game)
    }

    pub fn agents(&self) -> &[AgentSpec] {
        &self.agents
    }
    pub fn n(&self) -> usize {
        self.agents.len()
    }
    pub fn config(&self) -> &GameConfig {
        &self.config
    }
    pub fn env(&self) -> &Environment {
        &self.env
    }
    pub fn kind(&self) -> GameKind {
        self.kind
    }
    /// Index of the agent with this id.
    pub fn index_of(&self, id: AgentId) -> Option<usize> {
        self.agents.iter().position(|a| a.id == id)
    }
    /// Does agent i's cost depend on agent j's strategy at all (pair term and gate)?
    pub fn interacts(&self, i: usize, j: usize) -> bool {
        i != j && self.active[i * self.n() + j]
    }

    /// Predicted trajectory of agent `i` holding `action` for the horizon: the states after
    /// each of the `T` planning steps (the current state does not depend on the strategy, so
    /// it is left out of every sum). With [`GameConfig::saturate_at_desired`] a positive
    /// acceleration stops at the agent's desired speed.
    pub fn rollout(&self, i: usize, action: &Action) -> Vec<TrajPoint> {
        let h = self.config.horizon;
        let agent = &self.agents[i];
        let cap = self.speed_cap(i);
        let mut out = Vec::with_capacity(h.steps);
        match (&agent.kinematics, &self.env) {
            (Kinematics::Highway(state), Environment::Highway(road)) => {
                let mut f = road.to_frenet(state.x, state.y);
                let mut driver = LaneDriver::start(road, f.d, action.lane);
                let mut s = *state;
                for _ in 0..h.steps {
                    s = highway_step_from(
                        road,
                        &self.config,
                        &mut driver,
                        s,
                        &f,
                        action.accel,
                        cap,
                        h.dt,
                        h.substeps,
                    );
                    // The point's road frame is the next step's first steering input too.
                    f = road.to_frenet_hinted(s.x, s.y, &mut driver.hint);
                    out.push(highway_point_at(&s, &f, agent.dims));
                }
            }
            (Kinematics::Route { route, s, v }, _) => {
                let release = self
                    .config
                    .return_after_box
                    .then_some(route.box_exit + 0.5 * agent.dims.length);
                let (mut s, mut v) = (*s, *v);
                for k in 0..h.steps {
                    (s, v) = match release {
                        Some(r) if k > 0 && s >= r => {
                            let rate = action.accel.abs();
                            let a = ((agent.desired_speed - v) / h.dt).clamp(-rate, rate);
                            advance_1d(s, v, a, h.dt)
                        }
                        _ => advance_1d_capped(s, v, action.accel, cap, h.dt),
                    };
                    out.push(route_point(route, s, v, agent.dims));
                }
            }
            // validate_agent() refuses highway agents in intersection games and vice versa.
            (Kinematics::Highway(_), Environment::Intersection(_)) => {
                unreachable!("validated at construction")
            }
        }
        out
    }

    /// The speed at which agent `i`'s positive accelerations stop (none unless
    /// [`GameConfig::saturate_at_desired`]).
    pub fn speed_cap(&self, i: usize) -> Option<f64> {
        self.config
            .saturate_at_desired
            .then_some(self.agents[i].desired_speed)
    }

    /// Agent `i`'s current state as a trajectory point.
    pub fn start_point(&self, i: usize) -> &TrajPoint {
        &self.start[i]
    }

    /// The command that executes strategy `action` of agent `i` over the first planning step
    /// when held constant (as the simulator and the ROS node hold a decision): the strategy's
    /// mean acceleration over that step, so that the executed speed after one step is the
    /// predicted one. Equal to `action` unless its acceleration saturates within the step.
    pub fn executed(&self, i: usize, action: &Action) -> Action {
        let Some(cap) = self.speed_cap(i) else {
            return *action;
        };
        let h = self.config.horizon;
        let v0 = match &self.agents[i].kinematics {
            Kinematics::Highway(s) => s.v,
            Kinematics::Route { v, .. } => *v,
        };
        let v1 = capped_speed(v0, action.accel, Some(cap), h.dt);
        Action {
            accel: if action.accel > 0.0 {
                (v1 - v0) / h.dt
            } else {
                action.accel
            },
            lane: action.lane,
        }
    }

    /// Weighted self cost of agent `i` for a predicted trajectory produced by `action`:
    /// `th1 * speed_tracking + th2 * gamma * off_road_steps + varpi_i(action)`.
    pub fn self_cost(&self, i: usize, traj: &[TrajPoint], action: &Action) -> f64 {
        let a = &self.agents[i];
        let mut c = a.weights.speed * cost::speed_tracking(traj, a.desired_speed);
        if let Environment::Highway(road) = &self.env {
            if a.weights.off_road != 0.0 {
                // Where lanes start and end (an on-ramp), a point in a lane that does not
                // exist at its station is off the road: staying in an acceleration lane past
                // its end costs what leaving the road costs. The term depends on the agent's
                // own trajectory only, so the game stays an exact potential game.
                let off = if road.has_lane_extents() {
                    traj.iter()
                        .filter(|p| road.is_off_road_at(p.s, p.d))
                        .count()
                } else {
                    traj.iter().filter(|p| road.is_off_road(p.d)).count()
                };
                c += a.weights.off_road * self.config.off_road_penalty * off as f64;
                if road.has_lane_extents() {
                    // A point in a lane that ends ahead costs a hundredth of one off the
                    // road: MOBIL's bias for a mandatory change, so that the agent leaves
                    // the lane as soon as a change is as good otherwise (again its own
                    // trajectory only).
                    let ending = traj
                        .iter()
                        .filter(|p| road.lane_end(road.lane_of(p.d), p.s).is_some())
                        .count();
                    c += a.weights.off_road
                        * self.config.off_road_penalty
                        * ENDING_LANE_BIAS
                        * ending as f64;
                }
            }
        }
        c + self.tie_break(i, action)
    }

    /// The tie-breaking term `varpi_i`: `eta * (c_i * a / 3 + e_i(lane))`, smooth in the
    /// acceleration and different for every agent.
    pub fn tie_break(&self, i: usize, action: &Action) -> f64 {
        let (slope, lanes) = &self.tie[i];
        let lane = match action.lane {
            LaneChoice::Left => 0,
            LaneChoice::Keep => 1,
            LaneChoice::Right => 2,
        };
        self.config.tie_break * (slope * action.accel / 3.0 + lanes[lane])
    }

    /// Weighted pair cost `th3 * V_ij` between two predicted trajectories (0 for pairs whose
    /// term is gated off). Symmetric in (i, j).
    pub fn pair_cost(&self, i: usize, j: usize, ti: &[TrajPoint], tj: &[TrajPoint]) -> f64 {
        if !self.interacts(i, j) {
            return 0.0;
        }
        let a = &self.agents[i];
        a.weights.pair
            * a.pair_term
                .cumulative_from(&self.start[i], &self.start[j], ti, tj)
    }

    /// The potential `F` of a joint action profile.
    pub fn potential(&self, profile: &[Action]) -> f64 {
        let trajs: Vec<_> = (0..self.n())
            .map(|i| self.rollout(i, &profile[i]))
            .collect();
        let mut f = 0.0;
        for i in 0..self.n() {
            f += self.self_cost(i, &trajs[i], &profile[i]);
            for j in (i + 1)..self.n() {
                f += self.pair_cost(i, j, &trajs[i], &trajs[j]);
            }
        }
        f
    }

    /// Agent `i`'s own cumulative cost `V_i` at a joint action profile.
    pub fn agent_cost(&self, i: usize, profile: &[Action]) -> f64 {
        let ti = self.rollout(i, &profile[i]);
        let mut c = self.self_cost(i, &ti, &profile[i]);
        for (j, aj) in profile.iter().enumerate() {
            if self.interacts(i, j) {
                let tj = self.rollout(j, aj);
                c += self.pair_cost(i, j, &ti, &tj);
            }
        }
        c
    }

    /// Representative actions of agent `i` (the finite set, or a coarse grid of the interval).
    pub fn sample_actions(&self, i: usize, grid: usize) -> Vec<Action> {
        match &self.agents[i].actions {
            ActionSpace::Finite(a) => a.clone(),
            ActionSpace::Interval { lo, hi } => {
                let g = grid.max(2);
                (0..g)
                    .map(|k| Action::keep(lo + (hi - lo) * k as f64 / (g - 1) as f64))
                    .collect()
            }
        }
    }

    /// Custom pair terms must be symmetric on this game's own predicted points.
    fn check_custom_symmetry(&self) -> Result<(), GameError> {
        for i in 0..self.n() {
            let PairTerm::Custom(c) = &self.agents[i].pair_term else {
                continue;
            };
            let ti: Vec<_> = self
                .sample_actions(i, 5)
                .iter()
                .map(|a| self.rollout(i, a))
                .collect();
            for j in (i + 1)..self.n() {
                if !self.interacts(i, j) {
                    continue;
                }
                for a in self.sample_actions(j, 5) {
                    let tj = self.rollout(j, &a);
                    for t in &ti {
                        for (p, q) in t.iter().zip(&tj) {
                            let (x, y) = ((c.f)(p, q), (c.f)(q, p));
                            if !(x.is_finite() && y.is_finite())
                                || (x - y).abs() > 1e-9 * (1.0 + x.abs())
                            {
                                return Err(GameError::AsymmetricPairTerm {
                                    i: self.agents[i].id.0,
                                    j: self.agents[j].id.0,
                                    term: c.name.clone(),
                                    detail: format!("J(p_i, p_j) = {x} but J(p_j, p_i) = {y}"),
                                });
                            }
                        }
                    }
                }
            }
        }
        Ok(())
    }
}

/// The acceleration actually applied over a step of `dt` by a vehicle at speed `v` that holds
/// `accel` but whose positive accelerations stop at `cap` (see [`GameConfig::saturate_at_desired`]).
#[inline]
pub fn capped_accel(v: f64, accel: f64, cap: Option<f64>, dt: f64) -> f64 {
    match cap {
        Some(c) if accel > 0.0 => accel.min(((c - v) / dt).max(0.0)),
        _ => accel,
    }
}

/// Speed after `dt` at `accel` capped as in [`capped_accel`] (never negative).
fn capped_speed(v: f64, accel: f64, cap: Option<f64>, dt: f64) -> f64 {
    (v + capped_accel(v, accel, cap, dt) * dt).max(0.0)
}

/// [`advance_1d`] with positive accelerations stopping at `cap`: exact (the acceleration
/// phase, then the speed held).
pub fn advance_1d_capped(s: f64, v: f64, a: f64, cap: Option<f64>, dt: f64) -> (f64, f64) {
    match cap {
        Some(c) if a > 0.0 => {
            if v >= c {
                (s + v * dt, v)
            } else {
                let t_reach = (c - v) / a;
                if t_reach >= dt {
                    advance_1d(s, v, a, dt)
                } else {
                    let (s1, _) = advance_1d(s, v, a, t_reach);
                    (s1 + c * (dt - t_reach), c)
                }
            }
        }
        _ => advance_1d(s, v, a, dt),
    }
}

/// One planning step of a highway vehicle: `substeps` forward-Euler steps of the bicycle,
/// steered by `driver`, under `accel` capped as in [`capped_accel`]. Shared by the game's
/// rollouts and the safety envelope, which must predict the same motion.
#[allow(clippy::too_many_arguments)]
pub fn highway_step(
    road: &Highway,
    cfg: &GameConfig,
    driver: &mut LaneDriver,
    s: VehicleState,
    accel: f64,
    cap: Option<f64>,
    dt: f64,
    substeps: usize,
) -> VehicleState {
    let f = road.to_frenet_hinted(s.x, s.y, &mut driver.hint);
    highway_step_from(road, cfg, driver, s, &f, accel, cap, dt, substeps)
}

/// [`highway_step`] from a state whose road frame `f` the caller has already (the previous
/// step's trajectory point projected it): the first sub-step steers on it instead of
/// projecting the same position again.
#[allow(clippy::too_many_arguments)]
pub fn highway_step_from(
    road: &Highway,
    cfg: &GameConfig,
    driver: &mut LaneDriver,
    mut s: VehicleState,
    f: &crate::road::FrenetPose,
    accel: f64,
    cap: Option<f64>,
    dt: f64,
    substeps: usize,
) -> VehicleState {
    let sub = dt / substeps as f64;
    for k in 0..substeps {
        let steer = if k == 0 {
            driver.steer_at(road, &cfg.bicycle, &cfg.steering, &s, f)
        } else {
            driver.steer(road, &cfg.bicycle, &cfg.steering, &s)
        };
        s = cfg
            .bicycle
            .step(&s, capped_accel(s.v, accel, cap, sub), steer, sub);
    }
    s
}

/// A highway state as a trajectory point (road frame added).
pub fn highway_point(road: &Highway, s: &VehicleState, dims: BoxDims) -> TrajPoint {
    highway_point_at(s, &road.to_frenet(s.x, s.y), dims)
}

/// [`highway_point`] of a state whose road frame `f` is known.
pub fn highway_point_at(s: &VehicleState, f: &crate::road::FrenetPose, dims: BoxDims) -> TrajPoint {
    TrajPoint {
        x: s.x,
        y: s.y,
        v: s.v,
        s: f.s,
        d: f.d,
        dims,
        ..Default::default()
    }
    .with_heading(s.phi)
}

fn route_point(route: &Route, s: f64, v: f64, dims: BoxDims) -> TrajPoint {
    let (p, (cos_phi, sin_phi)) = route.path.pose_with_direction(s);
    TrajPoint {
        x: p.x,
        y: p.y,
        v,
        phi: p.heading,
        cos_phi,
        sin_phi,
        s,
        d: 0.0,
        dims,
    }
}

/// The current state of agent `a` as a trajectory point (validated agents only).
fn start_point(env: &Environment, a: &AgentSpec) -> TrajPoint {
    match (&a.kinematics, env) {
        (Kinematics::Highway(s), Environment::Highway(road)) => highway_point(road, s, a.dims),
        (Kinematics::Route { route, s, v }, _) => route_point(route, *s, *v, a.dims),
        (Kinematics::Highway(s), Environment::Intersection(_)) => TrajPoint {
            x: s.x,
            y: s.y,
            v: s.v,
            dims: a.dims,
            ..Default::default()
        }
        .with_heading(s.phi),
    }
}

/// 1-D motion with constant acceleration over `dt`, stopping (not reversing) at zero speed.
pub fn advance_1d(s: f64, v: f64, a: f64, dt: f64) -> (f64, f64) {
    let v_end = v + a * dt;
    if v_end >= 0.0 {
        (s + v * dt + 0.5 * a * dt * dt, v_end)
    } else {
        let t_stop = if a < 0.0 { -v / a } else { 0.0 };
        (s + v * t_stop + 0.5 * a * t_stop * t_stop, 0.0)
    }
}

fn pair_gate(env: &Environment, a: &AgentSpec, b: &AgentSpec) -> bool {
    match (&a.pair_term, env, &a.kinematics, &b.kinematics) {
        (PairTerm::None, ..) => false,
        (
            PairTerm::InverseDistance(t),
            Environment::Intersection(ix),
            Kinematics::Route {
                route: ra,
                s: sa,
                v: va,
            },
            Kinematics::Route {
                route: rb,
                s: sb,
                v: vb,
            },
        ) => {
            // A vehicle waiting to give way (junctions with rules) is out of the other's
            // path: the pair costs nothing to either (the gate is symmetric, so the game
            // stays an exact potential game).
            ix.in_conflict(ra, *sa, rb, *sb, t.clearance)
                && !ix.waits_to_give_way(ra, *sa, *va, rb, *sb, *vb)
        }
        _ => true,
    }
}

fn validate_agent(env: &Environment, a: &AgentSpec) -> Result<(), GameError> {
    let id = a.id.0;
    let nf = |field: &'static str, value: f64| GameError::NonFinite {
        agent: id,
        field,
        value,
    };
    match (&a.kinematics, env) {
        (Kinematics::Highway(s), Environment::Highway(_)) => {
            if let Some((field, value)) = s.non_finite_field() {
                return Err(nf(field, value));
            }
            if s.v < 0.0 {
                return Err(GameError::OutsideModel {
                    agent: id,
                    reason: format!("negative speed {} m/s", s.v),
                });
            }
        }
        (Kinematics::Route { route, s, v }, Environment::Intersection(ix)) => {
            if !s.is_finite() {
                return Err(nf("s", *s));
            }
            if !v.is_finite() {
                return Err(nf("v", *v));
            }
            if *v < 0.0 {
                return Err(GameError::OutsideModel {
                    agent: id,
                    reason: format!("negative speed {v} m/s"),
                });
            }
            if ix
                .routes()
                .get(route.index())
                .is_none_or(|r| **r != **route)
            {
                return Err(GameError::IncompatibleAgent {
                    agent: id,
                    reason: format!(
                        "route {} does not belong to this intersection",
                        route.name()
                    ),
                });
            }
            if let ActionSpace::Finite(acts) = &a.actions {
                if acts.iter().any(|x| x.lane != LaneChoice::Keep) {
                    return Err(GameError::IncompatibleAgent {
                        agent: id,
                        reason: "lane changes are not available on a fixed route".into(),
                    });
                }
            }
        }
        (Kinematics::Highway(_), Environment::Intersection(_)) => {
            return Err(GameError::IncompatibleAgent {
                agent: id,
                reason: "highway vehicle in an intersection game".into(),
            })
        }
        (Kinematics::Route { .. }, Environment::Highway(_)) => {
            return Err(GameError::IncompatibleAgent {
                agent: id,
                reason: "route vehicle in a highway game".into(),
            })
        }
    }
    if !a.desired_speed.is_finite() {
        return Err(nf("desired_speed", a.desired_speed));
    }
    if a.desired_speed <= 0.0 {
        return Err(GameError::BadDesiredSpeed {
            agent: id,
            value: a.desired_speed,
        });
    }
    for (field, w) in [
        ("weights.speed", a.weights.speed),
        ("weights.off_road", a.weights.off_road),
        ("weights.pair", a.weights.pair),
    ] {
        if !w.is_finite() {
            return Err(nf(field, w));
        }
        if w < 0.0 {
            return Err(GameError::NegativeWeight {
                agent: id,
                field,
                value: w,
            });
        }
    }
    match &a.actions {
        ActionSpace::Finite(acts) => {
            if acts.is_empty() {
                return Err(GameError::EmptyStrategySet { agent: id });
            }
            if let Some(x) = acts.iter().find(|x| !x.accel.is_finite()) {
                return Err(nf("action acceleration", x.accel));
            }
        }
        ActionSpace::Interval { lo, hi } => {
            if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
                return Err(GameError::BadInterval {
                    agent: id,
                    lo: *lo,
                    hi: *hi,
                });
            }
        }
    }
    Ok(())
}
