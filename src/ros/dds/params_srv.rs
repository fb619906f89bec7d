//! The six standard parameter services (`~/list_parameters`, `~/get_parameters`,
//! `~/get_parameter_types`, `~/describe_parameters`, `~/set_parameters`,
//! `~/set_parameters_atomically`) and `/parameter_events`, served from the node's
//! validated [`Params`] in a [`ParamStore`].
//!
//! `ros2-client` 0.12.1 serves them itself only in the "Enhanced" request/reply mapping (Fast
//! DDS style), which an `rmw_cyclonedds_cpp` client cannot use: the request arrives, the reply
//! never matches. This module serves them with [`DualServer`], which answers each request in
//! the mapping it came in (Cyclone's header or Fast DDS's related sample identity), so
//! `ros2 param` works whichever RMW the user runs; `RMW_IMPLEMENTATION`, when set, pins one
//! mapping.
//!
//! Writes follow rclcpp: `set_parameters` applies each parameter on its own (one result
//! each), `set_parameters_atomically` all or none. A value passes the same checks as at
//! start-up (type, range, and the node's rules between parameters, [`Validator`]); a
//! refused one leaves the running value in place and the result says why, naming the
//! parameter. Parameters declared `read_only` (and `use_sim_time`) are refused with that
//! reason. Every accepted change is published as an `rcl_interfaces/msg/ParameterEvent`
//! (`changed_parameters`); the node's parameters were announced at start
//! (`new_parameters`). The node sees a change through [`ParamStore::generation`] and
//! applies it at its next cycle.

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};

use futures::StreamExt;
use ros2_client::dds::{Node, Publisher, ServiceMapping};
use ros2_client::parameters::raw;
use ros2_client::rcl_interfaces as rcl;

use super::error::NodeError;
use super::service::DualServer;
use crate::ros::args::{ArgsError, ParamDecl, ParamValue, Params, Range, USE_SIM_TIME};

/// A node's rules between parameters, checked on a whole candidate set before a write is
/// accepted (e.g. `time_budget < decision_period`).
pub type Validator = Box<dyn Fn(&Params) -> Result<(), ArgsError> + Send + Sync>;

/// Accepted writes `(name, value)`, in order: the `changed_parameters` of an event.
pub type Accepted = Vec<(String, ParamValue)>;

/// The running parameter values of a node, shared by the parameter services and the node.
pub struct ParamStore {
    params: Mutex<Params>,
    decls: &'static [ParamDecl],
    validator: Mutex<Option<Validator>>,
    generation: AtomicU64,
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    match m.lock() {
        Ok(g) => g,
        Err(poisoned) => poisoned.into_inner(),
    }
}

impl ParamStore {
    pub fn new(params: Params, decls: &'static [ParamDecl]) -> ParamStore {
        ParamStore {
            params: Mutex::new(params),
            decls,
            validator: Mutex::new(None),
            generation: AtomicU64::new(0),
        }
    }

    /// The current values.
    pub fn snapshot(&self) -> Params {
        lock(&self.params).clone()
    }

    /// Bumped by every accepted write: compare with a remembered value to see a change.
    pub fn generation(&self) -> u64 {
        self.generation.load(Ordering::Acquire)
    }

    /// Installs the node's rules between parameters.
    pub fn set_validator(&self, v: Validator) {
        *lock(&self.validator) = Some(v);
    }

    /// Replaces the values before the node starts serving them (no checks beyond the
    /// caller's; no event).
    pub fn replace(&self, params: Params) {
        *lock(&self.params) = params;
    }

