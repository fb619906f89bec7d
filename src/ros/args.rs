//! The standard ROS 2 command line (`--ros-args ...`) and ROS 2 parameter files.
//!
//! Supported, as `rcl` does: `--params-file FILE`, `-p|--param name:=value`,
//! `-r|--remap __node:=NAME`, `__ns:=/NS`, `from:=to` (topic remapping, also
//! `node:from:=to`), `--log-level LEVEL`, `--enable-rosout-logs`/`--disable-rosout-logs`,
//! `-e|--enclave NAME` (the DDS Security enclave, applied by security.rs),
//! and the `--` terminator. Parameter values from `-p` are YAML scalars or flow sequences,
//! like `rcl` parses them. Files are ROS 2 parameter YAML: a node key (`/**`, `name`,
//! `/name`, `/ns/name`, `/**/name`) holding `ros__parameters:`; nested maps become
//! dotted names.
//!
//! Nothing here knows DDS; the node layer applies the result.

use std::collections::BTreeMap;
use std::fmt;
use std::path::{Path, PathBuf};

/// A parameter value, with the ROS 2 parameter types.
#[derive(Clone, Debug, PartialEq)]
pub enum ParamValue {
    Bool(bool),
    Integer(i64),
    Double(f64),
    String(String),
    BoolArray(Vec<bool>),
    IntegerArray(Vec<i64>),
    DoubleArray(Vec<f64>),
    StringArray(Vec<String>),
}

impl ParamValue {
    /// ROS 2 type name, for messages.
    pub fn type_name(&self) -> &'static str {
        match self {
            ParamValue::Bool(_) => "bool",
            ParamValue::Integer(_) => "integer",
            ParamValue::Double(_) => "double",
            ParamValue::String(_) => "string",
            ParamValue::BoolArray(_) => "bool array",
            ParamValue::IntegerArray(_) => "integer array",
            ParamValue::DoubleArray(_) => "double array",
            ParamValue::StringArray(_) => "string array",
        }
    }

    /// Converts `self` to the type of `like` where ROS would accept it (an integer where a
    /// double is declared); `None` if the types are incompatible.
    pub fn coerce_like(self, like: &ParamValue) -> Option<ParamValue> {
        match (self, like) {
            (ParamValue::Integer(i), ParamValue::Double(_)) => Some(ParamValue::Double(i as f64)),
            (ParamValue::IntegerArray(a), ParamValue::DoubleArray(_)) => Some(
                ParamValue::DoubleArray(a.into_iter().map(|i| i as f64).collect()),
            ),
            (v, l) if std::mem::discriminant(&v) == std::mem::discriminant(l) => Some(v),
            // An empty YAML list parses as an empty string array; accept it as any array.
            (ParamValue::StringArray(a), ParamValue::DoubleArray(_)) if a.is_empty() => {
                Some(ParamValue::DoubleArray(Vec::new()))
            }
            (ParamValue::StringArray(a), ParamValue::IntegerArray(_)) if a.is_empty() => {
                Some(ParamValue::IntegerArray(Vec::new()))
            }
            (ParamValue::StringArray(a), ParamValue::BoolArray(_)) if a.is_empty() => {
                Some(ParamValue::BoolArray(Vec::new()))
            }
            _ => None,
        }
    }

    pub fn as_f64(&self) -> Option<f64> {
        match self {
            ParamValue::Double(d) => Some(*d),
            ParamValue::Integer(i) => Some(*i as f64),
            _ => None,
        }
    }
    pub fn as_i64(&self) -> Option<i64> {
        match self {
            ParamValue::Integer(i) => Some(*i),
            _ => None,
        }
    }
    pub fn as_bool(&self) -> Option<bool> {
        match self {
            ParamValue::Bool(b) => Some(*b),
            _ => None,
        }
    }
    pub fn as_str(&self) -> Option<&str> {
        match self {
            ParamValue::String(s) => Some(s),
            _ => None,
        }
    }

    fn from_json(v: &serde_json::Value) -> Result<ParamValue, String> {
        use serde_json::Value;
        Ok(match v {
            Value::Bool(b) => ParamValue::Bool(*b),
            Value::Number(n) => match n.as_i64() {
                Some(i) => ParamValue::Integer(i),
                None => ParamValue::Double(n.as_f64().ok_or("number out of range")?),
            },
            Value::String(s) => ParamValue::String(s.clone()),
            Value::Array(a) => {
                if a.is_empty() {
                    ParamValue::StringArray(Vec::new())
                } else if a.iter().all(Value::is_boolean) {
                    ParamValue::BoolArray(a.iter().filter_map(Value::as_bool).collect())
                } else if a.iter().all(|x| x.as_i64().is_some()) {
                    ParamValue::IntegerArray(a.iter().filter_map(Value::as_i64).collect())
                } else if a.iter().all(Value::is_number) {
                    ParamValue::DoubleArray(a.iter().filter_map(Value::as_f64).collect())
                } else if a.iter().all(Value::is_string) {
                    ParamValue::StringArray(
                        a.iter()
                            .filter_map(Value::as_str)
                            .map(str::to_string)
                            .collect(),
                    )
                } else {
                    return Err("arrays must hold elements of one type".into());
                }
            }
            Value::Null => return Err("null is not a parameter value".into()),
            Value::Object(_) => return Err("a map is not a parameter value".into()),
        })
    }
}

