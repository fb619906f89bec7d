//! The `pgame_planner` node: `/ego/state` + `/traffic/vehicles` in, `/ego/command`,
//! `/planner/status`, `/planner/path` and `/diagnostics` out, one decision every
//! `decision_period` of ROS time (sim time from `/clock` with `use_sim_time`), and between
//! decisions `/ego/command` at `control_rate` (20 Hz): each the decision's acceleration and
//! the pure-pursuit steering on its planned path from the latest `/ego/state`
//! ([`crate::planner::control`]). `/planner/status` and `/planner/path` stay once per
//! decision.
//!
//! # Threads
//! The tokio runtime only moves messages: the spinner, the parameter services and the two
//! subscription tasks, which validate what arrives and store it. Decisions run on a
//! dedicated thread, so that the reactor never delays them:
//! - the decision thread waits for each decision instant on an absolute grid
//!   `t_k = t_0 + k * decision_period` (no drift: a late wake-up never shifts later
//!   instants); with the system clock it sleeps until `spin_before` before the instant and
//!   busy-waits the rest (a sleeping thread wakes late by the timer slack and, on a loaded
//!   machine, by however long the scheduler takes). An instant missed by a whole period or
//!   more is skipped, not made up in a burst (tokio's `MissedTickBehavior::Skip`): a stale
//!   decision is worth nothing.
//! - it solves on the same thread, with the deadline `t_k + time_budget`: the anytime
//!   solvers stop there with the best solution so far (flagged), and it publishes command,
//!   status and diagnostics itself (the DDS write is synchronous). No thread hand-off
//!   lies between the instant and the command.
//! - a watchdog thread covers a solve that does not return: if instant `t_k` is not
//!   published by the deadline plus a grace (half the slack left in the period, at most
//!   0.1 s), it publishes the fallback for it, and for each following instant until the
//!   solve returns; the late answer is then discarded. Each instant is published once.
//!
//! - a control thread publishes the commands between decisions on the grid of the last
//!   published decision (`t_k + j / control_rate`, the decision instants left to the
//!   decision thread; with sim time each tick waits for `/clock` and for the ego state of
//!   its instant). A stale ego state there brakes at `fallback_deceleration`, steering held.
//!
//! # Sim time (`use_sim_time`)
//! `/clock` is read best effort (any publisher's QoS matches) and every sample is judged
//! ([`super::dds::clock`]): a backward jump starts a new episode (grid, inputs and stamps
//! reset), a jump of whole periods re-anchors the grid at the new time, an implausible
//! sample is rejected; while the clock is silent for `state_timeout` of wall time the
//! fallback goes out once per period of wall time, stamped with the time it is stuck at.
//! Inputs that arrive before the first clock count as arriving with it.
//!
//! `thread_priority` > 0 puts the threads under SCHED_FIFO (the watchdog one level above
//! the decision and control threads).

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Condvar, Mutex};
use std::time::{Duration, Instant};

use futures::StreamExt;
use ros2_client::dds::Publisher;

use super::args::USE_SIM_TIME;
use super::dds::clock::{system_time_ns, ClockCounts, SimClock};
use super::dds::logging;
use super::dds::node::RosNode;
use super::dds::params_srv::ParamStore;
use super::msgs::*;
use super::planner::{
    apply_scenario_defaults, Decision, EgoPlan, Planner, PlannerConfig, Rejection, PLANNER_PARAMS,
};

/// Node name.
pub const NODE_NAME: &str = "pgame_planner";

/// ROS time source: the system clock, or `/clock`.
#[derive(Clone)]
enum RosClock {
    System,
    Sim(SimClock),
}

impl RosClock {
    fn now_ns(&self) -> Option<i64> {
        match self {
            RosClock::System => Some(system_time_ns()),
            RosClock::Sim(c) => c.now().map(Time::to_nanos),
        }
    }
}

const KINDS: usize = Rejection::ALL.len();

#[derive(Default)]
struct Inputs {
    ego: Option<(VehicleState, i64)>,
    /// (accepted vehicles, arrival time, header stamp)
    traffic: Option<(Vec<VehicleState>, i64, i64)>,
    rejected: [u64; KINDS],
    ego_rejected: u64,
    /// Why the newest ego state was rejected (cleared by an accepted one): the decision
    /// falls back with this reason rather than planning from the last accepted state.
    ego_rejection: Option<String>,
    last_rejection: String,
    /// An input arrived before the first `/clock` (its arrival time is set to the first
    /// clock's, so that the first decision does not find it "stale" by the whole clock).
    pre_clock: bool,
    /// Who published the current scene (the writer's GID, printed).
    traffic_from: String,
    /// Arrays that did not replace the last good scene (see [`keep_scene`]).
    scenes_kept: u64,
    /// Samples that could not be decoded (both topics).
    undecodable: u64,
}

impl Inputs {
    /// Counts an undecodable sample; logs the 1st, 10th, 100th, ... (a flood of them must
    /// not become a flood of log).
    fn undecodable(&mut self, topic: &str) {
        self.undecodable += 1;
        let digits = self.undecodable.to_string();
        if digits.starts_with('1') && digits[1..].bytes().all(|b| b == b'0') {
            log::warn!(target: "pgame::planner", "undecodable {topic} sample dropped ({} so far)", self.undecodable);
        }
    }
}

/// Whether an incoming `/traffic/vehicles` array must leave the current scene in place
/// (`Some(why)`), given the current scene's (publisher, header stamp): a non-empty array
/// with no acceptable vehicle (rejected whole, or every vehicle invalid) never replaces
/// it; an empty one only from the current scene's publisher (the road really emptied);
/// an array older than the current scene does not either. The kept scene keeps its
/// arrival time: it goes stale, and the fallback follows, if no good one comes.
fn keep_scene(
    current: Option<(&str, i64)>,
    publisher: &str,
    stamp: i64,
    received: usize,
    accepted: usize,
) -> Option<String> {
    let (from, current_stamp) = current?;
    if received > 0 && accepted == 0 {
        return Some(format!(
            "none of the {received} vehicle(s) of the array is acceptable"
        ));
    }
    if received == 0 && from != publisher {
        return Some("an empty array from another publisher than the scene's".into());
    }
    if stamp < current_stamp {
        return Some(format!(
            "stamped {:.3} s, older than the scene's {:.3} s",
            stamp as f64 * 1e-9,
            current_stamp as f64 * 1e-9
        ));
    }
    None
}

impl Inputs {
    fn count(&mut self, r: Rejection, why: String) {
        let n = &mut self.rejected[r.index()];
        *n += 1;
        // Logged, but not flooding: the 1st, 10th, 100th, ... of each kind.
        let digits = n.to_string();
        if digits.starts_with('1') && digits[1..].bytes().all(|b| b == b'0') {
            log::warn!(target: "pgame::planner", "input rejected ({} so far): {why}", r.key());
        }
        self.last_rejection = why;
    }
    fn total_rejected(&self) -> u64 {
        // The ego's rejections are counted per kind in `rejected` as well.
        self.rejected.iter().sum::<u64>()
    }
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    match m.lock() {
        Ok(g) => g,
        Err(p) => p.into_inner(),
    }
}

