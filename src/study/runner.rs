//! Running the tables: columns (decision-maker x surrounding strategy) over N situations,
//! in the closed-loop simulator, in parallel.
//!
//! Each episode: the base scenario with the situation's initial positions, 12 s (24 decisions
//! at 0.5 s, integration at the scenario's step), ending early at the ego's first collision.
//! The ego's decision-maker and the surrounding vehicles' strategy are the column's:
//! - potential-game egos use the simulator's `ne` behaviour (potential optimisation or best
//!   response, finite or continuous);
//! - NE surrounding vehicles solve the same game (every vehicle as a player, the ego too) with
//!   the same solver as a potential-game ego, and with finite potential optimisation when the
//!   ego is a baseline (Table III: finite action spaces);
//! - the baselines plug in as custom controllers ([`PccaController`], [`DqnController`]);
//! - an envelope ego (`finite_pfo_rss`, `continuous_pfo_rss`, `continuous_brd_rss`) is the
//!   paper's method with `SimVehicle.envelope` set ([`Study::set_envelope`]; default
//!   [`EnvelopeParams::default`]): its own strategy set is restricted before each solve, and
//!   NE traffic beside it plays that restricted game ([`Study::install_shared_restricted_game`]).
//!   Its game's strategies are crossing strategies
//!   ([`crate::game::GameConfig::return_after_box`]).
//!
//! Every ego decision is judged by the RSS blame standard ([`super::blame`]) so that each
//! collision says whether the ego was at fault.
//!
//! The result is a pure function of (base scenario, configuration, seed, N) except for the
//! decision times, which are wall-clock measurements.

use super::blame::{BlameLog, Judge};
use super::metrics::{time_average, CollisionRecord, ColumnMetrics, EpisodeOutcome};
use super::situations::{Situation, SituationConfig, SituationGenerator, VehicleInit};
use super::StudyError;
use crate::baselines::dqn::{observation, DqnPolicy};
use crate::baselines::pcca::{Pcca, PccaParams, RouteVehicle};
use crate::game::{Action, AgentId, Environment};
use crate::planner::envelope::EnvelopeParams;
use crate::road::Intersection;
use crate::sim::behaviour::SolveCache;
use crate::sim::scenario::{make_solver, BehaviourSpec};
use crate::sim::{
    ActionKind, Behaviour, Controller, Decision, Motion, Scenario, SimError, SolverKind, World,
};
use rand::rngs::StdRng;
use rand::SeedableRng;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::sync::{Arc, Mutex};
use std::time::Instant;

/// The ego's decision-maker.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// Finite potential game, potential function optimisation (exact).
    FinitePfo,
    /// Continuous potential game, potential function optimisation.
    ContinuousPfo,
    /// Continuous potential game, best-response dynamics.
    ContinuousBrd,
    /// Predictor–corrector collision avoidance (CBF).
    Pcca,
    /// Double deep Q-network.
    Dqn,
    /// [`Method::FinitePfo`] with the ego's strategy set restricted by the intersection
    /// safety envelope ([`crate::planner::envelope::intersection`]) before the game is solved.
    FinitePfoRss,
    /// [`Method::ContinuousPfo`] with the safety envelope (one connected safe piece).
    ContinuousPfoRss,
    /// [`Method::ContinuousBrd`] with the safety envelope (one connected safe piece).
    ContinuousBrdRss,
}

