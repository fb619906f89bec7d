//! The highway study: an ego among IDM/MOBIL traffic that does not play the game.
//!
//! # Road and episodes
//! A straight 3-lane highway (5 m lanes by default, `--lane-width` for motorway widths such
//! as 3.5 or 3.75 m; 5 km), 60 s episodes (0.05 s integration, 0.5 s
//! decisions), ending early at the ego's first collision. The ego (id 1) starts in the middle
//! lane at station 1000 m with desired speed 30 m/s.
//!
//! # Traffic for a flow of `q` veh/h
//! `q` is the flow of the whole carriageway (all three lanes together), split evenly: each
//! lane carries `q/3`. Vehicles are placed at the start of the episode (no inflow during it)
//! over stations `[1000 - 500, 1000 + 700]` m, lane by lane from the front: the gap between
//! consecutive centres is `v * h`, `h` a time headway drawn from a shifted exponential with
//! minimum 1 s and mean `3600 / (q/3)` s (so the lane carries `q/3` veh/h at speed `v`), and at
//! least the two half lengths plus 2 m plus 1 s at `v`. Each vehicle is, independently:
//! - a **truck** with probability 0.10: 12 m x 2.5 m, desired speed normal(23, 1) m/s clipped
//!   to [21, 25] (80-90 km/h), the truck IDM of [`crate::sim::traffic`];
//! - otherwise a **car**: the scenario's default footprint (4.5 m x 2 m), desired speed
//!   normal(30, 2.5) m/s clipped to [25, 36] (90-130 km/h), the Treiber 2000 car IDM;
//! - and, car or truck, **inattentive** with probability 0.05 (`--inattentive-share`):
//!   constant speed and lane, no reaction to anything (the simulator's `constant_speed`). A
//!   larger share models recorded traffic, whose vehicles replay what they did and do not
//!   react to the ego: an inattentive follower rear-ends an ego that brakes without cause.
//!
//! Every other vehicle drives IDM/MOBIL. A vehicle starts at its desired speed, or at its
//! leader's speed when it could not brake comfortably (at its IDM `b`) from its desired speed
//! to the leader's within the gap beyond `s0 + v T`. Vehicles closer than 30 m (bumper to
//! bumper) to the ego in its lane are left out. The draws use ChaCha8 keyed by
//! [`behaviour_seed`]`(seed, k)`: episode `k` of seed `S` is the same whatever runs beside it and
//! whatever `--jobs`, and the same situation for every method.
//!
//! # Methods (the ego's decision-maker)
//! - `pfo`: pgame's planner, [`our_planner`]: the finite game with the safety envelope, the
//!   traffic marked non-strategic (it does not play the game: predicted at constant speed).
//! - `pfo_paper`: the paper's method, [`paper_planner`]: every vehicle in range a player, no
//!   envelope.
//! - `idm_mobil`: the ego drives the traffic's own car model (the baseline a user would pick).
//!
//! # Hard brakes
//! Every ego decision braking harder than [`HARD_BRAKE`](crate::sim::log::HARD_BRAKE) (3 m/s^2, the game's own strongest
//! braking) is counted with its cause: whether it was the envelope's minimal-risk action (no
//! action of the game's set was safe) and the vehicles and rules that bound the choice.
//!
//! # Blame ([`Blame`], RSS)
//! Responsibility-Sensitive Safety (Shalev-Shwartz, Shammah, Shashua 2017): in a same-lane
//! situation the rear vehicle must keep the safe longitudinal distance
//! `d_min = v_r rho + a rho^2 / 2 + (v_r + a rho)^2 / (2 b_min) - v_f^2 / (2 b_max)` (floored
//! at 0, `rho`, `a`, `b_min`, `b_max` = [`EnvelopeParams`] `response_time`,
//! `others_max_accel`, `others_min_brake`, `others_max_brake`), and a vehicle that *cuts in*
//! is responsible if the gap it entered was shorter than that distance for the rear vehicle of
//! the pair. Two vehicles *share a lane* when the lane ranges their footprints cover overlap;
//! the pair's situation starts when they begin to share one, and the vehicle whose footprint
//! newly covered the shared lane at that step is the one that cut in. A cut-in situation
//! becomes an ordinary same-lane one as soon as the gap is safe again; pairs sharing a lane
//! from the start are same-lane situations. RSS also asks the rear vehicle of an unsafe cut-in
//! for the *proper response*: from `rho` after the cut-in, while the gap stays unsafe, it
//! brakes at least at `b_min`. The ego's collision with vehicle `o` is **ego at fault** when
//! 1. the ego cut in on `o` and the gap at that moment (bumper to bumper, negative when side by
//!    side) was below `d_min` for the rear vehicle of the pair ([`Blame::UnsafeCutIn`]), or
//! 2. otherwise the ego is the rear vehicle at the collision (it hit something from behind;
//!    [`Blame::RearEnd`]), unless `o` cut in unsafely and the ego gave the proper response
//!    throughout ([`Blame::CutInByOther`]).
//!
//! Every other ego collision is `o`'s: an unsafe cut-in by `o` ([`Blame::CutInByOther`]) or
//! `o` the rear vehicle ([`Blame::HitFromBehind`]).