/// What the subscription tasks and the decision thread share.
struct Shared {
    inputs: Mutex<Inputs>,
    /// Signalled (under `inputs`) when inputs or `/clock` change, or on stop.
    wake: Condvar,
    planner: Mutex<Arc<Planner>>,
    stop: AtomicBool,
}

/// A published decision's plan, as the control loop tracks it.
#[derive(Debug, Clone)]
struct ActivePlan {
    /// Stamp of the decision (ns of ROS time).
    t_ns: i64,
    frame: String,
    plan: EgoPlan,
    /// Steering of the last command sent for it (the rate limit's start).
    steer: f64,
}

impl Shared {
    fn planner(&self) -> Arc<Planner> {
        Arc::clone(&lock(&self.planner))
    }
    fn notify(&self) {
        let _g = lock(&self.inputs);
        self.wake.notify_all();
    }
}

/// Timing samples for the benchmark.
#[derive(Default)]
struct Stats {
    /// \[s\] period between consecutive `/ego/command` publications (wall time).
    periods: Vec<f64>,
    /// \[s\] decision trigger → command published, minus the solve.
    overheads: Vec<f64>,
    /// \[s\] solve times.
    solves: Vec<f64>,
    /// \[s\] how late the decision thread woke after each instant (system clock).
    wake_late: Vec<f64>,
    /// \[s\] period between consecutive `/ego/command` publications of the control loop and
    /// the decisions together (wall time, system clock).
    command_periods: Vec<f64>,
    /// Commands published between decisions.
    control_commands: u64,
    fallbacks: u64,
    decisions: u64,
    budget_exceeded: u64,
}

fn percentile(v: &[f64], q: f64) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    let idx = ((s.len() - 1) as f64 * q).round() as usize;
    s[idx.min(s.len() - 1)]
}

impl Stats {
    fn json(&self, period: f64, control_period: f64) -> serde_json::Value {
        let jitter: Vec<f64> = self.periods.iter().map(|p| (p - period).abs()).collect();
        let command_jitter: Vec<f64> = self
            .command_periods
            .iter()
            .map(|p| (p - control_period).abs())
            .collect();
        let over = |limit: f64| jitter.iter().filter(|j| **j > limit).count();
        serde_json::json!({
            "decisions": self.decisions,
            "fallbacks": self.fallbacks,
            "budget_exceeded": self.budget_exceeded,
            "period_p50_s": percentile(&self.periods, 0.5),
            "jitter_p50_s": percentile(&jitter, 0.5),
            "jitter_p99_s": percentile(&jitter, 0.99),
            "jitter_max_s": percentile(&jitter, 1.0),
            "jitter_over_1ms": over(1e-3),
            "jitter_over_10ms": over(1e-2),
            "overhead_p50_s": percentile(&self.overheads, 0.5),
            "overhead_p99_s": percentile(&self.overheads, 0.99),
            "solve_p50_s": percentile(&self.solves, 0.5),
            "solve_p99_s": percentile(&self.solves, 0.99),
            "solve_max_s": percentile(&self.solves, 1.0),
            "wake_late_p50_s": percentile(&self.wake_late, 0.5),
            "wake_late_p99_s": percentile(&self.wake_late, 0.99),
            "wake_late_max_s": percentile(&self.wake_late, 1.0),
            "control_commands": self.control_commands,
            "command_period_p50_s": percentile(&self.command_periods, 0.5),
            "command_jitter_p50_s": percentile(&command_jitter, 0.5),
            "command_jitter_p99_s": percentile(&command_jitter, 0.99),
            "command_jitter_max_s": percentile(&command_jitter, 1.0),
        })
    }
}

/// Entry point of the binary: `pgame_planner [--ros-args ...]`.
pub fn main_with_args(argv: Vec<String>) -> anyhow::Result<()> {
    let rt = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()?;
    let r = rt.block_on(async move {
        let mut ros = RosNode::create(NODE_NAME, PLANNER_PARAMS, argv)?;
        let store = ros.param_store();
        let mut params = store.snapshot();
        for (name, value) in apply_scenario_defaults(&mut params)? {
            log::info!(target: "pgame::planner", "{name} = {value} (from the scenario)");
        }
        store.replace(params.clone());
        let cfg = PlannerConfig::from_params(&params)?;
        let use_sim_time = params.bool(USE_SIM_TIME)?;
        run(&mut ros, cfg, use_sim_time).await
    });
    logging::quiet_transport();
    rt.shutdown_timeout(Duration::from_millis(300));
    r
}

/// Puts the calling thread under SCHED_FIFO at `priority` (1..=99).
fn set_fifo(priority: i64) -> Result<(), String> {
    let param = libc::sched_param {
        sched_priority: priority.clamp(1, 99) as libc::c_int,
    };
    // SAFETY: pthread_self() is the calling thread's valid handle and `param` is a valid
    // sched_param for the duration of the call.
    let rc = unsafe { libc::pthread_setschedparam(libc::pthread_self(), libc::SCHED_FIFO, &param) };
    if rc == 0 {
        Ok(())
    } else {
        Err(std::io::Error::from_raw_os_error(rc).to_string())
    }
}

fn apply_priority(priority: i64, what: &str) {
    if priority <= 0 {
        return;
    }
    match set_fifo(priority) {
        Ok(()) => {
            log::info!(target: "pgame::planner", "{what} thread: SCHED_FIFO priority {priority}")
        }
        Err(e) => log::warn!(
            target: "pgame::planner",
            "{what} thread: cannot use SCHED_FIFO priority {priority} ({e}); running with normal scheduling"
        ),
    }
}

