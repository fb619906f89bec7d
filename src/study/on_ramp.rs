//! Monte Carlo at a map's on-ramp: the ego on an acceleration lane must merge into the
//! motorway's traffic before the lane ends, driven either by the planner (the finite
//! potential game with the safety envelope, as `pgame simulate --map`) or by the IDM/MOBIL
//! driver (the baseline), over the same situations.
//!
//! # The on-ramp
//! An acceleration lane is a lanelet with no successor beside a same-direction left neighbour
//! that goes on ([`on_ramps`]); the lane runs back along predecessors while they have such a
//! neighbour. The ego's route starts 5 m into the lane's first parallel lanelet and ends on
//! the lane it merges into, `after` m past the acceleration lane's end; its road is the
//! route's corridor, on which the acceleration lane is a lane with an end
//! ([`crate::road::LaneExtent`]).
//!
//! # Situations
//! Situation `k` of seed `S` (ChaCha8 stream `k` of key `S`: the same whatever the threads):
//! traffic at `U[density]` vehicles per km and lane on the motorway's lanes, placed as
//! `pgame simulate --map` places it (exponential gaps, never closer than IDM's safe gap, a
//! desired speed of the speed limit times `U[0.85, 1.1]`) from its own seed drawn from the
//! stream; the acceleration lane holds the ego alone. The ego starts at `U[ego_speed]` times
//! the ramp's speed limit and wants the speed limit of the lane it merges into.
//!
//! # Outcome
//! The ego has merged once its whole footprint is left of the acceleration lane while its
//! front is still short of the lane's end. An episode ends at the ego's first collision
//! (judged by RSS blame, whatever drives it) or at `duration`.

use super::confidence::{clopper_pearson, std_error_of_mean, Interval};
use super::on_map::{simulate_run, MapSimulation, MapSummary};
use super::StudyError;
use crate::map::{LaneGraph, LaneletId};
use crate::road::geometry::Point2;
use crate::sim::map_traffic::{on_map, MapTraffic, RouteChoice, EGO_ID, FALLBACK_SPEED};
use crate::sim::recorded::EgoDriver;
use crate::sim::scenario::RoadSpec;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

/// One acceleration lane of a map.
#[derive(Debug, Clone, PartialEq)]
pub struct OnRamp {
    /// The acceleration lane's lanelets beside the motorway, first to last (the last has no
    /// successor).
    pub lanelets: Vec<LaneletId>,
    /// The lanelet beside the last one, whose lane the ego merges into.
    pub target: LaneletId,
    /// Length of the acceleration lane beside the motorway, m.
    pub length: f64,
    /// The ramp's and the target lane's speed limits, m/s.
    pub ramp_speed: f64,
    pub target_speed: f64,
}

/// The map's acceleration lanes, by lanelet id of their end.
pub fn on_ramps(graph: &LaneGraph) -> Vec<OnRamp> {
    let mut out = Vec::new();
    for l in graph.lanelets() {
        if !l.successors.is_empty() {
            continue;
        }
        let Some(target) = l
            .left_neighbour
            .filter(|n| n.same_direction)
            .and_then(|n| graph.get(n.id))
        else {
            continue;
        };
        if target.successors.is_empty() {
            continue;
        }
        let mut lanelets = vec![l.id];
        let mut cur = l;
        while let Some(p) = cur.predecessors.first().and_then(|p| graph.get(*p)) {
            let beside = p.left_neighbour.is_some_and(|n| n.same_direction);
            if !beside || lanelets.contains(&p.id) || lanelets.len() > 64 {
                break;
            }
            lanelets.insert(0, p.id);
            cur = p;
        }
        let length = lanelets
            .iter()
            .filter_map(|id| graph.get(*id))
            .map(|l| l.length())
            .sum();
        out.push(OnRamp {
            lanelets,
            target: target.id,
            length,
            ramp_speed: l.speed_limit.unwrap_or(FALLBACK_SPEED),
            target_speed: target.speed_limit.unwrap_or(FALLBACK_SPEED),
        });
    }
    out.sort_by_key(|r| r.lanelets.last().copied());
    out
}

/// Who drives the ego.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum MergeEgo {
    Planner,
    IdmMobil,
}

