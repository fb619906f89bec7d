//! Episodes: running a world for a duration, the per-step log (`log.csv`), the beliefs of
//! planners with intentions (`beliefs.csv`), the summary
//! (`summary.json`) and the decision timings (`timing.json`).
//!
//! `summary.json` and `log.csv` are deterministic: the same scenario and seed give
//! byte-identical files. Wall-clock solve times are not; they live in [`Timing`]
//! (`timing.json`) and are merged into `summary.json` only when asked
//! ([`Summary::with_timing`]).

use super::world::{Collision, DecisionRecord, StepRecord, World};
use super::SimError;
use crate::game::AgentId;
use crate::vehicle::LaneChoice;
use serde::Serialize;
use std::fmt::Write as _;

/// A finished (or failed-early) run.
#[derive(Debug, Clone, PartialEq)]
pub struct Episode {
    pub ego: AgentId,
    pub sim_dt: f64,
    pub steps: Vec<StepRecord>,
}

/// Runs `world` for `duration` seconds (rounded to whole integration steps).
pub fn run_episode(world: &mut World, duration: f64) -> Result<Episode, SimError> {
    let dt = world.config().sim_dt;
    if !(duration.is_finite() && duration >= 0.0) {
        return Err(SimError::Setup(format!("invalid duration {duration} s")));
    }
    let n = (duration / dt).round() as u64;
    Ok(Episode {
        ego: world.ego(),
        sim_dt: dt,
        steps: world.run(n)?,
    })
}

/// One lane change of the ego: the time its centre crossed the lane boundary.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LaneChange {
    /// s
    pub time: f64,
    /// Lanes numbered as in the paper: 1 = rightmost.
    pub from_lane: i64,
    pub to_lane: i64,
}

/// A collision as written to the summary.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CollisionSummary {
    pub time: f64,
    pub a: u32,
    pub b: u32,
    /// m/s
    pub relative_speed: f64,
    /// m/s
    pub ego_speed: f64,
}

impl From<&Collision> for CollisionSummary {
    fn from(c: &Collision) -> Self {
        Self {
            time: c.time,
            a: c.a.0,
            b: c.b.0,
            relative_speed: c.relative_speed,
            ego_speed: c.ego_speed,
        }
    }
}

/// One decision of the ego that brakes harder than [`HARD_BRAKE`], with its cause.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HardBrake {
    /// s
    pub time: f64,
    /// m/s^2 (< -[`HARD_BRAKE`])
    pub accel: f64,
    /// The envelope's minimal-risk action: no action of the game's set was safe.
    pub minimal_risk: bool,
    /// The vehicles and rules that made the set unsafe (`id:rule`, `;`-separated, nearest
    /// first; empty without an envelope).
    pub cause: String,
}

impl HardBrake {
    /// The hard brake a decision is, if it is one.
    pub fn of(d: &DecisionRecord) -> Option<Self> {
        let envelope = d.plan.as_ref().and_then(|p| p.envelope.as_ref());
        Self::of_action(d.time, d.action.accel, envelope)
    }

    /// The hard brake of a decision at `time` (s) to accelerate at `accel` (m/s^2) under the
    /// envelope's `restriction`, if it is one.
    pub fn of_action(
        time: f64,
        accel: f64,
        restriction: Option<&crate::planner::envelope::Restriction>,
    ) -> Option<Self> {
        (accel < -HARD_BRAKE - 1e-9).then(|| Self {
            time: round6(time),
            accel,
            minimal_risk: restriction.is_some_and(|r| r.minimal_risk),
            cause: restriction.map(binding_names).unwrap_or_default(),
        })
    }
}

/// \[m/s^2\] decelerations beyond this are hard brakes: the paper's highway strategies brake at
/// most this hard, so beyond it brakes only the envelope's minimal-risk action.
pub const HARD_BRAKE: f64 = 3.0;

/// `id:rule;id:rule` of a restriction's binding vehicles, nearest first.
fn binding_names(r: &crate::planner::envelope::Restriction) -> String {
    r.binding
        .iter()
        .map(|b| format!("{}:{}", b.by.0, b.rule.name()))
        .collect::<Vec<_>>()
        .join(";")
}

