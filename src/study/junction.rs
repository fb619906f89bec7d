//! Monte Carlo at a map's junction: the ego through a junction of a lane graph
//! ([`crate::map::junction`]) among IDM drivers that obey its rules, driven either by the
//! planner (the continuous potential game with the safety envelope, as the paper's
//! intersection study's `continuous_pfo_rss`) or by the same IDM driver obeying the same rules
//! (the baseline), over the same situations.
//!
//! # Situations
//! Situation `k` of seed `S` (ChaCha8 stream `k` of key `S`: the same whatever the threads):
//! the ego on a route drawn uniformly among the junction's routes, its centre
//! `U[ego_distance]` m before its route's junction entry; `vehicles` others, each on a route
//! drawn uniformly, `U[other_distance]` m before their entries, redrawn while two on one
//! approach are closer than `min_gap` along it or any two closer than `min_gap` in the plane.
//! Each starts at `U[0.5, 1]` of its desired speed, no faster than lets it stop before its
//! junction entry braking at 2 m/s^2; desired speeds are the route's speed
//! limit (the lowest along it, a driver's speed through a junction; 50 km/h where the map
//! posts none), times `U[0.85, 1.1]` for the others.
//!
//! # Traffic and rules
//! The others are IDM drivers with Treiber's published city parameters (the simulator's
//! [`crate::sim::IdmParams`] defaults) obeying the junction's rules
//! ([`crate::sim::behaviour`]: give way with gap acceptance, priority kept unless the other
//! has entered, order of arrival where the map leaves it to lights or an all-way stop).
//!
//! # Outcome
//! An episode ends when the ego's body has left its junction (its centre half a length past
//! the route's junction exit: the time through the junction), at its first collision, or at
//! `duration`. The ego's collisions are judged by RSS blame ([`super::blame`]), whatever
//! drives it, with the same envelope parameters the planner uses.

use super::blame::{BlameLog, Judge};
use super::confidence::{clopper_pearson, std_error_of_mean, Interval};
use super::StudyError;
use crate::game::{AgentId, Environment};
use crate::map::LaneGraph;
use crate::planner::envelope::EnvelopeParams;
use crate::road::{Intersection, Route};
use crate::sim::scenario::{BehaviourSpec, Scenario, SolverKind, VehicleSpec};
use crate::sim::ActionKind;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use std::sync::Arc;

/// Speed where the map posts none: 50 km/h, m/s.
const FALLBACK_SPEED: f64 = 13.9;
/// Deceleration at which every vehicle can still stop before its junction entry at the
/// start, m/s^2 (IDM's comfortable 1.5 m/s^2 and the 3 m/s^2 limit, between).
const STOPPABLE: f64 = 2.0;
/// Redraws of a situation before the configuration is declared infeasible.
const MAX_DRAWS: usize = 10_000;
/// Deceleration at or beyond which an ego decision counts as hard braking, m/s^2 (the action
/// set's strongest is 3).
pub const HARD_BRAKE: f64 = 3.0 - 1e-6;

/// Who drives the ego.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum JunctionEgo {
    /// The continuous potential game with the safety envelope.
    Planner,
    /// The traffic's IDM driver, obeying the same rules.
    Idm,
}

impl JunctionEgo {
    pub const ALL: [JunctionEgo; 2] = [JunctionEgo::Planner, JunctionEgo::Idm];
    pub fn name(self) -> &'static str {
        match self {
            JunctionEgo::Planner => "planner",
            JunctionEgo::Idm => "idm",
        }
    }
}

/// The study's settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JunctionConfig {
    /// Vehicles besides the ego.
    pub vehicles: usize,
    /// Range of the ego's distance to its junction entry at the start, m.
    pub ego_distance: (f64, f64),
    /// The same for the others, m.
    pub other_distance: (f64, f64),
    /// Least initial spacing, m.
    pub min_gap: f64,
    /// Longest episode, s.
    pub duration: f64,
    pub envelope: EnvelopeParams,
}

