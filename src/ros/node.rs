//! A ROS 2 node over `ros2-client`: name, namespace and remapping from `--ros-args`,
//! `ROS_DOMAIN_ID`, typed publishers and subscriptions, terminal + `/rosout` logging,
//! `/clock` for `use_sim_time`, and the parameter services, answered in whichever
//! request/reply mapping each caller uses (`RMW_IMPLEMENTATION` pins one).
//!
//! The nodes made by [`RosNode::create`] set their memory ceiling (memlimit.rs) and run
//! the DDS-liveness watchdog (liveness.rs).
//!
//! This file and `params_srv.rs` are the only ones that touch the `ros2-client` API; an
//! upgrade of the pinned version should touch nothing else.

use std::sync::{Arc, Mutex, OnceLock};
use std::time::Duration;

use futures::StreamExt;
use ros2_client::dds::{Context, Node, Publisher, ServiceMapping, Subscription};
use ros2_client::qos::{Durability, History, QosProfile, Reliability, WhenFull};
use ros2_client::{MessageTypeName, Name, NodeName, NodeOptions};

use super::args::{self, ArgsError, ParamDecl, Params, RosArgs};
use super::clock::{ClockCounts, ClockFilter, Verdict};
use super::msgs::{Clock, RosMessage, Time};
use super::params_srv::ParamStore;

/// The system clock in nanoseconds since the epoch (0 if it is before 1970).
pub fn system_time_ns() -> i64 {
    std::time::SystemTime::now()
        .duration_since(std::time::SystemTime::UNIX_EPOCH)
        .ok()
        .and_then(|d| i64::try_from(d.as_nanos()).ok())
        .unwrap_or(0)
}