/// Wall-clock times of the ego's decisions, ms (not reproducible).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Timing {
    pub decisions: usize,
    pub decision_ms_median: Option<f64>,
    pub decision_ms_max: Option<f64>,
    pub decision_ms_mean: Option<f64>,
}

/// What `summary.json` holds.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    pub ego: u32,
    /// Simulated time, s.
    pub duration: f64,
    /// Number of collision events (any pair).
    pub collision_count: usize,
    pub collisions: Vec<CollisionSummary>,
    /// Collisions involving the ego.
    pub ego_collisions: usize,
    /// Integration steps with some vehicle off the road, summed over vehicles.
    pub off_road_steps: usize,
    pub ego_off_road_steps: usize,
    /// m/s
    pub ego_mean_speed: f64,
    pub ego_min_speed: f64,
    pub ego_final_speed: f64,
    pub ego_lane_changes: Vec<LaneChange>,
    /// Paper numbering (1 = rightmost); null on intersections.
    pub ego_final_lane: Option<i64>,
    /// Ego decisions made by a planner.
    pub ego_decisions: usize,
    /// Largest equilibrium gap over the ego's decisions.
    pub max_ne_gap: Option<f64>,
    /// Ego decisions that brake harder than [`HARD_BRAKE`], and each with its cause.
    pub ego_hard_brakes: usize,
    pub ego_hard_brake_causes: Vec<HardBrake>,
    /// Median / max ego solve time, ms: null unless merged from [`Timing`] (they change
    /// from run to run, so the reproducible summary leaves them out).
    pub decision_ms_median: Option<f64>,
    pub decision_ms_max: Option<f64>,
}

impl Summary {
    /// The summary with the wall-clock decision times filled in (no longer reproducible).
    pub fn with_timing(mut self, t: &Timing) -> Self {
        self.decision_ms_median = t.decision_ms_median;
        self.decision_ms_max = t.decision_ms_max;
        self
    }
}

impl Episode {
    /// Rows of one vehicle over time: `(time, record)`.
    pub fn track(&self, id: AgentId) -> Vec<(f64, super::VehicleRecord)> {
        self.steps
            .iter()
            .filter_map(|s| s.vehicles.iter().find(|r| r.id == id).map(|r| (s.time, *r)))
            .collect()
    }

    /// Ids of the vehicles in log order.
    pub fn ids(&self) -> Vec<AgentId> {
        self.steps
            .first()
            .map(|s| s.vehicles.iter().map(|r| r.id).collect())
            .unwrap_or_default()
    }

    pub fn collisions(&self) -> Vec<Collision> {
        self.steps
            .iter()
            .flat_map(|s| s.collisions.iter().copied())
            .collect()
    }

    /// The ego's lane changes (highways).
    pub fn lane_changes(&self) -> Vec<LaneChange> {
        let track = self.track(self.ego);
        track
            .windows(2)
            .filter(|w| w[0].1.lane >= 0 && w[1].1.lane != w[0].1.lane)
            .map(|w| LaneChange {
                time: round6(w[1].0),
                from_lane: w[0].1.lane + 1,
                to_lane: w[1].1.lane + 1,
            })
            .collect()
    }

    /// Mean ego speed over rows with `time >= from`, m/s.
    pub fn ego_mean_speed_from(&self, from: f64) -> f64 {
        let track: Vec<_> = self
            .track(self.ego)
            .into_iter()
            .filter(|(t, _)| *t >= from - 1e-9)
            .collect();
        if track.is_empty() {
            return f64::NAN;
        }
        track.iter().map(|(_, r)| r.v).sum::<f64>() / track.len() as f64
    }

    /// The ego's planner decisions: `(time, plan)`.
    pub fn ego_plans(&self) -> Vec<(f64, &super::PlanInfo)> {
        self.steps
            .iter()
            .flat_map(|s| s.decisions.iter())
            .filter(|d| d.id == self.ego)
            .filter_map(|d| d.plan.as_ref().map(|p| (d.time, p)))
            .collect()
    }