impl fmt::Display for ParamValue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fn list<T: fmt::Display>(f: &mut fmt::Formatter<'_>, a: &[T]) -> fmt::Result {
            write!(f, "[")?;
            for (i, x) in a.iter().enumerate() {
                if i > 0 {
                    write!(f, ", ")?;
                }
                write!(f, "{x}")?;
            }
            write!(f, "]")
        }
        match self {
            ParamValue::Bool(b) => write!(f, "{b}"),
            ParamValue::Integer(i) => write!(f, "{i}"),
            ParamValue::Double(d) => write!(f, "{d:?}"),
            ParamValue::String(s) => write!(f, "{s:?}"),
            ParamValue::BoolArray(a) => list(f, a),
            ParamValue::IntegerArray(a) => list(f, a),
            ParamValue::DoubleArray(a) => list(f, a),
            ParamValue::StringArray(a) => {
                let quoted: Vec<String> = a.iter().map(|s| format!("{s:?}")).collect();
                list(f, &quoted)
            }
        }
    }
}

/// What went wrong with the command line or a parameter.
#[derive(Debug, thiserror::Error, PartialEq)]
#[non_exhaustive]
pub enum ArgsError {
    #[error("--ros-args: {flag} needs a value")]
    MissingValue { flag: String },
    #[error("--ros-args: unknown argument `{0}`")]
    UnknownArgument(String),
    #[error("--ros-args: `{0}` is not of the form name:=value")]
    NotAssignment(String),
    #[error(
        "--ros-args: invalid node name `{0}` (letters, digits and `_`, not starting with a digit)"
    )]
    BadNodeName(String),
    #[error("--ros-args: invalid namespace `{0}` (absolute, like /vehicle_1)")]
    BadNamespace(String),
    #[error("--ros-args: invalid enclave name `{0}` (absolute, like /pgame_planner)")]
    BadEnclave(String),
    #[error("cannot read parameter file {path}: {reason}")]
    ParamsFileRead { path: PathBuf, reason: String },
    #[error("parameter file {path}: {reason}")]
    ParamsFileFormat { path: PathBuf, reason: String },
    #[error("parameter `{name}`: {reason}")]
    BadParameter { name: String, reason: String },
    #[error("unknown parameter `{name}` (from {source_desc}); known parameters: {known}")]
    UnknownParameter {
        name: String,
        source_desc: String,
        known: String,
    },
}

/// The parsed `--ros-args` part of a command line.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RosArgs {
    /// Parameter files in the order given; later ones override earlier ones.
    pub params_files: Vec<PathBuf>,
    /// `-p name:=value` overrides in order (applied after all files).
    pub param_overrides: Vec<(String, ParamValue)>,
    /// `-r __node:=NAME`.
    pub node_name: Option<String>,
    /// `-r __ns:=/NS`.
    pub namespace: Option<String>,
    /// `-r from:=to` topic remaps (without node prefix, or with this node's).
    pub remaps: Vec<(String, String)>,
    /// `--log-level LEVEL` (a log filter like `info` or `pgame=debug`).
    pub log_level: Option<String>,
    /// `--disable-rosout-logs` turns publishing to `/rosout` off.
    pub rosout: bool,
    /// `-e|--enclave NAME`: the DDS Security enclave (see security.rs).
    pub enclave: Option<String>,
    /// Arguments outside `--ros-args` (the node's own).
    pub other: Vec<String>,
}

/// Parses `args` (without the program name).
pub fn parse_ros_args<I, S>(args: I) -> Result<RosArgs, ArgsError>
where
    I: IntoIterator<Item = S>,
    S: Into<String>,
{
    let mut out = RosArgs {
        rosout: true,
        ..Default::default()
    };
    let mut in_ros = false;
    let mut it = args.into_iter().map(Into::into);
    // Remaps with a node prefix apply only to the node they name; kept until the
    // final node name is known.
    let mut prefixed: Vec<(String, String, String)> = Vec::new();
    while let Some(arg) = it.next() {
        if !in_ros {
            if arg == "--ros-args" {
                in_ros = true;
            } else {
                out.other.push(arg);
            }
            continue;
        }
        let mut value_of = |flag: &str| {
            it.next().ok_or_else(|| ArgsError::MissingValue {
                flag: flag.to_string(),
            })
        };
        match arg.as_str() {
            "--" => in_ros = false,
            "--ros-args" => {}
            "--params-file" => out.params_files.push(PathBuf::from(value_of(&arg)?)),
            "-p" | "--param" => {
                let a = value_of(&arg)?;
                let (name, value) = split_assignment(&a)?;
                let value = parse_value_text(value).map_err(|reason| ArgsError::BadParameter {
                    name: name.to_string(),
                    reason,
                })?;
                out.param_overrides.push((name.to_string(), value));
            }
            "-r" | "--remap" => {
                let a = value_of(&arg)?;
                let (from, to) = split_assignment(&a)?;
                match from {
                    "__node" | "__name" => {
                        validate_base_name(to)?;
                        out.node_name = Some(to.to_string());
                    }
                    "__ns" => {
                        out.namespace = Some(normalise_namespace(to)?);
                    }
                    _ => match from.split_once(':') {
                        Some((node, topic)) if !node.is_empty() && !topic.starts_with('=') => {
                            prefixed.push((node.to_string(), topic.to_string(), to.to_string()))
                        }
                        _ => out.remaps.push((from.to_string(), to.to_string())),
                    },
                }
            }
            "--log-level" => out.log_level = Some(value_of(&arg)?),
            "--enable-rosout-logs" => out.rosout = true,
            "--disable-rosout-logs" => out.rosout = false,
            "--enable-stdout-logs"
            | "--disable-stdout-logs"
            | "--enable-external-lib-logs"
            | "--disable-external-lib-logs" => {}
            "-e" | "--enclave" => {
                let name = value_of(&arg)?;
                validate_enclave_name(&name)?;
                out.enclave = Some(name);
            }
            "--log-config-file" => {
                value_of(&arg)?;
            }
            _ => return Err(ArgsError::UnknownArgument(arg)),
        }
    }
    // Keep node-prefixed remaps for later resolution by `remaps_for`.
    for (node, from, to) in prefixed {
        out.remaps.push((format!("{node}:{from}"), to));
    }
    Ok(out)
}