use super::confidence::{clopper_pearson, std_error_of_mean, LEVEL};
use super::runner::behaviour_seed;
use super::tables::interval_percent;
use super::StudyError;
use crate::game::{AgentId, Environment, Weights};
use crate::planner::envelope::EnvelopeParams;
use crate::road::Highway;
use crate::sim::log::HardBrake;
use crate::sim::scenario::{make_solver, BehaviourSpec, HighwaySpec, RoadSpec, VehicleSpec};
use crate::sim::traffic::{idm_mobil_decide, IdmMobilParams};
use crate::sim::world::CommandPlant;
use crate::sim::{
    plan, ActionKind, Behaviour, BoxDims, Controller, Decision, PlannerConfig, Scenario, SimError,
    SolverKind, StepRecord, World,
};
use crate::solve::Solver;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use serde::Serialize;
use std::fmt::Write as _;
use std::sync::{Arc, Mutex};
use std::time::Instant;

/// The settings of pgame's planner in the study: [`PlannerConfig::highway_safe`] (the RSS
/// envelope on the ego's strategy set, footprint pair terms checked between samples, strategies
/// that stop at the desired speed) within a 100 m planning range.
pub fn our_planner() -> PlannerConfig {
    PlannerConfig {
        range: Some(PLANNING_RANGE),
        ..PlannerConfig::highway_safe()
    }
}

/// The paper's planner: no envelope, every vehicle within range a player.
pub fn paper_planner() -> PlannerConfig {
    PlannerConfig {
        range: Some(PLANNING_RANGE),
        ..PlannerConfig::default()
    }
}

/// Vehicles within this distance (m) of the ego enter its game (a sensor range; the paper's
/// games have 5 vehicles).
pub const PLANNING_RANGE: f64 = 100.0;

const LANES: usize = 3;
/// The default lane width, m (the paper's).
pub const LANE_WIDTH: f64 = 5.0;
const ROAD_LENGTH: f64 = 5000.0;
const EGO_ID: u32 = 1;
const EGO_STATION: f64 = 1000.0;
const EGO_LANE: usize = 1;
const EGO_DESIRED_SPEED: f64 = 30.0;

/// The ego's decision-maker.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum HighwayMethod {
    Pfo,
    PfoPaper,
    IdmMobil,
}

impl HighwayMethod {
    pub const ALL: [HighwayMethod; 3] = [
        HighwayMethod::Pfo,
        HighwayMethod::PfoPaper,
        HighwayMethod::IdmMobil,
    ];
    pub fn name(self) -> &'static str {
        match self {
            HighwayMethod::Pfo => "pfo",
            HighwayMethod::PfoPaper => "pfo_paper",
            HighwayMethod::IdmMobil => "idm_mobil",
        }
    }
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.name() == name)
    }
    /// The game settings of a potential-game ego (None for the IDM/MOBIL ego).
    pub fn planner(self) -> Option<PlannerConfig> {
        match self {
            HighwayMethod::Pfo => Some(our_planner()),
            HighwayMethod::PfoPaper => Some(paper_planner()),
            HighwayMethod::IdmMobil => None,
        }
    }
}

/// The traffic mix (see the module documentation for what each field does).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TrafficMix {
    pub truck_share: f64,
    pub inattentive_share: f64,
    /// Mean, standard deviation, lower and upper clip of the cars' desired speed, m/s.
    pub car_speed: (f64, f64, f64, f64),
    /// The same for trucks.
    pub truck_speed: (f64, f64, f64, f64),
    /// Shortest time headway at placement, s.
    pub min_headway: f64,
    /// Placement window behind and ahead of the ego, m.
    pub behind: f64,
    pub ahead: f64,
    /// Bumper gap kept free ahead of and behind the ego in its lane at the start, m.
    pub ego_clearance: f64,
}

impl Default for TrafficMix {
    fn default() -> Self {
        Self {
            truck_share: 0.10,
            inattentive_share: 0.05,
            car_speed: (30.0, 2.5, 25.0, 36.0),
            truck_speed: (23.0, 1.0, 21.0, 25.0),
            min_headway: 1.0,
            behind: 500.0,
            ahead: 700.0,
            ego_clearance: 30.0,
        }
    }
}

/// Everything a highway study needs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HighwayConfig {
    /// Carriageway flow, veh/h (all lanes).
    pub density: f64,
    /// Episode length, s (60).
    pub duration: f64,
    /// Lane width, m ([`LANE_WIDTH`]).
    pub lane_width: f64,
    pub mix: TrafficMix,
}

impl HighwayConfig {
    pub fn new(density: f64) -> Self {
        Self {
            density,
            duration: 60.0,
            lane_width: LANE_WIDTH,
            mix: TrafficMix::default(),
        }
    }
}

/// Whose fault an ego collision is (module documentation).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Blame {
    /// The ego is the rear vehicle of a same-lane situation (or of a safe cut-in).
    RearEnd,
    /// The ego cut in on the other vehicle into a gap unsafe by RSS.
    UnsafeCutIn,
    /// The other vehicle cut in unsafely.
    CutInByOther,
    /// The other vehicle is the rear one.
    HitFromBehind,
}

impl Blame {
    pub fn ego_at_fault(self) -> bool {
        matches!(self, Blame::RearEnd | Blame::UnsafeCutIn)
    }
    pub fn name(self) -> &'static str {
        match self {
            Blame::RearEnd => "rear_end",
            Blame::UnsafeCutIn => "unsafe_cut_in",
            Blame::CutInByOther => "cut_in_by_other",
            Blame::HitFromBehind => "hit_from_behind",
        }
    }
}

