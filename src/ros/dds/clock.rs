//! What a `/clock` sample may do to ROS time (`use_sim_time`).
//!
//! Anyone on the domain can publish `/clock`, and simulators restart, loop (`ros2 bag play
//! -l`) and pause. Taken as it comes, one sample at int32-max seconds silences a node until
//! sim time passes 2^31 s, and a backward jump silences it until sim time catches up. So
//! every sample goes through [`ClockFilter::offer`]:
//! - backward (any amount): accepted as a **new episode** (a simulator restart, a bag
//!   loop); the planner resets its decision grid and inputs;
//! - forward by more than [`FORWARD_JUMP_NS`]: accepted, counted and logged; the planner
//!   re-anchors its decision grid on it;
//! - forward by more than [`IMPLAUSIBLE_NS`], or negative: **rejected** and counted,
//!   unless [`WILD_ACCEPT_AFTER`] such samples in a row agree with each other (then it is
//!   a real, if huge, jump: a switch to another time base).

use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use crate::ros::msgs::Time;

/// \[ns\] A forward step larger than this is a jump (logged, grid re-anchored).
pub const FORWARD_JUMP_NS: i64 = 10_000_000_000;
/// \[ns\] A forward step larger than this is implausible (rejected).
pub const IMPLAUSIBLE_NS: i64 = 86_400_000_000_000;
/// Consecutive, mutually consistent implausible samples after which they are believed.
pub const WILD_ACCEPT_AFTER: u32 = 10;

/// Counters of clock anomalies (reported on `/diagnostics`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct ClockCounts {
    /// Samples rejected as implausible.
    pub rejected: u64,
    /// Backward jumps (each starts a new episode).
    pub back_jumps: u64,
    /// Forward jumps beyond [`FORWARD_JUMP_NS`].
    pub forward_jumps: u64,
}

/// What [`ClockFilter::offer`] made of a sample.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// The first sample.
    First,
    /// An ordinary step (forward within [`FORWARD_JUMP_NS`], or none).
    Step,
    /// Backward from `from` \[ns\]: a new episode.
    Back { from: i64 },
    /// Forward by `by` \[ns\], beyond [`FORWARD_JUMP_NS`].
    Forward { by: i64 },
    /// Not believed; ROS time stays where it was.
    Rejected,
}

impl Verdict {
    /// Whether ROS time takes the sample.
    pub fn accepted(self) -> bool {
        self != Verdict::Rejected
    }
}

/// The state the checks need: the last accepted time and the current streak of
/// implausible samples.
#[derive(Debug, Clone, Default)]
pub struct ClockFilter {
    last: Option<i64>,
    /// (count, last implausible stamp) of the current streak.
    wild: Option<(u32, i64)>,
    /// Wall time of the last accepted sample.
    last_accepted_at: Option<Instant>,
    pub counts: ClockCounts,
}

impl ClockFilter {
    /// The last accepted time \[ns\].
    pub fn last(&self) -> Option<i64> {
        self.last
    }

    /// When the last sample was accepted (wall clock).
    pub fn last_accepted_at(&self) -> Option<Instant> {
        self.last_accepted_at
    }

    /// Judges the sample `t_ns` (and takes it unless rejected).
    pub fn offer(&mut self, t_ns: i64) -> Verdict {
        let verdict = match self.last {
            _ if t_ns < 0 => Verdict::Rejected,
            None => Verdict::First,
            Some(prev) if t_ns < prev => Verdict::Back { from: prev },
            Some(prev) if t_ns - prev > IMPLAUSIBLE_NS => {
                let streak = match self.wild {
                    Some((n, w)) if (t_ns - w).abs() <= FORWARD_JUMP_NS => n + 1,
                    _ => 1,
                };
                self.wild = Some((streak, t_ns));
                if streak >= WILD_ACCEPT_AFTER {
                    Verdict::Forward { by: t_ns - prev }
                } else {
                    Verdict::Rejected
                }
            }
            Some(prev) if t_ns - prev > FORWARD_JUMP_NS => Verdict::Forward { by: t_ns - prev },
            Some(_) => Verdict::Step,
        };
        match verdict {
            Verdict::Rejected => self.counts.rejected += 1,
            Verdict::Back { .. } => self.counts.back_jumps += 1,
            Verdict::Forward { .. } => self.counts.forward_jumps += 1,
            Verdict::First | Verdict::Step => {}
        }
        if verdict.accepted() {
            self.last = Some(t_ns);
            self.wild = None;
            self.last_accepted_at = Some(Instant::now());
        }
        verdict
    }
}

// ---------------------------------------------------------------------------------------
// The node's clocks: the system one, and the simulated one fed by `/clock`.

/// The system clock in nanoseconds since the epoch (0 if it is before 1970).
pub fn system_time_ns() -> i64 {
    std::time::SystemTime::now()
        .duration_since(std::time::SystemTime::UNIX_EPOCH)
        .ok()
        .and_then(|d| i64::try_from(d.as_nanos()).ok())
        .unwrap_or(0)
}

/// A hook called on every `/clock` message (from the subscription task; keep it short).
pub type ClockHook = Arc<dyn Fn() + Send + Sync>;