impl Method {
    pub fn name(self) -> &'static str {
        match self {
            Method::FinitePfo => "finite_pfo",
            Method::ContinuousPfo => "continuous_pfo",
            Method::ContinuousBrd => "continuous_brd",
            Method::Pcca => "pcca",
            Method::Dqn => "dqn",
            Method::FinitePfoRss => "finite_pfo_rss",
            Method::ContinuousPfoRss => "continuous_pfo_rss",
            Method::ContinuousBrdRss => "continuous_brd_rss",
        }
    }
    /// Every method, in the order of `--methods` help.
    pub const ALL: [Method; 8] = [
        Method::FinitePfo,
        Method::ContinuousPfo,
        Method::ContinuousBrd,
        Method::Pcca,
        Method::Dqn,
        Method::FinitePfoRss,
        Method::ContinuousPfoRss,
        Method::ContinuousBrdRss,
    ];
    /// Parses a method name such as `finite_pfo_rss`.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.name() == name)
    }
    /// The paper's method this one is built on (itself for the paper's methods).
    pub fn paper_method(self) -> Method {
        match self {
            Method::FinitePfoRss => Method::FinitePfo,
            Method::ContinuousPfoRss => Method::ContinuousPfo,
            Method::ContinuousBrdRss => Method::ContinuousBrd,
            m => m,
        }
    }
    /// Does the ego restrict its strategy set with the safety envelope?
    pub fn uses_envelope(self) -> bool {
        self != self.paper_method()
    }
    /// Action space of the games played in this column.
    fn action_kind(self) -> ActionKind {
        match self.paper_method() {
            Method::ContinuousPfo | Method::ContinuousBrd => ActionKind::Continuous,
            _ => ActionKind::Finite,
        }
    }
    fn solver(self) -> SolverKind {
        match self.paper_method() {
            Method::ContinuousBrd => SolverKind::Brd,
            _ => SolverKind::Pfo,
        }
    }
}

/// What the surrounding vehicles do.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Surrounding {
    Ne,
    ConstantSpeed,
    RandomAcceleration,
}

impl Surrounding {
    pub fn name(self) -> &'static str {
        match self {
            Surrounding::Ne => "ne",
            Surrounding::ConstantSpeed => "constant_speed",
            Surrounding::RandomAcceleration => "random_acceleration",
        }
    }
    /// Parses a name such as `constant_speed`.
    pub fn from_name(name: &str) -> Option<Self> {
        [
            Surrounding::Ne,
            Surrounding::ConstantSpeed,
            Surrounding::RandomAcceleration,
        ]
        .into_iter()
        .find(|s| s.name() == name)
    }
    fn spec(self) -> BehaviourSpec {
        match self {
            Surrounding::Ne => BehaviourSpec::Ne,
            Surrounding::ConstantSpeed => BehaviourSpec::ConstantSpeed,
            Surrounding::RandomAcceleration => BehaviourSpec::RandomAcceleration,
        }
    }
}

/// One column of a table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Column {
    pub method: Method,
    pub surrounding: Surrounding,
}

/// The paper's three tables.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum TableId {
    /// Finite vs continuous potential game.
    One,
    /// Best response dynamics vs potential function optimisation.
    Two,
    /// Potential game vs RL vs CBF.
    Three,
}

impl TableId {
    /// Parses `1`, `2` or `3`.
    pub fn from_number(n: u32) -> Result<Self, StudyError> {
        match n {
            1 => Ok(TableId::One),
            2 => Ok(TableId::Two),
            3 => Ok(TableId::Three),
            _ => Err(StudyError::BadConfig {
                field: "table",
                reason: format!("unknown table {n}: the paper has tables 1, 2 and 3"),
            }),
        }
    }
    pub fn number(self) -> u32 {
        match self {
            TableId::One => 1,
            TableId::Two => 2,
            TableId::Three => 3,
        }
    }
    /// Columns in the paper's order, then the envelope egos' columns (`*_rss`) beside them.
    pub fn columns(self) -> Vec<Column> {
        use Method::*;
        use Surrounding::*;
        let groups: &[(Method, &[Surrounding])] = match self {
            TableId::One => &[
                (FinitePfo, &[Ne, ConstantSpeed, RandomAcceleration]),
                (ContinuousPfo, &[Ne, ConstantSpeed, RandomAcceleration]),
                (FinitePfoRss, &[Ne, ConstantSpeed, RandomAcceleration]),
                (ContinuousPfoRss, &[Ne, ConstantSpeed, RandomAcceleration]),
            ],
            TableId::Two => &[
                (ContinuousBrd, &[Ne, ConstantSpeed, RandomAcceleration]),
                (ContinuousPfo, &[Ne, ConstantSpeed, RandomAcceleration]),
                (ContinuousBrdRss, &[Ne, ConstantSpeed, RandomAcceleration]),
                (ContinuousPfoRss, &[Ne, ConstantSpeed, RandomAcceleration]),
            ],
            TableId::Three => &[
                (FinitePfo, &[Ne, ConstantSpeed]),
                (Pcca, &[Ne, ConstantSpeed]),
                (Dqn, &[Ne, ConstantSpeed]),
                (FinitePfoRss, &[Ne, ConstantSpeed]),
            ],
        };
        groups
            .iter()
            .flat_map(|(m, ss)| {
                ss.iter().map(move |&s| Column {
                    method: *m,
                    surrounding: s,
                })
            })
            .collect()
    }
}

