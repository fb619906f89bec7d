//! The decision thread: one decision per instant of the grid, as a loop over named steps:
//! wait for the instant (with sim time also: a new episode when `/clock` went back, the
//! fallback while it is silent), let the instant's inputs arrive, take the parameters
//! written since, snapshot the inputs, decide (watched by the watchdog), publish, and
//! schedule the next instant.

use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use super::inputs::{late_inputs, Snapshot};
use super::outbox::{output_frame, Meta, Outbox, Pubs};
use super::shared::{apply_priority, lock, sleep_until_wall, RosClock, Shared};
use super::stats::Stats;
use super::watchdog::Watch;
use super::{control_loop, watchdog};
use crate::ros::dds::clock::{system_time_ns, SimClock};
use crate::ros::dds::params_srv::ParamStore;
use crate::ros::msgs::Time;
use crate::ros::planner::{Decision, Planner, PlannerConfig};

/// What the decision thread is started with.
pub(super) struct LoopCtx {
    pub(super) shared: Arc<Shared>,
    pub(super) store: Arc<ParamStore>,
    pub(super) clock: RosClock,
    pub(super) pubs: Pubs,
    pub(super) use_sim_time: bool,
}

/// A decision and what its solve took.
struct Solved {
    decision: Decision,
    /// \[s\] 0 without a solve (the fallback).
    solve_time: f64,
    /// The solve hit its budget.
    overrun: bool,
}

/// The decision thread's state between instants.
struct DecisionLoop {
    shared: Arc<Shared>,
    store: Arc<ParamStore>,
    clock: RosClock,
    use_sim_time: bool,
    outbox: Arc<Mutex<Outbox>>,
    watch: Arc<Watch>,
    /// The planner in effect (its `cfg` the parameters in effect).
    planner: Arc<Planner>,
    /// The parameter generation in effect.
    generation: u64,
    /// The grid, fixed at start (`decision_period` and `spin_before` are read-only).
    period: Duration,
    period_ns: i64,
    spin_ns: i64,
    /// \[s\] how late the thread woke after each instant (system clock).
    wake_late: Vec<f64>,
    /// The next decision instant (ns of ROS time); None: the grid starts at the next time.
    next_ns: Option<i64>,
    /// Sim time: the episode (backward jumps of `/clock` so far).
    episode: u64,
    /// Sim time: when the next clock-silence fallback is due.
    silence_next: Option<Instant>,
}

/// Runs the decision thread (and starts the watchdog and control threads) until stop;
/// returns the statistics and the parameters in effect at the end.
pub(super) fn decision_loop(ctx: LoopCtx) -> (Stats, PlannerConfig) {
    let LoopCtx {
        shared,
        store,
        clock,
        pubs,
        use_sim_time,
    } = ctx;
    let planner = shared.planner();
    let priority = planner.cfg.thread_priority;
    apply_priority(priority, "decision");
    let period = Duration::from_secs_f64(planner.cfg.decision_period);
    let outbox = Arc::new(Mutex::new(Outbox::new(Box::new(pubs), use_sim_time)));
    let watch = Arc::new(Watch::new());
    let watchdog_thread = watchdog::spawn(&watch, &outbox, &shared, period, priority);
    if let Err(e) = &watchdog_thread {
        log::error!(target: "pgame::planner", "cannot start the watchdog thread: {e}; overruns are published late");
    }
    let control_thread = control_loop::spawn(&outbox, &shared, &clock, priority);
    if let Err(e) = &control_thread {
        log::error!(target: "pgame::planner", "cannot start the control thread: {e}; commands only at decisions");
    }
    let mut l = DecisionLoop {
        generation: store.generation(),
        episode: match &clock {
            RosClock::Sim(c) => c.counts().back_jumps,
            RosClock::System => 0,
        },
        shared: Arc::clone(&shared),
        store,
        clock,
        use_sim_time,
        outbox: Arc::clone(&outbox),
        watch: Arc::clone(&watch),
        period,
        period_ns: (planner.cfg.decision_period * 1e9).round() as i64,
        spin_ns: (planner.cfg.spin_before * 1e9).round() as i64,
        planner,
        wake_late: Vec::new(),
        next_ns: None,
        silence_next: None,
    };
    while let Some(t_ns) = l.wait_for_instant() {
        let late = l.wait_for_inputs_of(t_ns);
        let trigger = Instant::now();
        l.take_new_parameters();
        let (inputs, unusable) = l.snapshot(t_ns);
        let frame = output_frame(&l.planner.cfg, inputs.ego.as_ref());
        let solved = l.decide(t_ns, trigger, &inputs, unusable, &frame);
        let last_stamp = l.publish(t_ns, frame, trigger, solved, inputs, late);
        l.schedule_after(t_ns, last_stamp);
    }
    let (planner, wake_late) = (Arc::clone(&l.planner), std::mem::take(&mut l.wake_late));
    drop(l);
    watch.wake();
    if let Ok(h) = watchdog_thread {
        let _ = h.join();
    }
    shared.notify();
    if let Ok(h) = control_thread {
        let _ = h.join();
    }
    let mut stats = match Arc::try_unwrap(outbox) {
        Ok(m) => m.into_inner().map(|o| o.stats).unwrap_or_default(),
        Err(shared_outbox) => std::mem::take(&mut lock(&shared_outbox).stats),
    };
    stats.wake_late = wake_late;
    (stats, planner.cfg.clone())
}