/// The ego's first collision in an episode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HighwayCollision {
    pub situation: u64,
    pub time: f64,
    pub other: u32,
    /// `car`, `truck`, `inattentive_car` or `inattentive_truck`.
    pub other_kind: &'static str,
    pub blame: Blame,
    pub relative_speed: f64,
    pub ego_speed: f64,
}

/// One episode's outcome.
#[derive(Debug, Clone, PartialEq)]
pub struct HighwayOutcome {
    pub situation: u64,
    pub ego_mean_speed: f64,
    pub collision: Option<HighwayCollision>,
    /// Was the ego's centre ever off the road?
    pub off_road: bool,
    /// Collisions between traffic vehicles (not involving the ego), for context.
    pub traffic_collisions: usize,
    /// Of those, the ones between two attentive (IDM/MOBIL) drivers.
    pub attentive_traffic_collisions: usize,
    pub decisions: usize,
    pub envelope_bound: usize,
    /// The ego's decisions braking harder than [`HARD_BRAKE`](crate::sim::log::HARD_BRAKE), with their causes.
    pub hard_brakes: Vec<HardBrake>,
    pub decision_ms_sum: f64,
    pub decision_ms_max: f64,
}

/// One column of `table.json` (exactly these keys).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HighwayColumn {
    pub method: &'static str,
    pub density: f64,
    /// m
    pub lane_width: f64,
    pub inattentive_share: f64,
    pub episodes: usize,
    pub collisions: usize,
    pub ego_at_fault_collisions: usize,
    pub off_road: usize,
    pub avg_ego_speed: f64,
    pub avg_decision_ms: f64,
    pub max_decision_ms: f64,
    /// Fraction of the ego's decisions in which the envelope removed an action (0 for the
    /// methods without one).
    pub envelope_bound_fraction: f64,
    /// The ego's decisions braking harder than [`HARD_BRAKE`](crate::sim::log::HARD_BRAKE); of them, the envelope's
    /// minimal-risk actions; and the count per binding rule of those (the nearest cause).
    pub hard_brakes: usize,
    pub hard_brakes_minimal_risk: usize,
    pub hard_brake_causes: std::collections::BTreeMap<String, usize>,
    /// 95 % Clopper-Pearson intervals of the collision and at-fault rates (out of
    /// `episodes`) and the standard error of `avg_ego_speed` ([`super::confidence`]).
    pub collision_rate_ci95_low: Option<f64>,
    pub collision_rate_ci95_high: Option<f64>,
    pub ego_at_fault_rate_ci95_low: Option<f64>,
    pub ego_at_fault_rate_ci95_high: Option<f64>,
    pub avg_ego_speed_std_error: Option<f64>,
}

/// A method's outcomes and their summary.
#[derive(Debug, Clone, PartialEq)]
pub struct HighwayColumnResult {
    pub method: HighwayMethod,
    pub summary: HighwayColumn,
    pub outcomes: Vec<HighwayOutcome>,
}

/// A whole study run.
#[derive(Debug, Clone, PartialEq)]
pub struct HighwayResult {
    pub density: f64,
    /// m
    pub lane_width: f64,
    pub inattentive_share: f64,
    pub seed: u64,
    pub first: u64,
    pub episodes: usize,
    pub duration: f64,
    pub columns: Vec<HighwayColumnResult>,
}

/// One placed traffic vehicle.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Placed {
    lane: usize,
    s: f64,
    speed: f64,
    desired_speed: f64,
    truck: bool,
    inattentive: bool,
}

fn truck_dims() -> BoxDims {
    BoxDims {
        length: 12.0,
        width: 2.5,
    }
}

