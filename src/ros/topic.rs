//! `pgame topic list|echo|relay`: inspect pgame's topics without a ROS installation.
//!
//! RustDDS publishes no XTypes type information, so generic DDS tools cannot decode pgame's
//! topics; this tool knows the types of [`super::msgs`] and prints them as YAML, like
//! `ros2 topic echo`.

use std::collections::BTreeMap;
use std::time::{Duration, Instant};

use anyhow::{bail, Context as _};
use futures::StreamExt;

use super::args::RosArgs;
use super::dds::logging;
use super::dds::node::RosNode;
use super::ecosystem::wire as eco;
use super::msgs::*;

/// `pgame topic ...`
#[derive(Debug, clap::Args)]
pub struct TopicArgs {
    #[command(subcommand)]
    pub command: TopicCommand,
}

#[derive(Debug, clap::Subcommand)]
pub enum TopicCommand {
    /// List the ROS 2 topics discovered on ROS_DOMAIN_ID, with their types.
    List {
        /// How long to listen for discovery \[s\].
        #[arg(long, default_value_t = 2.0)]
        wait: f64,
        /// Also show how many publishers and subscribers each topic has.
        #[arg(short, long)]
        verbose: bool,
    },
    /// Print the messages of a topic as YAML (pgame's topics and the standard ones it uses).
    Echo {
        /// Topic name, e.g. /planner/status.
        topic: String,
        /// Message type (e.g. pgame_msgs/msg/PlannerStatus); default: known for pgame's
        /// topics, else discovered.
        #[arg(long = "type")]
        msg_type: Option<String>,
        /// Stop after this many messages.
        #[arg(short = 'n', long)]
        count: Option<u64>,
        /// Print one message and stop (same as -n 1).
        #[arg(long)]
        once: bool,
        /// Give up (exit status 1) if no message arrived within this many seconds.
        #[arg(long)]
        timeout: Option<f64>,
        /// Print one JSON object per line instead of YAML (NaN and Inf print as null).
        #[arg(long)]
        json: bool,
    },
    /// Receive a topic as its typed Rust message and publish it unchanged on another
    /// topic (a typed relay; it proves that the message decodes).
    Relay {
        /// Input topic.
        from: String,
        /// Output topic.
        to: String,
        /// Message type, e.g. pgame_msgs/msg/VehicleState.
        #[arg(long = "type")]
        msg_type: String,
        /// Stop after this many messages.
        #[arg(short = 'n', long)]
        count: Option<u64>,
    },
}

/// The types the tool can decode, by ROS name.
pub const KNOWN_TYPES: &[&str] = &[
    "pgame_msgs/msg/VehicleState",
    "pgame_msgs/msg/VehicleStateArray",
    "pgame_msgs/msg/PredictedTrajectory",
    "pgame_msgs/msg/VehicleBelief",
    "pgame_msgs/msg/PlannerStatus",
    "ackermann_msgs/msg/AckermannDrive",
    "ackermann_msgs/msg/AckermannDriveStamped",
    "diagnostic_msgs/msg/DiagnosticArray",
    "diagnostic_msgs/msg/DiagnosticStatus",
    "diagnostic_msgs/msg/KeyValue",
    "rosgraph_msgs/msg/Clock",
    "builtin_interfaces/msg/Time",
    "std_msgs/msg/Header",
    "geometry_msgs/msg/Point",
    "geometry_msgs/msg/Quaternion",
    "geometry_msgs/msg/Pose",
    "geometry_msgs/msg/PoseStamped",
    "nav_msgs/msg/Path",
    "visualization_msgs/msg/MarkerArray",
    "visualization_msgs/msg/Marker",
    "nav_msgs/msg/Odometry",
    "autoware_perception_msgs/msg/PredictedObjects",
    "autoware_perception_msgs/msg/TrackedObjects",
    "autoware_planning_msgs/msg/Trajectory",
    "autoware_control_msgs/msg/Control",
];

/// pgame's topics as the nodes name them (relative to their namespace; `diagnostics` and
/// `clock` are absolute by ROS convention) and their types.
const WELL_KNOWN_TOPICS: &[(&str, &str)] = &[
    ("ego/state", "pgame_msgs/msg/VehicleState"),
    ("traffic/vehicles", "pgame_msgs/msg/VehicleStateArray"),
    ("ego/command", "ackermann_msgs/msg/AckermannDriveStamped"),
    ("planner/status", "pgame_msgs/msg/PlannerStatus"),
    ("planner/path", "nav_msgs/msg/Path"),
    ("planner/markers", "visualization_msgs/msg/MarkerArray"),
    (
        "planner/trajectory",
        "autoware_planning_msgs/msg/Trajectory",
    ),
    ("diagnostics", "diagnostic_msgs/msg/DiagnosticArray"),
    ("clock", "rosgraph_msgs/msg/Clock"),
];