impl MergeEgo {
    pub const ALL: [MergeEgo; 2] = [MergeEgo::Planner, MergeEgo::IdmMobil];
    pub fn name(self) -> &'static str {
        match self {
            MergeEgo::Planner => "planner",
            MergeEgo::IdmMobil => "idm_mobil",
        }
    }
    fn driver(self) -> EgoDriver {
        match self {
            MergeEgo::Planner => EgoDriver::Planner,
            MergeEgo::IdmMobil => EgoDriver::IdmMobil,
        }
    }
}

/// The situations' ranges.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MergeConfig {
    /// Motorway traffic, vehicles per km and lane.
    pub density: (f64, f64),
    /// The ego's start speed as a fraction of the ramp's speed limit.
    pub ego_speed: (f64, f64),
    /// How far past the acceleration lane's end the route goes on, m.
    pub after: f64,
    /// s
    pub duration: f64,
}

impl Default for MergeConfig {
    fn default() -> Self {
        Self {
            density: (10.0, 35.0),
            ego_speed: (0.6, 1.0),
            after: 250.0,
            duration: 40.0,
        }
    }
}

/// One episode's outcome.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MergeEpisode {
    pub situation: u64,
    pub ego: MergeEgo,
    /// vehicles per km and lane
    pub density: f64,
    pub traffic_vehicles: usize,
    /// Time the ego's footprint left the acceleration lane before its end, s.
    pub merge_time: Option<f64>,
    /// How far short of the lane's end the ego's front was then, m.
    pub merge_margin: Option<f64>,
    /// The ego's first collision (the run stops there): its time, s, and RSS blame.
    pub collision_time: Option<f64>,
    pub collision_blame: Option<&'static str>,
    pub ego_at_fault: bool,
    pub traffic_collisions: usize,
    /// Ego steps off the map's lanelets.
    pub off_road_steps: usize,
    pub ego_mean_speed: f64,
    pub route_completed: bool,
    pub decisions: usize,
    /// Decisions braking harder than 3 m/s^2, and of them the envelope's minimal-risk
    /// actions; their nearest causes, `;`-separated.
    pub hard_brakes: usize,
    pub hard_brakes_minimal_risk: usize,
    pub hard_brake_causes: String,
}

/// One column's summary.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MergeColumn {
    pub ego: MergeEgo,
    pub episodes: usize,
    pub merged: usize,
    /// 95 % Clopper-Pearson interval of the merge rate.
    pub merged_interval: Option<Interval>,
    pub ego_collisions: usize,
    pub ego_at_fault: usize,
    pub ego_at_fault_interval: Option<Interval>,
    pub traffic_collisions: usize,
    pub off_road_steps: usize,
    /// Mean time to merge over the merged episodes, s, and its standard error.
    pub mean_merge_time: Option<f64>,
    pub merge_time_std_error: Option<f64>,
    pub mean_speed: f64,
    pub mean_speed_std_error: Option<f64>,
    pub hard_brakes: usize,
    pub hard_brakes_minimal_risk: usize,
}

/// The study on one on-ramp of a map.
#[derive(Debug, Clone)]
pub struct MergeStudy<'a> {
    graph: &'a LaneGraph,
    ramp: OnRamp,
    start: Point2<f64>,
    goal: Point2<f64>,
    cfg: MergeConfig,
}