impl DecisionLoop {
    /// Waits for the next decision instant of ROS time; None on stop.
    fn wait_for_instant(&mut self) -> Option<i64> {
        match self.clock.clone() {
            RosClock::System => {
                let next = *self.next_ns.get_or_insert_with(system_time_ns);
                let late = sleep_until_wall(next, self.spin_ns, &self.shared.stop)?;
                self.wake_late.push(late);
                Some(next)
            }
            RosClock::Sim(c) => self.wait_for_sim_instant(&c),
        }
    }

    /// Sim time: waits until `/clock` reaches the next instant, starting a new episode when
    /// it went back and publishing the fallback while it is silent.
    fn wait_for_sim_instant(&mut self, c: &SimClock) -> Option<i64> {
        let shared = Arc::clone(&self.shared);
        let mut g = lock(&shared.inputs);
        loop {
            if shared.stopped() {
                return None;
            }
            // ROS time went back (a simulator restart, a bag loop): a new episode.
            let back_jumps = c.counts().back_jumps;
            if back_jumps != self.episode {
                g.forget_scene();
                drop(g);
                self.start_episode(back_jumps);
                g = lock(&shared.inputs);
                continue;
            }
            if let Some(t) = c.now().map(Time::to_nanos).and_then(|now| self.due(now)) {
                return Some(t);
            }
            if let Some(silent) = self.clock_silence_due(c) {
                drop(g);
                self.publish_clock_silence(c, silent);
                g = lock(&shared.inputs);
                continue;
            }
            g = shared.wait(g, Duration::from_millis(50));
        }
    }

    /// A new episode of ROS time (`back_jumps` so far): grid, outbox stamps, tracks and
    /// beliefs start again (the caller forgot the inputs).
    fn start_episode(&mut self, back_jumps: u64) {
        self.episode = back_jumps;
        self.next_ns = None;
        lock(&self.outbox).new_episode();
        // The tracks of the old episode would be read as absurd motion.
        self.shared.planner().reset_episode();
        log::warn!(
            target: "pgame::planner",
            "new episode (ROS time went back): decision grid, inputs, tracks and beliefs reset"
        );
    }

    /// Sim time: the instant due at `now`, if one is. Decisions are on multiples of the
    /// period; when whole periods passed at once (a forward jump, a stall), the grid starts
    /// again at now, not at instants long past.
    fn due(&mut self, now: i64) -> Option<i64> {
        let period_ns = self.period_ns;
        let next = *self
            .next_ns
            .get_or_insert(now.div_euclid(period_ns) * period_ns);
        if now >= next + period_ns {
            let anchored = now.div_euclid(period_ns) * period_ns;
            log::warn!(
                target: "pgame::planner",
                "ROS time is {:.3} s past the next decision instant: decision grid re-anchored at {:.3} s",
                (now - next) as f64 * 1e-9,
                anchored as f64 * 1e-9
            );
            return Some(anchored);
        }
        (now >= next).then_some(next)
    }

    /// Sim time: how long `/clock` has been silent, when that is over `state_timeout` of
    /// wall time and a clock-silence fallback is due (once per decision period of wall time,
    /// until the clock returns).
    fn clock_silence_due(&mut self, c: &SimClock) -> Option<Duration> {
        match c.silent_for() {
            Some(silent) if silent.as_secs_f64() > self.planner.cfg.state_timeout => {
                if self.silence_next.is_none_or(|at| Instant::now() >= at) {
                    self.silence_next = Some(Instant::now() + self.period);
                    return Some(silent);
                }
            }
            _ => self.silence_next = None,
        }
        None
    }

    /// Publishes the stale fallback while `/clock` is silent: stamped with the time the
    /// clock is stuck at, the reason saying so.
    fn publish_clock_silence(&self, clock: &SimClock, silent: Duration) {
        let Some(stuck) = clock.now().map(Time::to_nanos) else {
            return;
        };
        let cfg = &self.planner.cfg;
        let inputs = lock(&self.shared.inputs).snapshot();
        let frame = output_frame(cfg, inputs.ego.as_ref());
        let reason = format!(
            "/clock silent for {:.2} s (ROS time stuck at {:.3} s)",
            silent.as_secs_f64(),
            stuck as f64 * 1e-9
        );
        let d = self.shared.planner().fallback(inputs.ego.as_ref(), &reason);
        let m = Meta {
            clock: clock.counts(),
            ..Meta::new(stuck, frame, inputs, cfg.ego_dims, cfg.time_budget)
        };
        lock(&self.outbox).publish_regardless(d, m);
    }

