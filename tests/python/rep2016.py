"""REP 2016 type descriptions and REP 2011 RIHS01 hashes from .msg/.srv text, written for
the tests from the REP and from rosidl_generator_type_description's algorithm (Jazzy),
independently of the Rust implementation (src/ros/dds/type_description.rs), which it checks.

- A .msg file is parsed into fields (constants and comments dropped); its types are mapped
  to IDL as rosidl_adapter does (`byte` -> octet, `char` -> uint8) and to the ids of
  type_description_interfaces/msg/FieldType.msg (read from that very file here).
- `capacity` is an array's size or a bounded sequence's bound; `string_capacity` a bounded
  string's bound; `nested_type_name` is `pkg/msg/Name` for nested types.
- A service is a type with `request_message`, `response_message`, `event_message`; its
  event is `info` (service_msgs/msg/ServiceEventInfo), `request` and `response` (`[<=1]`).
- The hash: json.dumps of {type_description, referenced_type_descriptions (sorted by name)}
  without default values, separators (", ", ": "), then SHA-256.
"""

import hashlib
import json
import pathlib
import re

REPO = pathlib.Path(__file__).resolve().parents[2]
OURS = {"pgame_msgs": REPO / "msg" / "msg"}
STD = REPO / "launch_scripts" / "msg_std"
# Types only the DDS library's own endpoints use (ros_discovery_info): rmw_dds_common 3.1.0
# (Jazzy), msg/*.msg as published.
RMW = pathlib.Path(__file__).resolve().parent / "msg_rmw"

# .msg primitive -> the IDL name whose FieldType constant is FIELD_TYPE_<NAME>
_IDL = {"bool": "BOOLEAN", "byte": "BYTE", "char": "UINT8", "int8": "INT8", "uint8": "UINT8",
        "int16": "INT16", "uint16": "UINT16", "int32": "INT32", "uint32": "UINT32",
        "int64": "INT64", "uint64": "UINT64", "float32": "FLOAT", "float64": "DOUBLE",
        "string": "STRING", "wstring": "WSTRING"}


def _field_type_ids():
    """The FIELD_TYPE_* constants of FieldType.msg, by name."""
    text = (STD / "type_description_interfaces" / "FieldType.msg").read_text()
    ids = {}
    for m in re.finditer(r"^uint8\s+FIELD_TYPE_(\w+)\s*=\s*(\d+)", text, flags=re.M):
        ids[m.group(1)] = int(m.group(2))
    return ids


IDS = _field_type_ids()


def source_path(type_name):
    """The file that defines `pkg/msg/Name` or `pkg/srv/Name`."""
    pkg, kind, name = type_name.split("/")
    if pkg in OURS:
        return OURS[pkg] / f"{name}.{kind}"
    if (RMW / pkg).is_dir():
        return RMW / pkg / f"{name}.{kind}"
    return STD / pkg / f"{name}.{kind}"


def _type(token, pkg):
    m = re.fullmatch(r"([A-Za-z_][\w/]*)(?:<=(\d+))?(?:\[(<=)?(\d*)\])?", token)
    if not m:
        raise ValueError(f"bad type {token!r}")
    base, sbound, bounded, size = m.groups()
    has_array = "[" in token
    nested = ""
    if base in _IDL:
        kind = _IDL[base]
        if sbound is not None:
            if base not in ("string", "wstring"):
                raise ValueError(f"bound on non-string {token!r}")
            kind = "BOUNDED_" + kind
    else:
        kind = "NESTED_TYPE"
        if "/" in base:
            p, n = base.split("/")
            nested = f"{p}/msg/{n}"
        elif base == "Header":
            nested = "std_msgs/msg/Header"
        else:
            nested = f"{pkg}/msg/{base}"
    capacity = 0
    if has_array:
        if size == "":
            kind += "_UNBOUNDED_SEQUENCE"
        elif bounded:
            kind += "_BOUNDED_SEQUENCE"
            capacity = int(size)
        else:
            kind += "_ARRAY"
            capacity = int(size)
    return {"type_id": IDS[kind], "capacity": capacity,
            "string_capacity": int(sbound or 0), "nested_type_name": nested}


def fields(text, pkg):
    out = []
    for raw in text.splitlines():
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        typ, rest = line.split(None, 1)
        m = re.match(r"(\w+)\s*(=)?", rest)
        if m.group(2):  # NAME=VALUE: a constant
            continue
        out.append({"name": m.group(1), "type": _type(typ, pkg)})
    if not out:
        out.append({"name": "structure_needs_at_least_one_member", "type": _type("uint8", pkg)})
    return out


def _nested(name, type_name, seq_bound=None):
    if seq_bound is None:
        t = {"type_id": IDS["NESTED_TYPE"], "capacity": 0}
    else:
        t = {"type_id": IDS["NESTED_TYPE_BOUNDED_SEQUENCE"], "capacity": seq_bound}
    t.update(string_capacity=0, nested_type_name=type_name)
    return {"name": name, "type": t}