/// Errors of node creation and I/O set-up.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum NodeError {
    #[error(transparent)]
    Args(#[from] ArgsError),
    #[error("ROS_DOMAIN_ID `{0}` is not an integer in 0..=232")]
    BadDomainId(String),
    #[error("invalid ROS name `{name}`: {reason}")]
    BadName { name: String, reason: String },
    #[error("DDS: {0}")]
    Dds(String),
    #[error("{0}")]
    Config(String),
    #[error(transparent)]
    Security(#[from] super::security::SecurityError),
}

/// QoS for our topics: the ROS 2 default (reliable, volatile, keep last 10).
///
/// Reliability and durability are announced in discovery as set here; the history depth
/// is not: RustDDS 0.15.1 keeps no history in its publication/subscription data and never
/// sends `PID_HISTORY`, so peers assume the DDS default (keep last 1) in
/// `ros2 topic info -v`. Only a patched RustDDS can change that; the local writer and
/// reader caches do keep 10.
pub fn default_qos() -> QosProfile {
    QosProfile::publisher_default()
        .reliability(Reliability::Reliable {
            when_full: WhenFull::Wait(Duration::from_millis(50)),
        })
        .durability(Durability::Volatile)
        .history(History::KeepLast { depth: 10 })
}

/// QoS of our `/clock` subscription: best effort, keep last 1 (rclcpp's and rclpy's
/// `ClockQoS`). A best-effort reader matches reliable and best-effort publishers alike
/// (`ros2 bag play --clock`, Gazebo, our traffic node); a reliable one would refuse the
/// best-effort ones, and then nothing is ever decided.
pub fn clock_qos() -> QosProfile {
    QosProfile::publisher_default()
        .reliability(Reliability::BestEffort)
        .durability(Durability::Volatile)
        .history(History::KeepLast { depth: 1 })
}

/// `/parameter_events` as rclcpp declares it: reliable, volatile, keep last 1000.
pub fn parameter_events_qos() -> QosProfile {
    default_qos().history(History::KeepLast { depth: 1000 })
}

/// The request/reply mapping `RMW_IMPLEMENTATION` pins for the parameter services:
/// Cyclone's own for `rmw_cyclonedds_cpp`, the "Enhanced" one for Fast DDS and Connext
/// (in its default "extended" mode); `None` (unset or another RMW) serves both, each
/// request in the mapping it came in (see `service.rs`).
pub fn service_mapping_from_env(rmw: Option<&str>) -> Option<ServiceMapping> {
    match rmw.map(str::trim) {
        Some(r) if r.contains("cyclonedds") => Some(ServiceMapping::Cyclone),
        Some(r) if r.contains("fastrtps") || r.contains("fastdds") || r.contains("connext") => {
            Some(ServiceMapping::Enhanced)
        }
        _ => None,
    }
}

/// The logger name rcl gives a node: its fully qualified name without the leading slash,
/// namespaces joined by dots (`/car1/pgame_planner` -> `car1.pgame_planner`), which is
/// what `/rosout` consumers (rqt_console, `ros2 run ... --log-level NAME:=debug`) match on.
pub fn rcl_logger_name(fully_qualified: &str) -> String {
    fully_qualified.trim_start_matches('/').replace('/', ".")
}

/// Parses `ROS_DOMAIN_ID` (unset or empty means 0).
pub fn domain_id_from_env(v: Option<&str>) -> Result<u16, NodeError> {
    match v.map(str::trim) {
        None | Some("") => Ok(0),
        Some(s) => match s.parse::<u16>() {
            Ok(d) if d <= 232 => Ok(d),
            _ => Err(NodeError::BadDomainId(s.to_string())),
        },
    }
}

// ---------------------------------------------------------------------------------------
// Logging: env_logger to the terminal, and our own records also to /rosout.

struct RosLogger {
    inner: env_logger::Logger,
    rosout: OnceLock<(ros2_client::dds::NodeLoggingHandle, String)>,
}

impl log::Log for RosLogger {
    fn enabled(&self, metadata: &log::Metadata) -> bool {
        self.inner.enabled(metadata)
    }
    fn log(&self, record: &log::Record) {
        if !self.inner.matches(record) {
            return;
        }
        if QUIET_TRANSPORT.load(std::sync::atomic::Ordering::Relaxed)
            && !record.target().starts_with("pgame")
        {
            return;
        }
        self.inner.log(record);
        if record.target().starts_with("pgame") {
            if let Some((handle, name)) = self.rosout.get() {
                use ros2_client::dds::RosoutRaw;
                let level = match record.level() {
                    log::Level::Error => ros2_client::log::LogLevel::Error,
                    log::Level::Warn => ros2_client::log::LogLevel::Warn,
                    log::Level::Info => ros2_client::log::LogLevel::Info,
                    log::Level::Debug | log::Level::Trace => ros2_client::log::LogLevel::Debug,
                };
                handle.rosout_raw(
                    ros2_client::builtin_interfaces::Time::now(),
                    level,
                    name,
                    &record.args().to_string(),
                    record.file().unwrap_or(""),
                    record.module_path().unwrap_or(""),
                    record.line().unwrap_or(0),
                );
            }
        }
    }
    fn flush(&self) {
        self.inner.flush()
    }
}

static LOGGER: OnceLock<&'static RosLogger> = OnceLock::new();
static QUIET_TRANSPORT: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// From now on, drop the transport's log records (RustDDS reports its own orderly
/// teardown as errors). Call it when the node is about to shut down.
pub fn quiet_transport() {
    QUIET_TRANSPORT.store(true, std::sync::atomic::Ordering::Relaxed);
}

/// The default log filter: our messages at `info`, the DDS transport's only when they are
/// errors (RustDDS warns a lot, harmlessly, at start and stop). RustDDS's discovery database
/// is silenced: ros2-client still creates a local `/clock` topic of type
/// `builtin_interfaces/Time` for its spinner (which we no longer run, see
/// [`RosNode::start`]) while ROS (and we) use `rosgraph_msgs/Clock`, which it reports as an
/// "inconsistent topic" error. `RUST_LOG` or
/// `--ros-args --log-level FILTER` replace it.
pub const DEFAULT_LOG_FILTER: &str =
    "warn,pgame=info,rustdds=error,rustdds::discovery::discovery_db=off,ros2_client=error";

/// Installs the logger once per process. `filter` overrides `RUST_LOG` and the default.
pub fn init_logging(filter: Option<&str>) {
    if LOGGER.get().is_some() {
        return;
    }
    let mut b = env_logger::Builder::new();
    match (filter, std::env::var("RUST_LOG").ok()) {
        (Some(f), _) => b.parse_filters(&normalise_level(f)),
        (None, Some(env)) if !env.trim().is_empty() => b.parse_filters(&env),
        _ => b.parse_filters(DEFAULT_LOG_FILTER),
    };
    b.format_timestamp_millis();
    let inner = b.build();
    let max = inner.filter();
    let logger: &'static RosLogger = Box::leak(Box::new(RosLogger {
        inner,
        rosout: OnceLock::new(),
    }));
    if log::set_logger(logger).is_ok() {
        log::set_max_level(max);
        let _ = LOGGER.set(logger);
    }
}

