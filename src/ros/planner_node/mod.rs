//! The `pgame_planner` node: `/ego/state` + `/traffic/vehicles` in (or, by `input.ego` and
//! `input.objects`, `nav_msgs/Odometry` and Autoware's objects: [`super::ecosystem`]),
//! `/ego/command`, `/planner/status`, `/planner/path`, `/planner/trajectory` and
//! `/diagnostics` out, one decision every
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
//!
//! # Files
//! Each file imports only those above it:
//!
//! | file | what lives there |
//! |---|---|
//! | `inputs.rs` | the stored inputs, their counters and the one snapshot publications take |
//! | `stats.rs` | timing statistics (`stats_file`) |
//! | `shared.rs` | what the threads share: inputs and planner, the ROS clock, timing helpers |
//! | `outbox.rs` | the publishing end: each instant once, messages and diagnostics |
//! | `readers.rs` | the subscription tasks and the `/clock` hook |
//! | `watchdog.rs` | the watchdog thread |
//! | `control_loop.rs` | the control thread (commands between decisions) |
//! | `decision_loop.rs` | the decision thread, a loop over named steps |

mod control_loop;
mod decision_loop;
mod inputs;
mod map_topic;
mod outbox;
mod qos_watch;
mod readers;
mod shared;
mod stats;
mod watchdog;

use std::sync::atomic::Ordering;
use std::sync::Arc;
use std::time::Duration;

use ros2_client::dds::Subscription;

use decision_loop::{decision_loop, LoopCtx};
use outbox::Pubs;
use shared::{RosClock, Shared};
use stats::Stats;

pub use shared::NODE_NAME;

use super::args::USE_SIM_TIME;
use super::dds::logging;
use super::dds::node::RosNode;
use super::ecosystem::{self, wire::*, EgoSource, ObjectsSource};
use super::msgs::*;
use super::planner::{apply_scenario_defaults, Planner, PlannerConfig, PLANNER_PARAMS};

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
    let (ego_topic, objects_topic) = (
        ros.resolve_topic(cfg.ego_source.topic()),
        ros.resolve_topic(cfg.objects_source.topic()),
    );
    let inputs = format!(
        "ego: {} on {ego_topic}; objects: {} on {objects_topic}; {}",
        cfg.ego_source.ros_type(),
        cfg.objects_source.ros_type(),
        cfg.input_reliability.name()
    );
    let readers = InputReaders::subscribe(ros, &cfg)?;
    let pubs = Pubs {
        cmd: ros.publisher::<AckermannDriveStamped>("ego/command")?,
        status: ros.publisher::<PlannerStatus>("planner/status")?,
        diag: ros.publisher::<DiagnosticArray>("/diagnostics")?,
        path: ros.publisher::<Path>("planner/path")?,
        markers: ros.publisher::<MarkerArray>("planner/markers")?,
        trajectory: ros.publisher::<Trajectory>(ecosystem::TRAJECTORY_TOPIC)?,
        control: if cfg.control_output {
            Some(ros.publisher::<Control>(ecosystem::CONTROL_TOPIC)?)
        } else {
            None
        },
        inputs: inputs.clone(),
        names: super::dds::discovery::watch(
            &ros.domain_participant(),
            &ros.fully_qualified_name(),
        )?,
        #[cfg(feature = "live")]
        live: start_live_view(ros).await?,
    };
    #[cfg(not(feature = "live"))]
    if ros.params().i64("live.port")? != 0 {
        anyhow::bail!("parameter `live.port`: this pgame_planner is built without the `live` feature (cargo build --features live)");
    }
    let mut map = map_topic::MapTopic::new(ros, &cfg)?;
    let clock = if use_sim_time {
        RosClock::Sim(ros.sim_clock()?)
    } else {
        RosClock::System
    };
    ros.start()?;
    if let Some(map) = &mut map {
        map.publish()?;
    }
    log::info!(
        target: "pgame::planner",
        "{} ready: {} game, solver {}, decision every {} s ({} time), budget {} s, timeout {} s; {inputs}",
        ros.fully_qualified_name(),
        if planner.is_intersection() { "intersection" } else { "highway" },
        planner.solver_name(),
        cfg.decision_period,
        if use_sim_time { "sim" } else { "system" },
        cfg.time_budget,
        cfg.state_timeout
    );

    let shared = Arc::new(Shared::new(Arc::clone(&planner)));
    if let RosClock::Sim(c) = &clock {
        readers::hook_clock(&shared, c);
    }
    qos_watch::spawn(
        ros.domain_participant(),
        vec![ego_topic.clone(), objects_topic.clone()],
        cfg.input_reliability,
    );
    readers.spawn(&shared, &clock, ego_topic, objects_topic);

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

