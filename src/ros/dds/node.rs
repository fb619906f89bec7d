//! A ROS 2 node over `ros2-client`: name, namespace and remapping from `--ros-args`,
//! `ROS_DOMAIN_ID`, typed publishers and subscriptions, terminal + `/rosout` logging,
//! `/clock` for `use_sim_time`, and the parameter services, answered in whichever
//! request/reply mapping each caller uses (`RMW_IMPLEMENTATION` pins one).
//!
//! The nodes made by [`RosNode::create`] set their memory ceiling (memlimit.rs) and run
//! the DDS-liveness watchdog (liveness.rs).
//!
//! The files of `dds/` are where the `ros2-client` API is used (outside them only its
//! `Publisher` type and the CDR serializer are named), so an upgrade of the pinned version
//! touches this directory and little else.

use std::sync::Arc;

use futures::StreamExt;
use ros2_client::dds::rustdds::{TopicDescription, TopicKind};
use ros2_client::dds::{Context, Node, Publisher, ServiceMapping, Subscription};
use ros2_client::qos::QosProfile;
use ros2_client::{MessageTypeName, Name, NodeName, NodeOptions};

use super::clock::{system_time_ns, SimClock};
use super::env::{domain_id_from_env, service_mapping_from_env};
use super::error::NodeError;
use super::logging::{attach_rosout, init_logging};
use super::params_srv::ParamStore;
use super::qos::{clock_qos, default_qos};
use crate::ros::args::{self, ArgsError, ParamDecl, Params, RosArgs};
use crate::ros::msgs::{Clock, RosMessage, Time};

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
        // The node serves the parameter services itself (see params_srv.rs), so that the
        // request/reply mapping matches the user's RMW.
        // Nor the `/parameter_events` writer: one per node, the one params_srv.rs publishes on.
        let options = NodeOptions::new()
            .enable_rosout(ros_args.rosout)
            .start_parameter_services(false)
            .start_parameter_event_publisher(false);
        let node = context
            .new_node(node_name, options)
            .map_err(|e| NodeError::Dds(format!("cannot create node: {e}")))?;
        attach_rosout(node.logging_handle(), &node.fully_qualified_name());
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

    /// Resolves a topic name as written in the code through the remaps to an absolute ROS
    /// name ([`args::resolve_topic_name`]: relative to the namespace, `~/` private).
    pub fn resolve_topic(&self, topic: &str) -> String {
        args::resolve_topic_name(topic, &self.namespace, &self.name, &self.remaps)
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
        let type_name = MessageTypeName::new(M::PACKAGE, M::NAME);
        let t = self
            .node
            .create_topic(&name, type_name.clone(), qos)
            .map_err(|e| NodeError::Dds(format!("topic {resolved}: {e}")))?;
        // The same topic, its QoS with the type hash in USER_DATA (REP 2011), which every
        // endpoint created on it announces in discovery.
        let announced = super::type_description::with_type_hash(qos.into(), &M::ros_type());
        let t = self
            ._context
            .domain_participant()
            .create_topic(
                t.name(),
                type_name.dds_msg_type(),
                &announced,
                TopicKind::NoKey,
            )
            .map_err(|e| NodeError::Dds(format!("topic {resolved}: {e}")))?;
        Ok((t, resolved))
    }

    /// A publisher on `topic` (remapped) with the default QoS.
    pub fn publisher<M: RosMessage>(&mut self, topic: &str) -> Result<Publisher<M>, NodeError> {
        self.publisher_with_qos(topic, default_qos())
    }

    /// A publisher on `topic` (remapped) with `qos`.
    pub fn publisher_with_qos<M: RosMessage>(
        &mut self,
        topic: &str,
        qos: QosProfile,
    ) -> Result<Publisher<M>, NodeError> {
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

    /// Starts the node's background work on the current tokio runtime: its parameter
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
        // (`ros_discovery_info`), and running it would add what the node does not use
        // (ros2-client's own parameter services are off, the node tracks no graph) plus its
        // simulated-clock reader: a best-effort `rt/clock` subscription of type
        // `builtin_interfaces/msg/Time` next to the node's `rosgraph_msgs/msg/Clock` one, which
        // makes `ros2 topic echo /clock` refuse ("more than one type"). Kept so that the node's
        // drop can signal it.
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
/// minutes (docs/known-issues.md, "A Cyclone DDS peer is not safe on a lossy link"). Nothing else reads the participant's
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