/// ROS log levels (`DEBUG`, `info`, ...) as filters for our crate, transport kept quiet.
fn normalise_level(f: &str) -> String {
    let l = f.trim().to_ascii_lowercase();
    match l.as_str() {
        "debug" | "info" | "warn" | "error" | "trace" => {
            format!("warn,pgame={l},rustdds=error,rustdds::discovery::discovery_db=off,ros2_client=error")
        }
        "fatal" => "error".to_string(),
        _ => f.to_string(),
    }
}

// ---------------------------------------------------------------------------------------

/// A hook called on every `/clock` message (from the subscription task; keep it short).
pub type ClockHook = Arc<dyn Fn() + Send + Sync>;

/// A simulated-time source fed by `/clock` (`rosgraph_msgs/Clock`), every sample judged
/// by a [`ClockFilter`] (backward = new episode, implausible = rejected; see clock.rs).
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

/// A node: the `ros2-client` node plus what `--ros-args` and the environment said.
pub struct RosNode {
    node: Node,
    /// Never spun (see [`RosNode::start`]); dropped after `node`, which signals it.
    spinner: Option<ros2_client::dds::Spinner>,
    _context: Context,
    name: String,
    namespace: String,
    remaps: Vec<(String, String)>,
    store: Arc<ParamStore>,
    mapping: Option<ServiceMapping>,
    spinning: bool,
    sim_clock: Option<SimClock>,
    /// Start the DDS-liveness watchdog with the node (the nodes, not the one-shot tools).
    watch_liveness: bool,
}

impl RosNode {
    /// Parses `argv` (without the program name), resolves the parameters, sets up logging
    /// and creates the DDS participant and the node. A bad argument or parameter is an
    /// error naming it.
    pub fn create(
        default_name: &str,
        decls: &'static [ParamDecl],
        argv: Vec<String>,
    ) -> Result<RosNode, NodeError> {
        let ros_args = args::parse_ros_args(argv)?;
        init_logging(ros_args.log_level.as_deref());
        // Before the participant exists: its receive buffers are what a hostile datagram
        // inflates (see memlimit.rs).
        super::memlimit::apply_from_env().map_err(NodeError::Config)?;
        let mut node = Self::create_with(default_name, decls, &ros_args)?;
        node.watch_liveness = true;
        Ok(node)
    }

    /// [`RosNode::create`] with parsed arguments.
    pub fn create_with(
        default_name: &str,
        decls: &'static [ParamDecl],
        ros_args: &RosArgs,
    ) -> Result<RosNode, NodeError> {
        if let Some(extra) = ros_args.other.first() {
            return Err(ArgsError::UnknownArgument(format!(
                "{extra} (node arguments go after --ros-args)"
            ))
            .into());
        }
        let name = ros_args
            .node_name
            .clone()
            .unwrap_or_else(|| default_name.to_string());
        let namespace = ros_args
            .namespace
            .clone()
            .unwrap_or_else(|| "/".to_string());
        let params = Params::resolve(decls, ros_args, &namespace, &name)?;
        let domain = domain_id_from_env(std::env::var("ROS_DOMAIN_ID").ok().as_deref())?;
        let mapping = service_mapping_from_env(std::env::var("RMW_IMPLEMENTATION").ok().as_deref());

        // Secured (SROS2) when the environment says so, as rcl does.
        let context = super::security::create_context(domain, ros_args.enclave.as_deref())?;
        let node_name = NodeName::new(&namespace, &name).map_err(|e| NodeError::BadName {
            name: format!("{namespace}/{name}"),
            reason: e.to_string(),
        })?;
        // We serve the parameter services ourselves (see params_srv.rs), so that the
        // request/reply mapping matches the user's RMW.
        let options = NodeOptions::new()
            .enable_rosout(ros_args.rosout)
            .start_parameter_services(false);
        let node = context
            .new_node(node_name, options)
            .map_err(|e| NodeError::Dds(format!("cannot create node: {e}")))?;
        if let Some(logger) = LOGGER.get() {
            let _ = logger.rosout.set((
                node.logging_handle(),
                rcl_logger_name(&node.fully_qualified_name()),
            ));
        }
        log::info!(
            target: "pgame::ros",
            "node {} on ROS_DOMAIN_ID {domain}, parameter services in {} mapping",
            node.fully_qualified_name(),
            match mapping {
                Some(m) => format!("the {m:?} (RMW_IMPLEMENTATION)"),
                None => "each request's own (Cyclone or Enhanced)".to_string(),
            }
        );
        Ok(RosNode {
            node,
            spinner: None,
            _context: context,
            name,
            namespace,
            remaps: ros_args.remaps_for(ros_args.node_name.as_deref().unwrap_or(default_name)),
            store: Arc::new(ParamStore::new(params, decls)),
            mapping,
            spinning: false,
            sim_clock: None,
            watch_liveness: false,
        })
    }