    pub fn decl(&self, name: &str) -> Option<&'static ParamDecl> {
        self.decls.iter().find(|d| d.name == name)
    }

    /// Whether `name` may be written while the node runs.
    pub fn is_read_only(&self, name: &str) -> bool {
        !Params::is_writable(self.decls, name)
    }

    /// Checks one write against `candidate` and applies it there.
    fn apply_one(
        &self,
        candidate: &mut Params,
        name: &str,
        value: Option<ParamValue>,
    ) -> Result<ParamValue, String> {
        if candidate.get(name).is_none() {
            let names: Vec<String> = candidate.iter().map(|(n, _)| n.clone()).collect();
            return Err(format!(
                "unknown parameter `{name}`; declared: {}",
                names.join(", ")
            ));
        }
        if self.is_read_only(name) {
            return Err(format!(
                "parameter `{name}` is read-only: it is fixed while the node runs; \
                 restart the node with --ros-args -p {name}:=VALUE"
            ));
        }
        let value = value.ok_or_else(|| {
            format!(
                "parameter `{name}`: a declared parameter cannot be unset or set to a byte array"
            )
        })?;
        // Parameter files and `-p` accept `8` for a double (as a convenience); a running
        // node refuses a type change, as rclcpp does for its statically typed parameters.
        if let Some(current) = candidate.get(name) {
            if std::mem::discriminant(current) != std::mem::discriminant(&value) {
                return Err(format!(
                    "Wrong parameter type, parameter `{name}` is of type {}, setting it to {} \
                     is not allowed",
                    current.type_name(),
                    value.type_name()
                ));
            }
        }
        candidate
            .set_checked(self.decls, name, value, "set_parameters")
            .map_err(|e| e.to_string())?;
        Ok(candidate
            .get(name)
            .cloned()
            .unwrap_or(ParamValue::Bool(false)))
    }

    fn validate(&self, candidate: &Params) -> Result<(), String> {
        match &*lock(&self.validator) {
            Some(v) => v(candidate).map_err(|e| e.to_string()),
            None => Ok(()),
        }
    }

    /// `set_parameters`: each write on its own, in order. Returns one result per write
    /// and the accepted values (for the `ParameterEvent`).
    pub fn set_each(
        &self,
        writes: Vec<(String, Option<ParamValue>)>,
    ) -> (Vec<Result<(), String>>, Accepted) {
        let mut results = Vec::with_capacity(writes.len());
        let mut changed = Vec::new();
        let mut params = lock(&self.params);
        for (name, value) in writes {
            let mut candidate = params.clone();
            let r = self
                .apply_one(&mut candidate, &name, value)
                .and_then(|v| self.validate(&candidate).map(|()| v));
            match r {
                Ok(v) => {
                    *params = candidate;
                    changed.push((name, v));
                    results.push(Ok(()));
                }
                Err(why) => results.push(Err(why)),
            }
        }
        if !changed.is_empty() {
            self.generation.fetch_add(1, Ordering::AcqRel);
        }
        (results, changed)
    }

    /// `set_parameters_atomically`: all writes or none.
    pub fn set_atomically(
        &self,
        writes: Vec<(String, Option<ParamValue>)>,
    ) -> (Result<(), String>, Accepted) {
        let mut params = lock(&self.params);
        let mut candidate = params.clone();
        let mut changed = Vec::new();
        for (name, value) in writes {
            match self.apply_one(&mut candidate, &name, value) {
                Ok(v) => changed.push((name, v)),
                Err(why) => return (Err(why), Vec::new()),
            }
        }
        if let Err(why) = self.validate(&candidate) {
            return (Err(why), Vec::new());
        }
        *params = candidate;
        if !changed.is_empty() {
            self.generation.fetch_add(1, Ordering::AcqRel);
        }
        (Ok(()), changed)
    }
}

type Srv<Q, A> = DualServer<Q, A>;

/// The servers and the event writer, created before the node's spinner starts.
pub struct ParamServers {
    list: Srv<rcl::ListParametersRequest, rcl::ListParametersResponse>,
    get: Srv<rcl::GetParametersRequest, rcl::GetParametersResponse>,
    types: Srv<rcl::GetParameterTypesRequest, rcl::GetParameterTypesResponse>,
    describe: Srv<rcl::DescribeParametersRequest, rcl::DescribeParametersResponse>,
    set: Srv<rcl::SetParametersRequest, rcl::SetParametersResponse>,
    set_atomic: Srv<rcl::SetParametersRequest, rcl::SetParametersAtomicallyResponse>,
    events: Arc<Publisher<raw::ParameterEvent>>,
    participant: ros2_client::dds::rustdds::DomainParticipant,
    node_fq: String,
}