async fn run(ros: &mut RosNode, cfg: PlannerConfig, use_sim_time: bool) -> anyhow::Result<()> {
    let planner = Arc::new(Planner::new(cfg.clone())?);
    let store = ros.param_store();
    {
        // Live writes get the start-up checks plus "does the planner accept it".
        let base = Arc::clone(&planner);
        store.set_validator(Box::new(move |p| {
            let c = PlannerConfig::from_params(p)?;
            base.reconfigure(c).map(|_| ())
        }));
    }
    let ego_sub = ros.subscription::<VehicleState>("/ego/state")?;
    let traffic_sub = ros.subscription::<VehicleStateArray>("/traffic/vehicles")?;
    let pubs = Pubs {
        cmd: ros.publisher::<AckermannDriveStamped>("/ego/command")?,
        status: ros.publisher::<PlannerStatus>("/planner/status")?,
        diag: ros.publisher::<DiagnosticArray>("/diagnostics")?,
        path: ros.publisher::<Path>("/planner/path")?,
        markers: ros.publisher::<MarkerArray>("/planner/markers")?,
        names: super::dds::discovery::watch(
            &ros.domain_participant(),
            &ros.fully_qualified_name(),
        )?,
    };
    let clock = if use_sim_time {
        RosClock::Sim(ros.sim_clock()?)
    } else {
        RosClock::System
    };
    ros.start()?;
    log::info!(
        target: "pgame::planner",
        "{} ready: {} game, solver {}, decision every {} s ({} time), budget {} s, timeout {} s",
        ros.fully_qualified_name(),
        if planner.is_intersection() { "intersection" } else { "highway" },
        planner.solver_name(),
        cfg.decision_period,
        if use_sim_time { "sim" } else { "system" },
        cfg.time_budget,
        cfg.state_timeout
    );

    let shared = Arc::new(Shared {
        inputs: Mutex::new(Inputs::default()),
        wake: Condvar::new(),
        planner: Mutex::new(Arc::clone(&planner)),
        stop: AtomicBool::new(false),
    });
    if let RosClock::Sim(c) = &clock {
        let s = Arc::clone(&shared);
        let c2 = c.clone();
        c.on_change(Arc::new(move || {
            let mut inp = lock(&s.inputs);
            if inp.pre_clock {
                // The first clock: inputs that came before it arrived "now".
                if let Some(t) = c2.now().map(Time::to_nanos) {
                    if let Some((_, rx)) = inp.ego.as_mut() {
                        *rx = t;
                    }
                    if let Some((_, rx, _)) = inp.traffic.as_mut() {
                        *rx = t;
                    }
                    inp.pre_clock = false;
                }
            }
            s.wake.notify_all();
        }));
    }

    // Ego state reader.
    {
        let shared = Arc::clone(&shared);
        let clock = clock.clone();
        tokio::spawn(async move {
            let stream = ego_sub.async_stream();
            futures::pin_mut!(stream);
            while let Some(m) = stream.next().await {
                let Ok((msg, _)) = m else {
                    lock(&shared.inputs).undecodable("/ego/state");
                    continue;
                };
                let now = clock.now_ns();
                let checked = shared.planner().check(&msg);
                let mut inp = lock(&shared.inputs);
                match checked {
                    Ok(()) => {
                        inp.ego = Some((msg, now.unwrap_or(0)));
                        inp.pre_clock |= now.is_none();
                        inp.ego_rejection = None;
                    }
                    Err((kind, why)) => {
                        inp.rejected[kind.index()] += 1;
                        inp.ego_rejection = Some(why.clone());
                        inp.ego_rejected += 1;
                        if inp.ego_rejected.is_power_of_two() {
                            log::warn!(target: "pgame::planner", "ego state rejected ({} so far): {why}", inp.ego_rejected);
                        }
                        inp.last_rejection = format!("ego: {why}");
                    }
                }
                shared.wake.notify_all();
            }
        });
    }
    // Traffic reader.
    {
        let shared = Arc::clone(&shared);
        let clock = clock.clone();
        tokio::spawn(async move {
            let stream = traffic_sub.async_stream();
            futures::pin_mut!(stream);
            while let Some(m) = stream.next().await {
                let Ok((msg, info)) = m else {
                    lock(&shared.inputs).undecodable("/traffic/vehicles");
                    continue;
                };
                let now = clock.now_ns();
                let planner = shared.planner();
                let ego_id = lock(&shared.inputs).ego.as_ref().map(|(e, _)| e.id);
                let screened = planner.screen(&msg.vehicles, ego_id);
                let publisher = format!("{:?}", info.publisher_gid());
                let stamp = msg.header.stamp.to_nanos();
                let mut inp = lock(&shared.inputs);
                for (r, why) in screened.rejected {
                    inp.count(r, why);
                }
                let current = inp
                    .traffic
                    .as_ref()
                    .map(|(_, _, st)| (inp.traffic_from.as_str(), *st));
                match keep_scene(
                    current,
                    &publisher,
                    stamp,
                    msg.vehicles.len(),
                    screened.accepted.len(),
                ) {
                    None => {
                        // Tracks see every state of an accepted scene at its arrival time
                        // (node clock; none before the first clock sample).
                        if let Some(t) = now {
                            planner.observe(&screened.accepted, t as f64 * 1e-9);
                        }
                        inp.traffic = Some((screened.accepted, now.unwrap_or(0), stamp));
                        inp.traffic_from = publisher;
                        inp.pre_clock |= now.is_none();
                    }
                    Some(why) => {
                        inp.scenes_kept += 1;
                        if inp.scenes_kept.is_power_of_two() {
                            log::warn!(target: "pgame::planner", "/traffic/vehicles: last good scene kept ({} time(s) so far): {why}", inp.scenes_kept);
                        }
                        inp.last_rejection = format!("scene: {why}");
                    }
                }
                shared.wake.notify_all();
            }
        });
    }

    let ctx = LoopCtx {
        shared: Arc::clone(&shared),
        store,
        clock,
        pubs,
        use_sim_time,
    };
    let decisions = std::thread::Builder::new()
        .name("pgame-decide".into())
        .spawn(move || decision_loop(ctx))?;

    let mut sigterm = tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate())?;
    tokio::select! {
        _ = tokio::signal::ctrl_c() => {}
        _ = sigterm.recv() => {}
    }
    super::dds::liveness::shutting_down();
    shared.stop.store(true, Ordering::Release);
    shared.notify();
    let joined = tokio::time::timeout(
        Duration::from_secs(2),
        tokio::task::spawn_blocking(move || decisions.join()),
    )
    .await;
    match joined {
        Ok(r) => {
            let (stats, cfg) = r?.map_err(|_| anyhow::anyhow!("the decision thread panicked"))?;
            finish(&cfg, &stats)
        }
        Err(_) => {
            log::warn!(target: "pgame::planner", "shutting down in the middle of a solve (no statistics written)");
            Ok(())
        }
    }
}

struct Pubs {
    cmd: Publisher<AckermannDriveStamped>,
    status: Publisher<PlannerStatus>,
    diag: Publisher<DiagnosticArray>,
    path: Publisher<Path>,
    markers: Publisher<MarkerArray>,
    /// One name, one node: its status goes with every `/diagnostics`.
    names: super::dds::discovery::NameCheck,
}

/// Where a decision goes: the four topics (a recorder in the tests).
trait Sink: Send {
    /// Publishes the four; returns when the command went out.
    fn send(
        &self,
        cmd: AckermannDriveStamped,
        status: PlannerStatus,
        diag: DiagnosticArray,
        path: Path,
    ) -> Instant;
    /// Publishes a command between decisions; returns when it went out.
    fn send_command(&self, cmd: AckermannDriveStamped) -> Instant;
    /// Publishes the decision's `/planner/markers` (after the four).
    fn send_markers(&self, _markers: MarkerArray) {}
}

impl Sink for Pubs {
    fn send(
        &self,
        cmd: AckermannDriveStamped,
        status: PlannerStatus,
        diag: DiagnosticArray,
        path: Path,
    ) -> Instant {
        // Command first: it is what the vehicle waits for.
        let sent = self.send_command(cmd);
        if let Err(e) = self.status.publish(status) {
            log::warn!(target: "pgame::planner", "/planner/status publish failed: {e:?}");
        }
        if let Err(e) = self.path.publish(path) {
            log::warn!(target: "pgame::planner", "/planner/path publish failed: {e:?}");
        }
        let mut diag = diag;
        diag.status.push(self.names.status());
        if let Err(e) = self.diag.publish(diag) {
            log::warn!(target: "pgame::planner", "/diagnostics publish failed: {e:?}");
        }
        sent
    }

    fn send_command(&self, cmd: AckermannDriveStamped) -> Instant {
        if let Err(e) = self.cmd.publish(cmd) {
            log::warn!(target: "pgame::planner", "/ego/command publish failed: {e:?}");
        }
        Instant::now()
    }

