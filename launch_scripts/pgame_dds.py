"""ROS 2 message types for the PyPI `cyclonedds` package, generated from `.msg` files.

Used by the helper scripts when rclpy is absent, and by the test suite as an independent
DDS peer. Types follow ROS 2's DDS naming (`pkg::msg::dds_::Type_`, topics `rt/...`), so
the same traffic reaches a real ROS 2 node or pgame's.

The definitions are read from `msg/msg/*.msg` (pgame_msgs) and `launch_scripts/msg_std/`
(copies of the upstream standard ones), never typed in by hand here.
"""

from __future__ import annotations

import dataclasses
import math
import os
import pathlib
import types
from typing import Any, Dict, List, Tuple

import cyclonedds.idl as idl
import cyclonedds.idl.types as t

HERE = pathlib.Path(__file__).resolve().parent
REPO = HERE.parent
MSG_DIRS = {"pgame_msgs": REPO / "msg" / "msg"}
STD_DIR = HERE / "msg_std"

PRIMITIVES = {
    "bool": bool,
    "byte": t.uint8,
    "char": t.uint8,
    "int8": t.int8,
    "uint8": t.uint8,
    "int16": t.int16,
    "uint16": t.uint16,
    "int32": t.int32,
    "uint32": t.uint32,
    "int64": t.int64,
    "uint64": t.uint64,
    "float32": t.float32,
    "float64": t.float64,
    "string": str,
}


@dataclasses.dataclass
class Field:
    name: str
    base: str  # primitive name or "pkg/Type"
    kind: str  # "scalar" | "seq" | "array" | "bseq"
    size: int = 0


def msg_path(pkg: str, name: str) -> pathlib.Path:
    if pkg in MSG_DIRS:
        return MSG_DIRS[pkg] / f"{name}.msg"
    return STD_DIR / pkg / f"{name}.msg"


def parse_msg(pkg: str, name: str) -> List[Field]:
    """Fields of `pkg/name` in order; constants are skipped (they are not on the wire)."""
    fields = []
    for raw in msg_path(pkg, name).read_text().splitlines():
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        typ, rest = line.split(None, 1)
        if "=" in rest:  # a constant
            continue
        fname = rest.split()[0]
        kind, size = "scalar", 0
        if typ.endswith("]"):
            typ, bracket = typ[:-1].split("[", 1)
            if bracket == "":
                kind = "seq"
            elif bracket.startswith("<="):
                kind, size = "bseq", int(bracket[2:])
            else:
                kind, size = "array", int(bracket)
        if typ not in PRIMITIVES:
            if "/" in typ:
                p, n = typ.split("/")[0], typ.split("/")[-1]
            else:
                p, n = pkg, typ
            typ = f"{p}/{n}"
        fields.append(Field(fname, typ, kind, size))
    return fields


_TYPES: Dict[str, Any] = {}
_FIELDS: Dict[str, List[Field]] = {}


def msg_type(ros_type: str):
    """The cyclonedds IdlStruct class for `pkg/msg/Type` (or `pkg/Type`)."""
    parts = ros_type.split("/")
    pkg, name = parts[0], parts[-1]
    key = f"{pkg}/{name}"
    if key in _TYPES:
        return _TYPES[key]
    fields = parse_msg(pkg, name)
    annotations = {}
    for f in fields:
        base = PRIMITIVES[f.base] if f.base in PRIMITIVES else msg_type(f.base)
        if f.kind == "scalar":
            annotations[f.name] = base
        elif f.kind == "seq":
            annotations[f.name] = t.sequence[base]
        elif f.kind == "bseq":
            annotations[f.name] = t.sequence[base, f.size]
        else:
            annotations[f.name] = t.array[base, f.size]

    def body(ns):
        ns["__annotations__"] = annotations

    cls = types.new_class(
        f"{name}_", (idl.IdlStruct,), {"typename": f"{pkg}::msg::dds_::{name}_"}, body
    )
    cls = dataclasses.dataclass(cls)
    _TYPES[key] = cls
    _FIELDS[key] = fields
    return cls


def fields_of(ros_type: str) -> List[Field]:
    msg_type(ros_type)
    parts = ros_type.split("/")
    return _FIELDS[f"{parts[0]}/{parts[-1]}"]


def _default_scalar(base: str):
    if base in PRIMITIVES:
        if base == "string":
            return ""
        if base == "bool":
            return False
        if base.startswith("float"):
            return 0.0
        return 0
    return new(base)


