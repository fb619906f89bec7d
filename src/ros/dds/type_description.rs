//! REP 2016 type descriptions and REP 2011 type hashes (`RIHS01_<sha256>`) of every type
//! the nodes use, and the `~/get_type_description` service
//! (`type_description_interfaces/srv/GetTypeDescription`) that hands them out.
//!
//! The descriptions are built from the `.msg`/`.srv` text embedded at build time
//! (`msg/msg/*.msg` for pgame_msgs, `launch_scripts/msg_std/` for the upstream ones), never
//! typed in by hand, following `rosidl_generator_type_description` (Jazzy):
//! - `.msg` types map to IDL as rosidl_adapter does (`byte` is `octet`, `char` is `uint8`,
//!   `Header` is `std_msgs/msg/Header`, a bare name is a type of the same package);
//! - a field's type is `{type_id, capacity, string_capacity, nested_type_name}` with the ids
//!   of `type_description_interfaces/msg/FieldType.msg`; `capacity` is an array's size or a
//!   bounded sequence's bound; a struct without fields gets rosidl's one `uint8` field;
//! - a service `pkg/srv/S` is a type with fields `request_message`, `response_message`,
//!   `event_message` (`S_Request`, `S_Response`, `S_Event`); `S_Event` is `info`
//!   (`service_msgs/msg/ServiceEventInfo`) and `request`/`response` as `[<=1]` sequences;
//! - the hash is SHA-256 of the description as Python's `json.dumps(..., separators=(", ",
//!   ": "))` writes it, keys in rosidl's order, default values left out, the referenced
//!   types (every nested type reached, transitively) sorted by name.
//!
//! The hashes are what `ros2 topic info -v` shows and what REP 2011 puts in each endpoint's
//! USER_DATA (`typehash=RIHS01_...;`, [`announced`]), which RustDDS sends in discovery with
//! pgame's patch (patches/rustdds-0.15.1).

use std::collections::{BTreeMap, BTreeSet};
use std::sync::OnceLock;

use futures::StreamExt;
use ros2_client::dds::rustdds::{policy::UserData, QosPolicies};
use ros2_client::dds::{Node, ServiceMapping};
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

use super::error::NodeError;
use super::service::DualServer;

/// `type_description_interfaces/msg/FieldType`.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct FieldType {
    pub type_id: u8,
    pub capacity: u64,
    pub string_capacity: u64,
    pub nested_type_name: String,
}

/// `type_description_interfaces/msg/Field`.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Field {
    pub name: String,
    pub r#type: FieldType,
    /// The default as rosidl writes it (`str()` of the value: `False`, `5`, text); left out
    /// of the hash.
    pub default_value: String,
}

/// `type_description_interfaces/msg/IndividualTypeDescription`.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct IndividualTypeDescription {
    pub type_name: String,
    pub fields: Vec<Field>,
}

/// `type_description_interfaces/msg/TypeDescription`.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct TypeDescription {
    pub type_description: IndividualTypeDescription,
    pub referenced_type_descriptions: Vec<IndividualTypeDescription>,
}

/// `type_description_interfaces/msg/TypeSource`.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct TypeSource {
    pub type_name: String,
    pub encoding: String,
    pub raw_file_contents: String,
}

/// `type_description_interfaces/msg/KeyValue`.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct KeyValue {
    pub key: String,
    pub value: String,
}

/// `type_description_interfaces/srv/GetTypeDescription` request.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct GetTypeDescriptionRequest {
    pub type_name: String,
    pub type_hash: String,
    pub include_type_sources: bool,
}

/// `type_description_interfaces/srv/GetTypeDescription` response.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct GetTypeDescriptionResponse {
    pub successful: bool,
    pub failure_reason: String,
    pub type_description: TypeDescription,
    pub type_sources: Vec<TypeSource>,
    pub extra_information: Vec<KeyValue>,
}

/// Why a type has no description.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum TypeDescError {
    #[error("unknown type `{0}`: this node uses no such type")]
    UnknownType(String),
    #[error("`{type_name}` refers to `{missing}`, whose definition is not embedded")]
    MissingReference { type_name: String, missing: String },
    #[error("{type_name}, line `{line}`: {reason}")]
    Parse {
        type_name: String,
        line: String,
        reason: String,
    },
}