fn normal_clipped(rng: &mut ChaCha8Rng, (mean, sd, lo, hi): (f64, f64, f64, f64)) -> f64 {
    // Box-Muller: one standard normal from two uniforms.
    let u1: f64 = rng.gen_range(f64::EPSILON..1.0);
    let u2: f64 = rng.gen();
    let z = (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos();
    (mean + sd * z).clamp(lo, hi)
}

/// A ready-to-run highway study.
#[derive(Debug, Clone)]
pub struct HighwayStudy {
    cfg: HighwayConfig,
}

impl HighwayStudy {
    pub fn new(cfg: HighwayConfig) -> Result<Self, StudyError> {
        let lane_flow = cfg.density / LANES as f64;
        if !(cfg.density.is_finite() && cfg.density > 0.0) {
            return Err(StudyError::BadConfig {
                field: "density",
                reason: format!("must be > 0 veh/h, got {}", cfg.density),
            });
        }
        if 3600.0 / lane_flow <= cfg.mix.min_headway {
            return Err(StudyError::BadConfig {
                field: "density",
                reason: format!(
                    "{} veh/h is {lane_flow:.0} veh/h per lane: the mean headway would be below \
                     the {} s minimum",
                    cfg.density, cfg.mix.min_headway
                ),
            });
        }
        if !(cfg.lane_width.is_finite() && (2.5..=10.0).contains(&cfg.lane_width)) {
            return Err(StudyError::BadConfig {
                field: "lane_width",
                reason: format!("must be in [2.5, 10] m, got {}", cfg.lane_width),
            });
        }
        if !(0.0..=1.0).contains(&cfg.mix.inattentive_share) {
            return Err(StudyError::BadConfig {
                field: "inattentive_share",
                reason: format!("must be in [0, 1], got {}", cfg.mix.inattentive_share),
            });
        }
        if !(cfg.duration.is_finite() && cfg.duration > 0.0) {
            return Err(StudyError::BadConfig {
                field: "duration",
                reason: format!("must be > 0 s, got {}", cfg.duration),
            });
        }
        Ok(Self { cfg })
    }

    pub fn config(&self) -> &HighwayConfig {
        &self.cfg
    }

    /// The traffic of situation `k` of seed `seed` (ego excluded).
    fn traffic(&self, seed: u64, k: u64) -> Vec<Placed> {
        let mix = &self.cfg.mix;
        let mut rng = ChaCha8Rng::seed_from_u64(behaviour_seed(seed, k));
        let mean_headway = 3600.0 / (self.cfg.density / LANES as f64);
        let car = IdmMobilParams::car().idm;
        let truck = IdmMobilParams::truck().idm;
        let ego_len = BoxDims::default().length;
        let mut out = Vec::new();
        for lane in 0..LANES {
            let mut front: Option<Placed> = None;
            // The first vehicle's position is itself a headway behind the window's front.
            let mut s_next = EGO_STATION + mix.ahead;
            loop {
                let truck_now = rng.gen_bool(mix.truck_share);
                let inattentive = rng.gen_bool(mix.inattentive_share);
                let v0 = normal_clipped(
                    &mut rng,
                    if truck_now {
                        mix.truck_speed
                    } else {
                        mix.car_speed
                    },
                );
                let h = mix.min_headway
                    - (mean_headway - mix.min_headway) * (1.0 - rng.gen::<f64>()).ln();
                let len = if truck_now { 12.0 } else { ego_len };
                let model = if truck_now { truck } else { car };
                let s = match front {
                    None => s_next - v0 * h,
                    Some(f) => {
                        let f_len = if f.truck { 12.0 } else { ego_len };
                        let least = 0.5 * (len + f_len) + model.min_gap + v0 * mix.min_headway;
                        f.s - (v0 * h).max(least)
                    }
                };
                if s < EGO_STATION - mix.behind {
                    break;
                }
                let mut speed = v0;
                if let Some(f) = front {
                    let f_len = if f.truck { 12.0 } else { ego_len };
                    let gap = f.s - s - 0.5 * (len + f_len);
                    let room = gap - model.min_gap - v0 * model.time_headway;
                    if f.speed < v0
                        && room < (v0 * v0 - f.speed * f.speed) / (2.0 * model.comfort_decel)
                    {
                        speed = f.speed;
                    }
                }
                let p = Placed {
                    lane,
                    s,
                    speed,
                    desired_speed: v0,
                    truck: truck_now,
                    inattentive,
                };
                out.push(p);
                front = Some(p);
                s_next = s;
            }
        }
        // Keep the ego's own lane clear around it.
        out.retain(|p| {
            let len = if p.truck { 12.0 } else { ego_len };
            p.lane != EGO_LANE
                || (p.s - EGO_STATION).abs() - 0.5 * (len + ego_len) >= mix.ego_clearance
        });
        out
    }

    /// The scenario of situation `k` of seed `seed` for `method`: what the study runs, and what
    /// `pgame simulate --scenario` replays.
    pub fn scenario(&self, method: HighwayMethod, seed: u64, k: u64) -> Scenario {
        let traffic = self.traffic(seed, k);
        let cfg = method.planner().unwrap_or_else(paper_planner);
        let ego_leader_speed = traffic
            .iter()
            .filter(|p| p.lane == EGO_LANE && p.s > EGO_STATION)
            .min_by(|a, b| a.s.total_cmp(&b.s))
            .map(|p| p.speed);
        let mut vehicles = vec![VehicleSpec {
            id: EGO_ID,
            lane: Some(EGO_LANE as i64 + 1),
            route: None,
            s: EGO_STATION,
            speed: ego_leader_speed.map_or(EGO_DESIRED_SPEED, |v| v.min(EGO_DESIRED_SPEED)),
            desired_speed: EGO_DESIRED_SPEED,
            weights: None,
            behaviour: match method {
                HighwayMethod::IdmMobil => BehaviourSpec::IdmMobil,
                _ => BehaviourSpec::Ne,
            },
            size: None,
            assumed_others_speed_weight: None,
            envelope: if method == HighwayMethod::Pfo {
                cfg.envelope
            } else {
                None
            },
            idm_mobil: None,
            intentions: false,
        }];
        for (n, p) in traffic.iter().enumerate() {
            vehicles.push(VehicleSpec {
                id: EGO_ID + 1 + n as u32,
                lane: Some(p.lane as i64 + 1),
                route: None,
                s: p.s,
                speed: p.speed,
                desired_speed: p.desired_speed,
                weights: None,
                behaviour: if p.inattentive {
                    BehaviourSpec::ConstantSpeed
                } else {
                    BehaviourSpec::IdmMobil
                },
                size: p.truck.then(truck_dims),
                assumed_others_speed_weight: None,
                envelope: None,
                idm_mobil: (p.truck && !p.inattentive).then(IdmMobilParams::truck),
                intentions: false,
            });
        }
        let non_strategic = if method == HighwayMethod::Pfo {
            vehicles.iter().skip(1).map(|v| v.id).collect()
        } else {
            Vec::new()
        };
        Scenario {
            name: format!("highway_{}_{}_{k}", method.name(), self.cfg.density),
            description: format!(
                "highway study situation {k} of seed {seed} at {} veh/h: ego {}",
                self.cfg.density,
                method.name()
            ),
            duration: self.cfg.duration,
            sim_dt: 0.05,
            decision_period: 0.5,
            seed: behaviour_seed(seed, k),
            ego: EGO_ID,
            solver: SolverKind::Pfo,
            game: cfg.game,
            tanh_box: cfg.tanh_box,
            inverse_distance: cfg.inverse_distance,
            actions: cfg.actions.clone(),
            idm: Default::default(),
            idm_mobil: IdmMobilParams::car(),
            weights: Weights::default(),
            vehicle_size: BoxDims::default(),
            planning_range: cfg.range,
            max_players: cfg.max_players,
            non_strategic,
            road: RoadSpec::Highway(HighwaySpec {
                lanes: LANES,
                lane_width: self.cfg.lane_width,
                segments: vec![crate::road::Segment {
                    length: ROAD_LENGTH,
                    curvature: 0.0,
                }],
                ..HighwaySpec::default()
            }),
            vehicles,
        }
    }

    /// Runs one episode of `method` on situation `k`.
    pub fn episode(
        &self,
        method: HighwayMethod,
        seed: u64,
        k: u64,
    ) -> Result<HighwayOutcome, StudyError> {
        let sc = self.scenario(method, seed, k);
        let kinds: Vec<&'static str> = sc
            .vehicles
            .iter()
            .map(|v| {
                let truck = v.size.is_some();
                match (truck, v.behaviour == BehaviourSpec::ConstantSpeed) {
                    (false, false) => "car",
                    (true, false) => "truck",
                    (false, true) => "inattentive_car",
                    (true, true) => "inattentive_truck",
                }
            })
            .collect();
        scenario_episode(&sc, method, k, &kinds, None, None)
    }

    /// Runs `methods` on situations `first..first + episodes` in parallel (current rayon
    /// pool); `progress` is called once per finished episode.
    pub fn run(
        &self,
        methods: &[HighwayMethod],
        first: u64,
        episodes: usize,
        seed: u64,
        progress: &(dyn Fn() + Sync),
    ) -> Result<HighwayResult, StudyError> {
        if methods.is_empty() || episodes == 0 {
            return Err(StudyError::BadConfig {
                field: "episodes",
                reason: "need at least one method and one episode".into(),
            });
        }
        let end = first
            .checked_add(episodes as u64)
            .ok_or(StudyError::BadConfig {
                field: "first",
                reason: "situation ids overflow".into(),
            })?;
        let jobs: Vec<(usize, u64)> = (0..methods.len())
            .flat_map(|m| (first..end).map(move |k| (m, k)))
            .collect();
        let outcomes: Vec<HighwayOutcome> = jobs
            .par_iter()
            .map(|&(m, k)| {
                let o = self.episode(methods[m], seed, k);
                progress();
                o
            })
            .collect::<Result<_, _>>()?;
        let columns = outcomes
            .chunks(episodes)
            .zip(methods)
            .map(|(chunk, &method)| HighwayColumnResult {
                method,
                summary: summarise(method, &self.cfg, chunk),
                outcomes: chunk.to_vec(),
            })
            .collect();
        Ok(HighwayResult {
            density: self.cfg.density,
            lane_width: self.cfg.lane_width,
            inattentive_share: self.cfg.mix.inattentive_share,
            seed,
            first,
            episodes,
            duration: self.cfg.duration,
            columns,
        })
    }
}

fn summarise(
    method: HighwayMethod,
    cfg: &HighwayConfig,
    outcomes: &[HighwayOutcome],
) -> HighwayColumn {
    let n = outcomes.len().max(1) as f64;
    let hard: Vec<&HardBrake> = outcomes.iter().flat_map(|o| &o.hard_brakes).collect();
    let mut causes = std::collections::BTreeMap::new();
    for h in &hard {
        let rule = h
            .cause
            .split(';')
            .next()
            .and_then(|c| c.split(':').nth(1))
            .unwrap_or("none");
        *causes.entry(rule.to_string()).or_insert(0) += 1;
    }
    let decisions: usize = outcomes.iter().map(|o| o.decisions).sum();
    let bound: usize = outcomes.iter().map(|o| o.envelope_bound).sum();
    let ms: f64 = outcomes.iter().map(|o| o.decision_ms_sum).sum();
    let collisions = outcomes.iter().filter(|o| o.collision.is_some()).count();
    let at_fault = outcomes
        .iter()
        .filter(|o| o.collision.is_some_and(|c| c.blame.ego_at_fault()))
        .count();
    let collision_ci = clopper_pearson(collisions, outcomes.len(), LEVEL);
    let at_fault_ci = clopper_pearson(at_fault, outcomes.len(), LEVEL);
    HighwayColumn {
        method: method.name(),
        density: cfg.density,
        lane_width: cfg.lane_width,
        inattentive_share: cfg.mix.inattentive_share,
        episodes: outcomes.len(),
        collisions,
        ego_at_fault_collisions: at_fault,
        off_road: outcomes.iter().filter(|o| o.off_road).count(),
        avg_ego_speed: outcomes.iter().map(|o| o.ego_mean_speed).sum::<f64>() / n,
        avg_decision_ms: if decisions == 0 {
            0.0
        } else {
            ms / decisions as f64
        },
        max_decision_ms: outcomes
            .iter()
            .map(|o| o.decision_ms_max)
            .fold(0.0, f64::max),
        envelope_bound_fraction: if decisions == 0 {
            0.0
        } else {
            bound as f64 / decisions as f64
        },
        hard_brakes: hard.len(),
        hard_brakes_minimal_risk: hard.iter().filter(|h| h.minimal_risk).count(),
        hard_brake_causes: causes,
        collision_rate_ci95_low: collision_ci.map(|i| i.low),
        collision_rate_ci95_high: collision_ci.map(|i| i.high),
        ego_at_fault_rate_ci95_low: at_fault_ci.map(|i| i.low),
        ego_at_fault_rate_ci95_high: at_fault_ci.map(|i| i.high),
        avg_ego_speed_std_error: std_error_of_mean(
            &outcomes
                .iter()
                .map(|o| o.ego_mean_speed)
                .collect::<Vec<_>>(),
        ),
    }
}

#[derive(Debug, Default)]
struct EgoStats {
    n: usize,
    bound: usize,
    hard: Vec<HardBrake>,
    sum_ms: f64,
    max_ms: f64,
}

fn lock(m: &Mutex<EgoStats>) -> std::sync::MutexGuard<'_, EgoStats> {
    // A poisoned lock only means a panic elsewhere; the numbers are still usable.
    m.lock().unwrap_or_else(|e| e.into_inner())
}