    fn send_markers(&self, markers: MarkerArray) {
        if let Err(e) = self.markers.publish(markers) {
            log::warn!(target: "pgame::planner", "/planner/markers publish failed: {e:?}");
        }
    }
}

/// `nav_msgs/Path` of a plan: one pose per path point, stamped at its planned time.
fn path_message(header: &Header, plan: &EgoPlan) -> Path {
    let t0 = header.stamp.to_nanos();
    Path {
        header: header.clone(),
        poses: plan
            .path
            .iter()
            .map(|p| PoseStamped {
                header: Header {
                    stamp: Time::from_nanos(t0 + (p.t * 1e9).round() as i64),
                    frame_id: header.frame_id.clone(),
                },
                pose: Pose {
                    position: Point {
                        x: p.x,
                        y: p.y,
                        z: 0.0,
                    },
                    orientation: Quaternion::from_yaw(p.heading),
                },
            })
            .collect(),
    }
}

fn command_message(header: Header, c: &super::planner::Command) -> AckermannDriveStamped {
    AckermannDriveStamped {
        header,
        drive: AckermannDrive {
            steering_angle: c.steering_angle as f32,
            steering_angle_velocity: 0.0,
            speed: c.speed as f32,
            acceleration: c.acceleration as f32,
            jerk: 0.0,
        },
    }
}

struct LoopCtx {
    shared: Arc<Shared>,
    store: Arc<ParamStore>,
    clock: RosClock,
    pubs: Pubs,
    use_sim_time: bool,
}

/// What goes with a decision when it is published.
struct Meta {
    t_ns: i64,
    frame: String,
    rejected_total: u64,
    rejected_by: [u64; KINDS],
    last_rejection: String,
    solve_time: f64,
    time_budget: f64,
    /// The solve hit its budget, or no answer came in time.
    overrun: bool,
    /// When the decision thread started on this instant (None: published by the watchdog).
    trigger: Option<Instant>,
    /// `/clock` anomalies so far (sim time).
    clock: ClockCounts,
    /// (scenes kept, undecodable samples) so far.
    kept_undecodable: (u64, u64),
    /// What `/planner/markers` draws besides the status.
    scene: super::markers::Scene,
}

/// The publishing end, shared by the decision thread and the watchdog: each decision
/// instant is published once, by whichever comes first.
struct Outbox {
    sink: Box<dyn Sink>,
    /// Stamp of the last published decision (ns of ROS time).
    last_stamp: Option<i64>,
    decision: u64,
    overruns: u64,
    last_pub: Option<Instant>,
    was_fallback: Option<String>,
    stats: Stats,
    use_sim_time: bool,
    /// The last published plan, which the control loop tracks.
    active: Option<ActivePlan>,
    /// When the last command (decision or control tick) went out.
    last_command: Option<Instant>,
    /// Episodes of ROS time (a backward jump starts one; the control loop follows).
    episode: u64,
}

impl Outbox {
    /// An outbox that has published nothing yet.
    fn new(sink: Box<dyn Sink>, use_sim_time: bool) -> Self {
        Self {
            sink,
            last_stamp: None,
            decision: 0,
            overruns: 0,
            last_pub: None,
            was_fallback: None,
            stats: Stats::default(),
            use_sim_time,
            active: None,
            last_command: None,
            episode: 0,
        }
    }

    /// ROS time went back: stamps start again (the decision counter goes on).
    fn new_episode(&mut self) {
        self.last_stamp = None;
        self.active = None;
        self.episode += 1;
    }

    /// Publishes `d` even if its instant is not after the last published one (the
    /// clock-silence fallback, stamped with the time the clock is stuck at); the grid of
    /// decisions is not moved by it.
    fn publish_regardless(&mut self, d: Decision, m: Meta) -> bool {
        let keep = self.last_stamp.take();
        let published = self.publish(d, m);
        self.last_stamp = keep;
        published
    }

    fn command_sent(&mut self, at: Instant) {
        if let (Some(prev), false) = (self.last_command, self.use_sim_time) {
            self.stats
                .command_periods
                .push(at.duration_since(prev).as_secs_f64());
        }
        self.last_command = Some(at);
    }

    /// Publishes a control-tick command stamped `t_ns` (between decisions).
    fn publish_command(&mut self, t_ns: i64, frame: &str, c: &super::planner::Command) {
        let at = self.sink.send_command(command_message(
            Header::new(Time::from_nanos(t_ns), frame),
            c,
        ));
        self.stats.control_commands += 1;
        self.command_sent(at);
    }

    /// Publishes `d` for instant `m.t_ns` unless that instant is already published;
    /// returns whether it did.
    fn publish(&mut self, mut d: Decision, m: Meta) -> bool {
        if self.last_stamp.is_some_and(|last| m.t_ns <= last) {
            return false;
        }
        self.last_stamp = Some(m.t_ns);
        self.overruns += u64::from(m.overrun);
        let header = Header::new(Time::from_nanos(m.t_ns), &m.frame);
        d.status.header = header.clone();
        d.status.decision = self.decision;
        d.status.solve_time = m.solve_time;
        d.status.time_budget = m.time_budget;
        d.status.rejected_vehicles = m.rejected_total;
        d.status.deadline_overruns = self.overruns;
        let cmd = command_message(header.clone(), &d.command);
        let path = path_message(&header, &d.plan);
        let markers = super::markers::marker_array(&header, &m.scene, &d.status);
        self.active = Some(ActivePlan {
            t_ns: m.t_ns,
            frame: m.frame.clone(),
            plan: d.plan.clone(),
            steer: d.command.steering_angle,
        });
        let fallback = d.status.fallback;
        let budget_exceeded = d.status.budget_exceeded;
        let reason = d.status.fallback_reason.clone();
        let diag = diagnostics(header, &d.status, &m, self.overruns);
        let published = self.sink.send(cmd, d.status, diag, path);
        self.sink.send_markers(markers);
        self.command_sent(published);

        // --- log transitions, keep statistics
        match (&self.was_fallback, fallback) {
            (None, true) => log::error!(target: "pgame::planner", "fallback brake: {reason}"),
            (Some(old), true) if *old != reason => {
                log::error!(target: "pgame::planner", "fallback brake: {reason}")
            }
            (Some(_), false) => log::info!(target: "pgame::planner", "normal planning resumed"),
            _ => {}
        }
        let st = &mut self.stats;
        if budget_exceeded && (st.budget_exceeded + 1).is_power_of_two() {
            log::warn!(
                target: "pgame::planner",
                "solve hit the {} s budget: published the best solution found so far ({} time(s) so far)",
                m.time_budget,
                st.budget_exceeded + 1
            );
        }
        self.was_fallback = fallback.then_some(reason);
        st.decisions += 1;
        st.fallbacks += u64::from(fallback);
        st.budget_exceeded += u64::from(budget_exceeded);
        if let (false, Some(trigger)) = (fallback, m.trigger) {
            st.solves.push(m.solve_time);
            st.overheads
                .push((published.duration_since(trigger).as_secs_f64() - m.solve_time).max(0.0));
        }
        if let Some(prev) = self.last_pub {
            if !self.use_sim_time {
                st.periods
                    .push(published.duration_since(prev).as_secs_f64());
            }
        }
        self.last_pub = Some(published);
        self.decision += 1;
        true
    }
}