impl ParamServers {
    /// Creates the six services of `node` and its `/parameter_events` writer. `forced`
    /// pins one request/reply mapping (`RMW_IMPLEMENTATION`); `None` serves both.
    pub fn create(
        node: &mut Node,
        participant: &ros2_client::dds::rustdds::DomainParticipant,
        events_topic: &ros2_client::dds::rustdds::Topic,
        forced: Option<ServiceMapping>,
        node_name: &str,
    ) -> Result<ParamServers, NodeError> {
        let qos = super::qos::default_qos();
        let fq = node.fully_qualified_name();
        let base = if fq == "/" { String::new() } else { fq.clone() };
        macro_rules! server {
            ($srv:literal, $ty:literal) => {
                DualServer::create(
                    node,
                    participant,
                    &format!("{base}/{}", $srv),
                    "rcl_interfaces",
                    $ty,
                    &qos,
                    super::type_description::announced(&format!("rcl_interfaces/srv/{}", $ty)),
                    forced,
                )?
            };
        }
        let events = node
            .create_publisher(events_topic, Some(super::qos::parameter_events_qos()))
            .map_err(|e| NodeError::Dds(format!("{node_name}: /parameter_events: {e}")))?;
        Ok(ParamServers {
            list: server!("list_parameters", "ListParameters"),
            get: server!("get_parameters", "GetParameters"),
            types: server!("get_parameter_types", "GetParameterTypes"),
            describe: server!("describe_parameters", "DescribeParameters"),
            set: server!("set_parameters", "SetParameters"),
            set_atomic: server!("set_parameters_atomically", "SetParametersAtomically"),
            events: Arc::new(events),
            participant: participant.clone(),
            node_fq: fq,
        })
    }
}

fn type_code(v: &ParamValue) -> u8 {
    match v {
        ParamValue::Bool(_) => raw::ParameterType::BOOL,
        ParamValue::Integer(_) => raw::ParameterType::INTEGER,
        ParamValue::Double(_) => raw::ParameterType::DOUBLE,
        ParamValue::String(_) => raw::ParameterType::STRING,
        ParamValue::BoolArray(_) => raw::ParameterType::BOOL_ARRAY,
        ParamValue::IntegerArray(_) => raw::ParameterType::INTEGER_ARRAY,
        ParamValue::DoubleArray(_) => raw::ParameterType::DOUBLE_ARRAY,
        ParamValue::StringArray(_) => raw::ParameterType::STRING_ARRAY,
    }
}

fn to_raw(v: Option<&ParamValue>) -> raw::ParameterValue {
    let mut r = raw::ParameterValue {
        ptype: v.map_or(raw::ParameterType::NOT_SET, type_code),
        boolean_value: false,
        int_value: 0,
        double_value: 0.0,
        string_value: String::new(),
        byte_array: Vec::new(),
        bool_array: Vec::new(),
        int_array: Vec::new(),
        double_array: Vec::new(),
        string_array: Vec::new(),
    };
    match v {
        None => {}
        Some(ParamValue::Bool(b)) => r.boolean_value = *b,
        Some(ParamValue::Integer(i)) => r.int_value = *i,
        Some(ParamValue::Double(d)) => r.double_value = *d,
        Some(ParamValue::String(s)) => r.string_value = s.clone(),
        Some(ParamValue::BoolArray(a)) => r.bool_array = a.clone(),
        Some(ParamValue::IntegerArray(a)) => r.int_array = a.clone(),
        Some(ParamValue::DoubleArray(a)) => r.double_array = a.clone(),
        Some(ParamValue::StringArray(a)) => r.string_array = a.clone(),
    }
    r
}

/// A wire value as pgame's `ParamValue`; `None` for `NOT_SET`, byte arrays and unknown type
/// codes.
pub fn from_raw(r: &raw::ParameterValue) -> Option<ParamValue> {
    Some(match r.ptype {
        raw::ParameterType::BOOL => ParamValue::Bool(r.boolean_value),
        raw::ParameterType::INTEGER => ParamValue::Integer(r.int_value),
        raw::ParameterType::DOUBLE => ParamValue::Double(r.double_value),
        raw::ParameterType::STRING => ParamValue::String(r.string_value.clone()),
        raw::ParameterType::BOOL_ARRAY => ParamValue::BoolArray(r.bool_array.clone()),
        raw::ParameterType::INTEGER_ARRAY => ParamValue::IntegerArray(r.int_array.clone()),
        raw::ParameterType::DOUBLE_ARRAY => ParamValue::DoubleArray(r.double_array.clone()),
        raw::ParameterType::STRING_ARRAY => ParamValue::StringArray(r.string_array.clone()),
        _ => return None,
    })
}