    pub fn timing(&self) -> Timing {
        let mut ms: Vec<f64> = self.ego_plans().iter().map(|(_, p)| p.solve_ms).collect();
        ms.sort_by(f64::total_cmp);
        let median = (!ms.is_empty()).then(|| {
            let m = ms.len() / 2;
            if ms.len() % 2 == 1 {
                ms[m]
            } else {
                0.5 * (ms[m - 1] + ms[m])
            }
        });
        Timing {
            decisions: ms.len(),
            decision_ms_median: median,
            decision_ms_max: ms.last().copied(),
            decision_ms_mean: (!ms.is_empty()).then(|| ms.iter().sum::<f64>() / ms.len() as f64),
        }
    }

    /// The reproducible summary (no wall-clock fields).
    pub fn summary(&self) -> Summary {
        let track = self.track(self.ego);
        let collisions = self.collisions();
        let speeds: Vec<f64> = track.iter().map(|(_, r)| r.v).collect();
        let plans = self.ego_plans();
        let hard: Vec<HardBrake> = self
            .steps
            .iter()
            .flat_map(|s| s.decisions.iter())
            .filter(|d| d.id == self.ego)
            .filter_map(HardBrake::of)
            .collect();
        Summary {
            ego: self.ego.0,
            duration: round6(self.steps.len() as f64 * self.sim_dt),
            collision_count: collisions.len(),
            ego_collisions: collisions
                .iter()
                .filter(|c| c.a == self.ego || c.b == self.ego)
                .count(),
            collisions: collisions.iter().map(CollisionSummary::from).collect(),
            off_road_steps: self
                .steps
                .iter()
                .map(|s| s.vehicles.iter().filter(|r| r.off_road).count())
                .sum(),
            ego_off_road_steps: track.iter().filter(|(_, r)| r.off_road).count(),
            ego_mean_speed: if speeds.is_empty() {
                0.0
            } else {
                speeds.iter().sum::<f64>() / speeds.len() as f64
            },
            ego_min_speed: speeds.iter().cloned().fold(f64::INFINITY, f64::min),
            ego_final_speed: speeds.last().copied().unwrap_or(0.0),
            ego_lane_changes: self.lane_changes(),
            ego_final_lane: track
                .last()
                .and_then(|(_, r)| (r.lane >= 0).then_some(r.lane + 1)),
            ego_decisions: plans.len(),
            max_ne_gap: plans.iter().map(|(_, p)| p.max_ne_gap).reduce(f64::max),
            ego_hard_brakes: hard.len(),
            ego_hard_brake_causes: hard,
            decision_ms_median: None,
            decision_ms_max: None,
        }
    }

    /// The per-step, per-vehicle log as CSV (fixed 6-decimal formatting: reproducible).
    pub fn to_csv(&self) -> String {
        let mut out = String::from(CSV_HEADER);
        for st in &self.steps {
            csv_rows(&mut out, st);
        }
        out
    }
}

/// First line of `log.csv` ([`Episode::to_csv`]).
pub const CSV_HEADER: &str =
    "time,id,x,y,v,heading,beta,s,d,lane,accel,steer,lane_choice,off_road,decision\n";

/// Appends one step's rows of `log.csv` to `out` (what [`Episode::to_csv`] writes for it):
/// a long episode can stream its log instead of keeping every step.
pub fn csv_rows(out: &mut String, st: &StepRecord) {
    for r in &st.vehicles {
        let decided = st.decisions.iter().any(|d| d.id == r.id);
        let lane = if r.lane >= 0 {
            (r.lane + 1).to_string()
        } else {
            String::new()
        };
        let choice = match r.lane_choice {
            LaneChoice::Left => "left",
            LaneChoice::Keep => "keep",
            LaneChoice::Right => "right",
        };
        // Writing to a String cannot fail.
        let _ = writeln!(
            out,
            "{:.3},{},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{},{:.6},{:.6},{},{},{}",
            st.time,
            r.id.0,
            r.x,
            r.y,
            r.v,
            r.heading,
            r.beta,
            r.s,
            r.d,
            lane,
            r.accel,
            r.steer,
            choice,
            u8::from(r.off_road),
            u8::from(decided)
        );
    }
}

