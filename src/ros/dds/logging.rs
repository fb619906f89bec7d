//! Logging of the nodes and tools: env_logger to the terminal, and the crate's own records
//! also to `/rosout` once a node is attached ([`attach_rosout`]).

use std::sync::OnceLock;

/// The logger name rcl gives a node: its fully qualified name without the leading slash,
/// namespaces joined by dots (`/car1/pgame_planner` -> `car1.pgame_planner`), which is
/// what `/rosout` consumers (rqt_console, `ros2 run ... --log-level NAME:=debug`) match on.
pub fn rcl_logger_name(fully_qualified: &str) -> String {
    fully_qualified.trim_start_matches('/').replace('/', ".")
}

struct RosLogger {
    inner: env_logger::Logger,
    rosout: OnceLock<(ros2_client::dds::NodeLoggingHandle, String)>,
}

/// Records of `tracing` spans (`tracing::span`, `tracing::span::active`): with `tracing`'s
/// `log` feature, which the Foxglove SDK enables, every span of a dependency that is entered
/// or left becomes a log record (ros2-client's `rosout_raw` is one, at ERROR). They say no
/// more than that a function ran.
fn is_span_record(target: &str) -> bool {
    target.starts_with("tracing::span")
}

/// The echo ros2-client's `rosout_raw` makes of every record it publishes on `/rosout`: a
/// `tracing` event `[rosout] (<logger>) <message>` from its `rosout` module, which `tracing`'s
/// `log` feature turns into a log record. The records sent to `/rosout` are pgame's own,
/// printed already; the default filter lets ros2-client's errors through, so without this
/// every ERROR of pgame's would print twice.
fn is_rosout_echo(target: &str) -> bool {
    target == "ros2_client::rosout"
}

/// Records the terminal does not show whatever the filter: span records and rosout echoes.
fn never_shown(target: &str) -> bool {
    is_span_record(target) || is_rosout_echo(target)
}

impl log::Log for RosLogger {
    fn enabled(&self, metadata: &log::Metadata) -> bool {
        !never_shown(metadata.target()) && self.inner.enabled(metadata)
    }
    fn log(&self, record: &log::Record) {
        if never_shown(record.target()) || !self.inner.matches(record) {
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

/// The default log filter: pgame's messages at `info`, the DDS transport's only when they are
/// errors (RustDDS warns a lot, harmlessly, at start and stop). RustDDS's discovery database
/// is silenced: ros2-client still creates a local `/clock` topic of type
/// `builtin_interfaces/Time` for its spinner (which is not run, see `RosNode::start` in
/// node.rs) while ROS (and pgame) use `rosgraph_msgs/Clock`, which it reports as an
/// "inconsistent topic" error. `RUST_LOG` or `--ros-args --log-level FILTER` replace it.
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

/// ROS log levels (`DEBUG`, `info`, ...) as filters for the pgame crate, transport kept quiet.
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

/// Sends the crate's log records to `/rosout` through `handle` from now on, under the
/// logger name rcl gives the node `fully_qualified` (the first node of the process wins).
pub fn attach_rosout(handle: ros2_client::dds::NodeLoggingHandle, fully_qualified: &str) {
    if let Some(logger) = LOGGER.get() {
        let _ = logger
            .rosout
            .set((handle, rcl_logger_name(fully_qualified)));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn logger_names_follow_rcl() {
        assert_eq!(rcl_logger_name("/pgame_planner"), "pgame_planner");
        assert_eq!(rcl_logger_name("/car1/pgame_planner"), "car1.pgame_planner");
    }

    #[test]
    fn rosout_echoes_and_spans_are_not_shown_pgames_records_are() {
        assert!(never_shown("ros2_client::rosout"));
        assert!(never_shown("tracing::span::active"));
        assert!(!never_shown("ros2_client::node"));
        assert!(!never_shown("pgame::planner"));
    }

    #[test]
    fn level_names_become_filters() {
        assert!(normalise_level("DEBUG").contains("pgame=debug"));
        assert_eq!(normalise_level("pgame=trace"), "pgame=trace");
    }
}