// FieldType.msg ids of the element types, and the offsets of arrays and sequences.
const NESTED: u8 = 1;
const BOUNDED_STRING: u8 = 21;
const BOUNDED_WSTRING: u8 = 22;
const ARRAY: u8 = 48;
const BOUNDED_SEQUENCE: u8 = 96;
const UNBOUNDED_SEQUENCE: u8 = 144;

/// `.msg` primitive -> FieldType id (through rosidl_adapter's IDL mapping).
fn primitive_id(name: &str) -> Option<u8> {
    Some(match name {
        "int8" => 2,
        "uint8" | "char" => 3,
        "int16" => 4,
        "uint16" => 5,
        "int32" => 6,
        "uint32" => 7,
        "int64" => 8,
        "uint64" => 9,
        "float32" => 10,
        "float64" => 11,
        "bool" => 15,
        "byte" => 16,
        "string" => 17,
        "wstring" => 18,
        _ => return None,
    })
}

/// Where an embedded definition comes from: `pkg/msg/Name` or `pkg/srv/Name`, its text.
const SOURCES: &[(&str, &str)] = {
    macro_rules! std {
        ($pkg:literal, msg, $name:literal) => {
            (
                concat!($pkg, "/msg/", $name),
                include_str!(concat!(
                    "../../../launch_scripts/msg_std/",
                    $pkg,
                    "/",
                    $name,
                    ".msg"
                )),
            )
        };
        ($pkg:literal, srv, $name:literal) => {
            (
                concat!($pkg, "/srv/", $name),
                include_str!(concat!(
                    "../../../launch_scripts/msg_std/",
                    $pkg,
                    "/",
                    $name,
                    ".srv"
                )),
            )
        };
    }
    macro_rules! ours {
        ($name:literal) => {
            (
                concat!("pgame_msgs/msg/", $name),
                include_str!(concat!("../../../msg/msg/", $name, ".msg")),
            )
        };
    }
    &[
        ours!("PlannerStatus"),
        ours!("PredictedTrajectory"),
        ours!("VehicleBelief"),
        ours!("VehicleState"),
        ours!("VehicleStateArray"),
        std!("ackermann_msgs", msg, "AckermannDrive"),
        std!("ackermann_msgs", msg, "AckermannDriveStamped"),
        std!("builtin_interfaces", msg, "Time"),
        std!("diagnostic_msgs", msg, "DiagnosticArray"),
        std!("diagnostic_msgs", msg, "DiagnosticStatus"),
        std!("diagnostic_msgs", msg, "KeyValue"),
        std!("geometry_msgs", msg, "Point"),
        std!("geometry_msgs", msg, "Pose"),
        std!("geometry_msgs", msg, "PoseStamped"),
        std!("geometry_msgs", msg, "Quaternion"),
        std!("nav_msgs", msg, "Path"),
        std!("nav_msgs", msg, "Odometry"),
        std!("geometry_msgs", msg, "Accel"),
        std!("geometry_msgs", msg, "AccelWithCovariance"),
        std!("geometry_msgs", msg, "Point32"),
        std!("geometry_msgs", msg, "Polygon"),
        std!("geometry_msgs", msg, "PoseWithCovariance"),
        std!("geometry_msgs", msg, "Twist"),
        std!("geometry_msgs", msg, "TwistWithCovariance"),
        std!("unique_identifier_msgs", msg, "UUID"),
        std!("autoware_perception_msgs", msg, "ObjectClassification"),
        std!("autoware_perception_msgs", msg, "PredictedObject"),
        std!("autoware_perception_msgs", msg, "PredictedObjectKinematics"),
        std!("autoware_perception_msgs", msg, "PredictedObjects"),
        std!("autoware_perception_msgs", msg, "PredictedPath"),
        std!("autoware_perception_msgs", msg, "Shape"),
        std!("autoware_perception_msgs", msg, "TrackedObject"),
        std!("autoware_perception_msgs", msg, "TrackedObjectKinematics"),
        std!("autoware_perception_msgs", msg, "TrackedObjects"),
        std!("autoware_planning_msgs", msg, "Trajectory"),
        std!("autoware_planning_msgs", msg, "TrajectoryPoint"),
        std!("autoware_control_msgs", msg, "Control"),
        std!("autoware_control_msgs", msg, "Lateral"),
        std!("autoware_control_msgs", msg, "Longitudinal"),
        std!("rosgraph_msgs", msg, "Clock"),
        std!("std_msgs", msg, "Header"),
        std!("std_msgs", msg, "ColorRGBA"),
        std!("builtin_interfaces", msg, "Duration"),
        std!("geometry_msgs", msg, "Vector3"),
        std!("sensor_msgs", msg, "CompressedImage"),
        std!("visualization_msgs", msg, "Marker"),
        std!("visualization_msgs", msg, "MarkerArray"),
        std!("visualization_msgs", msg, "MeshFile"),
        std!("visualization_msgs", msg, "UVCoordinate"),
        std!("rcl_interfaces", msg, "FloatingPointRange"),
        std!("rcl_interfaces", msg, "IntegerRange"),
        std!("rcl_interfaces", msg, "ListParametersResult"),
        std!("rcl_interfaces", msg, "Log"),
        std!("rcl_interfaces", msg, "Parameter"),
        std!("rcl_interfaces", msg, "ParameterDescriptor"),
        std!("rcl_interfaces", msg, "ParameterEvent"),
        std!("rcl_interfaces", msg, "ParameterValue"),
        std!("rcl_interfaces", msg, "SetParametersResult"),
        std!("rcl_interfaces", srv, "DescribeParameters"),
        std!("rcl_interfaces", srv, "GetParameterTypes"),
        std!("rcl_interfaces", srv, "GetParameters"),
        std!("rcl_interfaces", srv, "ListParameters"),
        std!("rcl_interfaces", srv, "SetParameters"),
        std!("rcl_interfaces", srv, "SetParametersAtomically"),
        std!("service_msgs", msg, "ServiceEventInfo"),
        std!("type_description_interfaces", msg, "Field"),
        std!("type_description_interfaces", msg, "FieldType"),
        std!(
            "type_description_interfaces",
            msg,
            "IndividualTypeDescription"
        ),
        std!("type_description_interfaces", msg, "KeyValue"),
        std!("type_description_interfaces", msg, "TypeDescription"),
        std!("type_description_interfaces", msg, "TypeSource"),
        std!("type_description_interfaces", srv, "GetTypeDescription"),
    ]
};