/// The type of pgame's well-known topics, in any namespace (`/planner/status` and
/// `/car1/planner/status` are both `pgame_msgs/msg/PlannerStatus`).
pub fn default_type_of(topic: &str) -> Option<&'static str> {
    WELL_KNOWN_TOPICS
        .iter()
        .find(|(name, _)| {
            topic
                .strip_suffix(name)
                .is_some_and(|namespace| namespace.ends_with('/'))
        })
        .map(|(_, ty)| *ty)
}

/// `pkg::msg::dds_::Type_` → `pkg/msg/Type` (other names unchanged).
pub fn ros_type_of_dds(dds: &str) -> String {
    let parts: Vec<&str> = dds.split("::").collect();
    match parts.as_slice() {
        [pkg, kind, "dds_", name] => format!("{pkg}/{kind}/{}", name.trim_end_matches('_')),
        _ => dds.to_string(),
    }
}

/// DDS topic name → ROS name: `rt/a/b` → `/a/b`; services and others keep their DDS name.
pub fn ros_topic_of_dds(dds: &str) -> Option<String> {
    dds.strip_prefix("rt/").map(|t| format!("/{t}"))
}

fn tool_node(name: &str) -> anyhow::Result<RosNode> {
    logging::init_logging(None);
    let args = RosArgs {
        rosout: false,
        ..Default::default()
    };
    let base = format!("{name}_{}", std::process::id());
    let mut n = RosNode::create_with(&base, &[], &args)?;
    n.start()?;
    Ok(n)
}

/// Runs `pgame topic ...`.
pub fn run(args: TopicArgs) -> anyhow::Result<()> {
    let rt = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
        .context("cannot start the async runtime")?;
    let result = rt.block_on(async move {
        let r = match args.command {
            TopicCommand::List { wait, verbose } => list(wait, verbose).await,
            TopicCommand::Echo {
                topic,
                msg_type,
                count,
                once,
                timeout,
                json,
            } => {
                let count = if once { Some(1) } else { count };
                let mut node = tool_node("pgame_topic_echo")?;
                let ty = match msg_type {
                    Some(t) => t,
                    None => match default_type_of(&topic) {
                        Some(t) => t.to_string(),
                        None => discover_type(&node, &topic).await?,
                    },
                };
                let opts = EchoOpts {
                    count,
                    timeout: timeout.map(Duration::from_secs_f64),
                    json,
                };
                dispatch_echo(&mut node, &topic, &ty, &opts).await
            }
            TopicCommand::Relay {
                from,
                to,
                msg_type,
                count,
            } => {
                let mut node = tool_node("pgame_topic_relay")?;
                dispatch_relay(&mut node, &from, &to, &msg_type, count).await
            }
        };
        logging::quiet_transport();
        r
    });
    rt.shutdown_timeout(Duration::from_millis(200));
    result
}

async fn list(wait: f64, verbose: bool) -> anyhow::Result<()> {
    if !(wait.is_finite() && wait >= 0.0) {
        bail!("--wait must be a number of seconds >= 0, got {wait}");
    }
    let node = tool_node("pgame_topic_list")?;
    tokio::time::sleep(Duration::from_secs_f64(wait)).await;
    let mut topics: BTreeMap<String, (String, usize, usize)> = BTreeMap::new();
    for (t, ty, is_pub) in node.discovered_endpoints() {
        if let Some(name) = ros_topic_of_dds(&t) {
            let e = topics
                .entry(name)
                .or_insert_with(|| (ros_type_of_dds(&ty), 0, 0));
            if is_pub {
                e.1 += 1;
            } else {
                e.2 += 1;
            }
        }
    }
    for (name, (ty, pubs, subs)) in topics {
        if verbose {
            println!("{name} [{ty}] {pubs} publisher(s), {subs} subscriber(s)");
        } else {
            println!("{name} [{ty}]");
        }
    }
    Ok(())
}