/// Everything a study needs.
#[derive(Clone)]
pub struct StudyConfig {
    /// The intersection scenario the situations vary (routes, speeds, weights, geometry).
    pub base: Scenario,
    pub situations: SituationConfig,
    /// Episode length, s (paper: 12).
    pub duration: f64,
    pub pcca: PccaParams,
    /// Run PCCA at the integration rate (it is a continuous-time feedback law) rather than
    /// once per decision period.
    pub pcca_at_sim_rate: bool,
    /// The trained RL policy (needed only by tables with a DQN column).
    pub dqn: Option<Arc<DqnPolicy>>,
}

impl std::fmt::Debug for StudyConfig {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("StudyConfig")
            .field("base", &self.base.name)
            .field("situations", &self.situations)
            .field("duration", &self.duration)
            .finish_non_exhaustive()
    }
}

/// A ready-to-run study: validated configuration and its situation generator.
pub struct Study {
    cfg: StudyConfig,
    gen: SituationGenerator,
    ix: Arc<Intersection>,
    /// The envelope of the `*_rss` egos, and the RSS standard every column's blame is judged
    /// by ([`super::blame`]).
    envelope: EnvelopeParams,
}

/// One column's outcomes and metrics.
#[derive(Debug, Clone, PartialEq)]
pub struct ColumnResult {
    pub column: Column,
    pub metrics: ColumnMetrics,
    pub outcomes: Vec<EpisodeOutcome>,
}

/// A whole table.
#[derive(Debug, Clone, PartialEq)]
pub struct TableResult {
    pub table: TableId,
    pub seed: u64,
    /// First situation id; the columns ran situations `first..first + episodes`.
    pub first: u64,
    pub episodes: usize,
    pub columns: Vec<ColumnResult>,
}

/// Templates (ego first) of a base scenario's vehicles.
pub fn templates(base: &Scenario) -> Result<Vec<VehicleInit>, StudyError> {
    let mut out: Vec<VehicleInit> = Vec::with_capacity(base.vehicles.len());
    let ego = base
        .vehicles
        .iter()
        .find(|v| v.id == base.ego)
        .ok_or_else(|| StudyError::BadConfig {
            field: "ego",
            reason: format!("the base scenario has no vehicle {}", base.ego),
        })?;
    for v in std::iter::once(ego).chain(base.vehicles.iter().filter(|v| v.id != base.ego)) {
        let route = v.route.clone().ok_or_else(|| StudyError::BadConfig {
            field: "vehicles.route",
            reason: format!(
                "vehicle {} has no route: the study needs an intersection scenario",
                v.id
            ),
        })?;
        out.push(VehicleInit {
            id: v.id,
            route,
            s: v.s,
            v: v.speed,
            desired_speed: v.desired_speed,
        });
    }
    Ok(out)
}

fn splitmix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// Seed of the random behaviours of situation `k` of seed `seed`.
pub fn behaviour_seed(seed: u64, k: u64) -> u64 {
    splitmix(splitmix(seed) ^ k)
}

impl Study {
    pub fn new(cfg: StudyConfig) -> Result<Self, StudyError> {
        if !(cfg.duration.is_finite() && cfg.duration > 0.0) {
            return Err(StudyError::BadConfig {
                field: "duration",
                reason: format!("must be > 0 s, got {}", cfg.duration),
            });
        }
        cfg.pcca.validate()?;
        let env = cfg.base.environment().map_err(|e| StudyError::BadConfig {
            field: "base scenario",
            reason: e.to_string(),
        })?;
        let Environment::Intersection(ix) = env else {
            return Err(StudyError::BadConfig {
                field: "base scenario",
                reason: "the study needs an intersection scenario".into(),
            });
        };
        let gen = SituationGenerator::new(cfg.situations, (*ix).clone(), templates(&cfg.base)?)?;
        Ok(Self {
            cfg,
            gen,
            ix,
            envelope: EnvelopeParams::default(),
        })
    }