/// The text of a line before its comment (a `#` outside a quoted default).
fn strip_comment(line: &str) -> &str {
    let mut quote: Option<char> = None;
    for (i, c) in line.char_indices() {
        match (quote, c) {
            (None, '#') => return &line[..i],
            (None, '"' | '\'') => quote = Some(c),
            (Some(q), c) if c == q => quote = None,
            _ => {}
        }
    }
    line
}

fn is_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// The FieldType of a `.msg` type token (`float64[]`, `string<=255`, `Header`, ...) in
/// package `package`.
fn field_type(token: &str, package: &str) -> Result<FieldType, String> {
    let (element, suffix) = match token.strip_suffix(']') {
        Some(t) => {
            let (e, inner) = t
                .rsplit_once('[')
                .ok_or_else(|| format!("`{token}`: `]` without `[`"))?;
            (e, Some(inner))
        }
        None => (token, None),
    };
    let bound = |s: &str| {
        s.parse::<u64>()
            .map_err(|_| format!("`{token}`: bad bound `{s}`"))
    };
    let (base, string_bound) = match element.split_once("<=") {
        Some((b, n)) => (b, Some(bound(n)?)),
        None => (element, None),
    };
    let mut ft = FieldType::default();
    match (primitive_id(base), string_bound) {
        (Some(17), Some(n)) => (ft.type_id, ft.string_capacity) = (BOUNDED_STRING, n),
        (Some(18), Some(n)) => (ft.type_id, ft.string_capacity) = (BOUNDED_WSTRING, n),
        (Some(_), Some(_)) => return Err(format!("`{token}`: a bound on a non-string")),
        (Some(id), None) => ft.type_id = id,
        (None, Some(_)) => return Err(format!("`{token}`: a bound on a non-string")),
        (None, None) => {
            ft.type_id = NESTED;
            ft.nested_type_name = match base.split_once('/') {
                Some((pkg, name)) if is_identifier(pkg) && is_identifier(name) => {
                    format!("{pkg}/msg/{name}")
                }
                None if base == "Header" => "std_msgs/msg/Header".to_string(),
                None if is_identifier(base) => format!("{package}/msg/{base}"),
                _ => return Err(format!("`{token}`: not a type name")),
            };
        }
    }
    match suffix {
        None => {}
        Some("") => ft.type_id += UNBOUNDED_SEQUENCE,
        Some(s) => match s.strip_prefix("<=") {
            Some(n) => (ft.type_id, ft.capacity) = (ft.type_id + BOUNDED_SEQUENCE, bound(n)?),
            None => (ft.type_id, ft.capacity) = (ft.type_id + ARRAY, bound(s)?),
        },
    }
    Ok(ft)
}