/// [`Episode::summary`] built step by step, without keeping the steps: memory grows only
/// with the events the summary lists (collisions, ego lane changes), not with time.
#[derive(Debug, Clone)]
pub struct RunningSummary {
    ego: AgentId,
    sim_dt: f64,
    steps: usize,
    collisions: Vec<CollisionSummary>,
    ego_collisions: usize,
    off_road_steps: usize,
    ego_off_road_steps: usize,
    ego_rows: usize,
    ego_speed_sum: f64,
    ego_min_speed: f64,
    ego_final_speed: f64,
    /// The ego's lane in its previous row.
    ego_lane: Option<i64>,
    ego_lane_changes: Vec<LaneChange>,
    ego_decisions: usize,
    max_ne_gap: Option<f64>,
    ego_hard_brakes: Vec<HardBrake>,
}

impl RunningSummary {
    pub fn new(ego: AgentId, sim_dt: f64) -> Self {
        Self {
            ego,
            sim_dt,
            steps: 0,
            collisions: Vec::new(),
            ego_collisions: 0,
            off_road_steps: 0,
            ego_off_road_steps: 0,
            ego_rows: 0,
            ego_speed_sum: 0.0,
            ego_min_speed: f64::INFINITY,
            ego_final_speed: 0.0,
            ego_lane: None,
            ego_lane_changes: Vec::new(),
            ego_decisions: 0,
            max_ne_gap: None,
            ego_hard_brakes: Vec::new(),
        }
    }

    /// Takes one step into account (in episode order).
    pub fn push(&mut self, st: &StepRecord) {
        self.steps += 1;
        for c in &st.collisions {
            if c.a == self.ego || c.b == self.ego {
                self.ego_collisions += 1;
            }
            self.collisions.push(CollisionSummary::from(c));
        }
        self.off_road_steps += st.vehicles.iter().filter(|r| r.off_road).count();
        if let Some(r) = st.vehicles.iter().find(|r| r.id == self.ego) {
            self.ego_rows += 1;
            self.ego_off_road_steps += usize::from(r.off_road);
            self.ego_speed_sum += r.v;
            self.ego_min_speed = self.ego_min_speed.min(r.v);
            self.ego_final_speed = r.v;
            if let Some(prev) = self.ego_lane {
                if prev >= 0 && r.lane != prev {
                    self.ego_lane_changes.push(LaneChange {
                        time: round6(st.time),
                        from_lane: prev + 1,
                        to_lane: r.lane + 1,
                    });
                }
            }
            self.ego_lane = Some(r.lane);
        }
        self.ego_hard_brakes.extend(
            st.decisions
                .iter()
                .filter(|d| d.id == self.ego)
                .filter_map(HardBrake::of),
        );
        for p in st
            .decisions
            .iter()
            .filter(|d| d.id == self.ego)
            .filter_map(|d| d.plan.as_ref())
        {
            self.ego_decisions += 1;
            self.max_ne_gap = Some(
                self.max_ne_gap
                    .map_or(p.max_ne_gap, |m| m.max(p.max_ne_gap)),
            );
        }
    }

    /// Events kept so far (collisions and ego lane changes): all the summary stores that
    /// grows during an episode.
    pub fn retained_events(&self) -> usize {
        self.collisions.len() + self.ego_lane_changes.len() + self.ego_hard_brakes.len()
    }