/// A solve in progress, watched: if it has not been published by `hard`, the watchdog
/// publishes the fallback for `t_ns`, then for every following instant until the solve
/// returns.
struct Armed {
    t_ns: i64,
    hard: Instant,
    reason: String,
    planner: Arc<Planner>,
    frame: String,
    time_budget: f64,
}

struct Watch {
    armed: Mutex<Option<Armed>>,
    cv: Condvar,
}

fn watchdog(watch: Arc<Watch>, outbox: Arc<Mutex<Outbox>>, shared: Arc<Shared>, period: Duration) {
    let period_ns = period.as_nanos() as i64;
    let mut g = lock(&watch.armed);
    while !shared.stop.load(Ordering::Acquire) {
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
        let (ego, others, rejected_total, rejected_by, last_rejection, kept_undecodable) = {
            let inp = lock(&shared.inputs);
            (
                inp.ego.as_ref().map(|(e, _)| e.clone()),
                inp.traffic
                    .as_ref()
                    .map(|(t, _, _)| t.clone())
                    .unwrap_or_default(),
                inp.total_rejected(),
                inp.rejected,
                inp.last_rejection.clone(),
                (inp.scenes_kept, inp.undecodable),
            )
        };
        let d = a.planner.fallback(ego.as_ref(), &a.reason);
        let m = Meta {
            t_ns: a.t_ns,
            frame: a.frame.clone(),
            rejected_total,
            rejected_by,
            last_rejection,
            solve_time: 0.0,
            time_budget: a.time_budget,
            overrun: true,
            trigger: None,
            clock: ClockCounts::default(),
            kept_undecodable,
            scene: super::markers::Scene {
                ego,
                ego_dims: a.planner.cfg.ego_dims,
                others,
            },
        };
        lock(&outbox).publish(d, m);
        // Still solving: cover the next instant too, at the same point of its period.
        a.t_ns += period_ns;
        a.hard += period;
        a.reason = "deadline: the solver is still busy with an earlier decision".into();
    }
}

/// Publishes the stale fallback while `/clock` is silent (sim time): stamped with the time
/// the clock is stuck at, the reason saying so.
fn publish_clock_silence(
    shared: &Shared,
    outbox: &Mutex<Outbox>,
    clock: &SimClock,
    cfg: &PlannerConfig,
    silent: Duration,
) {
    let Some(stuck) = clock.now().map(Time::to_nanos) else {
        return;
    };
    let (ego, others, rejected_total, rejected_by, last_rejection, kept_undecodable) = {
        let inp = lock(&shared.inputs);
        (
            inp.ego.as_ref().map(|(e, _)| e.clone()),
            inp.traffic
                .as_ref()
                .map(|(t, _, _)| t.clone())
                .unwrap_or_default(),
            inp.total_rejected(),
            inp.rejected,
            inp.last_rejection.clone(),
            (inp.scenes_kept, inp.undecodable),
        )
    };
    let frame = output_frame(cfg, ego.as_ref());
    let reason = format!(
        "/clock silent for {:.2} s (ROS time stuck at {:.3} s)",
        silent.as_secs_f64(),
        stuck as f64 * 1e-9
    );
    let d = shared.planner().fallback(ego.as_ref(), &reason);
    let m = Meta {
        t_ns: stuck,
        frame,
        rejected_total,
        rejected_by,
        last_rejection,
        solve_time: 0.0,
        time_budget: cfg.time_budget,
        overrun: false,
        trigger: None,
        clock: clock.counts(),
        kept_undecodable,
        scene: super::markers::Scene {
            ego,
            ego_dims: cfg.ego_dims,
            others,
        },
    };
    lock(outbox).publish_regardless(d, m);
}

/// Waits (on the system clock) until `target_ns`: sleeps in slices of at most 50 ms until
/// `spin_ns` before it, then spins. Returns how late it is at return \[s\], or None on stop.
fn sleep_until_wall(target_ns: i64, spin_ns: i64, stop: &AtomicBool) -> Option<f64> {
    loop {
        if stop.load(Ordering::Acquire) {
            return None;
        }
        let now = system_time_ns();
        let left = target_ns - now;
        if left <= 0 {
            return Some(-left as f64 * 1e-9);
        }
        if left > spin_ns {
            let nap = (left - spin_ns).min(50_000_000);
            std::thread::sleep(Duration::from_nanos(nap as u64));
        }
        // Else busy-wait by reading the clock again. Not `std::hint::spin_loop()`: in a
        // virtual machine a tight PAUSE loop makes the hypervisor deschedule the vCPU
        // (pause-loop exiting), which measured tens of milliseconds late here.
    }
}

/// The control loop: between decisions, a command every control period on the grid of the
/// last published decision (`t_k + j / control_rate`; the decision instants themselves are
/// the decision thread's), each from the latest `/ego/state`: the tracking law's steering
/// on the decision's path, the decision's acceleration. With `use_sim_time` the ticks follow
/// `/clock` and each waits (briefly) for the ego state of its instant, as decisions do.
fn control_loop(shared: Arc<Shared>, outbox: Arc<Mutex<Outbox>>, clock: RosClock) {
    let cfg = shared.planner().cfg.clone();
    let ctrl_ns = (1e9 / cfg.control_rate).round() as i64;
    let ctrl_dt = ctrl_ns as f64 * 1e-9;
    let per_decision = (cfg.control_rate * cfg.decision_period).round().max(1.0) as i64;
    let spin_ns = (cfg.spin_before * 1e9).round() as i64;
    let mut current: Option<i64> = None;
    let mut j: i64 = 1;
    // Stamp of the last command sent: stamps only increase (a late decision's plan starts
    // after the ticks already sent with the previous one).
    let mut last_sent = i64::MIN;
    let mut episode = 0;
    while !shared.stop.load(Ordering::Acquire) {
        let (active, now_episode) = {
            let out = lock(&outbox);
            (out.active.clone(), out.episode)
        };
        if now_episode != episode {
            // ROS time went back: the stamps of the old episode mean nothing now.
            episode = now_episode;
            last_sent = i64::MIN;
            current = None;
        }
        let Some(active) = active else {
            let g = lock(&shared.inputs);
            drop(shared.wake.wait_timeout(g, Duration::from_millis(10)));
            continue;
        };
        if current != Some(active.t_ns) {
            current = Some(active.t_ns);
            j = 1;
        }
        // Ticks already passed (a late wake-up, a clock jump) are skipped, not made up.
        if let Some(now) = clock.now_ns() {
            let due = (now - active.t_ns).div_euclid(ctrl_ns);
            if due > j {
                j = due;
            }
        }
        if active.t_ns + j * ctrl_ns <= last_sent {
            j = (last_sent - active.t_ns).div_euclid(ctrl_ns) + 1;
        }
        if j % per_decision == 0 {
            // A decision instant: the decision thread publishes it. Wait for it (or for the
            // next tick, when it is late).
            j += 1;
        }
        let tick = active.t_ns + j * ctrl_ns;
        let superseded = |o: &Outbox| o.active.as_ref().is_some_and(|a| a.t_ns != active.t_ns);
        match &clock {
            RosClock::System => {
                if sleep_until_wall(tick, spin_ns, &shared.stop).is_none() {
                    break;
                }
            }
            RosClock::Sim(c) => {
                loop {
                    if shared.stop.load(Ordering::Acquire) {
                        return;
                    }
                    if c.now().is_some_and(|t| t.to_nanos() >= tick) || superseded(&lock(&outbox)) {
                        break;
                    }
                    let g = lock(&shared.inputs);
                    drop(shared.wake.wait_timeout(g, Duration::from_millis(20)));
                }
                if superseded(&lock(&outbox)) {
                    continue;
                }
                // The states of this instant may trail the clock on another topic.
                let deadline = Instant::now() + Duration::from_millis(200);
                let mut g = lock(&shared.inputs);
                while g
                    .ego
                    .as_ref()
                    .is_none_or(|(e, _)| e.header.stamp.to_nanos() < tick)
                {
                    let left = deadline.saturating_duration_since(Instant::now());
                    if left.is_zero() || shared.stop.load(Ordering::Acquire) {
                        break;
                    }
                    g = match shared.wake.wait_timeout(g, left) {
                        Ok((g, _)) => g,
                        Err(p) => p.into_inner().0,
                    };
                }
            }
        }
        let planner = shared.planner();
        let (ego, fresh) = {
            let inp = lock(&shared.inputs);
            let timeout_ns = (planner.cfg.state_timeout * 1e9).round() as i64;
            match &inp.ego {
                Some((e, rx)) => (Some(e.clone()), tick - rx <= timeout_ns),
                None => (None, false),
            }
        };
        let command = ego.as_ref().and_then(|e| {
            let mut c = planner.control_command(&active.plan, e, active.steer, ctrl_dt)?;
            if !fresh {
                // A stale state: brake, steering held (the decision's fallback follows).
                c.acceleration = -planner.cfg.fallback_deceleration;
                c.steering_angle = active.steer;
            }
            Some(c)
        });
        let mut out = lock(&outbox);
        if !superseded(&out) {
            if let Some(c) = command {
                out.publish_command(tick, &active.frame, &c);
                last_sent = tick;
                if let Some(a) = out.active.as_mut() {
                    a.steer = c.steering_angle;
                }
            }
            j += 1;
        }
    }
}