/// A default value as rosidl's description has it (`str()` of the Python value).
fn default_text(type_id: u8, raw: &str) -> String {
    let raw = raw.trim();
    match (type_id, raw) {
        (15, "true" | "True" | "1") => "True".to_string(),
        (15, "false" | "False" | "0") => "False".to_string(),
        (17 | 18 | 21 | 22, s) if s.len() >= 2 && (s.starts_with('"') || s.starts_with('\'')) => {
            s[1..s.len() - 1].to_string()
        }
        _ => raw.to_string(),
    }
}

/// The fields of one `.msg` text (or one half of a `.srv`) of type `type_name`.
fn parse_fields(type_name: &str, text: &str) -> Result<Vec<Field>, TypeDescError> {
    let package = type_name.split('/').next().unwrap_or_default();
    let mut fields = Vec::new();
    for raw in text.lines() {
        let line = strip_comment(raw).trim();
        if line.is_empty() {
            continue;
        }
        let err = |reason: String| TypeDescError::Parse {
            type_name: type_name.to_string(),
            line: line.to_string(),
            reason,
        };
        let (token, rest) = line
            .split_once(char::is_whitespace)
            .ok_or_else(|| err("a type without a name".into()))?;
        let rest = rest.trim_start();
        let name_end = rest.find(|c: char| c.is_whitespace() || c == '=');
        let (name, after) = rest.split_at(name_end.unwrap_or(rest.len()));
        if !is_identifier(name) {
            return Err(err(format!("`{name}` is not a field name")));
        }
        if after.trim_start().starts_with('=') {
            continue; // a constant: not part of the description
        }
        let ft = field_type(token, package).map_err(err)?;
        let default_value = default_text(ft.type_id, after);
        fields.push(Field {
            name: name.to_string(),
            r#type: ft,
            default_value,
        });
    }
    if fields.is_empty() {
        fields.push(Field {
            name: "structure_needs_at_least_one_member".into(),
            r#type: FieldType {
                type_id: 3,
                ..FieldType::default()
            },
            default_value: String::new(),
        });
    }
    Ok(fields)
}

fn nested(type_id: u8, capacity: u64, name: String) -> FieldType {
    FieldType {
        type_id,
        capacity,
        string_capacity: 0,
        nested_type_name: name,
    }
}

fn plain(name: &str, r#type: FieldType) -> Field {
    Field {
        name: name.into(),
        r#type,
        default_value: String::new(),
    }
}

/// Every individual description, by type name, with the source of the top-level types.
struct Registry {
    types: BTreeMap<String, IndividualTypeDescription>,
    sources: BTreeMap<String, (&'static str, &'static str)>,
}

impl Registry {
    fn build() -> Result<Registry, TypeDescError> {
        let mut types = BTreeMap::new();
        let mut sources = BTreeMap::new();
        let mut add = |name: String, fields: Vec<Field>| {
            types.insert(
                name.clone(),
                IndividualTypeDescription {
                    type_name: name,
                    fields,
                },
            );
        };
        for &(name, text) in SOURCES {
            if name.contains("/srv/") {
                let (req, resp) = split_srv(text).ok_or_else(|| TypeDescError::Parse {
                    type_name: name.to_string(),
                    line: String::new(),
                    reason: "a .srv without its `---` line".into(),
                })?;
                let (rq, rs, ev) = (
                    format!("{name}_Request"),
                    format!("{name}_Response"),
                    format!("{name}_Event"),
                );
                add(rq.clone(), parse_fields(&rq, req)?);
                add(rs.clone(), parse_fields(&rs, resp)?);
                add(
                    ev.clone(),
                    vec![
                        plain(
                            "info",
                            nested(NESTED, 0, "service_msgs/msg/ServiceEventInfo".into()),
                        ),
                        plain("request", nested(NESTED + BOUNDED_SEQUENCE, 1, rq.clone())),
                        plain("response", nested(NESTED + BOUNDED_SEQUENCE, 1, rs.clone())),
                    ],
                );
                add(
                    name.to_string(),
                    vec![
                        plain("request_message", nested(NESTED, 0, rq)),
                        plain("response_message", nested(NESTED, 0, rs)),
                        plain("event_message", nested(NESTED, 0, ev)),
                    ],
                );
                sources.insert(name.to_string(), ("srv", text));
            } else {
                add(name.to_string(), parse_fields(name, text)?);
                sources.insert(name.to_string(), ("msg", text));
            }
        }
        Ok(Registry { types, sources })
    }