    /// The summary of the steps pushed so far, equal to [`Episode::summary`] of them.
    pub fn summary(&self) -> Summary {
        Summary {
            ego: self.ego.0,
            duration: round6(self.steps as f64 * self.sim_dt),
            collision_count: self.collisions.len(),
            collisions: self.collisions.clone(),
            ego_collisions: self.ego_collisions,
            off_road_steps: self.off_road_steps,
            ego_off_road_steps: self.ego_off_road_steps,
            ego_mean_speed: if self.ego_rows == 0 {
                0.0
            } else {
                self.ego_speed_sum / self.ego_rows as f64
            },
            ego_min_speed: self.ego_min_speed,
            ego_final_speed: self.ego_final_speed,
            ego_lane_changes: self.ego_lane_changes.clone(),
            ego_final_lane: self.ego_lane.and_then(|l| (l >= 0).then_some(l + 1)),
            ego_decisions: self.ego_decisions,
            max_ne_gap: self.max_ne_gap,
            ego_hard_brakes: self.ego_hard_brakes.len(),
            ego_hard_brake_causes: self.ego_hard_brakes.clone(),
            decision_ms_median: None,
            decision_ms_max: None,
        }
    }
}

impl Episode {
    /// Whether any decision carries beliefs (a planner with intentions decided).
    pub fn has_beliefs(&self) -> bool {
        self.steps
            .iter()
            .flat_map(|s| s.decisions.iter())
            .any(|d| d.plan.as_ref().is_some_and(|p| !p.beliefs.is_empty()))
    }

    /// Every decider's belief about every other vehicle, per decision, as CSV
    /// (`beliefs.csv`): probabilities of player / follower / constant speed, the most
    /// likely kind, the estimated desired speed, whether the game held the vehicle to its
    /// prediction, and whether the envelope trusted it to play. Fixed formatting:
    /// reproducible.
    pub fn beliefs_csv(&self) -> String {
        let mut out = String::from(
            "time,decider,id,p_player,p_follower,p_constant_speed,most_likely,desired_speed,updates,predicted,trusted\n",
        );
        for d in self.steps.iter().flat_map(|s| s.decisions.iter()) {
            let Some(plan) = &d.plan else { continue };
            for (b, predicted) in &plan.beliefs {
                let [p, f, c] = b.belief.probabilities;
                // Writing to a String cannot fail.
                let _ = writeln!(
                    out,
                    "{:.3},{},{},{p:.6},{f:.6},{c:.6},{},{:.6},{},{},{}",
                    d.time,
                    d.id.0,
                    b.id.0,
                    b.most_likely.name(),
                    b.belief.desired_speed,
                    b.belief.updates,
                    u8::from(*predicted),
                    u8::from(b.trusted)
                );
            }
        }
        out
    }

    /// Whether any decision was restricted by a safety envelope.
    pub fn has_envelope(&self) -> bool {
        self.steps
            .iter()
            .flat_map(|s| s.decisions.iter())
            .any(|d| d.plan.as_ref().is_some_and(|p| p.envelope.is_some()))
    }

    /// Every envelope restriction, per decision, as CSV (`envelope.csv`): whether it removed
    /// actions, whether no action was safe (the set is the minimal-risk action), the
    /// accelerations left (lowest, highest; and how many for a finite set), and the vehicles
    /// that bound the choice with their rules (`id:rule`, `;`-separated, nearest first).
    /// Fixed formatting: reproducible.
    pub fn envelope_csv(&self) -> String {
        use crate::game::ActionSpace;
        let mut out =
            String::from("time,decider,bound,minimal_risk,accel_min,accel_max,actions,binding\n");
        for d in self.steps.iter().flat_map(|s| s.decisions.iter()) {
            let Some(r) = d.plan.as_ref().and_then(|p| p.envelope.as_ref()) else {
                continue;
            };
            let (lo, hi, n) = match &r.actions {
                ActionSpace::Interval { lo, hi } => (*lo, *hi, String::new()),
                ActionSpace::Finite(a) => {
                    let (lo, hi) = a.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |m, x| {
                        (m.0.min(x.accel), m.1.max(x.accel))
                    });
                    (lo, hi, a.len().to_string())
                }
            };
            // Writing to a String cannot fail.
            let _ = writeln!(
                out,
                "{:.3},{},{},{},{lo:.6},{hi:.6},{n},{}",
                d.time,
                d.id.0,
                u8::from(r.bound),
                u8::from(r.minimal_risk),
                binding_names(r)
            );
        }
        out
    }
}

fn round6(x: f64) -> f64 {
    (x * 1e6).round() / 1e6
}