    /// Sets the envelope parameters (the `*_rss` egos' envelope and the blame standard).
    pub fn set_envelope(&mut self, params: EnvelopeParams) -> Result<(), StudyError> {
        if let Some((field, reason)) = params.invalid_field() {
            return Err(StudyError::BadConfig { field, reason });
        }
        self.envelope = params;
        Ok(())
    }
    pub fn envelope(&self) -> &EnvelopeParams {
        &self.envelope
    }
    pub fn intersection(&self) -> &Arc<Intersection> {
        &self.ix
    }

    pub fn generator(&self) -> &SituationGenerator {
        &self.gen
    }
    pub fn config(&self) -> &StudyConfig {
        &self.cfg
    }

    /// The scenario of situation `k` of seed `seed` for `column`: what `pgame simulate` needs
    /// to replay it (the baselines' egos are not expressible in a scenario file and appear as
    /// `ne`; the study swaps them in).
    pub fn scenario(
        &self,
        column: Column,
        seed: u64,
        k: u64,
    ) -> Result<(Scenario, Situation), StudyError> {
        let sit = self.gen.situation(seed, k)?;
        let mut sc = self.cfg.base.clone();
        sc.name = format!(
            "{}_{}_{}",
            column.method.name(),
            column.surrounding.name(),
            k
        );
        sc.description = format!(
            "study situation {k} of seed {seed}: ego {}, surrounding {}",
            column.method.name(),
            column.surrounding.name()
        );
        sc.duration = self.cfg.duration;
        sc.seed = behaviour_seed(seed, k);
        sc.solver = column.method.solver();
        sc.actions.kind = column.method.action_kind();
        // The envelope egos play crossing strategies (return to the desired speed once past
        // the box, `GameConfig::return_after_box`): with the paper's held accelerations the
        // envelope's "clear before" option is scored as a 4 s acceleration and never chosen.
        if column.method.uses_envelope() {
            sc.game.return_after_box = true;
        }
        // A baseline ego does not play the game: NE traffic cannot assume it plays the
        // equilibrium, and predicts it at its current speed instead.
        if matches!(column.method, Method::Pcca | Method::Dqn) {
            sc.non_strategic = vec![sc.ego];
        }
        for v in &mut sc.vehicles {
            let init = sit.vehicles.iter().find(|x| x.id == v.id).ok_or_else(|| {
                StudyError::BadConfig {
                    field: "vehicles",
                    reason: format!("vehicle {} missing from the situation", v.id),
                }
            })?;
            v.s = init.s;
            v.speed = init.v;
            v.behaviour = if v.id == sc.ego {
                BehaviourSpec::Ne
            } else {
                column.surrounding.spec()
            };
            v.envelope = (v.id == sc.ego && column.method.uses_envelope()).then_some(self.envelope);
            // The envelope egos keep tracks and beliefs: they hold vehicles believed not to
            // play to their predictions, and their envelope trusts only vehicles whose play
            // it has observed (`EnvelopeParams::players_accel_time`).
            v.intentions = v.id == sc.ego && column.method.uses_envelope();
        }
        Ok((sc, sit))
    }

    /// Beside an envelope ego, NE traffic solves the game the ego plays, the ego's strategy
    /// set restricted by its envelope: the game is common knowledge (as every NE vehicle
    /// knows every other's strategy set in the paper's setting), so the equilibrium every
    /// vehicle plays is one, and the others do not wait for an ego that the envelope keeps
    /// from going. No-op for other columns. The NE vehicles do not share the ego's beliefs:
    /// the restriction they compute trusts nobody (the world's states carry no
    /// [`crate::sim::Observed::believed_player`]), so where the ego's trust widens its set
    /// they assume it narrower, and yield less than the ego's own game expects.
    pub fn install_shared_restricted_game(
        &self,
        world: &mut World,
        sc: &Scenario,
        column: Column,
    ) -> Result<(), StudyError> {
        if !(column.method.uses_envelope() && column.surrounding == Surrounding::Ne) {
            return Ok(());
        }
        let cfg = crate::sim::PlannerConfig {
            envelope: Some(self.envelope),
            ..world.config().planner.clone()
        };
        let shared = Arc::new(Mutex::new(None));
        let solver = make_solver(sc.solver, sc.actions.kind);
        for v in sc.vehicles.iter().filter(|v| v.id != sc.ego) {
            let c = SharedRestrictedGame {
                ego: AgentId(sc.ego),
                solver: solver.clone(),
                cfg: cfg.clone(),
                shared: shared.clone(),
            };
            world.set_behaviour(AgentId(v.id), Behaviour::Custom(Box::new(c)))?;
        }
        Ok(())
    }