    fn full(&self, type_name: &str) -> Result<TypeDescription, TypeDescError> {
        let top = self
            .types
            .get(type_name)
            .ok_or_else(|| TypeDescError::UnknownType(type_name.to_string()))?;
        let mut seen = BTreeSet::new();
        let mut queue: Vec<&str> = nested_names(top).collect();
        while let Some(n) = queue.pop() {
            if seen.insert(n.to_string()) {
                let t = self
                    .types
                    .get(n)
                    .ok_or_else(|| TypeDescError::MissingReference {
                        type_name: type_name.to_string(),
                        missing: n.to_string(),
                    })?;
                queue.extend(nested_names(t));
            }
        }
        Ok(TypeDescription {
            type_description: top.clone(),
            // BTreeSet iterates in byte order, as Python's sorted() orders these ASCII names.
            referenced_type_descriptions: seen.iter().map(|n| self.types[n].clone()).collect(),
        })
    }
}

fn nested_names(t: &IndividualTypeDescription) -> impl Iterator<Item = &str> {
    t.fields
        .iter()
        .map(|f| f.r#type.nested_type_name.as_str())
        .filter(|n| !n.is_empty())
}

/// A `.srv` text's request and response halves (split at the `---` line).
fn split_srv(text: &str) -> Option<(&str, &str)> {
    let mut offset = 0;
    for line in text.split_inclusive('\n') {
        if line.trim() == "---" {
            return Some((&text[..offset], &text[offset + line.len()..]));
        }
        offset += line.len();
    }
    None
}

fn registry() -> Result<&'static Registry, TypeDescError> {
    static REGISTRY: OnceLock<Result<Registry, TypeDescError>> = OnceLock::new();
    REGISTRY
        .get_or_init(Registry::build)
        .as_ref()
        .map_err(Clone::clone)
}

/// The full description of `type_name` (`pkg/msg/Name` or `pkg/srv/Name`).
pub fn describe(type_name: &str) -> Result<TypeDescription, TypeDescError> {
    registry()?.full(type_name)
}

/// The top-level types described here (`.msg` and `.srv` files), sorted.
pub fn type_names() -> Vec<&'static str> {
    let mut v: Vec<&str> = SOURCES.iter().map(|(n, _)| *n).collect();
    v.sort_unstable();
    v
}

/// Python's `json.dumps` of a string with `ensure_ascii=True`.
fn json_string(out: &mut String, s: &str) {
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            '\u{8}' => out.push_str("\\b"),
            '\u{c}' => out.push_str("\\f"),
            c if (c as u32) < 0x20 || (c as u32) > 0x7e => {
                let mut buf = [0u16; 2];
                for unit in c.encode_utf16(&mut buf) {
                    out.push_str(&format!("\\u{unit:04x}"));
                }
            }
            c => out.push(c),
        }
    }
    out.push('"');
}

fn json_individual(out: &mut String, t: &IndividualTypeDescription) {
    out.push_str("{\"type_name\": ");
    json_string(out, &t.type_name);
    out.push_str(", \"fields\": [");
    for (i, f) in t.fields.iter().enumerate() {
        if i > 0 {
            out.push_str(", ");
        }
        out.push_str("{\"name\": ");
        json_string(out, &f.name);
        let ft = &f.r#type;
        out.push_str(&format!(
            ", \"type\": {{\"type_id\": {}, \"capacity\": {}, \"string_capacity\": {}, \"nested_type_name\": ",
            ft.type_id, ft.capacity, ft.string_capacity
        ));
        json_string(out, &ft.nested_type_name);
        out.push_str("}}");
    }
    out.push_str("]}");
}

/// The text rosidl hashes: the description as JSON, without default values.
pub fn hashable_json(d: &TypeDescription) -> String {
    let mut out = String::from("{\"type_description\": ");
    json_individual(&mut out, &d.type_description);
    out.push_str(", \"referenced_type_descriptions\": [");
    for (i, t) in d.referenced_type_descriptions.iter().enumerate() {
        if i > 0 {
            out.push_str(", ");
        }
        json_individual(&mut out, t);
    }
    out.push_str("]}");
    out
}

/// The REP 2011 hash of a description: `RIHS01_` and the SHA-256 of [`hashable_json`].
pub fn rihs01(d: &TypeDescription) -> String {
    let digest = Sha256::digest(hashable_json(d).as_bytes());
    let hex: String = digest.iter().map(|b| format!("{b:02x}")).collect();
    format!("RIHS01_{hex}")
}