impl Default for JunctionConfig {
    fn default() -> Self {
        Self {
            vehicles: 4,
            ego_distance: (15.0, 40.0),
            other_distance: (5.0, 45.0),
            min_gap: 8.0,
            duration: 40.0,
            // The ego does not know where the others will leave the junction.
            envelope: EnvelopeParams {
                route_hypotheses: true,
                ..EnvelopeParams::default()
            },
        }
    }
}

/// One episode's outcome.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct JunctionEpisode {
    pub situation: u64,
    pub ego: JunctionEgo,
    pub ego_route: String,
    /// Time until the ego's body left the junction, s (None: it did not within the episode).
    pub time_through: Option<f64>,
    /// The ego's first collision: the other's id, the time, and whether the ego was at fault.
    pub collision: Option<(u32, f64, bool)>,
    /// Collisions between two other vehicles, both still on their routes.
    pub traffic_collisions: usize,
    pub ego_mean_speed: f64,
    pub decisions: usize,
    /// Ego decisions braking at the action set's strongest while moving.
    pub hard_brakes: usize,
    pub decision_ms_sum: f64,
}

/// One column's summary.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct JunctionColumn {
    pub ego: JunctionEgo,
    pub episodes: usize,
    pub ego_collisions: usize,
    pub ego_at_fault: usize,
    pub ego_at_fault_interval: Option<Interval>,
    pub traffic_collisions: usize,
    /// Episodes whose ego got through the junction.
    pub completed: usize,
    /// Mean time through the junction over the completed episodes, s, and its standard
    /// error.
    pub mean_time_through: Option<f64>,
    pub time_through_std_error: Option<f64>,
    pub hard_brakes: usize,
    pub mean_decision_ms: Option<f64>,
}

/// The study on one junction.
#[derive(Debug, Clone)]
pub struct JunctionStudy {
    ix: Arc<Intersection>,
    base: Scenario,
    cfg: JunctionConfig,
    /// Each route's speed, m/s.
    speeds: Vec<f64>,
}

impl JunctionStudy {
    /// `base` gives the game's settings (the paper's intersection scenario); its vehicles are
    /// replaced. `route_lanelets` are each route's lanelets (speed limits from `graph`).
    pub fn new(
        ix: Intersection,
        graph: &LaneGraph,
        route_lanelets: &[Vec<crate::map::LaneletId>],
        base: Scenario,
        cfg: JunctionConfig,
    ) -> Result<Self, StudyError> {
        let bad = |field: &'static str, reason: String| StudyError::BadConfig { field, reason };
        for (field, (lo, hi)) in [
            ("ego_distance", cfg.ego_distance),
            ("other_distance", cfg.other_distance),
        ] {
            if !(lo.is_finite() && hi.is_finite() && 0.0 <= lo && lo <= hi) {
                return Err(bad(
                    field,
                    format!("must satisfy 0 <= lo <= hi, got [{lo}, {hi}]"),
                ));
            }
        }
        if !(cfg.duration.is_finite() && cfg.duration > 0.0) {
            return Err(bad(
                "duration",
                format!("must be > 0 s, got {}", cfg.duration),
            ));
        }
        if cfg.vehicles > 64 {
            return Err(bad("vehicles", format!("at most 64, got {}", cfg.vehicles)));
        }
        let speeds = ix
            .routes()
            .iter()
            .map(|r| {
                route_lanelets
                    .get(r.index())
                    .into_iter()
                    .flatten()
                    .filter_map(|id| graph.get(*id).and_then(|l| l.speed_limit))
                    .filter(|v| v.is_finite() && *v > 0.0)
                    .fold(f64::INFINITY, f64::min)
            })
            .map(|v| if v.is_finite() { v } else { FALLBACK_SPEED })
            .collect();
        let study = Self {
            ix: Arc::new(ix),
            base,
            cfg,
            speeds,
        };
        study.scenario(JunctionEgo::Idm, 0, 0)?;
        Ok(study)
    }