fn decision_loop(ctx: LoopCtx) -> (Stats, PlannerConfig) {
    let LoopCtx {
        shared,
        store,
        clock,
        pubs,
        use_sim_time,
    } = ctx;
    let mut planner = shared.planner();
    let mut cfg = planner.cfg.clone();
    let priority = cfg.thread_priority;
    apply_priority(priority, "decision");
    let period = Duration::from_secs_f64(cfg.decision_period);
    let period_ns = (cfg.decision_period * 1e9).round() as i64;
    let spin_ns = (cfg.spin_before * 1e9).round() as i64;
    let outbox = Arc::new(Mutex::new(Outbox::new(Box::new(pubs), use_sim_time)));
    let watch = Arc::new(Watch {
        armed: Mutex::new(None),
        cv: Condvar::new(),
    });
    let watchdog_thread = {
        let (w, o, s) = (Arc::clone(&watch), Arc::clone(&outbox), Arc::clone(&shared));
        std::thread::Builder::new()
            .name("pgame-watchdog".into())
            .spawn(move || {
                // Above the decision thread, so that it can interrupt a long solve.
                apply_priority(
                    if priority > 0 {
                        (priority + 1).min(99)
                    } else {
                        0
                    },
                    "watchdog",
                );
                watchdog(w, o, s, period)
            })
    };
    if let Err(e) = &watchdog_thread {
        log::error!(target: "pgame::planner", "cannot start the watchdog thread: {e}; overruns are published late");
    }
    let control_thread = {
        let (o, s, c) = (Arc::clone(&outbox), Arc::clone(&shared), clock.clone());
        std::thread::Builder::new()
            .name("pgame-control".into())
            .spawn(move || {
                apply_priority(priority, "control");
                control_loop(s, o, c)
            })
    };
    if let Err(e) = &control_thread {
        log::error!(target: "pgame::planner", "cannot start the control thread: {e}; commands only at decisions");
    }
    let mut generation = store.generation();
    let mut wake_late = Vec::new();
    let mut next_ns: Option<i64> = None;
    // Sim time: the episode (backward jumps of /clock so far) and when the next
    // clock-silence fallback is due.
    let mut episode = match &clock {
        RosClock::Sim(c) => c.counts().back_jumps,
        RosClock::System => 0,
    };
    let mut silence_next: Option<Instant> = None;

    loop {
        // --- wait for the decision instant (ROS time)
        let t_ns = match &clock {
            RosClock::System => {
                let next = *next_ns.get_or_insert_with(system_time_ns);
                match sleep_until_wall(next, spin_ns, &shared.stop) {
                    Some(late) => {
                        wake_late.push(late);
                        next
                    }
                    None => break,
                }
            }
            RosClock::Sim(c) => {
                let mut g = lock(&shared.inputs);
                let t = loop {
                    if shared.stop.load(Ordering::Acquire) {
                        break None;
                    }
                    // ROS time went back (a simulator restart, a bag loop): a new episode.
                    let back_jumps = c.counts().back_jumps;
                    if back_jumps != episode {
                        episode = back_jumps;
                        next_ns = None;
                        g.ego = None;
                        g.traffic = None;
                        drop(g);
                        lock(&outbox).new_episode();
                        // The tracks of the old episode would be read as absurd motion.
                        shared.planner().reset_episode();
                        log::warn!(
                            target: "pgame::planner",
                            "new episode (ROS time went back): decision grid, inputs, tracks and beliefs reset"
                        );
                        g = lock(&shared.inputs);
                        continue;
                    }
                    if let Some(now) = c.now().map(Time::to_nanos) {
                        // Sim time: decisions on multiples of the period.
                        let next = *next_ns.get_or_insert(now.div_euclid(period_ns) * period_ns);
                        if now >= next + period_ns {
                            // Whole periods at once (a forward jump, a stall): the grid
                            // starts again at now, not at instants long past.
                            let anchored = now.div_euclid(period_ns) * period_ns;
                            log::warn!(
                                target: "pgame::planner",
                                "ROS time is {:.3} s past the next decision instant: decision grid re-anchored at {:.3} s",
                                (now - next) as f64 * 1e-9,
                                anchored as f64 * 1e-9
                            );
                            break Some(anchored);
                        }
                        if now >= next {
                            break Some(next);
                        }
                    }
                    // The clock silent for state_timeout of wall time: the stale fallback,
                    // once per decision period of wall time, until it returns.
                    match c.silent_for() {
                        Some(silent) if silent.as_secs_f64() > cfg.state_timeout => {
                            if silence_next.is_none_or(|at| Instant::now() >= at) {
                                silence_next = Some(Instant::now() + period);
                                drop(g);
                                publish_clock_silence(&shared, &outbox, c, &cfg, silent);
                                g = lock(&shared.inputs);
                                continue;
                            }
                        }
                        _ => silence_next = None,
                    }
                    g = match shared.wake.wait_timeout(g, Duration::from_millis(50)) {
                        Ok((g, _)) => g,
                        Err(p) => p.into_inner().0,
                    };
                };
                drop(g);
                match t {
                    Some(t) => t,
                    None => break,
                }
            }
        };
        // In sim time the states for this instant may trail the clock on another topic:
        // give them a moment (bounded by the budget) to arrive.
        if use_sim_time {
            let deadline = Instant::now() + Duration::from_secs_f64(cfg.time_budget);
            let mut g = lock(&shared.inputs);
            loop {
                let fresh = g
                    .ego
                    .as_ref()
                    .is_some_and(|(e, _)| e.header.stamp.to_nanos() >= t_ns)
                    && g.traffic.as_ref().is_some_and(|(_, _, st)| *st >= t_ns);
                let left = deadline.saturating_duration_since(Instant::now());
                if fresh || left.is_zero() || shared.stop.load(Ordering::Acquire) {
                    break;
                }
                g = match shared.wake.wait_timeout(g, left) {
                    Ok((g, _)) => g,
                    Err(p) => p.into_inner().0,
                };
            }
        }
        let trigger = Instant::now();

        // --- parameters written since the last decision take effect now
        let gen = store.generation();
        if gen != generation {
            generation = gen;
            match PlannerConfig::from_params(&store.snapshot()).and_then(|c| planner.reconfigure(c))
            {
                Ok(p) => {
                    planner = Arc::new(p);
                    cfg = planner.cfg.clone();
                    *lock(&shared.planner) = Arc::clone(&planner);
                    log::info!(target: "pgame::planner", "new parameters in effect (solver {})", planner.solver_name());
                }
                Err(e) => log::error!(target: "pgame::planner", "parameters not applied: {e}"),
            }
        }
        let timeout_ns = (cfg.state_timeout * 1e9).round() as i64;

        // --- snapshot inputs and check freshness
        let (
            ego,
            traffic,
            stale_reason,
            rejected_total,
            rejected_by,
            last_rejection,
            kept_undecodable,
        ) = {
            let inp = lock(&shared.inputs);
            let age = |rx: i64| (t_ns - rx) as f64 * 1e-9;
            let stale_reason = match (&inp.ego, &inp.traffic) {
                _ if inp.ego_rejection.is_some() => inp
                    .ego_rejection
                    .as_ref()
                    .map(|why| format!("ego state rejected: {why}")),
                (None, _) => Some("ego state never received".to_string()),
                (_, None) => Some("traffic never received".to_string()),
                (Some((_, e)), _) if t_ns - e > timeout_ns => {
                    Some(format!("ego state stale ({:.2} s old)", age(*e)))
                }
                (_, Some((_, tr, _))) if t_ns - tr > timeout_ns => {
                    Some(format!("traffic stale ({:.2} s old)", age(*tr)))
                }
                _ => None,
            };
            (
                inp.ego.as_ref().map(|(e, _)| e.clone()),
                inp.traffic
                    .as_ref()
                    .map(|(t, _, _)| t.clone())
                    .unwrap_or_default(),
                stale_reason,
                inp.total_rejected(),
                inp.rejected,
                inp.last_rejection.clone(),
                (inp.scenes_kept, inp.undecodable),
            )
        };
        let frame = output_frame(&cfg, ego.as_ref());

        // --- decide within the budget, on this thread; the watchdog covers an overrun
        let mut solve_time = 0.0;
        let mut overrun = false;
        let d: Decision = match (&stale_reason, &ego) {
            (Some(why), _) => planner.fallback(ego.as_ref(), why),
            (None, None) => planner.fallback(None, "ego state never received"),
            (None, Some(e)) => {
                let budget = Duration::from_secs_f64(cfg.time_budget);
                let slack = (cfg.decision_period - cfg.time_budget).max(0.0);
                let grace = Duration::from_secs_f64((0.5 * slack).min(0.1));
                let deadline = trigger + budget;
                *lock(&watch.armed) = Some(Armed {
                    t_ns,
                    hard: deadline + grace,
                    reason: format!(
                        "deadline: no solution within the {} s budget (+{:.0} ms grace)",
                        cfg.time_budget,
                        grace.as_secs_f64() * 1e3
                    ),
                    planner: Arc::clone(&planner),
                    frame: frame.clone(),
                    time_budget: cfg.time_budget,
                });
                watch.cv.notify_all();
                let started = Instant::now();
                let r = planner.decide(e, &traffic, t_ns as f64 * 1e-9, Some(deadline));
                solve_time = started.elapsed().as_secs_f64();
                *lock(&watch.armed) = None;
                match r {
                    Ok(d) => {
                        overrun = d.status.budget_exceeded;
                        d
                    }
                    Err(err) => planner.fallback(Some(e), &format!("no decision: {err}")),
                }
            }
        };

        // --- publish (unless the watchdog already did for this instant)
        let meta = Meta {
            t_ns,
            frame,
            rejected_total,
            rejected_by,
            last_rejection,
            solve_time,
            time_budget: cfg.time_budget,
            overrun,
            trigger: Some(trigger),
            clock: match &clock {
                RosClock::Sim(c) => c.counts(),
                RosClock::System => ClockCounts::default(),
            },
            kept_undecodable,
            scene: super::markers::Scene {
                ego,
                ego_dims: cfg.ego_dims,
                others: traffic,
            },
        };
        let mut out = lock(&outbox);
        if !out.publish(d, meta) {
            log::warn!(
                target: "pgame::planner",
                "a solve returned after {:.0} ms, past its deadline: discarded (the fallback went out)",
                solve_time * 1e3
            );
        }
        let last_stamp = out.last_stamp.unwrap_or(t_ns);
        drop(out);

        // --- schedule the next decision after the last published one; skip instants
        // already missed
        let mut next = t_ns.max(last_stamp) + period_ns;
        if let Some(now) = clock.now_ns() {
            if now >= next + period_ns {
                let missed = (now - next) / period_ns;
                log::warn!(target: "pgame::planner", "{missed} decision instant(s) missed");
                next += missed * period_ns;
            }
        }
        next_ns = Some(next);
    }
    watch.cv.notify_all();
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
    (stats, cfg)
}