enum EgoKind {
    Planner {
        cfg: Box<PlannerConfig>,
        solver: Arc<dyn Solver>,
    },
    IdmMobil(IdmMobilParams),
}

/// The ego's decision-maker, timed: the wall time of the whole decision (game building,
/// envelope and solve for the planners, the IDM/MOBIL evaluation for the baseline). The
/// planner path is the simulator's `ne` behaviour for a single deciding vehicle
/// ([`plan`]), so a replay with `behaviour: ne` takes the same decisions.
struct TimedEgo {
    kind: EgoKind,
    stats: Arc<Mutex<EgoStats>>,
}

impl Controller for TimedEgo {
    fn name(&self) -> &str {
        match self.kind {
            EgoKind::Planner { .. } => "planner",
            EgoKind::IdmMobil(_) => "idm_mobil",
        }
    }
    fn decide(&mut self, world: &World, me: usize) -> Result<Decision, SimError> {
        let start = Instant::now();
        let (action, envelope) = match &self.kind {
            EgoKind::Planner { cfg, solver } => {
                let v = &world.vehicles()[me];
                let p = plan(world.env(), v.id, &world.observed(), cfg, solver.as_ref())?;
                (p.action, p.envelope)
            }
            EgoKind::IdmMobil(p) => (idm_mobil_decide(world, me, p), None),
        };
        let bound = envelope.as_ref().is_some_and(|r| r.bound);
        let hard = HardBrake::of_action(world.time(), action.accel, envelope.as_ref());
        let ms = start.elapsed().as_secs_f64() * 1e3;
        let mut s = lock(&self.stats);
        s.n += 1;
        s.bound += usize::from(bound);
        s.hard.extend(hard);
        s.sum_ms += ms;
        s.max_ms = s.max_ms.max(ms);
        Ok(Decision::action(action))
    }
}