impl RosArgs {
    /// The topic remaps that apply to a node with base name `node`: plain ones and those
    /// prefixed with `node:`. Later remaps win.
    pub fn remaps_for(&self, node: &str) -> Vec<(String, String)> {
        self.remaps
            .iter()
            .filter_map(|(from, to)| match from.split_once(':') {
                Some((n, f)) if n == node => Some((f.to_string(), to.clone())),
                Some(_) => None,
                None => Some((from.clone(), to.clone())),
            })
            .collect()
    }
}

/// Resolves a topic name as rcl does, then applies the remaps (the last matching one wins):
/// `/clock` stays absolute, `ego/state` is relative to the namespace (`/car1/ego/state` in
/// `/car1`), `~/x` is private to the node (`/car1/pgame_planner/x`). A remap's two sides are
/// resolved the same way, so `ego/command:=cmd` and `/car1/ego/command:=cmd` both move the
/// node's `ego/command` in `/car1` to `/car1/cmd`. `namespace` is absolute (`/` for the root).
pub fn resolve_topic_name(
    topic: &str,
    namespace: &str,
    node: &str,
    remaps: &[(String, String)],
) -> String {
    let ns = namespace.trim_end_matches('/');
    let absolute = |t: &str| {
        if let Some(private) = t.strip_prefix('~') {
            format!("{ns}/{node}{private}")
        } else if t.starts_with('/') {
            t.to_string()
        } else {
            format!("{ns}/{t}")
        }
    };
    let resolved = absolute(topic);
    let mut out = resolved.clone();
    for (from, to) in remaps {
        if absolute(from) == resolved {
            out = absolute(to);
        }
    }
    out
}

fn split_assignment(a: &str) -> Result<(&str, &str), ArgsError> {
    match a.split_once(":=") {
        Some((n, v)) if !n.is_empty() => Ok((n, v)),
        _ => Err(ArgsError::NotAssignment(a.to_string())),
    }
}

fn validate_base_name(name: &str) -> Result<(), ArgsError> {
    let ok = !name.is_empty()
        && !name.starts_with(|c: char| c.is_ascii_digit())
        && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    if ok {
        Ok(())
    } else {
        Err(ArgsError::BadNodeName(name.to_string()))
    }
}

/// An enclave name as rcl accepts it (`rcl_validate_enclave_name`, namespace rules): `/`,
/// or absolute `/`-separated tokens of letters, digits and `_`, none starting with a digit.
fn validate_enclave_name(name: &str) -> Result<(), ArgsError> {
    let ok = name == "/"
        || name.strip_prefix('/').is_some_and(|rest| {
            rest.split('/').all(|token| {
                !token.is_empty()
                    && !token.starts_with(|c: char| c.is_ascii_digit())
                    && token.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
            })
        });
    if ok {
        Ok(())
    } else {
        Err(ArgsError::BadEnclave(name.to_string()))
    }
}

fn normalise_namespace(ns: &str) -> Result<String, ArgsError> {
    let ns = if ns.starts_with('/') {
        ns.to_string()
    } else {
        format!("/{ns}")
    };
    let ns = if ns.len() > 1 {
        ns.trim_end_matches('/').to_string()
    } else {
        ns
    };
    let ok = ns == "/"
        || ns[1..].split('/').all(|part| {
            !part.is_empty()
                && !part.starts_with(|c: char| c.is_ascii_digit())
                && part.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
        });
    if ok {
        Ok(ns)
    } else {
        Err(ArgsError::BadNamespace(ns))
    }
}

/// Parses a `-p` value as YAML like `rcl` does (`1` integer, `1.0` double, `true` bool,
/// `[1, 2]` array, anything else a string).
pub fn parse_value_text(text: &str) -> Result<ParamValue, String> {
    let trimmed = text.trim();
    if trimmed.is_empty() {
        return Ok(ParamValue::String(String::new()));
    }
    match serde_saphyr::from_str::<serde_json::Value>(trimmed) {
        Ok(serde_json::Value::Null) => Ok(ParamValue::String(text.to_string())),
        Ok(serde_json::Value::Object(_)) => Ok(ParamValue::String(text.to_string())),
        Ok(v) => ParamValue::from_json(&v),
        // YAML that does not parse (e.g. `a: b: c`) is taken as a plain string.
        Err(_) => Ok(ParamValue::String(text.to_string())),
    }
}