def individual(type_name, known):
    """Adds `type_name`'s individual description (and a service's parts) to `known`."""
    if type_name in known:
        return
    pkg, kind, name = type_name.split("/")
    base = type_name
    if kind == "srv":
        for suffix in ("_Request", "_Response", "_Event"):
            if name.endswith(suffix):
                base = f"{pkg}/srv/{name[:-len(suffix)]}"
        if base not in known:
            text = source_path(base).read_text()
            req, resp = re.split(r"^---\s*$", text, maxsplit=1, flags=re.M)
            rq, rs, ev = base + "_Request", base + "_Response", base + "_Event"
            known[rq] = {"type_name": rq, "fields": fields(req, pkg)}
            known[rs] = {"type_name": rs, "fields": fields(resp, pkg)}
            known[ev] = {"type_name": ev, "fields": [
                _nested("info", "service_msgs/msg/ServiceEventInfo"),
                _nested("request", rq, 1), _nested("response", rs, 1)]}
            known[base] = {"type_name": base, "fields": [
                _nested("request_message", rq), _nested("response_message", rs),
                _nested("event_message", ev)]}
        return
    known[type_name] = {"type_name": type_name,
                        "fields": fields(source_path(type_name).read_text(), pkg)}


def describe(type_name):
    known = {}
    individual(type_name, known)
    refs, todo = set(), [f["type"]["nested_type_name"] for f in known[type_name]["fields"]]
    while todo:
        n = todo.pop()
        if not n or n in refs:
            continue
        refs.add(n)
        individual(n, known)
        todo += [f["type"]["nested_type_name"] for f in known[n]["fields"]]
    return {"type_description": known[type_name],
            "referenced_type_descriptions": [known[n] for n in sorted(refs)]}


def rihs01(description):
    """RIHS01 of a description (default values, if present, are dropped first)."""
    def strip(t):
        return {"type_name": t["type_name"],
                "fields": [{"name": f["name"], "type": {k: f["type"][k] for k in (
                    "type_id", "capacity", "string_capacity", "nested_type_name")}}
                    for f in t["fields"]]}
    d = {"type_description": strip(description["type_description"]),
         "referenced_type_descriptions": [strip(t) for t in description["referenced_type_descriptions"]]}
    text = json.dumps(d, ensure_ascii=True, separators=(", ", ": "), sort_keys=False)
    return "RIHS01_" + hashlib.sha256(text.encode("utf-8")).hexdigest()


def type_hash(type_name):
    return rihs01(describe(type_name))


# Hashes rosidl generated for ROS 2 Jazzy, as published elsewhere (the same table as the
# Rust unit test): xblick/xblick src/xblick/ros.py TYPE_HASHES ("from ROS 2 Jazzy's
# share/<package>/<msg|srv>/<Name>.json") and, for Header, the nano-ros fixture
# packages/testing/nros-tests/fixtures/ros-editions/jazzy/hashes.txt.
ROSIDL_JAZZY = {
    "builtin_interfaces/msg/Time": "RIHS01_b106235e25a4c5ed35098aa0a61a3ee9c9b18d197f398b0e4206cea9acf9c197",
    "std_msgs/msg/Header": "RIHS01_f49fb3ae2cf070f793645ff749683ac6b06203e41c891e17701b1cb597ce6a01",
    "diagnostic_msgs/msg/DiagnosticArray": "RIHS01_5a8a36efb05fb25070fa0fb3810290c0e6cd4862b54a8fb975a1ee8dc55a333e",
    "rosgraph_msgs/msg/Clock": "RIHS01_692f7a66e93a3c83e71765d033b60349ba68023a8c689a79e48078bcb5c58564",
    # xblick/xblick src/xblick/ros.py TYPE_HASHES (Jazzy share/nav_msgs/msg/Odometry.json)
    "nav_msgs/msg/Odometry": "RIHS01_3cc97dc7fb7502f8714462c526d369e35b603cfc34d946e3f2eda2766dfec6e0",
    "rcl_interfaces/msg/ParameterEvent": "RIHS01_043e627780fcad87a22d225bc2a037361dba713fca6a6b9f4b869a5aa0393204",
    "rcl_interfaces/srv/DescribeParameters": "RIHS01_845b484d71eb0673dae682f2e3ba3c4851a65a3dcfb97bddd82c5b57e91e4cff",
    "rcl_interfaces/srv/GetParameterTypes": "RIHS01_da199c878688b3e530bdfe3ca8f74cb9fa0c303101e980a9e8f260e25e1c80ca",
    "rcl_interfaces/srv/GetParameters": "RIHS01_bf9803d5c74cf989a5de3e0c2e99444599a627c7ff75f97b8c05b01003675cbc",
    "rcl_interfaces/srv/ListParameters": "RIHS01_3e6062bfbb27bfb8730d4cef2558221f51a11646d78e7bb30a1e83afac3aad9d",
    "rcl_interfaces/srv/SetParameters": "RIHS01_56eed9a67e169f9cb6c1f987bc88f868c14a8fc9f743a263bc734c154015d7e0",
    "rcl_interfaces/srv/SetParametersAtomically":
        "RIHS01_0e192ef259c07fc3c07a13191d27002222e65e00ccec653ca05e856f79285fcd",
}