    /// Runs one episode of `column` on situation `k`.
    pub fn episode(&self, column: Column, seed: u64, k: u64) -> Result<EpisodeOutcome, StudyError> {
        let (mut sc, _) = self.scenario(column, seed, k)?;
        let ego = AgentId(sc.ego);
        // PCCA is a continuous-time feedback law: it runs at the integration rate, while every
        // other vehicle still decides once per decision period and holds its action between.
        let pcca_rate = column.method == Method::Pcca && self.cfg.pcca_at_sim_rate;
        let period = (sc.decision_period / sc.sim_dt).round().max(1.0) as u64;
        if pcca_rate {
            sc.decision_period = sc.sim_dt;
        }
        let mut world = sc
            .build_world_in(
                Environment::Intersection(self.ix.clone()),
                Default::default(),
            )
            .map_err(|e| StudyError::BadConfig {
                field: "scenario",
                reason: e.to_string(),
            })?;
        if pcca_rate {
            let cache = Arc::new(Mutex::new(SolveCache::default()));
            let solver = make_solver(sc.solver, sc.actions.kind);
            for v in sc.vehicles.iter().filter(|v| v.id != sc.ego) {
                let inner = match v.behaviour {
                    BehaviourSpec::Ne => Behaviour::Ne {
                        solver: solver.clone(),
                    },
                    BehaviourSpec::RandomAcceleration => Behaviour::RandomAcceleration {
                        rng: Box::new(StdRng::seed_from_u64(
                            sc.seed ^ (u64::from(v.id).wrapping_mul(0x9E37_79B9_7F4A_7C15)),
                        )),
                    },
                    _ => Behaviour::ConstantSpeed,
                };
                let held = Held {
                    inner,
                    every: period,
                    cache: cache.clone(),
                    held: None,
                };
                world.set_behaviour(AgentId(v.id), Behaviour::Custom(Box::new(held)))?;
            }
        }
        if !pcca_rate {
            self.install_shared_restricted_game(&mut world, &sc, column)?;
        }
        let timer = Arc::new(Mutex::new(DecisionTimes::default()));
        match column.method {
            Method::Pcca => {
                let c = PccaController {
                    pcca: Pcca::new(self.cfg.pcca, self.ix.clone(), ego.0)?,
                    last: None,
                    times: timer.clone(),
                };
                world.set_behaviour(ego, Behaviour::Custom(Box::new(c)))?;
            }
            Method::Dqn => {
                let policy = self.cfg.dqn.clone().ok_or_else(|| StudyError::BadConfig {
                    field: "dqn",
                    reason: "a DQN column needs trained weights".into(),
                })?;
                let c = DqnController {
                    policy,
                    ix: self.ix.clone(),
                    clearance: self.cfg.pcca.clearance,
                    times: timer.clone(),
                };
                world.set_behaviour(ego, Behaviour::Custom(Box::new(c)))?;
            }
            // Potential-game egos keep the scenario's `ne` behaviour: the same solver object as
            // the surrounding NE vehicles, so that their identical games are solved once per
            // decision (the simulator's solve cache).
            _ => {}
        }
        let custom = matches!(column.method, Method::Pcca | Method::Dqn);
        let judge = Judge {
            ix: &self.ix,
            params: &self.envelope,
            space: sc
                .actions
                .space(&Environment::Intersection(self.ix.clone())),
            game: world.config().planner.game,
        };
        run_closed_loop(&mut world, ego, sc.duration, k, custom, &timer, &judge)
    }