/// Reads a ROS 2 parameter file and returns the parameters that apply to the node
/// `namespace`/`node` (namespace absolute, e.g. `/`), in file order; more specific node
/// keys are applied after `/**`.
pub fn read_params_file(
    path: &Path,
    namespace: &str,
    node: &str,
) -> Result<Vec<(String, ParamValue)>, ArgsError> {
    let text = std::fs::read_to_string(path).map_err(|e| ArgsError::ParamsFileRead {
        path: path.to_path_buf(),
        reason: e.to_string(),
    })?;
    parse_params_yaml(&text, namespace, node).map_err(|reason| ArgsError::ParamsFileFormat {
        path: path.to_path_buf(),
        reason,
    })
}

/// [`read_params_file`] on text.
pub fn parse_params_yaml(
    text: &str,
    namespace: &str,
    node: &str,
) -> Result<Vec<(String, ParamValue)>, String> {
    let doc: serde_json::Value = serde_saphyr::from_str(text).map_err(|e| e.to_string())?;
    let top = match doc {
        serde_json::Value::Object(m) => m,
        serde_json::Value::Null => return Ok(Vec::new()),
        _ => return Err("the top level must be a map of node names".into()),
    };
    let fq = if namespace == "/" {
        format!("/{node}")
    } else {
        format!("{namespace}/{node}")
    };
    // (specificity, params) so that `/**` comes first and exact names last.
    let mut matched: Vec<(u8, Vec<(String, ParamValue)>)> = Vec::new();
    for (key, body) in &top {
        let specificity = if key == "/**" || key == "**" {
            0
        } else if key.strip_prefix("/**/") == Some(node) {
            1
        } else if key == node || key.trim_start_matches('/') == fq.trim_start_matches('/') {
            2
        } else {
            continue;
        };
        let body = body
            .as_object()
            .ok_or_else(|| format!("`{key}` must hold a map with `ros__parameters`"))?;
        let mut params = Vec::new();
        for (k, v) in body {
            if k != "ros__parameters" {
                return Err(format!(
                    "`{key}` holds `{k}`; only `ros__parameters` is allowed"
                ));
            }
            flatten("", v, &mut params)?;
        }
        matched.push((specificity, params));
    }
    matched.sort_by_key(|(s, _)| *s);
    Ok(matched.into_iter().flat_map(|(_, p)| p).collect())
}

fn flatten(
    prefix: &str,
    v: &serde_json::Value,
    out: &mut Vec<(String, ParamValue)>,
) -> Result<(), String> {
    match v {
        serde_json::Value::Object(m) => {
            for (k, v) in m {
                let name = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                flatten(&name, v, out)?;
            }
            Ok(())
        }
        _ if prefix.is_empty() => Err("`ros__parameters` must be a map".into()),
        _ => {
            let value =
                ParamValue::from_json(v).map_err(|e| format!("parameter `{prefix}`: {e}"))?;
            out.push((prefix.to_string(), value));
            Ok(())
        }
    }
}

/// The physically sensible values of a parameter, announced in its ROS descriptor
/// (`floating_point_range` / `integer_range`, so `ros2 param describe` and GUIs show them)
/// and enforced on every write, at start-up and while the node runs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Range {
    /// No bound beyond the declaration's check (bools).
    Unbounded,
    /// `[from, to]`, or `(from, to]` when `open_from` (ROS ranges are closed; the
    /// descriptor's `additional_constraints` says the lower end is excluded).
    Float { from: f64, to: f64, open_from: bool },
    /// `[from, to]`.
    Integer { from: i64, to: i64 },
    /// A string of at most this many bytes.
    MaxLen(usize),
}

impl Range {
    /// `(0, to]`.
    pub const fn above_zero(to: f64) -> Range {
        Range::Float {
            from: 0.0,
            to,
            open_from: true,
        }
    }
    /// `[from, to]`.
    pub const fn closed(from: f64, to: f64) -> Range {
        Range::Float {
            from,
            to,
            open_from: false,
        }
    }

    /// Why `v` is outside, if it is.
    pub fn check(&self, v: &ParamValue) -> Result<(), String> {
        match (*self, v) {
            (Range::Unbounded, _) => Ok(()),
            (
                Range::Float {
                    from,
                    to,
                    open_from,
                },
                _,
            ) => match v.as_f64() {
                Some(x) if x.is_finite() && (x > from || (!open_from && x == from)) && x <= to => {
                    Ok(())
                }
                Some(_) => Err(format!("{v} is out of range {}", self.describe())),
                None => Ok(()),
            },
            (Range::Integer { from, to }, ParamValue::Integer(i)) if *i < from || *i > to => {
                Err(format!("{v} is out of range {}", self.describe()))
            }
            (Range::MaxLen(n), ParamValue::String(s)) if s.len() > n => Err(format!(
                "the value is {} bytes long, more than the limit of {n}",
                s.len()
            )),
            _ => Ok(()),
        }
    }