    /// Base name.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// Namespace (absolute).
    pub fn namespace(&self) -> &str {
        &self.namespace
    }
    /// Fully qualified node name.
    pub fn fully_qualified_name(&self) -> String {
        self.node.fully_qualified_name()
    }
    /// A snapshot of the parameters.
    pub fn params(&self) -> Params {
        self.store.snapshot()
    }

    /// The running parameters, shared with the parameter services (writes through
    /// `set_parameters` land here; see [`ParamStore::generation`]).
    /// The context's DDS participant (for DDS topics ros2-client does not expose, such as
    /// `ros_discovery_info`).
    pub fn domain_participant(&self) -> ros2_client::dds::rustdds::DomainParticipant {
        self._context.domain_participant()
    }

    pub fn param_store(&self) -> Arc<ParamStore> {
        Arc::clone(&self.store)
    }

    /// DDS endpoints discovered so far: (DDS topic name, DDS type name, is a writer).
    pub fn discovered_endpoints(&self) -> Vec<(String, String, bool)> {
        let dp = self._context.domain_participant();
        let mut out: Vec<(String, String, bool)> = dp
            .discovered_writers()
            .into_iter()
            .map(|w| {
                (
                    w.publication_topic_data.topic_name.clone(),
                    w.publication_topic_data.type_name.clone(),
                    true,
                )
            })
            .collect();
        out.extend(dp.discovered_readers().into_iter().map(|r| {
            (
                r.subscription_topic_data.topic_name().clone(),
                r.subscription_topic_data.type_name().clone(),
                false,
            )
        }));
        out
    }

    /// Resolves a topic name as written in the code (`/ego/state`, or relative to the
    /// namespace) through the remaps to an absolute ROS name.
    pub fn resolve_topic(&self, topic: &str) -> String {
        let absolute = |t: &str| {
            if t.starts_with('/') {
                t.to_string()
            } else if self.namespace == "/" {
                format!("/{t}")
            } else {
                format!("{}/{t}", self.namespace)
            }
        };
        let resolved = absolute(topic);
        let mut out = resolved.clone();
        for (from, to) in &self.remaps {
            if from == topic || absolute(from) == resolved {
                out = absolute(to);
            }
        }
        out
    }

    fn topic<M: RosMessage>(
        &self,
        topic: &str,
        qos: &QosProfile,
    ) -> Result<(ros2_client::dds::rustdds::Topic, String), NodeError> {
        let resolved = self.resolve_topic(topic);
        let name = Name::parse(&resolved).map_err(|e| NodeError::BadName {
            name: resolved.clone(),
            reason: e.to_string(),
        })?;
        let t = self
            .node
            .create_topic(&name, MessageTypeName::new(M::PACKAGE, M::NAME), qos)
            .map_err(|e| NodeError::Dds(format!("topic {resolved}: {e}")))?;
        Ok((t, resolved))
    }