impl<'a> MergeStudy<'a> {
    /// The study at on-ramp `index` of [`on_ramps`].
    pub fn new(graph: &'a LaneGraph, index: usize, cfg: MergeConfig) -> Result<Self, StudyError> {
        let ramps = on_ramps(graph);
        let bad = |reason: String| StudyError::BadConfig {
            field: "on-ramp",
            reason,
        };
        let ramp = ramps.get(index).cloned().ok_or_else(|| {
            bad(format!(
                "the map has {} acceleration lanes (a lanelet without successor beside a lane that goes on); there is no number {index}",
                ramps.len()
            ))
        })?;
        for (name, (lo, hi)) in [("density", cfg.density), ("ego_speed", cfg.ego_speed)] {
            if !(lo.is_finite() && hi.is_finite() && 0.0 <= lo && lo <= hi) {
                return Err(StudyError::BadConfig {
                    field: name,
                    reason: format!("the range [{lo}, {hi}] is not ordered, finite and >= 0"),
                });
            }
        }
        let first = graph
            .get(ramp.lanelets[0])
            .ok_or_else(|| bad("the ramp's lanelet vanished".into()))?;
        let start = first.centre.at(5.0_f64.min(first.length() / 2.0)).0;
        // The goal: `after` m along the target lane's successors past the ramp's end.
        let mut goal_lanelet = ramp.target;
        let mut along = 0.0;
        while along < cfg.after {
            let Some(next) = graph
                .get(goal_lanelet)
                .and_then(|l| l.successors.first().copied())
            else {
                break;
            };
            goal_lanelet = next;
            along += graph.get(next).map_or(0.0, |l| l.length());
        }
        let g = graph
            .get(goal_lanelet)
            .ok_or_else(|| bad("the goal lanelet vanished".into()))?;
        let goal = g.centre.at(g.length() / 2.0).0;
        Ok(Self {
            graph,
            ramp,
            start,
            goal,
            cfg,
        })
    }

    pub fn ramp(&self) -> &OnRamp {
        &self.ramp
    }

    /// Situation `k` of `seed` driven by `ego`.
    pub fn episode(&self, ego: MergeEgo, seed: u64, k: u64) -> Result<MergeEpisode, StudyError> {
        self.episode_with_run(ego, seed, k).map(|(e, _)| e)
    }

    /// [`MergeStudy::episode`] with the simulation it ran (steps, scenario, corridor).
    pub fn episode_with_run(
        &self,
        ego: MergeEgo,
        seed: u64,
        k: u64,
    ) -> Result<(MergeEpisode, MapSimulation), StudyError> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(k);
        let draw = |rng: &mut ChaCha8Rng, (lo, hi): (f64, f64)| {
            if hi > lo {
                rng.gen_range(lo..hi)
            } else {
                lo
            }
        };
        let density = draw(&mut rng, self.cfg.density);
        let speed = draw(&mut rng, self.cfg.ego_speed) * self.ramp.ramp_speed;
        let traffic_seed: u64 = rng.gen();
        let spec = MapTraffic {
            route: RouteChoice::Between {
                start: self.start,
                goal: self.goal,
            },
            density,
            duration: self.cfg.duration,
            seed: traffic_seed,
            driver: ego.driver(),
        };
        let planner = super::highway::our_planner();
        let bad = |e: String| StudyError::BadConfig {
            field: "map",
            reason: e,
        };
        let mut run = on_map(self.graph, &spec, &planner).map_err(|e| bad(e.to_string()))?;
        let sc = &mut run.scenario;
        // The acceleration lane: the extent the ego starts in.
        let (ego_lane, ego_s) = sc
            .vehicles
            .iter()
            .find(|v| v.id == EGO_ID)
            .map(|v| (v.lane.unwrap_or(0) - 1, v.s))
            .ok_or_else(|| bad("the run has no ego".into()))?;
        let ramp_lane = run
            .corridor
            .lane_extents
            .iter()
            .find(|e| e.lane as i64 == ego_lane && e.from <= ego_s && ego_s <= e.to)
            .filter(|e| e.to.is_finite())
            .ok_or_else(|| bad("the ego's lane on the route's corridor does not end".into()))?;
        let (lane, end) = (ramp_lane.lane, ramp_lane.to);
        // The acceleration lane holds the ego alone.
        let in_ramp_lane = |v: &crate::sim::scenario::VehicleSpec| {
            v.id != EGO_ID && v.lane == Some(lane as i64 + 1)
        };
        let dropped: Vec<u32> = sc
            .vehicles
            .iter()
            .filter(|v| in_ramp_lane(v))
            .map(|v| v.id)
            .collect();
        sc.vehicles.retain(|v| !dropped.contains(&v.id));
        sc.non_strategic.retain(|id| !dropped.contains(id));
        run.traffic -= dropped.len();
        for v in sc.vehicles.iter_mut().filter(|v| v.id == EGO_ID) {
            v.speed = speed;
            v.desired_speed = self.ramp.target_speed;
        }
        run.desired_speed = self.ramp.target_speed;
        let RoadSpec::Highway(h) = &sc.road else {
            return Err(bad("a map run is on a highway".into()));
        };
        let lane_width = h.lane_width;
        let (half_w, half_l) = (0.5 * sc.vehicle_size.width, 0.5 * sc.vehicle_size.length);
        let road = run.corridor.highway().map_err(|e| bad(e.to_string()))?;
        let traffic_vehicles = run.traffic;
        let sim = simulate_run(self.graph, &spec, run)?;
        let mut merge = None;
        for rec in &sim.steps {
            let Some(r) = rec.vehicles.iter().find(|r| r.id.0 == EGO_ID) else {
                continue;
            };
            let f = road.to_frenet(r.x, r.y);
            if f.s + half_l > end {
                break;
            }
            if f.d - half_w >= (lane + 1) as f64 * lane_width {
                merge = Some((rec.time, end - (f.s + half_l)));
                break;
            }
        }
        let episode = episode_of(k, ego, density, traffic_vehicles, merge, &sim.summary);
        Ok((episode, sim))
    }

    /// Situations `first..first + episodes` for each ego, in parallel on the current rayon
    /// pool; `progress` is called once per finished episode.
    pub fn run(
        &self,
        egos: &[MergeEgo],
        first: u64,
        episodes: usize,
        seed: u64,
        progress: &(dyn Fn() + Sync),
    ) -> Result<Vec<Vec<MergeEpisode>>, StudyError> {
        super::columns::over_situations(egos, first, episodes, progress, |ego, k| {
            self.episode(ego, seed, k)
        })
    }
}

