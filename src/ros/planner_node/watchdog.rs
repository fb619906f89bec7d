//! The watchdog thread: it covers a solve that does not return. Armed for each solve, it
//! publishes the fallback for the solve's instant when that is not published by the hard
//! deadline, and for every following instant until the solve returns.

use std::sync::{Arc, Condvar, Mutex};
use std::time::{Duration, Instant};

use super::outbox::{Meta, Outbox};
use super::shared::{lock, Shared};
use crate::ros::planner::Planner;

/// A solve in progress, watched: if it has not been published by `hard`, the watchdog
/// publishes the fallback for `t_ns`, then for every following instant until the solve
/// returns.
pub(super) struct Armed {
    pub(super) t_ns: i64,
    pub(super) hard: Instant,
    pub(super) reason: String,
    pub(super) planner: Arc<Planner>,
    pub(super) frame: String,
    pub(super) time_budget: f64,
}

pub(super) struct Watch {
    armed: Mutex<Option<Armed>>,
    cv: Condvar,
}

impl Watch {
    pub(super) fn new() -> Self {
        Self {
            armed: Mutex::new(None),
            cv: Condvar::new(),
        }
    }

    /// Watches the solve of instant `t_ns` that `planner` starts at `trigger`, its output
    /// in `frame`; returns the solve's deadline, `trigger + time_budget`. The hard
    /// deadline adds a grace of half the slack left in the period, at most 0.1 s.
    pub(super) fn arm(
        &self,
        t_ns: i64,
        trigger: Instant,
        planner: &Arc<Planner>,
        frame: &str,
    ) -> Instant {
        let cfg = &planner.cfg;
        let budget = Duration::from_secs_f64(cfg.time_budget);
        let slack = (cfg.decision_period - cfg.time_budget).max(0.0);
        let grace = Duration::from_secs_f64((0.5 * slack).min(0.1));
        let deadline = trigger + budget;
        self.arm_with(Armed {
            t_ns,
            hard: deadline + grace,
            reason: format!(
                "deadline: no solution within the {} s budget (+{:.0} ms grace)",
                cfg.time_budget,
                grace.as_secs_f64() * 1e3
            ),
            planner: Arc::clone(planner),
            frame: frame.to_string(),
            time_budget: cfg.time_budget,
        });
        deadline
    }

    /// Watches `armed`.
    pub(super) fn arm_with(&self, armed: Armed) {
        *lock(&self.armed) = Some(armed);
        self.cv.notify_all();
    }

    /// The solve returned.
    pub(super) fn disarm(&self) {
        *lock(&self.armed) = None;
    }

    /// Wakes the watchdog (to see `stop`).
    pub(super) fn wake(&self) {
        self.cv.notify_all();
    }
}

/// Starts the watchdog thread, one SCHED_FIFO level above the decision thread's
/// `priority` (so that it can interrupt a long solve).
pub(super) fn spawn(
    watch: &Arc<Watch>,
    outbox: &Arc<Mutex<Outbox>>,
    shared: &Arc<Shared>,
    period: Duration,
    priority: i64,
) -> std::io::Result<std::thread::JoinHandle<()>> {
    let (w, o, s) = (Arc::clone(watch), Arc::clone(outbox), Arc::clone(shared));
    std::thread::Builder::new()
        .name("pgame-watchdog".into())
        .spawn(move || {
            // Above the decision thread, so that it can interrupt a long solve.
            super::shared::apply_priority(
                if priority > 0 {
                    (priority + 1).min(99)
                } else {
                    0
                },
                "watchdog",
            );
            watchdog(w, o, s, period)
        })
}

pub(super) fn watchdog(
    watch: Arc<Watch>,
    outbox: Arc<Mutex<Outbox>>,
    shared: Arc<Shared>,
    period: Duration,
) {
    let period_ns = period.as_nanos() as i64;
    let mut g = lock(&watch.armed);
    while !shared.stopped() {
        let wait = match &*g {
            None => Duration::from_millis(100),
            Some(a) => a.hard.saturating_duration_since(Instant::now()),
        };
        if !wait.is_zero() {
            g = match watch.cv.wait_timeout(g, wait) {
                Ok((g, _)) => g,
                Err(p) => p.into_inner().0,
            };
            continue;
        }
        let Some(a) = g.as_mut() else { continue };
        let inputs = lock(&shared.inputs).snapshot();
        let d = a.planner.fallback(inputs.ego.as_ref(), &a.reason);
        let m = Meta {
            overrun: true,
            ..Meta::new(
                a.t_ns,
                a.frame.clone(),
                inputs,
                a.planner.cfg.ego_dims,
                a.time_budget,
            )
        };
        lock(&outbox).publish(d, m);
        // Still solving: cover the next instant too, at the same point of its period.
        a.t_ns += period_ns;
        a.hard += period;
        a.reason = "deadline: the solver is still busy with an earlier decision".into();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ros::planner_node::outbox::testing::{meta, outbox, planner, Recorder};

    #[test]
    fn the_watchdog_covers_a_solve_that_does_not_return() {
        let rec = Recorder::default();
        let out = outbox(&rec);
        let shared = Arc::new(Shared::new(planner()));
        let watch = Arc::new(Watch::new());
        let period = Duration::from_millis(40);
        let dog = {
            let (w, o, s) = (Arc::clone(&watch), Arc::clone(&out), Arc::clone(&shared));
            std::thread::spawn(move || watchdog(w, o, s, period))
        };
        // A "solve" for instant 10 s that takes 200 ms against a 10 ms hard deadline.
        let t0 = 10_000_000_000i64;
        watch.arm_with(Armed {
            t_ns: t0,
            hard: Instant::now() + Duration::from_millis(10),
            reason: "deadline: test".into(),
            planner: shared.planner(),
            frame: "road".into(),
            time_budget: 0.005,
        });
        std::thread::sleep(Duration::from_millis(200));
        watch.disarm();
        // The late answer finds its instant taken.
        assert!(!lock(&out).publish(shared.planner().fallback(None, "late"), meta(t0)));
        shared
            .stop
            .store(true, std::sync::atomic::Ordering::Release);
        watch.wake();
        dog.join().expect("watchdog");
        let got = lock(&rec.0).clone();
        let stamps: Vec<i64> = got.iter().map(|(t, _)| *t).collect();
        // At 10, 50, 90, ... ms: the instant and each one that followed while it "solved".
        assert!(stamps.len() >= 3, "{stamps:?}");
        for (k, t) in stamps.iter().enumerate() {
            assert_eq!(*t, t0 + 40_000_000 * k as i64, "{stamps:?}");
        }
        assert!(got
            .iter()
            .all(|(_, s)| s.fallback && s.fallback_reason.starts_with("deadline")));
        assert_eq!(got[0].1.fallback_reason, "deadline: test");
        assert!(got[1].1.fallback_reason.contains("still busy"));
        assert_eq!(got[2].1.deadline_overruns, 3);
        assert_eq!(got[2].1.decision, 2);
        assert!(got.iter().all(|(_, s)| s.acceleration == -3.0));
    }
}