/// A simulated-time source fed by `/clock` (`rosgraph_msgs/Clock`), every sample judged
/// by a [`ClockFilter`] (backward = new episode, implausible = rejected; see
/// [`ClockFilter::offer`]).
#[derive(Clone, Default)]
pub struct SimClock {
    state: Arc<Mutex<ClockFilter>>,
    notify: Arc<tokio::sync::Notify>,
    hooks: Arc<Mutex<Vec<ClockHook>>>,
}

impl SimClock {
    /// The latest accepted `/clock` time, if any arrived.
    pub fn now(&self) -> Option<Time> {
        self.state
            .lock()
            .ok()
            .and_then(|g| g.last())
            .map(Time::from_nanos)
    }
    /// Anomaly counters; `back_jumps` is also the episode number.
    pub fn counts(&self) -> ClockCounts {
        self.state.lock().map(|g| g.counts).unwrap_or_default()
    }
    /// How long ago (wall time) the last sample was accepted; None before the first.
    pub fn silent_for(&self) -> Option<Duration> {
        self.state
            .lock()
            .ok()
            .and_then(|g| g.last_accepted_at())
            .map(|at| at.elapsed())
    }
    /// Offers a sample (the subscription task does; public for tests and replays).
    pub fn offer(&self, t: Time) -> Verdict {
        let t_ns = t.to_nanos();
        let (verdict, counts) = match self.state.lock() {
            Ok(mut g) => (g.offer(t_ns), g.counts),
            Err(_) => return Verdict::Rejected,
        };
        let secs = |ns: i64| ns as f64 * 1e-9;
        match verdict {
            Verdict::Back { from } => log::warn!(
                target: "pgame::ros",
                "/clock jumped back from {:.3} s to {:.3} s: a new episode ({} so far)",
                secs(from),
                secs(t_ns),
                counts.back_jumps
            ),
            Verdict::Forward { by } => log::warn!(
                target: "pgame::ros",
                "/clock jumped forward by {:.3} s to {:.3} s",
                secs(by),
                secs(t_ns)
            ),
            Verdict::Rejected if counts.rejected.is_power_of_two() => log::warn!(
                target: "pgame::ros",
                "/clock sample at {:.3} s rejected as implausible ({} so far)",
                secs(t_ns),
                counts.rejected
            ),
            _ => {}
        }
        if verdict.accepted() {
            self.notify.notify_waiters();
            let hooks: Vec<ClockHook> = self.hooks.lock().map(|h| h.clone()).unwrap_or_default();
            for h in hooks {
                h();
            }
        }
        verdict
    }
    /// Calls `hook` on every accepted `/clock` message (lets a plain thread wait for the
    /// clock).
    pub fn on_change(&self, hook: ClockHook) {
        if let Ok(mut h) = self.hooks.lock() {
            h.push(hook);
        }
    }
    /// Waits until a `/clock` message arrives (or returns at once if `timeout` passes).
    pub async fn changed(&self, timeout: Duration) {
        let _ = tokio::time::timeout(timeout, self.notify.notified()).await;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const S: i64 = 1_000_000_000;

    #[test]
    fn steps_jumps_and_wild_samples() {
        let mut f = ClockFilter::default();
        assert_eq!(f.offer(100 * S), Verdict::First);
        assert_eq!(f.offer(100 * S + S / 20), Verdict::Step);
        assert_eq!(f.offer(100 * S + S / 20), Verdict::Step);
        // A simulator restart.
        assert_eq!(
            f.offer(S),
            Verdict::Back {
                from: 100 * S + S / 20
            }
        );
        assert_eq!(f.offer(1000 * S), Verdict::Forward { by: 999 * S });
        // int32-max seconds: rejected, time stays.
        assert_eq!(f.offer(i64::from(i32::MAX) * S), Verdict::Rejected);
        assert_eq!(f.offer(-S), Verdict::Rejected);
        assert_eq!(f.last(), Some(1000 * S));
        assert_eq!(f.offer(1000 * S + S / 20), Verdict::Step);
        assert_eq!(
            f.counts,
            ClockCounts {
                rejected: 2,
                back_jumps: 1,
                forward_jumps: 1
            }
        );
    }

    #[test]
    fn a_persistent_new_time_base_is_believed() {
        let mut f = ClockFilter::default();
        f.offer(100 * S);
        let base = 1_700_000_000 * S;
        for k in 0..WILD_ACCEPT_AFTER - 1 {
            assert_eq!(f.offer(base + i64::from(k) * S / 20), Verdict::Rejected);
        }
        let t = base + i64::from(WILD_ACCEPT_AFTER) * S / 20;
        assert_eq!(f.offer(t), Verdict::Forward { by: t - 100 * S });
        assert_eq!(f.last(), Some(t));
    }

    #[test]
    fn scattered_wild_samples_never_add_up() {
        let mut f = ClockFilter::default();
        f.offer(100 * S);
        for k in 0..3 * WILD_ACCEPT_AFTER {
            // Each one far from the previous one: no streak.
            let wild = (1_000_000 + 100_000 * i64::from(k)) * S;
            assert_eq!(f.offer(wild), Verdict::Rejected);
        }
        assert_eq!(f.last(), Some(100 * S));
    }
}