    pub fn intersection(&self) -> &Arc<Intersection> {
        &self.ix
    }

    /// The scenario of situation `k` of seed `seed` with the ego driven by `ego`.
    pub fn scenario(&self, ego: JunctionEgo, seed: u64, k: u64) -> Result<Scenario, StudyError> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(k);
        let routes = self.ix.routes();
        let c = &self.cfg;
        for _ in 0..MAX_DRAWS {
            let mut placed: Vec<(Arc<Route>, f64, f64, f64)> = Vec::new();
            for i in 0..=c.vehicles {
                let r = routes[rng.gen_range(0..routes.len())].clone();
                let (lo, hi) = if i == 0 {
                    c.ego_distance
                } else {
                    c.other_distance
                };
                let d = draw(&mut rng, lo, hi.min(r.box_entry));
                let limit = self.speeds[r.index()];
                let desired = if i == 0 {
                    limit
                } else {
                    limit * draw(&mut rng, 0.85, 1.1)
                };
                // No vehicle starts unable to stop before the junction braking at
                // `STOPPABLE` (it would begin with a rule broken that nobody can help).
                let v = (desired * draw(&mut rng, 0.5, 1.0)).min((2.0 * STOPPABLE * d).sqrt());
                placed.push((r.clone(), (r.box_entry - d).max(0.0), v, desired));
            }
            if !self.well_separated(&placed) {
                continue;
            }
            let mut sc = self.base.clone();
            sc.name = format!("junction_{}_{k}", ego.name());
            sc.description = format!(
                "junction study situation {k} of seed {seed}, ego {}",
                ego.name()
            );
            sc.duration = c.duration;
            sc.seed = seed ^ k.wrapping_mul(0x9E37_79B9_7F4A_7C15);
            sc.ego = 1;
            sc.solver = SolverKind::Pfo;
            sc.actions.kind = ActionKind::Continuous;
            sc.game.return_after_box = true;
            sc.vehicles = placed
                .iter()
                .enumerate()
                .map(|(i, (r, s, v, desired))| {
                    let is_ego = i == 0;
                    let planner = is_ego && ego == JunctionEgo::Planner;
                    VehicleSpec {
                        id: i as u32 + 1,
                        lane: None,
                        route: Some(r.name()),
                        s: *s,
                        speed: *v,
                        desired_speed: *desired,
                        weights: None,
                        behaviour: if planner {
                            BehaviourSpec::Ne
                        } else {
                            BehaviourSpec::Idm
                        },
                        size: None,
                        assumed_others_speed_weight: None,
                        envelope: planner.then_some(c.envelope),
                        intentions: planner,
                        idm_mobil: None,
                    }
                })
                .collect();
            return Ok(sc);
        }
        Err(StudyError::BadConfig {
            field: "min_gap",
            reason: format!(
                "no placement found in {MAX_DRAWS} draws; fewer vehicles or a smaller gap"
            ),
        })
    }

    /// No two closer than `min_gap` in the plane, and on one approach the follower at least
    /// an IDM driver's safe gap behind its leader (`S0 + v T` between bumpers, Treiber's
    /// city values), so that no situation begins with a collision nobody could avoid.
    fn well_separated(&self, placed: &[(Arc<Route>, f64, f64, f64)]) -> bool {
        const S0: f64 = 2.0;
        const T_HEADWAY: f64 = 1.0;
        let length = self.base.vehicle_size.length;
        for (i, (ri, si, vi, _)) in placed.iter().enumerate() {
            let pi = ri.path.pose(*si);
            for (rj, sj, vj, _) in &placed[i + 1..] {
                let pj = rj.path.pose(*sj);
                if (pi.x - pj.x).hypot(pi.y - pj.y) < self.cfg.min_gap {
                    return false;
                }
                if ri.approach == rj.approach {
                    let v_follower = if si < sj { vi } else { vj };
                    let gap = (si - sj).abs() - length;
                    if gap < S0 + v_follower * T_HEADWAY || gap < self.cfg.min_gap - length {
                        return false;
                    }
                }
            }
        }
        true
    }

    /// Runs situation `k` with the ego driven by `ego`.
    pub fn episode(
        &self,
        ego: JunctionEgo,
        seed: u64,
        k: u64,
    ) -> Result<JunctionEpisode, StudyError> {
        self.run_episode(ego, seed, k, false).map(|(e, _)| e)
    }

    /// [`JunctionStudy::episode`] with every step's record (for a log and figures).
    pub fn episode_with_steps(
        &self,
        ego: JunctionEgo,
        seed: u64,
        k: u64,
    ) -> Result<(JunctionEpisode, Vec<crate::sim::StepRecord>), StudyError> {
        self.run_episode(ego, seed, k, true)
    }

    fn run_episode(
        &self,
        ego: JunctionEgo,
        seed: u64,
        k: u64,
        keep: bool,
    ) -> Result<(JunctionEpisode, Vec<crate::sim::StepRecord>), StudyError> {
        let mut kept = Vec::new();
        let sc = self.scenario(ego, seed, k)?;
        let env = Environment::Intersection(self.ix.clone());
        let mut world = sc
            .build_world_in(env.clone(), Default::default())
            .map_err(|e| StudyError::BadConfig {
                field: "scenario",
                reason: e.to_string(),
            })?;
        let ego_id = AgentId(sc.ego);
        let ego_idx = world
            .index_of(ego_id)
            .ok_or(crate::sim::SimError::UnknownVehicle { id: ego_id.0 })?;
        let judge = Judge {
            ix: &self.ix,
            params: &self.cfg.envelope,
            space: sc.actions.space(&env),
            game: world.config().planner.game,
        };
        let (route, half) = match &world.vehicles()[ego_idx].motion {
            crate::sim::Motion::Route { route, .. } => {
                (route.clone(), 0.5 * world.vehicles()[ego_idx].dims.length)
            }
            _ => {
                return Err(StudyError::BadConfig {
                    field: "ego",
                    reason: "the ego is not on a junction route".into(),
                })
            }
        };
        let leave = route.box_exit + half;
        let mut blame = BlameLog::default();
        let steps = (sc.duration / sc.sim_dt).round() as u64;
        let mut speeds = Vec::with_capacity(steps as usize);
        let mut out = JunctionEpisode {
            situation: k,
            ego,
            ego_route: route.name(),
            time_through: None,
            collision: None,
            traffic_collisions: 0,
            ego_mean_speed: 0.0,
            decisions: 0,
            hard_brakes: 0,
            decision_ms_sum: 0.0,
        };
        for _ in 0..steps {
            let scene = world.observed();
            let rec = world.step()?;
            speeds.push(rec.vehicles[ego_idx].v);
            let rec = if keep {
                kept.push(rec);
                kept.last().expect("just pushed")
            } else {
                &rec
            };
            for d in rec.decisions.iter().filter(|d| d.id == ego_id) {
                judge.record(&mut blame, &scene, ego_id, d.action.accel, d.time);
                out.decisions += 1;
                if d.action.accel <= -HARD_BRAKE
                    && scene_speed(&scene, ego_id) > crate::road::WAITING
                {
                    out.hard_brakes += 1;
                }
                if let Some(p) = &d.plan {
                    out.decision_ms_sum += p.solve_ms;
                }
            }
            // Beyond its route's end a path runs straight on along its last tangent, where
            // the map has no lane: contacts there are not the junction's.
            let on_route = |id: AgentId| {
                world
                    .index_of(id)
                    .is_some_and(|i| match &world.vehicles()[i].motion {
                        crate::sim::Motion::Route { route, s, .. } => *s <= route.path.length(),
                        _ => true,
                    })
            };
            out.traffic_collisions += rec
                .collisions
                .iter()
                .filter(|c| c.a != ego_id && c.b != ego_id && on_route(c.a) && on_route(c.b))
                .count();
            if let Some(c) = rec
                .collisions
                .iter()
                .find(|c| c.a == ego_id || c.b == ego_id)
            {
                let other = if c.a == ego_id { c.b } else { c.a };
                let at_contact = world.observed();
                let fault = judge.at_fault(&blame, &at_contact, ego_id, other);
                out.collision = Some((other.0, c.time, fault));
                break;
            }
            if let crate::sim::Motion::Route { s, .. } = &world.vehicles()[ego_idx].motion {
                if *s >= leave {
                    out.time_through = Some(world.time());
                    break;
                }
            }
        }
        out.ego_mean_speed = super::metrics::time_average(&speeds);
        Ok((out, kept))
    }

    /// Situations `first..first + episodes` for each ego, in parallel on the current rayon
    /// pool; `progress` is called once per finished episode.
    pub fn run(
        &self,
        egos: &[JunctionEgo],
        first: u64,
        episodes: usize,
        seed: u64,
        progress: &(dyn Fn() + Sync),
    ) -> Result<Vec<Vec<JunctionEpisode>>, StudyError> {
        super::columns::over_situations(egos, first, episodes, progress, |ego, k| {
            self.episode(ego, seed, k)
        })
    }
}