/// An unsafe cut-in: where a pair's current lane-sharing situation began, while its gap
/// is still below the RSS safe distance.
#[derive(Debug, Clone, Copy, PartialEq)]
struct CutIn {
    time: f64,
    ego_cut_in: bool,
    other_cut_in: bool,
    /// The ego was the rear vehicle of the pair, and has braked at `b_min` whenever the
    /// proper response asked it to.
    ego_rear_responded: bool,
}

/// RSS safe longitudinal distance for a rear vehicle at `v_rear` behind one at `v_front`.
pub fn rss_safe_distance(v_rear: f64, v_front: f64, p: &EnvelopeParams) -> f64 {
    let rho = p.response_time;
    let a = p.others_max_accel;
    let v_resp = v_rear + rho * a;
    (v_rear * rho + 0.5 * a * rho * rho + v_resp * v_resp / (2.0 * p.others_min_brake)
        - v_front * v_front / (2.0 * p.others_max_brake))
        .max(0.0)
}

fn covered(road: &Highway, d: f64, width: f64) -> (i64, i64) {
    let eps = 1e-6;
    (
        road.lane_of(d - 0.5 * width + eps),
        road.lane_of(d + 0.5 * width - eps),
    )
}

fn overlap(a: (i64, i64), b: (i64, i64)) -> bool {
    a.0 <= b.1 && b.0 <= a.1
}