    /// A publisher on `topic` (remapped) with the default QoS.
    pub fn publisher<M: RosMessage>(&mut self, topic: &str) -> Result<Publisher<M>, NodeError> {
        let qos = default_qos();
        let (t, resolved) = self.topic::<M>(topic, &qos)?;
        log::debug!(target: "pgame::ros", "publishing {} on {resolved}", M::ros_type());
        self.node
            .create_publisher(&t, Some(qos))
            .map_err(|e| NodeError::Dds(format!("publisher {resolved}: {e}")))
    }

    /// A subscription on `topic` (remapped) with the default QoS.
    pub fn subscription<M: RosMessage>(
        &mut self,
        topic: &str,
    ) -> Result<Subscription<M>, NodeError> {
        self.subscription_with_qos(topic, default_qos())
    }

    /// A subscription on `topic` (remapped) with `qos`.
    pub fn subscription_with_qos<M: RosMessage>(
        &mut self,
        topic: &str,
        qos: QosProfile,
    ) -> Result<Subscription<M>, NodeError> {
        let (t, resolved) = self.topic::<M>(topic, &qos)?;
        log::debug!(target: "pgame::ros", "subscribing {} on {resolved}", M::ros_type());
        self.node
            .create_subscription(&t, Some(qos))
            .map_err(|e| NodeError::Dds(format!("subscription {resolved}: {e}")))
    }

    /// Subscribes to `/clock` and returns the clock it feeds (the task runs until the
    /// returned handle is aborted or the process ends).
    pub fn sim_clock(&mut self) -> Result<SimClock, NodeError> {
        let sub = self.subscription_with_qos::<Clock>("/clock", clock_qos())?;
        let clock = SimClock::default();
        self.sim_clock = Some(clock.clone());
        let c = clock.clone();
        tokio::spawn(async move {
            let stream = sub.async_stream();
            futures::pin_mut!(stream);
            while let Some(msg) = stream.next().await {
                match msg {
                    Ok((m, _)) => {
                        c.offer(m.clock);
                    }
                    Err(e) => log::debug!(target: "pgame::ros", "/clock read error: {e:?}"),
                }
            }
        });
        Ok(clock)
    }

    /// Starts the node's background work on the current tokio runtime: our parameter
    /// services (and announces the node on the ROS graph).
    pub fn start(&mut self) -> Result<(), NodeError> {
        if self.spinning {
            return Ok(());
        }
        let events_topic = self._context.get_parameter_events_topic();
        let participant = self._context.domain_participant();
        let servers = super::params_srv::ParamServers::create(
            &mut self.node,
            &participant,
            &events_topic,
            self.mapping,
            &self.name,
        )?;
        // `~/get_type_description` (REP 2016), as rclcpp nodes serve it.
        super::type_description::serve(&mut self.node, &participant, self.mapping)?;
        // The spinner is created, not run: creating it announces the node on the ROS graph
        // (`ros_discovery_info`), and running it would add what we do not use (ros2-client's
        // own parameter services are off, we track no graph) plus its simulated-clock
        // reader: a best-effort `rt/clock` subscription of type `builtin_interfaces/msg/Time`
        // next to our `rosgraph_msgs/msg/Clock` one, which makes `ros2 topic echo /clock`
        // refuse ("more than one type"). Kept so that the node's drop can signal it.
        self.spinner = Some(
            self.node
                .spinner()
                .map_err(|e| NodeError::Dds(format!("cannot create spinner: {e}")))?,
        );
        let sim = self
            .params()
            .bool(args::USE_SIM_TIME)
            .unwrap_or(false)
            .then(|| self.sim_clock.clone())
            .flatten();
        let stamp: Arc<dyn Fn() -> i64 + Send + Sync> = Arc::new(move || match &sim {
            Some(c) => c.now().map_or(0, Time::to_nanos),
            None => system_time_ns(),
        });
        super::params_srv::spawn(servers, Arc::clone(&self.store), stamp);
        self.spinning = true;
        if self.watch_liveness {
            self.watch_dds_liveness();
        }
        watch_participants(participant);
        Ok(())
    }