/// A column's summary of its episodes.
pub fn summarise(ego: JunctionEgo, eps: &[JunctionEpisode]) -> JunctionColumn {
    let times: Vec<f64> = eps.iter().filter_map(|e| e.time_through).collect();
    let at_fault = eps
        .iter()
        .filter(|e| e.collision.is_some_and(|c| c.2))
        .count();
    let decisions: usize = eps.iter().map(|e| e.decisions).sum();
    let ms: f64 = eps.iter().map(|e| e.decision_ms_sum).sum();
    JunctionColumn {
        ego,
        episodes: eps.len(),
        ego_collisions: eps.iter().filter(|e| e.collision.is_some()).count(),
        ego_at_fault: at_fault,
        ego_at_fault_interval: clopper_pearson(at_fault, eps.len(), 0.95),
        traffic_collisions: eps.iter().map(|e| e.traffic_collisions).sum(),
        completed: times.len(),
        mean_time_through: (!times.is_empty())
            .then(|| times.iter().sum::<f64>() / times.len() as f64),
        time_through_std_error: std_error_of_mean(&times),
        hard_brakes: eps.iter().map(|e| e.hard_brakes).sum(),
        mean_decision_ms: (decisions > 0 && ms > 0.0).then(|| ms / decisions as f64),
    }
}

/// Mean time through the junction of each of two columns over the situations both got
/// through: (count, mean of the first, mean of the second), s.
pub fn paired_times(a: &[JunctionEpisode], b: &[JunctionEpisode]) -> (usize, f64, f64) {
    let mut n = 0usize;
    let (mut sa, mut sb) = (0.0, 0.0);
    for (x, y) in a.iter().zip(b) {
        if let (Some(tx), Some(ty)) = (x.time_through, y.time_through) {
            n += 1;
            sa += tx;
            sb += ty;
        }
    }
    if n == 0 {
        (0, f64::NAN, f64::NAN)
    } else {
        (n, sa / n as f64, sb / n as f64)
    }
}

fn scene_speed(scene: &[crate::planner::Observed], id: AgentId) -> f64 {
    scene
        .iter()
        .find(|o| o.id == id)
        .map_or(0.0, |o| match &o.kinematics {
            crate::game::Kinematics::Route { v, .. } => *v,
            crate::game::Kinematics::Highway(s) => s.v,
        })
}

fn draw(rng: &mut ChaCha8Rng, lo: f64, hi: f64) -> f64 {
    if hi > lo {
        rng.gen_range(lo..hi)
    } else {
        lo
    }
}