/// `rcl_interfaces/ListParameters` semantics: names under any of `prefixes` (all if
/// none), at most `depth` levels below the prefix (0 = unlimited).
pub fn list_names(names: &[String], prefixes: &[String], depth: u64) -> (Vec<String>, Vec<String>) {
    let sep_count = |s: &str| s.matches('.').count() as u64;
    let mut out = Vec::new();
    let mut out_prefixes = Vec::new();
    for n in names {
        let ok = if prefixes.is_empty() {
            depth == 0 || sep_count(n) < depth
        } else {
            prefixes.iter().any(|p| {
                n == p
                    || (n.starts_with(&format!("{p}."))
                        && (depth == 0 || sep_count(&n[p.len() + 1..]) < depth))
            })
        };
        if ok {
            out.push(n.clone());
            if let Some((pre, _)) = n.rsplit_once('.') {
                if !out_prefixes.iter().any(|p: &String| p == pre) {
                    out_prefixes.push(pre.to_string());
                }
            }
        }
    }
    (out, out_prefixes)
}

fn result(r: Result<(), String>) -> raw::SetParametersResult {
    match r {
        Ok(()) => raw::SetParametersResult {
            successful: true,
            reason: String::new(),
        },
        Err(reason) => raw::SetParametersResult {
            successful: false,
            reason,
        },
    }
}

fn writes(req: &rcl::SetParametersRequest) -> Vec<(String, Option<ParamValue>)> {
    req.parameter
        .iter()
        .map(|p| (p.name.clone(), from_raw(&p.value)))
        .collect()
}

fn descriptor(store: &ParamStore, p: &Params, n: &str) -> raw::ParameterDescriptor {
    let decl = store.decl(n);
    let description = match decl {
        Some(d) => d.description,
        None if n == USE_SIM_TIME => "follow /clock instead of the system clock",
        None => "",
    };
    let range = decl.map_or(Range::Unbounded, |d| d.range);
    let (floating_point_range, integer_range) = ranges(&range);
    let when = if decl.is_some_and(|d| !d.read_only) {
        "checked as at start-up; a change takes effect at the next cycle"
    } else {
        "fixed while the node runs"
    };
    let additional_constraints = match range {
        Range::Unbounded => when.to_string(),
        r => format!("in {}; {when}", r.describe()),
    };
    raw::ParameterDescriptor {
        name: n.to_string(),
        r#type: p.get(n).map_or(raw::ParameterType::NOT_SET, type_code),
        description: description.to_string(),
        additional_constraints,
        read_only: store.is_read_only(n),
        dynamic_typing: false,
        floating_point_range,
        integer_range,
    }
}

/// A range as the descriptor's `floating_point_range` / `integer_range` (step 0: any
/// value between). ROS ranges are closed; an open lower end is said in
/// `additional_constraints`. String lengths have no descriptor field.
fn ranges(r: &Range) -> (Vec<raw::FloatingPointRange>, Vec<raw::IntegerRange>) {
    match *r {
        Range::Float { from, to, .. } => (
            vec![raw::FloatingPointRange {
                from_value: from,
                to_value: to,
                step: 0.0,
            }],
            Vec::new(),
        ),
        Range::Integer { from, to } => (
            Vec::new(),
            vec![raw::IntegerRange {
                from_value: from,
                to_value: to,
                step: 0,
            }],
        ),
        Range::Unbounded | Range::MaxLen(_) => (Vec::new(), Vec::new()),
    }
}

/// How long the start-up announcement waits for `/parameter_events` subscribers that were
/// there before the node to be discovered.
const EVENT_READERS_WAIT: std::time::Duration = std::time::Duration::from_secs(2);