/// The hash of `type_name`.
pub fn type_hash(type_name: &str) -> Result<String, TypeDescError> {
    describe(type_name).map(|d| rihs01(&d))
}

/// The USER_DATA an endpoint of `type_name` (`pkg/msg/Name`, `pkg/srv/Name`) announces
/// (REP 2011: `typehash=RIHS01_<hex>;`). A type without an embedded definition is a build
/// defect: logged, and the endpoint announces nothing (peers then show its hash as invalid).
pub fn announced(type_name: &str) -> Option<UserData> {
    match type_hash(type_name) {
        Ok(h) => Some(ros2_client::builtin_topics::type_hash_user_data(&h)),
        Err(e) => {
            log::warn!(target: "pgame::ros", "no type hash to announce for {type_name}: {e}");
            None
        }
    }
}

/// `qos` with the USER_DATA of `type_name` ([`announced`]).
pub fn with_type_hash(qos: QosPolicies, type_name: &str) -> QosPolicies {
    match announced(type_name) {
        Some(u) => qos.with_user_data(u),
        None => qos,
    }
}

/// The source texts of a description: the type's own file and each referenced type that
/// has one (the `_Request`/`_Response`/`_Event` parts of a service are in its `.srv`).
fn sources(d: &TypeDescription) -> Result<Vec<TypeSource>, TypeDescError> {
    let reg = registry()?;
    Ok(std::iter::once(&d.type_description)
        .chain(&d.referenced_type_descriptions)
        .filter_map(|t| {
            reg.sources
                .get(&t.type_name)
                .map(|(encoding, text)| TypeSource {
                    type_name: t.type_name.clone(),
                    encoding: encoding.to_string(),
                    raw_file_contents: text.to_string(),
                })
        })
        .collect())
}

/// The answer to one request: unknown types and mismatched hashes fail with a reason (an
/// empty `type_hash` asks for whatever this node has).
pub fn answer(req: &GetTypeDescriptionRequest) -> GetTypeDescriptionResponse {
    let fail = |reason: String| GetTypeDescriptionResponse {
        successful: false,
        failure_reason: reason,
        ..GetTypeDescriptionResponse::default()
    };
    let d = match describe(&req.type_name) {
        Ok(d) => d,
        Err(e) => return fail(e.to_string()),
    };
    let hash = rihs01(&d);
    if !req.type_hash.is_empty() && req.type_hash != hash {
        return fail(format!(
            "type hash mismatch for `{}`: asked for {}, this node has {hash}",
            req.type_name, req.type_hash
        ));
    }
    let type_sources = if req.include_type_sources {
        match sources(&d) {
            Ok(s) => s,
            Err(e) => return fail(e.to_string()),
        }
    } else {
        Vec::new()
    };
    GetTypeDescriptionResponse {
        successful: true,
        failure_reason: String::new(),
        type_description: d,
        type_sources,
        extra_information: vec![KeyValue {
            key: "type_hash".into(),
            value: hash,
        }],
    }
}