    /// Starts the DDS-liveness watchdog (see liveness.rs): if the DDS library's threads
    /// end (a SIGSTOP/SIGCONT does that), the process re-executes itself. [`RosNode::create`]
    /// (the nodes) starts it with [`RosNode::start`]; the one-shot tools do without. Logs
    /// the restart count after a restart.
    pub fn watch_dds_liveness(&self) {
        let n = super::liveness::restarts();
        if n > 0 {
            log::warn!(
                target: "pgame::ros",
                "{} restarted by the DDS-liveness watchdog ({n} time(s) so far)",
                self.fully_qualified_name()
            );
        }
        super::liveness::spawn_watchdog(self.fully_qualified_name());
    }
}

/// Logs each remote participant the DDS library drops because its lease expired, with its
/// vendor: RustDDS 0.15.1 renews a lease only on SPDP announcements and re-discovers a
/// dropped participant only from an announcement with a new sequence number, which Cyclone
/// DDS never sends, so a Cyclone peer dropped after lost announcements stays dropped for
/// minutes (README "Known limits", "Loss on the link"). Nothing else reads the participant's
/// status events (ros2-client's spinner would, but it is not run, see [`RosNode::start`]).
fn watch_participants(participant: ros2_client::dds::rustdds::DomainParticipant) {
    use ros2_client::dds::rustdds::{
        DomainParticipantStatusEvent as Event, LostReason, StatusEvented,
    };
    let Ok(rt) = tokio::runtime::Handle::try_current() else {
        return; // not on a runtime (a one-shot tool): nothing to report to
    };
    rt.spawn(async move {
        let listener = participant.status_listener();
        let mut events = listener.as_async_status_stream();
        let mut vendors = std::collections::HashMap::new();
        while let Some(event) = events.next().await {
            match event {
                Event::ParticipantDiscovered { dpd } => {
                    vendors.insert(dpd.guid.prefix, dpd.vendor_id);
                }
                Event::ParticipantLost {
                    id,
                    reason: LostReason::Timeout { lease, elapsed },
                } => {
                    let vendor = vendors
                        .remove(&id)
                        .map_or_else(|| "unknown vendor".to_string(), |v| format!("{v:?}"));
                    log::warn!(
                        target: "pgame::ros",
                        "DDS participant {id:?} ({vendor}) dropped: no announcement for {:.1} s, \
                         lease {:.1} s; RustDDS re-discovers it only from a new announcement \
                         (a Cyclone DDS peer may stay unmatched for minutes)",
                        elapsed.to_std().as_secs_f64(),
                        lease.to_std().as_secs_f64(),
                    );
                }
                Event::ParticipantLost { id, .. } => {
                    vendors.remove(&id);
                }
                _ => {}
            }
        }
    });
}

impl Drop for RosNode {
    /// The DDS threads end with the participant: not a reason to restart.
    fn drop(&mut self) {
        super::liveness::shutting_down();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn domain_id_parsing() {
        assert_eq!(domain_id_from_env(None).ok(), Some(0));
        assert_eq!(domain_id_from_env(Some("")).ok(), Some(0));
        assert_eq!(domain_id_from_env(Some(" 42 ")).ok(), Some(42));
        assert!(domain_id_from_env(Some("233")).is_err());
        assert!(domain_id_from_env(Some("-1")).is_err());
        let e = domain_id_from_env(Some("abc")).expect_err("not a number");
        assert!(e.to_string().contains("ROS_DOMAIN_ID `abc`"));
    }

    #[test]
    fn mapping_follows_rmw() {
        assert_eq!(
            service_mapping_from_env(Some("rmw_cyclonedds_cpp")),
            Some(ServiceMapping::Cyclone)
        );
        assert_eq!(
            service_mapping_from_env(Some("rmw_fastrtps_cpp")),
            Some(ServiceMapping::Enhanced)
        );
        assert_eq!(service_mapping_from_env(None), None);
        assert_eq!(service_mapping_from_env(Some("")), None);
    }

    #[test]
    fn logger_names_follow_rcl() {
        assert_eq!(rcl_logger_name("/pgame_planner"), "pgame_planner");
        assert_eq!(rcl_logger_name("/car1/pgame_planner"), "car1.pgame_planner");
    }

    #[test]
    fn level_names_become_filters() {
        assert!(normalise_level("DEBUG").contains("pgame=debug"));
        assert_eq!(normalise_level("pgame=trace"), "pgame=trace");
    }
}