async fn discover_type(node: &RosNode, topic: &str) -> anyhow::Result<String> {
    let dds = format!(
        "rt{}",
        if topic.starts_with('/') {
            topic.to_string()
        } else {
            format!("/{topic}")
        }
    );
    let deadline = Instant::now() + Duration::from_secs(3);
    loop {
        if let Some((_, ty, _)) = node
            .discovered_endpoints()
            .into_iter()
            .find(|(t, _, _)| *t == dds)
        {
            return Ok(ros_type_of_dds(&ty));
        }
        if Instant::now() > deadline {
            bail!("topic {topic} not found on the network; give its type with --type");
        }
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
}

struct EchoOpts {
    count: Option<u64>,
    timeout: Option<Duration>,
    json: bool,
}

macro_rules! by_type {
    ($ty:expr, $f:ident, $($arg:expr),*) => {
        match $ty {
            "pgame_msgs/msg/VehicleState" => $f::<VehicleState>($($arg),*).await,
            "pgame_msgs/msg/VehicleStateArray" => $f::<VehicleStateArray>($($arg),*).await,
            "pgame_msgs/msg/PredictedTrajectory" => $f::<PredictedTrajectory>($($arg),*).await,
            "pgame_msgs/msg/VehicleBelief" => $f::<VehicleBelief>($($arg),*).await,
            "pgame_msgs/msg/PlannerStatus" => $f::<PlannerStatus>($($arg),*).await,
            "ackermann_msgs/msg/AckermannDrive" => $f::<AckermannDrive>($($arg),*).await,
            "ackermann_msgs/msg/AckermannDriveStamped" => $f::<AckermannDriveStamped>($($arg),*).await,
            "diagnostic_msgs/msg/DiagnosticArray" => $f::<DiagnosticArray>($($arg),*).await,
            "diagnostic_msgs/msg/DiagnosticStatus" => $f::<DiagnosticStatus>($($arg),*).await,
            "diagnostic_msgs/msg/KeyValue" => $f::<KeyValue>($($arg),*).await,
            "rosgraph_msgs/msg/Clock" => $f::<Clock>($($arg),*).await,
            "builtin_interfaces/msg/Time" => $f::<Time>($($arg),*).await,
            "std_msgs/msg/Header" => $f::<Header>($($arg),*).await,
            "geometry_msgs/msg/Point" => $f::<Point>($($arg),*).await,
            "geometry_msgs/msg/Quaternion" => $f::<Quaternion>($($arg),*).await,
            "geometry_msgs/msg/Pose" => $f::<Pose>($($arg),*).await,
            "geometry_msgs/msg/PoseStamped" => $f::<PoseStamped>($($arg),*).await,
            "nav_msgs/msg/Path" => $f::<Path>($($arg),*).await,
            "visualization_msgs/msg/MarkerArray" => $f::<MarkerArray>($($arg),*).await,
            "visualization_msgs/msg/Marker" => $f::<Marker>($($arg),*).await,
            "nav_msgs/msg/Odometry" => $f::<eco::Odometry>($($arg),*).await,
            "autoware_perception_msgs/msg/PredictedObjects" => $f::<eco::PredictedObjects>($($arg),*).await,
            "autoware_perception_msgs/msg/TrackedObjects" => $f::<eco::TrackedObjects>($($arg),*).await,
            "autoware_planning_msgs/msg/Trajectory" => $f::<eco::Trajectory>($($arg),*).await,
            "autoware_control_msgs/msg/Control" => $f::<eco::Control>($($arg),*).await,
            other => bail!("cannot decode type `{other}`; known types: {}", KNOWN_TYPES.join(", ")),
        }
    };
}

async fn dispatch_echo(
    node: &mut RosNode,
    topic: &str,
    ty: &str,
    o: &EchoOpts,
) -> anyhow::Result<()> {
    let ty = normalise_type(ty);
    by_type!(ty.as_str(), echo, node, topic, o)
}

async fn dispatch_relay(
    node: &mut RosNode,
    from: &str,
    to: &str,
    ty: &str,
    count: Option<u64>,
) -> anyhow::Result<()> {
    let ty = normalise_type(ty);
    by_type!(ty.as_str(), relay, node, from, to, count)
}

/// Accepts `pkg/msg/Type`, `pkg/Type` and the DDS form.
fn normalise_type(ty: &str) -> String {
    let ty = ros_type_of_dds(ty);
    match ty.split('/').collect::<Vec<_>>().as_slice() {
        [pkg, name] => format!("{pkg}/msg/{name}"),
        _ => ty,
    }
}

/// Renders a message as `ros2 topic echo` does: YAML, then `---`.
pub fn to_yaml<M: RosMessage>(m: &M) -> anyhow::Result<String> {
    serde_saphyr::to_string(m).context("cannot render message")
}

async fn echo<M: RosMessage>(node: &mut RosNode, topic: &str, o: &EchoOpts) -> anyhow::Result<()> {
    let sub = node.subscription::<M>(topic)?;
    let stream = sub.async_stream();
    futures::pin_mut!(stream);
    let mut seen = 0u64;
    loop {
        if o.count.is_some_and(|c| seen >= c) {
            return Ok(());
        }
        let next = match (o.timeout, seen) {
            (Some(t), 0) => match tokio::time::timeout(t, stream.next()).await {
                Ok(n) => n,
                Err(_) => bail!("no message on {topic} within {:.1} s", t.as_secs_f64()),
            },
            _ => stream.next().await,
        };
        match next {
            Some(Ok((m, _))) => {
                seen += 1;
                if o.json {
                    println!("{}", serde_json::to_string(&m)?);
                } else {
                    println!("{}---", to_yaml(&m)?);
                }
            }
            Some(Err(e)) => {
                log::warn!(target: "pgame::topic", "cannot decode a message on {topic}: {e:?}")
            }
            None => return Ok(()),
        }
    }
}

async fn relay<M: RosMessage>(
    node: &mut RosNode,
    from: &str,
    to: &str,
    count: Option<u64>,
) -> anyhow::Result<()> {
    let sub = node.subscription::<M>(from)?;
    let publisher = node.publisher::<M>(to)?;
    let stream = sub.async_stream();
    futures::pin_mut!(stream);
    let mut seen = 0u64;
    while count.is_none_or(|c| seen < c) {
        match stream.next().await {
            Some(Ok((m, _))) => {
                seen += 1;
                if let Err(e) = publisher.async_publish(m).await {
                    log::warn!(target: "pgame::topic", "relay publish on {to}: {e:?}");
                }
            }
            Some(Err(e)) => {
                log::warn!(target: "pgame::topic", "cannot decode a message on {from}: {e:?}")
            }
            None => break,
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_map_between_dds_and_ros() {
        assert_eq!(
            ros_type_of_dds("pgame_msgs::msg::dds_::PlannerStatus_"),
            "pgame_msgs/msg/PlannerStatus"
        );
        assert_eq!(
            ros_topic_of_dds("rt/ego/state").as_deref(),
            Some("/ego/state")
        );
        assert_eq!(ros_topic_of_dds("rq/x/get_parametersRequest"), None);
        assert_eq!(
            normalise_type("rosgraph_msgs/Clock"),
            "rosgraph_msgs/msg/Clock"
        );
    }

    #[test]
    fn every_default_topic_type_is_known() {
        for t in [
            "/ego/state",
            "/traffic/vehicles",
            "/ego/command",
            "/planner/status",
            "/planner/markers",
            "/diagnostics",
            "/clock",
        ] {
            let ty = default_type_of(t).expect("known topic");
            assert!(KNOWN_TYPES.contains(&ty), "{ty}");
        }
        for (name, ty) in WELL_KNOWN_TOPICS {
            assert!(KNOWN_TYPES.contains(ty), "{name}: {ty}");
        }
    }

    #[test]
    fn default_types_hold_in_any_namespace() {
        assert_eq!(
            default_type_of("/car1/planner/status"),
            Some("pgame_msgs/msg/PlannerStatus")
        );
        assert_eq!(
            default_type_of("/fleet/car2/ego/command"),
            Some("ackermann_msgs/msg/AckermannDriveStamped")
        );
        assert_eq!(default_type_of("/car1/xego/state"), None);
        assert_eq!(default_type_of("/ego/states"), None);
    }

    #[test]
    fn yaml_keeps_field_order_and_nan() {
        let v = VehicleState {
            id: 3,
            desired_speed: f64::NAN,
            ..Default::default()
        };
        let y = to_yaml(&v).expect("yaml");
        let keys: Vec<&str> = y
            .lines()
            .filter(|l| !l.starts_with(' '))
            .filter_map(|l| l.split(':').next())
            .map(|k| k.trim_matches('"'))
            .collect();
        assert_eq!(
            keys,
            [
                "header",
                "id",
                "x",
                "y",
                "speed",
                "phi",
                "beta",
                "length",
                "width",
                "lane",
                "route",
                "station",
                "desired_speed"
            ]
        );
        assert!(y.contains("desired_speed: .nan"), "{y}");
    }
}
