//! The paper's metrics (section V-C), from per-situation episode outcomes.
//!
//! - **collision rate**: number of situations in which the *ego* collides, out of N;
//! - **ego-at-fault collisions**: those of them the ego is to blame for (RSS blame, see
//!   [`super::blame`]);
//! - **average ego speed**: mean over the N situations of the ego's time-averaged speed
//!   during the episode (until its end, or until the ego's first collision);
//! - **avg/max relative collision speed**: over the ego's collisions (the first one of each
//!   colliding situation), the norm of the difference of the two velocity vectors, m/s;
//! - **avg/max ego speed at collision**: the ego's speed at those collisions, m/s;
//! - **avg/max decision time**: over every decision the ego made in the N situations, ms.
//!
//! Collision statistics are `None` when there was no collision (the paper's "N/A").

use serde::{Deserialize, Serialize};

/// One collision of the ego.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CollisionRecord {
    /// Situation index `k`.
    pub situation: u64,
    /// Time since the start of the episode, s.
    pub time: f64,
    /// Ids of the two vehicles (the ego first).
    pub vehicles: (u32, u32),
    /// Norm of the velocity difference, m/s.
    pub relative_speed: f64,
    /// Ego speed, m/s.
    pub ego_speed: f64,
    /// RSS blame ([`super::blame`]): the ego is at fault for this collision.
    #[serde(default)]
    pub ego_at_fault: bool,
}

/// What one situation produced.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EpisodeOutcome {
    pub situation: u64,
    /// Time-averaged ego speed over the episode, m/s.
    pub ego_mean_speed: f64,
    /// The ego's first collision, if any.
    pub collision: Option<CollisionRecord>,
    /// Number of ego decisions.
    pub decisions: usize,
    /// Sum and maximum of the ego's decision times, ms.
    pub decision_ms_sum: f64,
    pub decision_ms_max: f64,
}

/// Average and maximum of a sample (None when empty).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AvgMax {
    pub avg: f64,
    pub max: f64,
}

impl AvgMax {
    pub fn of(values: impl IntoIterator<Item = f64>) -> Option<Self> {
        let (mut n, mut sum, mut max) = (0usize, 0.0, f64::NEG_INFINITY);
        for v in values {
            n += 1;
            sum += v;
            max = max.max(v);
        }
        (n > 0).then(|| Self {
            avg: sum / n as f64,
            max,
        })
    }
}

/// One column of a table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ColumnMetrics {
    pub episodes: usize,
    pub collisions: usize,
    /// Collisions the ego is to blame for (RSS blame, [`super::blame`]).
    pub ego_at_fault_collisions: usize,
    pub avg_ego_speed: f64,
    /// Standard error of [`ColumnMetrics::avg_ego_speed`] (the situations' time-averaged
    /// speeds as the sample; `None` below two situations).
    #[serde(default)]
    pub avg_ego_speed_std_error: Option<f64>,
    pub rel_collision_speed: Option<AvgMax>,
    pub ego_collision_speed: Option<AvgMax>,
    /// Over all decisions, ms (None when no decision was made).
    pub decision_ms: Option<AvgMax>,
}

impl ColumnMetrics {
    /// Aggregates outcomes (in any order: the result does not depend on it beyond
    /// floating-point summation order, so callers pass them sorted by situation).
    pub fn from_outcomes(outcomes: &[EpisodeOutcome]) -> Self {
        let episodes = outcomes.len();
        let cols: Vec<&CollisionRecord> = outcomes
            .iter()
            .filter_map(|o| o.collision.as_ref())
            .collect();
        let avg_ego_speed = if episodes == 0 {
            0.0
        } else {
            outcomes.iter().map(|o| o.ego_mean_speed).sum::<f64>() / episodes as f64
        };
        let decisions: usize = outcomes.iter().map(|o| o.decisions).sum();
        let decision_ms = (decisions > 0).then(|| AvgMax {
            avg: outcomes.iter().map(|o| o.decision_ms_sum).sum::<f64>() / decisions as f64,
            max: outcomes
                .iter()
                .map(|o| o.decision_ms_max)
                .fold(0.0, f64::max),
        });
        Self {
            episodes,
            collisions: cols.len(),
            ego_at_fault_collisions: cols.iter().filter(|c| c.ego_at_fault).count(),
            avg_ego_speed,
            avg_ego_speed_std_error: super::confidence::std_error_of_mean(
                &outcomes
                    .iter()
                    .map(|o| o.ego_mean_speed)
                    .collect::<Vec<_>>(),
            ),
            rel_collision_speed: AvgMax::of(cols.iter().map(|c| c.relative_speed)),
            ego_collision_speed: AvgMax::of(cols.iter().map(|c| c.ego_speed)),
            decision_ms,
        }
    }

    /// Collision rate as a fraction.
    pub fn collision_rate(&self) -> f64 {
        if self.episodes == 0 {
            0.0
        } else {
            self.collisions as f64 / self.episodes as f64
        }
    }
}

/// Time average of a speed sampled at a fixed step (left Riemann sum of the samples taken
/// at the start of each step: `samples[k]` holds over `[k dt, (k+1) dt)`).
pub fn time_average(samples: &[f64]) -> f64 {
    if samples.is_empty() {
        0.0
    } else {
        samples.iter().sum::<f64>() / samples.len() as f64
    }
}