fn episode_of(
    k: u64,
    ego: MergeEgo,
    density: f64,
    traffic_vehicles: usize,
    merge: Option<(f64, f64)>,
    s: &MapSummary,
) -> MergeEpisode {
    MergeEpisode {
        situation: k,
        ego,
        density,
        traffic_vehicles,
        merge_time: merge.map(|m| m.0),
        merge_margin: merge.map(|m| m.1),
        collision_time: s.ego_collision_blame.map(|_| s.duration),
        collision_blame: s.ego_collision_blame,
        ego_at_fault: s.ego_at_fault_collisions > 0,
        traffic_collisions: s.traffic_collisions,
        off_road_steps: s.off_road_steps,
        ego_mean_speed: s.ego_mean_speed,
        route_completed: s.ego_route_completed,
        decisions: s.decisions,
        hard_brakes: s.hard_brakes,
        hard_brakes_minimal_risk: s.hard_brakes_minimal_risk,
        hard_brake_causes: s
            .hard_brake_causes
            .iter()
            .map(|(c, n)| format!("{c} x{n}"))
            .collect::<Vec<_>>()
            .join(";"),
    }
}

/// A column's summary of its episodes.
pub fn summarise(ego: MergeEgo, eps: &[MergeEpisode]) -> MergeColumn {
    let times: Vec<f64> = eps.iter().filter_map(|e| e.merge_time).collect();
    let speeds: Vec<f64> = eps.iter().map(|e| e.ego_mean_speed).collect();
    let at_fault = eps.iter().filter(|e| e.ego_at_fault).count();
    MergeColumn {
        ego,
        episodes: eps.len(),
        merged: times.len(),
        merged_interval: clopper_pearson(times.len(), eps.len(), 0.95),
        ego_collisions: eps.iter().filter(|e| e.collision_blame.is_some()).count(),
        ego_at_fault: at_fault,
        ego_at_fault_interval: clopper_pearson(at_fault, eps.len(), 0.95),
        traffic_collisions: eps.iter().map(|e| e.traffic_collisions).sum(),
        off_road_steps: eps.iter().map(|e| e.off_road_steps).sum(),
        mean_merge_time: (!times.is_empty())
            .then(|| times.iter().sum::<f64>() / times.len() as f64),
        merge_time_std_error: std_error_of_mean(&times),
        mean_speed: if speeds.is_empty() {
            0.0
        } else {
            speeds.iter().sum::<f64>() / speeds.len() as f64
        },
        mean_speed_std_error: std_error_of_mean(&speeds),
        hard_brakes: eps.iter().map(|e| e.hard_brakes).sum(),
        hard_brakes_minimal_risk: eps.iter().map(|e| e.hard_brakes_minimal_risk).sum(),
    }
}