    /// Runs every column of `table` on situations `0..episodes` in parallel (on the current
    /// rayon pool); `progress` is called once per finished episode.
    pub fn run_table(
        &self,
        table: TableId,
        episodes: usize,
        seed: u64,
        progress: &(dyn Fn() + Sync),
    ) -> Result<TableResult, StudyError> {
        self.run_columns(table, &table.columns(), 0, episodes, seed, progress)
    }

    /// Runs the episodes `pending` (column index into `columns`, situation) in parallel (on
    /// the current rayon pool), handing each outcome to `done` as it finishes (in completion
    /// order, from worker threads); the first error of an episode or of `done` stops the run.
    /// A situation's outcome does not depend on which others run beside it, so a run split
    /// into parts gives the outcomes of one run of the whole.
    pub fn run_episodes(
        &self,
        columns: &[Column],
        pending: &[(usize, u64)],
        seed: u64,
        done: &(dyn Fn(Column, &EpisodeOutcome) -> Result<(), String> + Sync),
    ) -> Result<(), StudyError> {
        if let Some((c, _)) = pending.iter().find(|(c, _)| *c >= columns.len()) {
            return Err(StudyError::BadConfig {
                field: "columns",
                reason: format!("column {c} of {}", columns.len()),
            });
        }
        if columns.iter().any(|c| c.method == Method::Dqn) && self.cfg.dqn.is_none() {
            return Err(StudyError::BadConfig {
                field: "dqn",
                reason: "a DQN column needs trained weights".into(),
            });
        }
        pending.par_iter().try_for_each(|&(c, k)| {
            let o = self.episode(columns[c], seed, k)?;
            done(columns[c], &o).map_err(StudyError::Record)
        })
    }

    /// Like [`Study::run_table`] for a subset of the table's columns, on situations
    /// `first..first + episodes` (situation k is the same whatever else runs, so a later range
    /// is a held-out set for anything tuned on an earlier one).
    pub fn run_columns(
        &self,
        table: TableId,
        columns: &[Column],
        first: u64,
        episodes: usize,
        seed: u64,
        progress: &(dyn Fn() + Sync),
    ) -> Result<TableResult, StudyError> {
        if columns.is_empty() {
            return Err(StudyError::BadConfig {
                field: "columns",
                reason: "no column selected".into(),
            });
        }
        if episodes == 0 {
            return Err(StudyError::BadConfig {
                field: "episodes",
                reason: "must be at least 1".into(),
            });
        }
        let Some(end) = first.checked_add(episodes as u64) else {
            return Err(StudyError::BadConfig {
                field: "first",
                reason: format!("situations {first}.. + {episodes} run past the last id"),
            });
        };
        if columns.iter().any(|c| c.method == Method::Dqn) && self.cfg.dqn.is_none() {
            return Err(StudyError::BadConfig {
                field: "dqn",
                reason: format!(
                    "table {} has a DQN column but no weights were loaded",
                    table.number()
                ),
            });
        }
        let jobs: Vec<(usize, u64)> = (0..columns.len())
            .flat_map(|c| (first..end).map(move |k| (c, k)))
            .collect();
        let outcomes: Vec<EpisodeOutcome> = jobs
            .par_iter()
            .map(|&(c, k)| {
                let o = self.episode(columns[c], seed, k);
                progress();
                o
            })
            .collect::<Result<_, _>>()?;
        let mut results = Vec::with_capacity(columns.len());
        for (c, chunk) in outcomes.chunks(episodes).enumerate() {
            results.push(ColumnResult {
                column: columns[c],
                metrics: ColumnMetrics::from_outcomes(chunk),
                outcomes: chunk.to_vec(),
            });
        }
        Ok(TableResult {
            table,
            seed,
            first,
            episodes,
            columns: results,
        })
    }
}

#[derive(Debug, Default)]
struct DecisionTimes {
    n: usize,
    sum_ms: f64,
    max_ms: f64,
}

impl DecisionTimes {
    fn add(&mut self, ms: f64) {
        self.n += 1;
        self.sum_ms += ms;
        self.max_ms = self.max_ms.max(ms);
    }
}

fn lock(t: &Mutex<DecisionTimes>) -> std::sync::MutexGuard<'_, DecisionTimes> {
    // A poisoned lock only means a panic elsewhere; the numbers are still usable.
    t.lock().unwrap_or_else(|e| e.into_inner())
}