    /// In sim time the states for instant `t_ns` may trail the clock on other topics: waits
    /// (at most `time_budget` of wall time) until every input has its sample of the instant,
    /// so that the decision does not depend on which topic's sample came first. Returns the
    /// inputs whose sample had not come when the wait ended (`"ego"`, `"objects"`).
    fn wait_for_inputs_of(&self, t_ns: i64) -> Vec<String> {
        if !self.use_sim_time {
            return Vec::new();
        }
        let deadline = Instant::now() + Duration::from_secs_f64(self.planner.cfg.time_budget);
        let mut g = lock(&self.shared.inputs);
        loop {
            let late = late_inputs(&g, t_ns);
            let left = deadline.saturating_duration_since(Instant::now());
            if late.is_empty() || left.is_zero() || self.shared.stopped() {
                if !late.is_empty() {
                    log::warn!(
                        target: "pgame::planner",
                        "decision at {:.3} s: no sample of this instant from {} after {} s; decided on the newest there was",
                        t_ns as f64 * 1e-9,
                        late.join(", "),
                        self.planner.cfg.time_budget
                    );
                }
                return late;
            }
            g = self.shared.wait(g, left);
        }
    }

    /// Parameters written since the last decision take effect now (all or none: a set the
    /// planner refuses leaves the running one in place).
    fn take_new_parameters(&mut self) {
        let gen = self.store.generation();
        if gen == self.generation {
            return;
        }
        self.generation = gen;
        match PlannerConfig::from_params(&self.store.snapshot())
            .and_then(|c| self.planner.reconfigure(c))
        {
            Ok(p) => {
                self.planner = Arc::new(p);
                *lock(&self.shared.planner) = Arc::clone(&self.planner);
                log::info!(target: "pgame::planner", "new parameters in effect (solver {})", self.planner.solver_name());
            }
            Err(e) => log::error!(target: "pgame::planner", "parameters not applied: {e}"),
        }
    }

    /// The inputs for instant `t_ns`, and why they cannot be planned from (if so).
    fn snapshot(&self, t_ns: i64) -> (Snapshot, Option<String>) {
        let timeout_ns = (self.planner.cfg.state_timeout * 1e9).round() as i64;
        let inp = lock(&self.shared.inputs);
        (inp.snapshot(), inp.unusable(t_ns, timeout_ns))
    }

    /// Decides instant `t_ns` within the budget, on this thread; the watchdog covers an
    /// overrun. Unusable inputs give the fallback without a solve.
    fn decide(
        &self,
        t_ns: i64,
        trigger: Instant,
        inputs: &Snapshot,
        unusable: Option<String>,
        frame: &str,
    ) -> Solved {
        let planner = &self.planner;
        let fallback = |decision| Solved {
            decision,
            solve_time: 0.0,
            overrun: false,
        };
        let e = match (&unusable, &inputs.ego) {
            (Some(why), _) => return fallback(planner.fallback(inputs.ego.as_ref(), why)),
            (None, None) => return fallback(planner.fallback(None, "ego state never received")),
            (None, Some(e)) => e,
        };
        let deadline = self.watch.arm(t_ns, trigger, planner, frame);
        let started = Instant::now();
        let r = planner.decide(e, &inputs.traffic, t_ns as f64 * 1e-9, Some(deadline));
        let solve_time = started.elapsed().as_secs_f64();
        self.watch.disarm();
        match r {
            Ok(d) => Solved {
                overrun: d.status.budget_exceeded,
                decision: d,
                solve_time,
            },
            Err(err) => Solved {
                decision: planner.fallback(Some(e), &format!("no decision: {err}")),
                solve_time,
                overrun: false,
            },
        }
    }

    /// Publishes the decision of instant `t_ns` unless the watchdog already did; returns
    /// the stamp of the last published decision.
    fn publish(
        &self,
        t_ns: i64,
        frame: String,
        trigger: Instant,
        solved: Solved,
        inputs: Snapshot,
        late_inputs: Vec<String>,
    ) -> i64 {
        let cfg = &self.planner.cfg;
        let meta = Meta {
            solve_time: solved.solve_time,
            overrun: solved.overrun,
            trigger: Some(trigger),
            clock: self.clock.counts(),
            late_inputs,
            ..Meta::new(t_ns, frame, inputs, cfg.ego_dims, cfg.time_budget)
        };
        let mut out = lock(&self.outbox);
        if !out.publish(solved.decision, meta) {
            log::warn!(
                target: "pgame::planner",
                "a solve returned after {:.0} ms, past its deadline: discarded (the fallback went out)",
                solved.solve_time * 1e3
            );
        }
        out.last_stamp.unwrap_or(t_ns)
    }

    /// Schedules the next decision after the last published one; instants already missed
    /// are skipped.
    fn schedule_after(&mut self, t_ns: i64, last_stamp: i64) {
        let period_ns = self.period_ns;
        let mut next = t_ns.max(last_stamp) + period_ns;
        if let Some(now) = self.clock.now_ns() {
            if now >= next + period_ns {
                let missed = (now - next) / period_ns;
                log::warn!(target: "pgame::planner", "{missed} decision instant(s) missed");
                next += missed * period_ns;
            }
        }
        self.next_ns = Some(next);
    }
}