/// Creates `~/get_type_description` on `node` (both request/reply mappings, or `forced`)
/// and answers it until the process ends.
pub fn serve(
    node: &mut Node,
    participant: &ros2_client::dds::rustdds::DomainParticipant,
    forced: Option<ServiceMapping>,
) -> Result<(), NodeError> {
    // A broken embedded definition is a build defect; say so at start, not per request.
    registry().map_err(|e| NodeError::Dds(format!("type descriptions: {e}")))?;
    let fq = node.fully_qualified_name();
    let base = if fq == "/" { String::new() } else { fq };
    let server: DualServer<GetTypeDescriptionRequest, GetTypeDescriptionResponse> =
        DualServer::create(
            node,
            participant,
            &format!("{base}/get_type_description"),
            "type_description_interfaces",
            "GetTypeDescription",
            &super::qos::default_qos(),
            announced("type_description_interfaces/srv/GetTypeDescription"),
            forced,
        )?;
    tokio::spawn(async move {
        let requests = server.requests();
        futures::pin_mut!(requests);
        while let Some((to, req)) = requests.next().await {
            let resp = answer(&req);
            if !resp.successful {
                log::info!(target: "pgame::ros", "get_type_description `{}`: {}", req.type_name, resp.failure_reason);
            }
            if let Err(e) = server.reply(to, resp).await {
                log::warn!(target: "pgame::ros", "get_type_description reply: {e}");
            }
        }
    });
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Hashes rosidl generated (Jazzy), as published elsewhere; see each entry.
    const KNOWN: &[(&str, &str)] = &[
        // xblick/xblick src/xblick/ros.py TYPE_HASHES ("from ROS 2 Jazzy's
        // share/<package>/<msg|srv>/<Name>.json"); Time also in the nano-ros fixture
        // packages/testing/nros-tests/fixtures/ros-editions/jazzy/hashes.txt.
        (
            "builtin_interfaces/msg/Time",
            "RIHS01_b106235e25a4c5ed35098aa0a61a3ee9c9b18d197f398b0e4206cea9acf9c197",
        ),
        // The nano-ros Jazzy fixture (as above), "captured live from Jazzy".
        (
            "std_msgs/msg/Header",
            "RIHS01_f49fb3ae2cf070f793645ff749683ac6b06203e41c891e17701b1cb597ce6a01",
        ),
        // xblick/xblick src/xblick/ros.py TYPE_HASHES (Jazzy share/*.json), from here on.
        (
            "diagnostic_msgs/msg/DiagnosticArray",
            "RIHS01_5a8a36efb05fb25070fa0fb3810290c0e6cd4862b54a8fb975a1ee8dc55a333e",
        ),
        (
            "nav_msgs/msg/Odometry",
            "RIHS01_3cc97dc7fb7502f8714462c526d369e35b603cfc34d946e3f2eda2766dfec6e0",
        ),
        (
            "rosgraph_msgs/msg/Clock",
            "RIHS01_692f7a66e93a3c83e71765d033b60349ba68023a8c689a79e48078bcb5c58564",
        ),
        (
            "rcl_interfaces/msg/ParameterEvent",
            "RIHS01_043e627780fcad87a22d225bc2a037361dba713fca6a6b9f4b869a5aa0393204",
        ),
        (
            "rcl_interfaces/srv/DescribeParameters",
            "RIHS01_845b484d71eb0673dae682f2e3ba3c4851a65a3dcfb97bddd82c5b57e91e4cff",
        ),
        (
            "rcl_interfaces/srv/GetParameterTypes",
            "RIHS01_da199c878688b3e530bdfe3ca8f74cb9fa0c303101e980a9e8f260e25e1c80ca",
        ),
        (
            "rcl_interfaces/srv/GetParameters",
            "RIHS01_bf9803d5c74cf989a5de3e0c2e99444599a627c7ff75f97b8c05b01003675cbc",
        ),
        (
            "rcl_interfaces/srv/ListParameters",
            "RIHS01_3e6062bfbb27bfb8730d4cef2558221f51a11646d78e7bb30a1e83afac3aad9d",
        ),
        (
            "rcl_interfaces/srv/SetParameters",
            "RIHS01_56eed9a67e169f9cb6c1f987bc88f868c14a8fc9f743a263bc734c154015d7e0",
        ),
        (
            "rcl_interfaces/srv/SetParametersAtomically",
            "RIHS01_0e192ef259c07fc3c07a13191d27002222e65e00ccec653ca05e856f79285fcd",
        ),
    ];

    #[test]
    fn hashes_equal_the_ones_rosidl_generated() {
        let wrong: Vec<String> = KNOWN
            .iter()
            .filter_map(|(name, want)| match type_hash(name) {
                Ok(h) if h == *want => None,
                other => Some(format!("{name}: {other:?}, rosidl: {want}")),
            })
            .collect();
        assert!(wrong.is_empty(), "{wrong:#?}");
    }

    #[test]
    fn every_embedded_type_is_described() {
        for name in type_names() {
            let d = describe(name).unwrap_or_else(|e| panic!("{name}: {e}"));
            assert_eq!(d.type_description.type_name, name);
            let h = rihs01(&d);
            assert!(h.starts_with("RIHS01_") && h.len() == 7 + 64, "{h}");
        }
    }

    #[test]
    fn the_json_is_rosidls() {
        let d = describe("std_msgs/msg/Header").expect("header");
        assert_eq!(
            hashable_json(&d),
            "{\"type_description\": {\"type_name\": \"std_msgs/msg/Header\", \"fields\": [\
             {\"name\": \"stamp\", \"type\": {\"type_id\": 1, \"capacity\": 0, \"string_capacity\": 0, \
             \"nested_type_name\": \"builtin_interfaces/msg/Time\"}}, {\"name\": \"frame_id\", \"type\": \
             {\"type_id\": 17, \"capacity\": 0, \"string_capacity\": 0, \"nested_type_name\": \"\"}}]}, \
             \"referenced_type_descriptions\": [{\"type_name\": \"builtin_interfaces/msg/Time\", \
             \"fields\": [{\"name\": \"sec\", \"type\": {\"type_id\": 6, \"capacity\": 0, \
             \"string_capacity\": 0, \"nested_type_name\": \"\"}}, {\"name\": \"nanosec\", \"type\": \
             {\"type_id\": 7, \"capacity\": 0, \"string_capacity\": 0, \"nested_type_name\": \"\"}}]}]}"
        );
        let mut s = String::new();
        json_string(&mut s, "a\"é\u{1F600}");
        assert_eq!(s, "\"a\\\"\\u00e9\\ud83d\\ude00\"");
    }

    #[test]
    fn field_types_follow_field_type_msg() {
        let ft = |t| field_type(t, "p").expect(t);
        assert_eq!(ft("byte").type_id, 16);
        assert_eq!(ft("char").type_id, 3);
        assert_eq!(ft("float64[]").type_id, 155);
        assert_eq!((ft("char[16]").type_id, ft("char[16]").capacity), (51, 16));
        let b = ft("IntegerRange[<=1]");
        assert_eq!(
            (b.type_id, b.capacity, b.nested_type_name.as_str()),
            (97, 1, "p/msg/IntegerRange")
        );
        let s = ft("string<=255");
        assert_eq!((s.type_id, s.string_capacity), (21, 255));
        let s = ft("string<=8[<=3]");
        assert_eq!((s.type_id, s.capacity, s.string_capacity), (117, 3, 8));
        assert_eq!(ft("Header").nested_type_name, "std_msgs/msg/Header");
        assert!(field_type("float64<=3", "p").is_err());
        assert!(field_type("a/b/c", "p").is_err());
        assert!(field_type("x[", "p").is_err());
        assert!(field_type("x[y]", "p").is_err());
    }

    #[test]
    fn constants_comments_and_defaults_stay_out_of_the_hash() {
        let f = parse_fields(
            "p/msg/T",
            "uint8 A=1\nuint8 B = 2 # two\nbool flag false # c\nstring s \"x#y\"\nint32 n\n",
        )
        .expect("fields");
        let names: Vec<&str> = f.iter().map(|f| f.name.as_str()).collect();
        assert_eq!(names, ["flag", "s", "n"]);
        assert_eq!(f[0].default_value, "False");
        assert_eq!(f[1].default_value, "x#y");
        let empty = parse_fields("p/msg/E", "# nothing\nuint8 C=3\n").expect("empty");
        assert_eq!(empty[0].name, "structure_needs_at_least_one_member");
        assert!(parse_fields("p/msg/B", "int32\n").is_err());
        assert!(parse_fields("p/msg/B", "int32 9x\n").is_err());
    }

    #[test]
    fn requests_are_checked() {
        let req = |name: &str, hash: &str| GetTypeDescriptionRequest {
            type_name: name.into(),
            type_hash: hash.into(),
            include_type_sources: true,
        };
        let ok = answer(&req("pgame_msgs/msg/VehicleStateArray", ""));
        assert!(ok.successful, "{}", ok.failure_reason);
        let names: Vec<&str> = ok
            .type_sources
            .iter()
            .map(|s| s.type_name.as_str())
            .collect();
        assert_eq!(
            names,
            [
                "pgame_msgs/msg/VehicleStateArray",
                "builtin_interfaces/msg/Time",
                "pgame_msgs/msg/VehicleState",
                "std_msgs/msg/Header"
            ]
        );
        assert!(ok.type_sources.iter().all(|s| s.encoding == "msg"));
        let hash = type_hash("pgame_msgs/msg/VehicleStateArray").expect("hash");
        assert!(answer(&req("pgame_msgs/msg/VehicleStateArray", &hash)).successful);
        let bad = answer(&req("pgame_msgs/msg/VehicleStateArray", "RIHS01_00"));
        assert!(!bad.successful && bad.failure_reason.contains("mismatch"));
        let unknown = answer(&req("nope_msgs/msg/Nothing", ""));
        assert!(!unknown.successful && unknown.failure_reason.contains("unknown type"));
        let srv = answer(&req(
            "type_description_interfaces/srv/GetTypeDescription",
            "",
        ));
        assert!(srv.successful && srv.type_sources[0].encoding == "srv");
    }
}