    /// The range as a reader writes it: `(0, 5]`, `[1, 40]`, `at most 256 bytes`.
    pub fn describe(&self) -> String {
        match *self {
            Range::Unbounded => "any".to_string(),
            Range::Float {
                from,
                to,
                open_from,
            } => format!("{}{from}, {to}]", if open_from { "(" } else { "[" }),
            Range::Integer { from, to } => format!("[{from}, {to}]"),
            Range::MaxLen(n) => format!("at most {n} bytes"),
        }
    }
}

/// A declared parameter: name, default (which fixes its type), description, its range, a
/// check, and whether it may change while the node runs.
pub struct ParamDecl {
    pub name: &'static str,
    pub default: ParamValue,
    pub description: &'static str,
    /// The sensible values, checked before `check` and announced in the descriptor.
    pub range: Range,
    /// Returns a reason when the value is not acceptable (rules a range cannot say).
    pub check: fn(&ParamValue) -> Result<(), String>,
    /// Fixed once the node runs (`set_parameters` refuses it; the descriptor says
    /// `read_only`). Parameters the node reads only at start-up are read-only.
    pub read_only: bool,
}

impl fmt::Debug for ParamDecl {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("ParamDecl")
            .field("name", &self.name)
            .field("default", &self.default)
            .field("read_only", &self.read_only)
            .finish()
    }
}

/// The declarations as a markdown section for the parameter reference (`docs/parameters.md`):
/// `## title`, then one table row per declaration with its name, default, unit (a
/// description's leading `[unit]`, `-` without one), range (as the descriptor states it,
/// [`Range::describe`]; `-` when unbounded), whether it is live or read-only, and the rest of
/// the description.
pub fn parameter_reference(title: &str, decls: &[ParamDecl]) -> String {
    let cell = |s: &str| s.replace('|', "\\|");
    let mut out = format!(
        "## {title}\n\n| name | default | unit | range | live | description |\n|---|---|---|---|---|---|\n"
    );
    for d in decls {
        let (unit, text) = match d
            .description
            .strip_prefix('[')
            .and_then(|r| r.split_once(']'))
        {
            Some((unit, rest)) => (unit, rest.trim_start()),
            None => ("-", d.description),
        };
        let range = match d.range {
            Range::Unbounded => "-".to_string(),
            r => r.describe(),
        };
        let live = if d.read_only { "read-only" } else { "live" };
        out.push_str(&format!(
            "| `{}` | `{}` | {} | {} | {live} | {} |\n",
            d.name,
            d.default,
            cell(unit),
            cell(&range),
            cell(text)
        ));
    }
    out
}

/// Checks shared by many declarations.
pub mod checks {
    use super::ParamValue;

    pub fn any(_: &ParamValue) -> Result<(), String> {
        Ok(())
    }
    pub fn positive(v: &ParamValue) -> Result<(), String> {
        match v.as_f64() {
            Some(x) if x.is_finite() && x > 0.0 => Ok(()),
            _ => Err(format!("must be a finite number > 0, got {v}")),
        }
    }
    pub fn non_negative(v: &ParamValue) -> Result<(), String> {
        match v.as_f64() {
            Some(x) if x.is_finite() && x >= 0.0 => Ok(()),
            _ => Err(format!("must be a finite number >= 0, got {v}")),
        }
    }
    pub fn positive_int(v: &ParamValue) -> Result<(), String> {
        match v.as_i64() {
            Some(x) if x > 0 => Ok(()),
            _ => Err(format!("must be an integer > 0, got {v}")),
        }
    }
    pub fn non_negative_int(v: &ParamValue) -> Result<(), String> {
        match v.as_i64() {
            Some(x) if x >= 0 => Ok(()),
            _ => Err(format!("must be an integer >= 0, got {v}")),
        }
    }
    pub fn non_empty(v: &ParamValue) -> Result<(), String> {
        match v.as_str() {
            Some(s) if !s.trim().is_empty() => Ok(()),
            _ => Err(format!("must be a non-empty string, got {v}")),
        }
    }
}

/// The parameter `use_sim_time` every ROS 2 node has.
pub const USE_SIM_TIME: &str = "use_sim_time";

/// Resolved parameter values of one node: declared defaults, then files, then `-p`.
/// Equality compares the values only.
#[derive(Clone, Debug)]
pub struct Params {
    values: BTreeMap<String, ParamValue>,
    /// Names given a value by a parameter file or `-p` (not just their default).
    explicit: std::collections::BTreeSet<String>,
}

impl PartialEq for Params {
    fn eq(&self, other: &Self) -> bool {
        self.values == other.values
    }
}