/// Waits until every `/parameter_events` reader discovery has seen so far has had time to
/// match the node's writer, or `limit` passes with none seen.
async fn wait_for_event_readers(
    participant: &ros2_client::dds::rustdds::DomainParticipant,
    limit: std::time::Duration,
) {
    use ros2_client::dds::rustdds::RTPSEntity;
    let own = participant.guid().prefix;
    let start = tokio::time::Instant::now();
    loop {
        let seen = participant.discovered_readers().iter().any(|r| {
            r.subscription_topic_data.topic_name() == "rt/parameter_events"
                && r.reader_proxy.remote_reader_guid.prefix != own
        });
        if seen {
            // Discovery reports a reader before the writer has matched it and sent its
            // heartbeat; the match follows within a few event-loop turns.
            tokio::time::sleep(std::time::Duration::from_millis(300)).await;
            return;
        }
        if start.elapsed() >= limit {
            return;
        }
        tokio::time::sleep(std::time::Duration::from_millis(50)).await;
    }
}

/// Serves the requests and publishes the events until the process ends. `stamp` gives the
/// events' time (ROS time, nanoseconds). The node's parameters are announced first
/// (`new_parameters`).
pub fn spawn(s: ParamServers, store: Arc<ParamStore>, stamp: Arc<dyn Fn() -> i64 + Send + Sync>) {
    let publish = {
        let stamp = Arc::clone(&stamp);
        move |events: &Arc<Publisher<raw::ParameterEvent>>,
              node: &str,
              new: Vec<(String, ParamValue)>,
              changed: Vec<(String, ParamValue)>| {
            if new.is_empty() && changed.is_empty() {
                return;
            }
            let conv = |v: Vec<(String, ParamValue)>| {
                v.into_iter()
                    .map(|(name, value)| raw::Parameter {
                        name,
                        value: to_raw(Some(&value)),
                    })
                    .collect()
            };
            let for_log: Vec<String> = changed.iter().map(|(n, v)| format!("{n} = {v}")).collect();
            let ev = raw::ParameterEvent {
                stamp: ros2_client::builtin_interfaces::Time::from_nanos(stamp()),
                node: node.to_string(),
                new_parameters: conv(new),
                changed_parameters: conv(changed),
                deleted_parameters: Vec::new(),
            };
            if let Err(e) = events.publish(ev) {
                log::warn!(target: "pgame::ros", "/parameter_events publish failed: {e:?}");
            }
            if !for_log.is_empty() {
                log::info!(target: "pgame::ros", "parameters set: {}", for_log.join(", "));
            }
        }
    };
    tokio::spawn(async move {
        let initial: Vec<(String, ParamValue)> = store
            .snapshot()
            .iter()
            .map(|(n, v)| (n.clone(), v.clone()))
            .collect();
        {
            // rclcpp announces the parameters once at start on a volatile topic; a
            // subscriber that was there first gets it only once discovery has matched it,
            // so the announcement waits for that (briefly), without holding up the services.
            let events = Arc::clone(&s.events);
            let participant = s.participant.clone();
            let node = s.node_fq.clone();
            let publish = publish.clone();
            tokio::spawn(async move {
                wait_for_event_readers(&participant, EVENT_READERS_WAIT).await;
                publish(&events, &node, initial, Vec::new());
            });
        }
        let list = s.list.requests();
        let get = s.get.requests();
        let types = s.types.requests();
        let describe = s.describe.requests();
        let set = s.set.requests();
        let set_atomic = s.set_atomic.requests();
        futures::pin_mut!(list, get, types, describe, set, set_atomic);
        loop {
            // One request at a time; reads answer from a snapshot, writes go through the
            // store's checks.
            futures::select! {
                r = list.select_next_some() => { let (id, req) = r;
                    let names: Vec<String> = store.snapshot().iter().map(|(n, _)| n.clone()).collect();
                    let (names, prefixes) = list_names(&names, &req.prefixes, req.depth);
                    let resp = rcl::ListParametersResponse {
                        result: rcl::ListParametersResult { names, prefixes },
                    };
                    if let Err(e) = s.list.reply(id, resp).await {
                        log::warn!(target: "pgame::ros", "list_parameters reply: {e:?}");
                    }
                },
                r = get.select_next_some() => { let (id, req) = r;
                    let p = store.snapshot();
                    let values = req.names.iter().map(|n| to_raw(p.get(n))).collect();
                    if let Err(e) = s.get.reply(id, rcl::GetParametersResponse { values }).await {
                        log::warn!(target: "pgame::ros", "get_parameters reply: {e:?}");
                    }
                },
                r = types.select_next_some() => { let (id, req) = r;
                    let p = store.snapshot();
                    let values = req.names.iter().map(|n| p.get(n).map_or(raw::ParameterType::NOT_SET, type_code)).collect();
                    if let Err(e) = s.types.reply(id, rcl::GetParameterTypesResponse { values }).await {
                        log::warn!(target: "pgame::ros", "get_parameter_types reply: {e:?}");
                    }
                },
                r = describe.select_next_some() => { let (id, req) = r;
                    let p = store.snapshot();
                    let values = req.names.iter().map(|n| descriptor(&store, &p, n)).collect();
                    if let Err(e) = s.describe.reply(id, rcl::DescribeParametersResponse { values }).await {
                        log::warn!(target: "pgame::ros", "describe_parameters reply: {e:?}");
                    }
                },
                r = set.select_next_some() => { let (id, req) = r;
                    let (results, changed) = store.set_each(writes(&req));
                    for (w, r) in req.parameter.iter().zip(&results) {
                        if let Err(why) = r {
                            log::warn!(target: "pgame::ros", "set_parameters `{}` refused: {why}", w.name);
                        }
                    }
                    publish(&s.events, &s.node_fq, Vec::new(), changed);
                    let results = results.into_iter().map(result).collect();
                    if let Err(e) = s.set.reply(id, rcl::SetParametersResponse { results }).await {
                        log::warn!(target: "pgame::ros", "set_parameters reply: {e:?}");
                    }
                },
                r = set_atomic.select_next_some() => { let (id, req) = r;
                    let (r, changed) = store.set_atomically(writes(&req));
                    if let Err(why) = &r {
                        log::warn!(target: "pgame::ros", "set_parameters_atomically refused: {why}");
                    }
                    publish(&s.events, &s.node_fq, Vec::new(), changed);
                    if let Err(e) = s.set_atomic.reply(id, rcl::SetParametersAtomicallyResponse { result: result(r) }).await {
                        log::warn!(target: "pgame::ros", "set_parameters_atomically reply: {e:?}");
                    }
                },
            }
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ros::args::{checks, parse_ros_args};

    #[test]
    fn list_respects_prefix_and_depth() {
        let names: Vec<String> = [
            "a",
            "road.lane_width",
            "road.lanes",
            "solver.exact.max_nodes",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        assert_eq!(list_names(&names, &[], 0).0.len(), 4);
        assert_eq!(list_names(&names, &[], 1).0, vec!["a".to_string()]);
        let (n, p) = list_names(&names, &["road".to_string()], 0);
        assert_eq!(
            n,
            vec!["road.lane_width".to_string(), "road.lanes".to_string()]
        );
        assert_eq!(p, vec!["road".to_string()]);
        assert!(list_names(&names, &["solver".to_string()], 1).0.is_empty());
    }

    static DECLS: &[ParamDecl] = &[
        ParamDecl {
            name: "period",
            default: ParamValue::Double(0.5),
            description: "",
            range: Range::Unbounded,
            check: checks::positive,
            read_only: true,
        },
        ParamDecl {
            name: "budget",
            default: ParamValue::Double(0.2),
            description: "",
            range: Range::Unbounded,
            check: checks::positive,
            read_only: false,
        },
        ParamDecl {
            name: "agents",
            default: ParamValue::Integer(5),
            description: "",
            range: Range::Unbounded,
            check: checks::positive_int,
            read_only: false,
        },
    ];

    fn store() -> ParamStore {
        let args = parse_ros_args(Vec::<String>::new()).expect("args");
        let p = Params::resolve(DECLS, &args, "/", "n").expect("params");
        let s = ParamStore::new(p, DECLS);
        s.set_validator(Box::new(|p: &Params| {
            if p.f64("budget")? >= p.f64("period")? {
                return Err(ArgsError::BadParameter {
                    name: "budget".into(),
                    reason: "must be shorter than period".into(),
                });
            }
            Ok(())
        }));
        s
    }

    fn d(x: f64) -> Option<ParamValue> {
        Some(ParamValue::Double(x))
    }

    #[test]
    fn writes_are_checked_like_start_up_and_refusals_keep_the_value() {
        let s = store();
        let g0 = s.generation();
        let (r, changed) = s.set_each(vec![
            ("budget".into(), d(0.1)),
            ("budget".into(), d(-1.0)),
            ("budget".into(), d(0.7)),
            ("agents".into(), Some(ParamValue::String("many".into()))),
            ("agents".into(), Some(ParamValue::Integer(3))),
            ("period".into(), d(0.25)),
            (USE_SIM_TIME.into(), Some(ParamValue::Bool(true))),
            ("nope".into(), d(1.0)),
            ("budget".into(), None),
            ("budget".into(), Some(ParamValue::Integer(0))),
        ]);
        assert!(r[0].is_ok() && r[4].is_ok(), "{r:?}");
        let err = |k: usize| r[k].clone().err().unwrap_or_default();
        assert!(
            err(1).contains("`budget`") && err(1).contains("> 0"),
            "{}",
            err(1)
        );
        assert!(
            err(2).contains("`budget`") && err(2).contains("shorter"),
            "{}",
            err(2)
        );
        assert!(
            err(3).contains("`agents` is of type integer") && err(3).contains("string"),
            "{}",
            err(3)
        );
        assert!(err(5).contains("`period` is read-only"), "{}", err(5));
        assert!(
            err(9).contains("`budget` is of type double, setting it to integer"),
            "{}",
            err(9)
        );
        assert!(err(6).contains("read-only"), "{}", err(6));
        assert!(err(7).contains("unknown parameter `nope`"), "{}", err(7));
        assert!(err(8).contains("cannot be unset"), "{}", err(8));
        let p = s.snapshot();
        assert_eq!(p.f64("budget"), Ok(0.1));
        assert_eq!(p.i64("agents"), Ok(3));
        assert_eq!(p.f64("period"), Ok(0.5));
        assert_eq!(changed.len(), 2);
        assert!(s.generation() > g0);
    }

    #[test]
    fn atomic_writes_are_all_or_nothing() {
        let s = store();
        let (r, changed) = s.set_atomically(vec![
            ("agents".into(), Some(ParamValue::Integer(2))),
            ("budget".into(), d(0.9)),
        ]);
        assert!(r.is_err() && changed.is_empty());
        assert_eq!(s.snapshot().i64("agents"), Ok(5));
        let (r, changed) = s.set_atomically(vec![
            ("agents".into(), Some(ParamValue::Integer(2))),
            ("budget".into(), d(0.3)),
        ]);
        assert!(r.is_ok() && changed.len() == 2);
        assert_eq!(s.snapshot().i64("agents"), Ok(2));
    }

    #[test]
    fn descriptors_announce_ranges() {
        assert_eq!(ranges(&Range::above_zero(5.0)).0[0].to_value, 5.0);
        let (f, i) = ranges(&Range::Integer { from: 1, to: 40 });
        assert!(f.is_empty());
        assert_eq!((i[0].from_value, i[0].to_value, i[0].step), (1, 40, 0));
        let (f, i) = ranges(&Range::MaxLen(256));
        assert!(f.is_empty() && i.is_empty());
    }

    #[test]
    fn wire_values_convert_both_ways() {
        for v in [
            ParamValue::Bool(true),
            ParamValue::Integer(-4),
            ParamValue::Double(0.25),
            ParamValue::String("pfo".into()),
            ParamValue::DoubleArray(vec![1.0, 2.0]),
            ParamValue::StringArray(vec!["a".into()]),
        ] {
            assert_eq!(from_raw(&to_raw(Some(&v))), Some(v));
        }
        assert_eq!(from_raw(&to_raw(None)), None);
    }
}