/// Steps `world` until `duration` or the ego's first collision, judging the ego's decisions
/// by `judge` (RSS blame, [`super::blame`]).
fn run_closed_loop(
    world: &mut World,
    ego: AgentId,
    duration: f64,
    situation: u64,
    custom: bool,
    timer: &Mutex<DecisionTimes>,
    judge: &Judge<'_>,
) -> Result<EpisodeOutcome, StudyError> {
    let mut blame = BlameLog::default();

    let steps = (duration / world.config().sim_dt).round() as u64;
    let ego_idx = world
        .index_of(ego)
        .ok_or(SimError::UnknownVehicle { id: ego.0 })?;
    let mut speeds = Vec::with_capacity(steps as usize);
    let mut collision = None;
    for _ in 0..steps {
        let scene = world.observed();
        let rec = world.step()?;
        speeds.push(rec.vehicles[ego_idx].v);
        for d in rec.decisions.iter().filter(|d| d.id == ego) {
            judge.record(&mut blame, &scene, ego, d.action.accel, d.time);
        }
        // A custom ego decides at every step; its commands are judged at that rate too.
        if custom && rec.decisions.iter().all(|d| d.id != ego) {
            judge.record(
                &mut blame,
                &scene,
                ego,
                world.vehicles()[ego_idx].action.accel,
                rec.time,
            );
        }

        if !custom {
            for d in rec.decisions.iter().filter(|d| d.id == ego) {
                if let Some(p) = &d.plan {
                    lock(timer).add(p.solve_ms);
                }
            }
        }
        if let Some(c) = rec.collisions.iter().find(|c| c.a == ego || c.b == ego) {
            let other = if c.a == ego { c.b } else { c.a };
            let at_contact = world.observed();
            collision = Some(CollisionRecord {
                situation,
                time: c.time,
                vehicles: (ego.0, other.0),
                relative_speed: c.relative_speed,
                ego_speed: c.ego_speed,
                ego_at_fault: judge.at_fault(&blame, &at_contact, ego, other),
            });
            break;
        }
    }
    let t = lock(timer);
    Ok(EpisodeOutcome {
        situation,
        ego_mean_speed: time_average(&speeds),
        collision,
        decisions: t.n,
        decision_ms_sum: t.sum_ms,
        decision_ms_max: t.max_ms,
    })
}

/// The route vehicles of a world (intersection worlds only).
pub fn route_vehicles(world: &World) -> Result<Vec<RouteVehicle>, SimError> {
    world
        .vehicles()
        .iter()
        .map(|v| match &v.motion {
            Motion::Route { route, s, v: speed } => Ok(RouteVehicle {
                id: v.id.0,
                route: route.clone(),
                s: *s,
                v: *speed,
                desired_speed: v.desired_speed,
            }),
            Motion::Highway { .. } => Err(SimError::Setup(format!(
                "vehicle {} is not on an intersection route",
                v.id.0
            ))),
        })
        .collect()
}

/// The solution of the step's shared game: step index, players, profile.
type SharedSolution = Arc<Mutex<Option<(u64, Vec<AgentId>, Vec<Action>)>>>;

/// An NE vehicle playing the envelope ego's restricted game (see
/// [`Study::install_shared_restricted_game`]); all of them share one solve per decision.
struct SharedRestrictedGame {
    ego: AgentId,
    solver: Arc<dyn crate::solve::Solver>,
    cfg: crate::sim::PlannerConfig,
    shared: SharedSolution,
}

impl Controller for SharedRestrictedGame {
    fn name(&self) -> &str {
        "ne(ego's restricted game)"
    }
    fn decide(&mut self, world: &World, me: usize) -> Result<Decision, SimError> {
        let id = world.vehicles()[me].id;
        let mut shared = self.shared.lock().unwrap_or_else(|e| e.into_inner());
        let fresh = matches!(&*shared, Some((step, _, _)) if *step == world.step_index());
        if !fresh {
            let (game, _) = crate::planner::build_restricted_game(
                world.env(),
                self.ego,
                &world.observed(),
                &self.cfg,
            )?;
            let plan = crate::planner::solve_for(&game, self.ego, self.solver.as_ref())?;
            *shared = Some((world.step_index(), plan.players, plan.solution.profile));
        }
        let Some((_, players, profile)) = &*shared else {
            return Err(SimError::Controller {
                id: id.0,
                reason: "no shared solution".into(),
            });
        };
        let k = players
            .iter()
            .position(|p| *p == id)
            .ok_or(SimError::UnknownVehicle { id: id.0 })?;
        Ok(Decision::action(profile[k]))
    }
}