/// The ego subscription `input.ego` chose.
enum EgoReader {
    Native(Subscription<VehicleState>),
    Odometry(Subscription<Odometry>),
}

/// The objects subscription `input.objects` chose.
enum SceneReader {
    Native(Subscription<VehicleStateArray>),
    Predicted(Subscription<PredictedObjects>),
    Tracked(Subscription<TrackedObjects>),
}

/// The input subscriptions, before their tasks start.
struct InputReaders {
    ego: EgoReader,
    scene: SceneReader,
}

impl InputReaders {
    /// Subscribes to the inputs `input.ego` and `input.objects` name, with the reliability
    /// `input.reliability` requests.
    fn subscribe(ros: &mut RosNode, cfg: &PlannerConfig) -> anyhow::Result<InputReaders> {
        let qos = cfg.input_reliability.qos();
        let topic = cfg.ego_source.topic();
        let ego = match cfg.ego_source {
            EgoSource::Pgame => EgoReader::Native(ros.subscription_with_qos(topic, qos.clone())?),
            EgoSource::Odometry => {
                EgoReader::Odometry(ros.subscription_with_qos(topic, qos.clone())?)
            }
        };
        let topic = cfg.objects_source.topic();
        let scene = match cfg.objects_source {
            ObjectsSource::Pgame => SceneReader::Native(ros.subscription_with_qos(topic, qos)?),
            ObjectsSource::PredictedObjects => {
                SceneReader::Predicted(ros.subscription_with_qos(topic, qos)?)
            }
            ObjectsSource::TrackedObjects => {
                SceneReader::Tracked(ros.subscription_with_qos(topic, qos)?)
            }
        };
        Ok(InputReaders { ego, scene })
    }

    /// Starts the two subscription tasks (`ego_topic`, `objects_topic`: the resolved names,
    /// for the log).
    fn spawn(
        self,
        shared: &Arc<Shared>,
        clock: &RosClock,
        ego_topic: String,
        objects_topic: String,
    ) {
        use ecosystem::inputs::{ego_from_odometry, from_predicted_objects, from_tracked_objects};
        match self.ego {
            EgoReader::Native(s) => {
                readers::spawn_ego_reader(shared, clock, s, ego_topic, readers::native_ego)
            }
            EgoReader::Odometry(s) => {
                readers::spawn_ego_reader(shared, clock, s, ego_topic, |m, cfg| {
                    ego_from_odometry(m, cfg.ego_dims)
                })
            }
        }
        match self.scene {
            SceneReader::Native(s) => readers::spawn_traffic_reader(
                shared,
                clock,
                s,
                objects_topic,
                readers::native_scene,
            ),
            SceneReader::Predicted(s) => {
                readers::spawn_traffic_reader(shared, clock, s, objects_topic, |m, cfg| {
                    from_predicted_objects(&m, cfg.max_vehicles)
                })
            }
            SceneReader::Tracked(s) => {
                readers::spawn_traffic_reader(shared, clock, s, objects_topic, |m, cfg| {
                    from_tracked_objects(&m, cfg.max_vehicles)
                })
            }
        }
    }
}

/// The live view (Foxglove WebSocket, src/ros/live.rs) on `live.port`, if not 0.
#[cfg(feature = "live")]
async fn start_live_view(ros: &RosNode) -> anyhow::Result<Option<super::live::LiveView>> {
    let params = ros.params();
    let port = params.i64("live.port")?;
    if port == 0 {
        return Ok(None);
    }
    let host = params.string("live.host")?;
    let host = if host.is_empty() {
        "127.0.0.1".to_string()
    } else {
        host
    };
    let port = u16::try_from(port).map_err(|_| anyhow::anyhow!("live.port {port}"))?;
    let view = super::live::LiveView::start(&ros.fully_qualified_name(), &host, port)
        .await
        .map_err(|e| anyhow::anyhow!("parameter `live.port`: {e}"))?;
    log::info!(
        target: "pgame::planner",
        "live view: Foxglove WebSocket on ws://{host}:{} ({}, {}, {})",
        view.port(),
        super::live::SCENE_TOPIC,
        super::live::STATUS_TOPIC,
        super::live::COMMAND_TOPIC
    );
    Ok(Some(view))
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