def new(ros_type: str, **values):
    """A message with every field at its ROS default (0, "", [], nested defaults)."""
    cls = msg_type(ros_type)
    kwargs = {}
    for f in fields_of(ros_type):
        if f.kind in ("seq", "bseq"):
            kwargs[f.name] = []
        elif f.kind == "array":
            kwargs[f.name] = [_default_scalar(f.base) for _ in range(f.size)]
        else:
            kwargs[f.name] = _default_scalar(f.base)
    kwargs.update(values)
    return cls(**kwargs)


def to_plain(m) -> Any:
    """Nested dicts/lists of a message, for printing and comparison."""
    if dataclasses.is_dataclass(m):
        return {f.name: to_plain(getattr(m, f.name)) for f in dataclasses.fields(m)}
    if isinstance(m, (list, tuple)):
        return [to_plain(x) for x in m]
    return m


def same(a, b) -> bool:
    """Equality where NaN equals NaN and -0.0 differs from 0.0 (bit-exact floats)."""
    if isinstance(a, float) and isinstance(b, float):
        if math.isnan(a) and math.isnan(b):
            return True
        return a == b and math.copysign(1, a) == math.copysign(1, b)
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(same(a[k], b[k]) for k in a)
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(same(x, y) for x, y in zip(a, b))
    return type(a) is type(b) and a == b


ALL_TYPES = [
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
]

TOPIC_TYPES = {
    "/ego/state": "pgame_msgs/msg/VehicleState",
    "/traffic/vehicles": "pgame_msgs/msg/VehicleStateArray",
    "/ego/command": "ackermann_msgs/msg/AckermannDriveStamped",
    "/planner/status": "pgame_msgs/msg/PlannerStatus",
    "/planner/path": "nav_msgs/msg/Path",
    "/diagnostics": "diagnostic_msgs/msg/DiagnosticArray",
    "/clock": "rosgraph_msgs/msg/Clock",
}


# --------------------------------------------------------------------------------------
# DDS entities with ROS 2 naming and the ROS 2 default QoS (reliable, volatile, keep 10).


def domain_id() -> int:
    return int(os.environ.get("ROS_DOMAIN_ID", "0") or 0)


class Peer:
    """One DDS participant with ROS 2 conventions."""

    def __init__(self, domain: int | None = None):
        from cyclonedds.core import Policy, Qos
        from cyclonedds.domain import DomainParticipant
        from cyclonedds.util import duration

        self.dp = DomainParticipant(domain_id() if domain is None else domain)
        self.qos = Qos(
            Policy.Reliability.Reliable(duration(milliseconds=100)),
            Policy.Durability.Volatile,
            Policy.History.KeepLast(10),
        )
        self._topics: Dict[Tuple[str, str], Any] = {}

    def topic(self, name: str, ros_type: str):
        from cyclonedds.topic import Topic

        dds_name = "rt" + (name if name.startswith("/") else "/" + name)
        key = (dds_name, ros_type)
        if key not in self._topics:
            self._topics[key] = Topic(self.dp, dds_name, msg_type(ros_type), qos=self.qos)
        return self._topics[key]

    def writer(self, name: str, ros_type: str | None = None):
        from cyclonedds.pub import DataWriter

        ros_type = ros_type or TOPIC_TYPES[name]
        return DataWriter(self.dp, self.topic(name, ros_type), qos=self.qos)

    def reader(self, name: str, ros_type: str | None = None):
        from cyclonedds.sub import DataReader

        ros_type = ros_type or TOPIC_TYPES[name]
        return DataReader(self.dp, self.topic(name, ros_type), qos=self.qos)


def wait_matched(entity, timeout: float) -> bool:
    """Waits until a DataWriter/DataReader has a matched peer; False on timeout."""
    import time

    from cyclonedds.pub import DataWriter

    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        status = (
            entity.get_publication_matched_status()
            if isinstance(entity, DataWriter)
            else entity.get_subscription_matched_status()
        )
        if status.current_count > 0:
            return True
        time.sleep(0.01)
    return False


def take_within(reader, timeout: float, n: int = 1) -> list:
    """Takes up to `n` samples, waiting at most `timeout` seconds for them."""
    import time

    out: list = []
    deadline = time.monotonic() + timeout
    while len(out) < n and time.monotonic() < deadline:
        from cyclonedds.internal import InvalidSample

        out.extend(s for s in reader.take(N=n - len(out)) if not isinstance(s, InvalidSample))
        if len(out) < n:
            time.sleep(0.005)
    return out