/// One episode of highway scenario `sc` with its ego (`sc.ego`) driven by `method`, blamed as
/// the study blames ([`Blame`]); `kinds` names each vehicle of `sc` for the outcome; `plant`,
/// when given, drives the ego by its commands instead of the lane driver; `records`, when
/// given, receives every step.
pub fn scenario_episode(
    sc: &Scenario,
    method: HighwayMethod,
    situation: u64,
    kinds: &[&'static str],
    plant: Option<CommandPlant>,
    records: Option<&mut Vec<StepRecord>>,
) -> Result<HighwayOutcome, StudyError> {
    let mut world = sc
        .build_world(Default::default())
        .map_err(|e| StudyError::BadConfig {
            field: "scenario",
            reason: e.to_string(),
        })?;
    let Environment::Highway(road) = world.env().clone() else {
        return Err(StudyError::BadConfig {
            field: "scenario",
            reason: "the highway study needs a highway".into(),
        });
    };
    let stats = Arc::new(Mutex::new(EgoStats::default()));
    let ego = AgentId(sc.ego);
    let kind = match method.planner() {
        Some(mut cfg) => {
            cfg.non_strategic = sc.non_strategic.iter().map(|&i| AgentId(i)).collect();
            EgoKind::Planner {
                cfg: Box::new(cfg),
                solver: make_solver(SolverKind::Pfo, ActionKind::Finite),
            }
        }
        None => EgoKind::IdmMobil(sc.idm_mobil),
    };
    let timed = TimedEgo {
        kind,
        stats: stats.clone(),
    };
    world.set_behaviour(ego, Behaviour::Custom(Box::new(timed)))?;
    if let Some(plant) = plant {
        world.set_ego_plant(plant);
    }
    let mut out = run_episode(
        &mut world,
        &road,
        ego,
        situation,
        sc.duration,
        kinds,
        // Blame by the same limits the highway envelope assumes, for every column alike.
        &EnvelopeParams::highway(),
        records,
    )?;
    let s = lock(&stats);
    out.decisions = s.n;
    out.envelope_bound = s.bound;
    out.hard_brakes = s.hard.clone();
    out.decision_ms_sum = s.sum_ms;
    out.decision_ms_max = s.max_ms;
    Ok(out)
}

/// Steps the world to the end or the ego's first collision, judging blame (module docs).
#[allow(clippy::too_many_arguments)]
fn run_episode(
    world: &mut World,
    road: &Highway,
    ego: AgentId,
    situation: u64,
    duration: f64,
    kinds: &[&'static str],
    rss: &EnvelopeParams,
    mut records: Option<&mut Vec<StepRecord>>,
) -> Result<HighwayOutcome, StudyError> {
    let steps = (duration / world.config().sim_dt).round() as u64;
    let e = world
        .index_of(ego)
        .ok_or(SimError::UnknownVehicle { id: ego.0 })?;
    let dims: Vec<BoxDims> = world.vehicles().iter().map(|v| v.dims).collect();
    let n = dims.len();
    let mut lanes_prev: Vec<(i64, i64)> = Vec::new();
    let mut situations: Vec<Option<CutIn>> = vec![None; n];
    let mut speed_sum = 0.0;
    let mut samples = 0usize;
    let mut off_road = false;
    let mut traffic_collisions = 0;
    let mut attentive_traffic_collisions = 0;
    let mut collision = None;
    for step in 0..steps {
        let rec = world.step()?;
        let rows = &rec.vehicles;
        let lanes: Vec<(i64, i64)> = rows
            .iter()
            .zip(&dims)
            .map(|(r, d)| covered(road, r.d, d.width))
            .collect();
        let ego_row = &rows[e];
        speed_sum += ego_row.v;
        samples += 1;
        off_road |= ego_row.off_road;
        for j in (0..n).filter(|&j| j != e) {
            let now = overlap(lanes[e], lanes[j]);
            if step == 0 || !now {
                situations[j] = None;
                continue;
            }
            let (rear, front) = if rows[e].s < rows[j].s {
                (e, j)
            } else {
                (j, e)
            };
            let gap = rows[front].s - rows[rear].s - 0.5 * (dims[front].length + dims[rear].length);
            let safe_now = gap >= rss_safe_distance(rows[rear].v, rows[front].v, rss);
            if overlap(lanes_prev[e], lanes_prev[j]) {
                if let Some(c) = &mut situations[j] {
                    if safe_now {
                        // Safe again: an ordinary same-lane situation from here on.
                        situations[j] = None;
                    } else if rear == e
                        && rec.time >= c.time + rss.response_time
                        && rows[e].accel > -rss.others_min_brake
                    {
                        c.ego_rear_responded = false;
                    }
                }
                continue;
            }
            // They begin to share a lane: who moved into it, and was the gap RSS-safe?
            let gained = |now: (i64, i64), before: (i64, i64), other: (i64, i64)| {
                (now.0.max(other.0)..=now.1.min(other.1))
                    .any(|l| !(before.0..=before.1).contains(&l))
            };
            situations[j] = (!safe_now).then(|| CutIn {
                time: rec.time,
                ego_cut_in: gained(lanes[e], lanes_prev[e], lanes[j]),
                other_cut_in: gained(lanes[j], lanes_prev[j], lanes[e]),
                ego_rear_responded: true,
            });
        }
        lanes_prev = lanes;
        for c in &rec.collisions {
            if c.a != ego && c.b != ego {
                traffic_collisions += 1;
                let attentive = |id: AgentId| {
                    world.index_of(id).is_some_and(|i| {
                        !kinds.get(i).is_some_and(|k| k.starts_with("inattentive"))
                    })
                };
                attentive_traffic_collisions += usize::from(attentive(c.a) && attentive(c.b));
                continue;
            }
            let other = if c.a == ego { c.b } else { c.a };
            let j = world
                .index_of(other)
                .ok_or(SimError::UnknownVehicle { id: other.0 })?;
            // Positions after the step, where the contact is.
            let (se, so) = (world.vehicles()[e].pose(), world.vehicles()[j].pose());
            let (fe, fo) = (road.to_frenet(se.x, se.y), road.to_frenet(so.x, so.y));
            let ego_rear = fe.s < fo.s;
            let blame = match situations[j] {
                Some(c) if c.ego_cut_in => Blame::UnsafeCutIn,
                Some(c) if c.other_cut_in && (!ego_rear || c.ego_rear_responded) => {
                    Blame::CutInByOther
                }
                _ if ego_rear => Blame::RearEnd,
                _ => Blame::HitFromBehind,
            };
            collision = Some(HighwayCollision {
                situation,
                time: c.time,
                other: other.0,
                other_kind: kinds.get(j).copied().unwrap_or("car"),
                blame,
                relative_speed: c.relative_speed,
                ego_speed: c.ego_speed,
            });
            break;
        }
        if let Some(sink) = records.as_deref_mut() {
            sink.push(rec);
        }
        if collision.is_some() {
            break;
        }
    }
    Ok(HighwayOutcome {
        situation,
        ego_mean_speed: if samples == 0 {
            0.0
        } else {
            speed_sum / samples as f64
        },
        collision,
        off_road,
        traffic_collisions,
        attentive_traffic_collisions,
        decisions: 0,
        envelope_bound: 0,
        hard_brakes: Vec::new(),
        decision_ms_sum: 0.0,
        decision_ms_max: 0.0,
    })
}

/// `table.json`: one record per method, with exactly the keys of [`HighwayColumn`].
pub fn json(r: &HighwayResult) -> Result<String, serde_json::Error> {
    let cols: Vec<&HighwayColumn> = r.columns.iter().map(|c| &c.summary).collect();
    serde_json::to_string_pretty(&cols)
}

/// `table.md`.
pub fn markdown(r: &HighwayResult) -> String {
    let mut s = format!(
        "Highway study: {} veh/h (3 lanes of {} m, {} % inattentive), {} episodes of {} s (situations {}..{}, seed {}). \
         Rates: the 95 % Clopper-Pearson interval in brackets, in %; mean speed ± its standard error.\n\n\
         | method | collisions | ego at fault | off road | mean ego speed m/s | decision ms avg / max | envelope bound | hard brakes (minimal risk) | traffic-traffic collisions (both attentive) |\n\
         |---|---|---|---|---|---|---|---|---|\n",
        r.density,
        r.lane_width,
        100.0 * r.inattentive_share,
        r.episodes,
        r.duration,
        r.first,
        r.first + r.episodes as u64,
        r.seed
    );
    for c in &r.columns {
        let m = &c.summary;
        let traffic: usize = c.outcomes.iter().map(|o| o.traffic_collisions).sum();
        let attentive: usize = c
            .outcomes
            .iter()
            .map(|o| o.attentive_traffic_collisions)
            .sum();
        let _ = writeln!(
            s,
            "| {} | {}/{} {} | {} {} | {} | {:.2}{} | {:.2} / {:.2} | {:.1} % | {} ({}) | {} ({}) |",
            m.method,
            m.collisions,
            m.episodes,
            interval_percent(clopper_pearson(m.collisions, m.episodes, LEVEL)),
            m.ego_at_fault_collisions,
            interval_percent(clopper_pearson(m.ego_at_fault_collisions, m.episodes, LEVEL)),
            m.off_road,
            m.avg_ego_speed,
            m.avg_ego_speed_std_error
                .map_or(String::new(), |e| format!(" ± {e:.3}")),
            m.avg_decision_ms,
            m.max_decision_ms,
            100.0 * m.envelope_bound_fraction,
            m.hard_brakes,
            m.hard_brakes_minimal_risk,
            traffic,
            attentive
        );
    }
    s
}

/// `collisions.csv`: one row per ego collision, with its replay file.
pub fn collisions_csv(r: &HighwayResult) -> String {
    let mut s = String::from(
        "method,density,situation,time,other,other_kind,blame,ego_at_fault,relative_speed,ego_speed,replay\n",
    );
    for c in &r.columns {
        for o in &c.outcomes {
            if let Some(k) = &o.collision {
                let _ = writeln!(
                    s,
                    "{},{},{},{:.2},{},{},{},{},{:.3},{:.3},{}",
                    c.method.name(),
                    r.density,
                    k.situation,
                    k.time,
                    k.other,
                    k.other_kind,
                    k.blame.name(),
                    k.blame.ego_at_fault(),
                    k.relative_speed,
                    k.ego_speed,
                    replay_name(c.method, k.situation)
                );
            }
        }
    }
    s
}

/// `hard_brakes.csv`: one row per ego decision braking harder than [`HARD_BRAKE`](crate::sim::log::HARD_BRAKE), with its
/// cause (`id:rule` of the binding vehicles, nearest first).
pub fn hard_brakes_csv(r: &HighwayResult) -> String {
    let mut s = String::from("method,density,situation,time,accel,minimal_risk,cause\n");
    for c in &r.columns {
        for o in &c.outcomes {
            for h in &o.hard_brakes {
                let _ = writeln!(
                    s,
                    "{},{},{},{:.2},{:.3},{},{}",
                    c.method.name(),
                    r.density,
                    o.situation,
                    h.time,
                    h.accel,
                    h.minimal_risk,
                    h.cause
                );
            }
        }
    }
    s
}

/// Path of a collision's replay scenario inside the output directory.
pub fn replay_name(method: HighwayMethod, situation: u64) -> String {
    format!("replay/{}_{situation}.yaml", method.name())
}