/// A built-in behaviour that decides once every `every` integration steps and holds its
/// decision in between (the other vehicles' 0.5 s cycle in a world stepped at PCCA's rate).
struct Held {
    inner: Behaviour,
    every: u64,
    cache: Arc<Mutex<SolveCache>>,
    held: Option<Decision>,
}

impl Controller for Held {
    fn name(&self) -> &str {
        "held"
    }
    fn decide(&mut self, world: &World, me: usize) -> Result<Decision, SimError> {
        if let (Some(d), false) = (&self.held, world.step_index().is_multiple_of(self.every)) {
            return Ok(Decision::action(d.action));
        }
        let mut cache = self.cache.lock().unwrap_or_else(|e| e.into_inner());
        let d = self.inner.decide(world, me, &mut cache)?;
        self.held = Some(Decision::action(d.action));
        Ok(d)
    }
}

/// PCCA as a simulator controller: observes the others' accelerations from their speed
/// changes since its last decision.
pub struct PccaController {
    pcca: Pcca,
    last: Option<(f64, Vec<f64>)>,
    times: Arc<Mutex<DecisionTimes>>,
}

impl PccaController {
    pub fn new(pcca: Pcca) -> Self {
        Self {
            pcca,
            last: None,
            times: Arc::default(),
        }
    }
}

impl Controller for PccaController {
    fn name(&self) -> &str {
        "pcca"
    }
    fn decide(&mut self, world: &World, me: usize) -> Result<Decision, SimError> {
        let start = Instant::now();
        let cars = route_vehicles(world)?;
        let now = world.time();
        let observed: Vec<Option<f64>> = match &self.last {
            Some((t, v)) if now > *t && v.len() == cars.len() => cars
                .iter()
                .zip(v)
                .map(|(c, v0)| Some((c.v - v0) / (now - t)))
                .collect(),
            _ => vec![None; cars.len()],
        };
        let d = self
            .pcca
            .decide(&cars, &observed)
            .map_err(|e| SimError::Controller {
                id: world.vehicles()[me].id.0,
                reason: e.to_string(),
            })?;
        self.last = Some((now, cars.iter().map(|c| c.v).collect()));
        lock(&self.times).add(start.elapsed().as_secs_f64() * 1e3);
        Ok(Decision::action(Action::keep(d.accel)))
    }
}

/// The trained double DQN as a simulator controller (greedy).
pub struct DqnController {
    policy: Arc<DqnPolicy>,
    ix: Arc<Intersection>,
    clearance: f64,
    times: Arc<Mutex<DecisionTimes>>,
}

/// The DQN's observation of vehicle `me` in `world`.
pub fn dqn_observation(
    world: &World,
    me: usize,
    ix: &Intersection,
    clearance: f64,
) -> Result<[f32; crate::baselines::dqn::STATE_DIM], SimError> {
    let cars = route_vehicles(world)?;
    let others: Vec<RouteVehicle> = cars
        .iter()
        .enumerate()
        .filter(|(i, _)| *i != me)
        .map(|(_, c)| c.clone())
        .collect();
    observation(ix, &cars[me], &others, clearance).map_err(|e| SimError::Controller {
        id: cars[me].id,
        reason: e.to_string(),
    })
}

impl Controller for DqnController {
    fn name(&self) -> &str {
        "dqn"
    }
    fn decide(&mut self, world: &World, me: usize) -> Result<Decision, SimError> {
        let start = Instant::now();
        let obs = dqn_observation(world, me, &self.ix, self.clearance)?;
        let a = self.policy.act(&obs).map_err(|e| SimError::Controller {
            id: world.vehicles()[me].id.0,
            reason: e.to_string(),
        })?;
        lock(&self.times).add(start.elapsed().as_secs_f64() * 1e3);
        Ok(Decision::action(Action::keep(self.policy.actions[a])))
    }
}