impl Params {
    /// Applies `args` to `decls` for the node `namespace`/`node`. Unknown names, type
    /// mismatches and values failing their check are errors naming the parameter.
    pub fn resolve(
        decls: &[ParamDecl],
        args: &RosArgs,
        namespace: &str,
        node: &str,
    ) -> Result<Params, ArgsError> {
        let mut values: BTreeMap<String, ParamValue> = decls
            .iter()
            .map(|d| (d.name.to_string(), d.default.clone()))
            .collect();
        values
            .entry(USE_SIM_TIME.to_string())
            .or_insert(ParamValue::Bool(false));
        let mut sources: Vec<(String, Vec<(String, ParamValue)>)> = Vec::new();
        for f in &args.params_files {
            sources.push((
                f.display().to_string(),
                read_params_file(f, namespace, node)?,
            ));
        }
        sources.push(("-p".to_string(), args.param_overrides.clone()));
        let mut p = Params {
            values,
            explicit: Default::default(),
        };
        for (source, list) in sources {
            for (name, value) in list {
                p.set_checked(decls, &name, value, &source)?;
                p.explicit.insert(name);
            }
        }
        Ok(p)
    }

    /// Whether a parameter file or `-p` gave `name` a value (rather than its default).
    pub fn is_explicit(&self, name: &str) -> bool {
        self.explicit.contains(name)
    }

    /// Whether `name` may change while the node runs: declared and not `read_only`
    /// (`use_sim_time` is read-only).
    pub fn is_writable(decls: &[ParamDecl], name: &str) -> bool {
        decls.iter().any(|d| d.name == name && !d.read_only)
    }

    /// Sets one parameter after the same checks as at start-up.
    pub fn set_checked(
        &mut self,
        decls: &[ParamDecl],
        name: &str,
        value: ParamValue,
        source_desc: &str,
    ) -> Result<(), ArgsError> {
        let current = self
            .values
            .get(name)
            .ok_or_else(|| ArgsError::UnknownParameter {
                name: name.to_string(),
                source_desc: source_desc.to_string(),
                known: self.values.keys().cloned().collect::<Vec<_>>().join(", "),
            })?;
        let type_name = current.type_name();
        let value = value
            .clone()
            .coerce_like(current)
            .ok_or_else(|| ArgsError::BadParameter {
                name: name.to_string(),
                reason: format!(
                    "expected {type_name}, got {} {value} (from {source_desc})",
                    value.type_name()
                ),
            })?;
        if let Some(d) = decls.iter().find(|d| d.name == name) {
            // A value out of range also carries the declaration's own reason, when it has
            // one (why the bound is where it is).
            d.range
                .check(&value)
                .map_err(|out| match (d.check)(&value) {
                    Err(why) => format!("{out}: {why}"),
                    Ok(()) => out,
                })
                .and_then(|()| (d.check)(&value))
                .map_err(|reason| ArgsError::BadParameter {
                    name: name.to_string(),
                    reason: format!("{reason} (from {source_desc})"),
                })?;
        }
        self.values.insert(name.to_string(), value);
        Ok(())
    }

    pub fn get(&self, name: &str) -> Option<&ParamValue> {
        self.values.get(name)
    }
    pub fn iter(&self) -> impl Iterator<Item = (&String, &ParamValue)> {
        self.values.iter()
    }