/// The frame of everything the planner publishes: `frame_id` when set, else the ego state's.
fn output_frame(cfg: &PlannerConfig, ego: Option<&VehicleState>) -> String {
    if cfg.frame_id.is_empty() {
        ego.map(|e| e.header.frame_id.clone()).unwrap_or_default()
    } else {
        cfg.frame_id.clone()
    }
}

fn finish(cfg: &PlannerConfig, stats: &Stats) -> anyhow::Result<()> {
    let summary = stats.json(cfg.decision_period, 1.0 / cfg.control_rate);
    log::info!(target: "pgame::planner", "shutting down after {} decisions", stats.decisions);
    if !cfg.stats_file.is_empty() {
        std::fs::write(&cfg.stats_file, serde_json::to_string_pretty(&summary)?)
            .map_err(|e| anyhow::anyhow!("cannot write stats_file {}: {e}", cfg.stats_file))?;
    }
    Ok(())
}

fn diagnostics(header: Header, s: &PlannerStatus, m: &Meta, overruns: u64) -> DiagnosticArray {
    let (rejected_by, last_rejection, solve_time, clock) = (
        m.rejected_by,
        m.last_rejection.as_str(),
        m.solve_time,
        m.clock,
    );
    let (scenes_kept, undecodable) = m.kept_undecodable;
    let mut input_values = vec![KeyValue::new("rejected_total", s.rejected_vehicles)];
    for (k, n) in Rejection::ALL.iter().zip(rejected_by) {
        input_values.push(KeyValue::new(k.key(), n));
    }
    input_values.push(KeyValue::new("clock_rejected", clock.rejected));
    input_values.push(KeyValue::new("clock_back_jumps", clock.back_jumps));
    input_values.push(KeyValue::new("clock_forward_jumps", clock.forward_jumps));
    input_values.push(KeyValue::new("scenes_kept", scenes_kept));
    input_values.push(KeyValue::new("undecodable_samples", undecodable));
    input_values.push(KeyValue::new("last_rejection", last_rejection));
    let (level, message) = if s.fallback {
        (
            DiagnosticStatus::LEVEL_ERROR,
            format!("fallback brake: {}", s.fallback_reason),
        )
    } else if s.rejected_vehicles > 0 {
        (
            DiagnosticStatus::LEVEL_WARN,
            format!("{} input vehicle(s) rejected so far", s.rejected_vehicles),
        )
    } else {
        (
            DiagnosticStatus::LEVEL_OK,
            "inputs fresh and valid".to_string(),
        )
    };
    let solver_level = if s.budget_exceeded || overruns > 0 {
        DiagnosticStatus::LEVEL_WARN
    } else {
        DiagnosticStatus::LEVEL_OK
    };
    DiagnosticArray {
        header,
        status: vec![
            DiagnosticStatus {
                level,
                name: "pgame_planner: inputs".into(),
                message,
                hardware_id: String::new(),
                values: input_values,
            },
            DiagnosticStatus {
                level: solver_level,
                name: "pgame_planner: solver".into(),
                message: format!(
                    "{} {} in {:.3} ms{}",
                    s.solver,
                    s.solver_status,
                    solve_time * 1e3,
                    if s.budget_exceeded {
                        " (budget exceeded: best solution so far)"
                    } else {
                        ""
                    }
                ),
                hardware_id: String::new(),
                values: vec![
                    KeyValue::new("solve_time_s", solve_time),
                    KeyValue::new("time_budget_s", s.time_budget),
                    KeyValue::new("budget_exceeded", s.budget_exceeded),
                    KeyValue::new("deadline_overruns", overruns),
                    KeyValue::new("num_agents", s.num_agents),
                    KeyValue::new("potential", s.potential),
                    KeyValue::new("optimality_gap", s.optimality_gap),
                    KeyValue::new("ne_gap", s.ne_gap),
                    KeyValue::new("decision", s.decision),
                ],
            },
        ],
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ros::args::{parse_ros_args, Params};

    #[derive(Clone, Default)]
    struct Recorder(Arc<Mutex<Vec<(i64, PlannerStatus)>>>);

    impl Sink for Recorder {
        fn send(
            &self,
            cmd: AckermannDriveStamped,
            status: PlannerStatus,
            _: DiagnosticArray,
            _: Path,
        ) -> Instant {
            lock(&self.0).push((cmd.header.stamp.to_nanos(), status));
            Instant::now()
        }

        fn send_command(&self, _: AckermannDriveStamped) -> Instant {
            Instant::now()
        }
    }

    fn planner() -> Arc<Planner> {
        let args = parse_ros_args(Vec::<String>::new()).expect("args");
        let p = Params::resolve(PLANNER_PARAMS, &args, "/", NODE_NAME).expect("params");
        Arc::new(Planner::new(PlannerConfig::from_params(&p).expect("cfg")).expect("planner"))
    }

    fn meta(t_ns: i64) -> Meta {
        Meta {
            t_ns,
            frame: "road".into(),
            rejected_total: 0,
            rejected_by: [0; KINDS],
            last_rejection: String::new(),
            solve_time: 0.001,
            time_budget: 0.2,
            overrun: false,
            trigger: Some(Instant::now()),
            clock: ClockCounts::default(),
            kept_undecodable: (0, 0),
            scene: Default::default(),
        }
    }

    fn outbox(rec: &Recorder) -> Arc<Mutex<Outbox>> {
        Arc::new(Mutex::new(Outbox::new(Box::new(rec.clone()), true)))
    }

    #[test]
    fn the_last_good_scene_is_kept() {
        // No scene yet: anything is taken.
        assert_eq!(keep_scene(None, "b", 5, 0, 0), None);
        let cur = Some(("a", 10));
        assert_eq!(keep_scene(cur, "a", 11, 3, 3), None);
        assert_eq!(keep_scene(cur, "b", 11, 3, 2), None);
        // Rejected whole, or all invalid, from anyone.
        assert!(keep_scene(cur, "a", 11, 300, 0).is_some());
        assert!(keep_scene(cur, "b", 11, 2, 0).is_some());
        // Empty: only from the scene's publisher.
        assert_eq!(keep_scene(cur, "a", 11, 0, 0), None);
        assert!(keep_scene(cur, "b", 11, 0, 0).is_some());
        // Older than the scene.
        assert!(keep_scene(cur, "a", 9, 3, 3).is_some());
    }

    #[test]
    fn each_instant_is_published_once_and_in_order() {
        let rec = Recorder::default();
        let out = outbox(&rec);
        let p = planner();
        assert!(lock(&out).publish(p.fallback(None, "a"), meta(1_000)));
        assert!(!lock(&out).publish(p.fallback(None, "again"), meta(1_000)));
        assert!(!lock(&out).publish(p.fallback(None, "older"), meta(500)));
        assert!(lock(&out).publish(p.fallback(None, "b"), meta(2_000)));
        let got = lock(&rec.0).clone();
        assert_eq!(
            got.iter().map(|(t, _)| *t).collect::<Vec<_>>(),
            [1_000, 2_000]
        );
        assert_eq!(got[1].1.decision, 1);
        assert_eq!(got[1].1.fallback_reason, "b");
    }

    #[test]
    fn the_watchdog_covers_a_solve_that_does_not_return() {
        let rec = Recorder::default();
        let out = outbox(&rec);
        let shared = Arc::new(Shared {
            inputs: Mutex::new(Inputs::default()),
            wake: Condvar::new(),
            planner: Mutex::new(planner()),
            stop: AtomicBool::new(false),
        });
        let watch = Arc::new(Watch {
            armed: Mutex::new(None),
            cv: Condvar::new(),
        });
        let period = Duration::from_millis(40);
        let dog = {
            let (w, o, s) = (Arc::clone(&watch), Arc::clone(&out), Arc::clone(&shared));
            std::thread::spawn(move || watchdog(w, o, s, period))
        };
        // A "solve" for instant 10 s that takes 200 ms against a 10 ms hard deadline.
        let t0 = 10_000_000_000i64;
        *lock(&watch.armed) = Some(Armed {
            t_ns: t0,
            hard: Instant::now() + Duration::from_millis(10),
            reason: "deadline: test".into(),
            planner: shared.planner(),
            frame: "road".into(),
            time_budget: 0.005,
        });
        watch.cv.notify_all();
        std::thread::sleep(Duration::from_millis(200));
        *lock(&watch.armed) = None;
        // The late answer finds its instant taken.
        assert!(!lock(&out).publish(shared.planner().fallback(None, "late"), meta(t0)));
        shared.stop.store(true, Ordering::Release);
        watch.cv.notify_all();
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