    fn typed<T>(
        &self,
        name: &str,
        f: impl Fn(&ParamValue) -> Option<T>,
        what: &str,
    ) -> Result<T, ArgsError> {
        self.values
            .get(name)
            .and_then(f)
            .ok_or_else(|| ArgsError::BadParameter {
                name: name.to_string(),
                reason: format!("not declared as {what}"),
            })
    }
    pub fn f64(&self, name: &str) -> Result<f64, ArgsError> {
        self.typed(name, ParamValue::as_f64, "a double")
    }
    pub fn i64(&self, name: &str) -> Result<i64, ArgsError> {
        self.typed(name, ParamValue::as_i64, "an integer")
    }
    pub fn bool(&self, name: &str) -> Result<bool, ArgsError> {
        self.typed(name, ParamValue::as_bool, "a bool")
    }
    pub fn string(&self, name: &str) -> Result<String, ArgsError> {
        self.typed(name, |v| v.as_str().map(str::to_string), "a string")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn decls() -> Vec<ParamDecl> {
        vec![
            ParamDecl {
                name: "decision_period",
                default: ParamValue::Double(0.5),
                description: "s",
                range: Range::Unbounded,
                check: checks::positive,
                read_only: false,
            },
            ParamDecl {
                name: "max_vehicles",
                default: ParamValue::Integer(64),
                description: "",
                range: Range::Unbounded,
                check: checks::positive_int,
                read_only: false,
            },
            ParamDecl {
                name: "solver",
                default: ParamValue::String("pfo_exact".into()),
                description: "",
                range: Range::Unbounded,
                check: checks::non_empty,
                read_only: false,
            },
            ParamDecl {
                name: "road.lane_width",
                default: ParamValue::Double(5.0),
                description: "",
                range: Range::Unbounded,
                check: checks::positive,
                read_only: false,
            },
        ]
    }

    #[test]
    fn topic_names_resolve_against_the_namespace_and_remaps_win() {
        let none: Vec<(String, String)> = Vec::new();
        let r = |t: &str, ns: &str, remaps: &[(String, String)]| {
            resolve_topic_name(t, ns, "pgame_planner", remaps)
        };
        assert_eq!(r("ego/state", "/", &none), "/ego/state");
        assert_eq!(r("ego/state", "/car1", &none), "/car1/ego/state");
        assert_eq!(
            r("ego/state", "/fleet/car1", &none),
            "/fleet/car1/ego/state"
        );
        assert_eq!(r("/clock", "/car1", &none), "/clock");
        assert_eq!(r("~/debug", "/", &none), "/pgame_planner/debug");
        assert_eq!(r("~/debug", "/car1", &none), "/car1/pgame_planner/debug");
        let pair = |a: &str, b: &str| (a.to_string(), b.to_string());
        // A remap written relative, absolute or private matches the name it resolves to.
        for from in ["ego/command", "/car1/ego/command"] {
            let remaps = [pair(from, "cmd")];
            assert_eq!(r("ego/command", "/car1", &remaps), "/car1/cmd", "{from}");
            assert_eq!(
                r("ego/state", "/car1", &remaps),
                "/car1/ego/state",
                "{from}"
            );
        }
        assert_eq!(
            r("ego/command", "/car1", &[pair("/ego/command", "/x")]),
            "/car1/ego/command"
        );
        assert_eq!(
            r("ego/command", "/", &[pair("/ego/command", "/car1/cmd")]),
            "/car1/cmd"
        );
        assert_eq!(r("~/debug", "/car1", &[pair("~/debug", "/dbg")]), "/dbg");
        // The last matching remap wins.
        let two = [pair("ego/command", "/a"), pair("ego/command", "/b")];
        assert_eq!(r("ego/command", "/car1", &two), "/b");
    }

    #[test]
    fn ranges_refuse_outside_values_and_say_so() {
        let r = Range::above_zero(5.0);
        assert!(r.check(&ParamValue::Double(5.0)).is_ok());
        assert!(r.check(&ParamValue::Double(1e-9)).is_ok());
        let e = r
            .check(&ParamValue::Double(0.0))
            .expect_err("open lower end");
        assert_eq!(e, "0.0 is out of range (0, 5]");
        assert!(r.check(&ParamValue::Double(5.01)).is_err());
        assert!(r.check(&ParamValue::Double(f64::NAN)).is_err());
        assert!(Range::closed(0.0, 1.0)
            .check(&ParamValue::Double(0.0))
            .is_ok());
        let i = Range::Integer { from: 1, to: 40 };
        assert!(i.check(&ParamValue::Integer(40)).is_ok());
        assert_eq!(
            i.check(&ParamValue::Integer(41)),
            Err("41 is out of range [1, 40]".to_string())
        );
        assert!(i.check(&ParamValue::Integer(0)).is_err());
        let l = Range::MaxLen(3);
        assert!(l.check(&ParamValue::String("abc".into())).is_ok());
        assert!(l.check(&ParamValue::String("abcd".into())).is_err());
        assert!(Range::Unbounded.check(&ParamValue::Bool(true)).is_ok());
    }

    #[test]
    fn start_up_values_outside_the_range_are_errors() {
        let decls = [ParamDecl {
            name: "horizon_steps",
            default: ParamValue::Integer(8),
            description: "",
            range: Range::Integer { from: 1, to: 40 },
            check: checks::positive_int,
            read_only: false,
        }];
        let args = parse_ros_args(["--ros-args", "-p", "horizon_steps:=41"]).expect("args");
        let e = Params::resolve(&decls, &args, "/", "n").expect_err("out of range");
        assert_eq!(
            e.to_string(),
            "parameter `horizon_steps`: 41 is out of range [1, 40] (from -p)"
        );
    }

    #[test]
    fn parses_standard_ros_args() {
        let a = parse_ros_args([
            "own",
            "--ros-args",
            "--params-file",
            "p.yaml",
            "-p",
            "decision_period:=0.25",
            "-r",
            "__node:=planner2",
            "-r",
            "__ns:=car1",
            "-r",
            "/ego/command:=/car1/cmd",
            "-r",
            "other:/x:=/y",
            "--log-level",
            "debug",
            "--",
            "tail",
        ])
        .expect("valid");
        assert_eq!(a.params_files, vec![PathBuf::from("p.yaml")]);
        assert_eq!(
            a.param_overrides,
            vec![("decision_period".to_string(), ParamValue::Double(0.25))]
        );
        assert_eq!(a.node_name.as_deref(), Some("planner2"));
        assert_eq!(a.namespace.as_deref(), Some("/car1"));
        assert_eq!(a.log_level.as_deref(), Some("debug"));
        assert_eq!(a.other, vec!["own".to_string(), "tail".to_string()]);
        assert_eq!(
            a.remaps_for("planner2"),
            vec![("/ego/command".to_string(), "/car1/cmd".to_string())]
        );
        assert_eq!(
            a.remaps_for("other"),
            vec![
                ("/ego/command".to_string(), "/car1/cmd".to_string()),
                ("/x".to_string(), "/y".to_string())
            ]
        );
    }

    #[test]
    fn takes_the_enclave_as_rcl_does() {
        for (flag, name) in [
            ("--enclave", "/pgame_planner"),
            ("-e", "/a/b_2"),
            ("-e", "/"),
        ] {
            let a = parse_ros_args(["--ros-args", flag, name]).expect("valid");
            assert_eq!(a.enclave.as_deref(), Some(name));
        }
        assert_eq!(parse_ros_args(["--ros-args"]).unwrap().enclave, None);
        for bad in ["planner", "/a//b", "/a/", "/1a", "/a-b", ""] {
            assert_eq!(
                parse_ros_args(["--ros-args", "--enclave", bad]),
                Err(ArgsError::BadEnclave(bad.into())),
                "{bad}"
            );
        }
    }

    #[test]
    fn rejects_malformed_args() {
        assert_eq!(
            parse_ros_args(["--ros-args", "-p"]),
            Err(ArgsError::MissingValue { flag: "-p".into() })
        );
        assert_eq!(
            parse_ros_args(["--ros-args", "-p", "novalue"]),
            Err(ArgsError::NotAssignment("novalue".into()))
        );
        assert_eq!(
            parse_ros_args(["--ros-args", "--bogus"]),
            Err(ArgsError::UnknownArgument("--bogus".into()))
        );
        assert!(matches!(
            parse_ros_args(["--ros-args", "-r", "__node:=9bad"]),
            Err(ArgsError::BadNodeName(_))
        ));
        assert!(matches!(
            parse_ros_args(["--ros-args", "-r", "__ns:=/a//b"]),
            Err(ArgsError::BadNamespace(_))
        ));
    }

    #[test]
    fn value_text_follows_yaml() {
        assert_eq!(parse_value_text("1"), Ok(ParamValue::Integer(1)));
        assert_eq!(parse_value_text("1.5"), Ok(ParamValue::Double(1.5)));
        assert_eq!(parse_value_text("true"), Ok(ParamValue::Bool(true)));
        assert_eq!(
            parse_value_text("hello"),
            Ok(ParamValue::String("hello".into()))
        );
        assert_eq!(
            parse_value_text("[1.0, 2]"),
            Ok(ParamValue::DoubleArray(vec![1.0, 2.0]))
        );
    }

    #[test]
    fn params_file_specific_node_overrides_wildcard() {
        let yaml = "/**:\n  ros__parameters:\n    decision_period: 0.4\n    road:\n      lane_width: 4.0\n\
                    /pgame_planner:\n  ros__parameters:\n    decision_period: 0.3\n\
                    /other:\n  ros__parameters:\n    decision_period: 9.0\n";
        let p = parse_params_yaml(yaml, "/", "pgame_planner").expect("valid");
        let last_period = p
            .iter()
            .rev()
            .find(|(n, _)| n == "decision_period")
            .map(|(_, v)| v.clone());
        assert_eq!(last_period, Some(ParamValue::Double(0.3)));
        assert!(p.contains(&("road.lane_width".to_string(), ParamValue::Double(4.0))));
        assert!(!p.iter().any(|(_, v)| *v == ParamValue::Double(9.0)));
    }

    #[test]
    fn bad_yaml_is_an_error_not_a_panic() {
        assert!(parse_params_yaml("/**: [unclosed", "/", "n").is_err());
        assert!(parse_params_yaml("/**:\n  other: 1\n", "/", "n").is_err());
        assert!(parse_params_yaml("- a\n- b\n", "/", "n").is_err());
        assert_eq!(parse_params_yaml("", "/", "n"), Ok(Vec::new()));
    }

    #[test]
    fn resolve_applies_file_then_overrides_and_names_bad_values() {
        let dir = std::env::temp_dir().join(format!("pgame_args_{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("tmp dir");
        let f = dir.join("p.yaml");
        std::fs::write(
            &f,
            "/**:\n  ros__parameters:\n    decision_period: 0.4\n    max_vehicles: 8\n",
        )
        .expect("write");
        let f_str = f.display().to_string();
        let args = parse_ros_args([
            "--ros-args",
            "--params-file",
            &f_str,
            "-p",
            "max_vehicles:=9",
        ])
        .expect("args");
        let p = Params::resolve(&decls(), &args, "/", "pgame_planner").expect("resolve");
        assert_eq!(p.f64("decision_period"), Ok(0.4));
        assert_eq!(p.i64("max_vehicles"), Ok(9));
        assert_eq!(p.bool(USE_SIM_TIME), Ok(false));

        let bad = parse_ros_args(["--ros-args", "-p", "decision_period:=-1.0"]).expect("args");
        let e = Params::resolve(&decls(), &bad, "/", "n").expect_err("negative period");
        assert!(e.to_string().contains("`decision_period`"), "{e}");
        assert!(e.to_string().contains("> 0"), "{e}");

        let wrong_type = parse_ros_args(["--ros-args", "-p", "max_vehicles:=lots"]).expect("args");
        let e = Params::resolve(&decls(), &wrong_type, "/", "n").expect_err("type");
        assert!(
            e.to_string().contains("`max_vehicles`: expected integer"),
            "{e}"
        );

        let unknown = parse_ros_args(["--ros-args", "-p", "decision_perod:=1.0"]).expect("args");
        let e = Params::resolve(&decls(), &unknown, "/", "n").expect_err("unknown");
        assert!(
            e.to_string().contains("unknown parameter `decision_perod`"),
            "{e}"
        );

        let missing =
            parse_ros_args(["--ros-args", "--params-file", "/nonexistent/p.yaml"]).expect("args");
        let e = Params::resolve(&decls(), &missing, "/", "n").expect_err("missing file");
        assert!(e.to_string().contains("/nonexistent/p.yaml"), "{e}");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
