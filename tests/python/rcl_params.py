"""A ROS 2 parameter client over the rmw_cyclonedds_cpp request/reply mapping, written
against the PyPI cyclonedds package: what `ros2 param` does on a Cyclone system.

Usage: rcl_params.py NODE  -> prints JSON with list/get/describe/set results.
As a module: `ParamClient(peer, node)` (list/get/describe/set/set_atomically) and
`event_reader(peer)` for /parameter_events.

The rcl_interfaces types are hand-mirrored from the upstream .srv/.msg definitions.
Each request carries rmw_cyclonedds' header {uint64 guid; int64 seq}.

Discovery is not symmetric in time: the client's reply reader may have matched the
server's reply writer before that writer has matched the client's reader (a reply sent
then is lost: volatile durability), and the client's request writer may match before the
server's request reader has matched it (the request is lost). Like `ros2 param`, the
client first waits until both of its endpoints are matched; every call then gets a fresh
sequence number and is resent with a new one when no reply comes within a second. Each
service's endpoints are created once and reused, so discovery happens once per service,
not once per call.
"""

import itertools
import json
import sys
import time
from dataclasses import dataclass

import cyclonedds.idl as idl
import cyclonedds.idl.types as t

import pgame_dds as p


def S(name):
    return f"rcl_interfaces::srv::dds_::{name}_"


def M(name):
    return f"rcl_interfaces::msg::dds_::{name}_"


@dataclass
class ParameterValue(idl.IdlStruct, typename=M("ParameterValue")):
    type: t.uint8
    bool_value: bool
    integer_value: t.int64
    double_value: t.float64
    string_value: str
    byte_array_value: t.sequence[t.uint8]
    bool_array_value: t.sequence[bool]
    integer_array_value: t.sequence[t.int64]
    double_array_value: t.sequence[t.float64]
    string_array_value: t.sequence[str]


@dataclass
class Parameter(idl.IdlStruct, typename=M("Parameter")):
    name: str
    value: ParameterValue


@dataclass
class SetParametersResult(idl.IdlStruct, typename=M("SetParametersResult")):
    successful: bool
    reason: str


@dataclass
class FloatingPointRange(idl.IdlStruct, typename=M("FloatingPointRange")):
    from_value: t.float64
    to_value: t.float64
    step: t.float64


@dataclass
class IntegerRange(idl.IdlStruct, typename=M("IntegerRange")):
    from_value: t.int64
    to_value: t.int64
    step: t.uint64


@dataclass
class ParameterDescriptor(idl.IdlStruct, typename=M("ParameterDescriptor")):
    name: str
    type: t.uint8
    description: str
    additional_constraints: str
    read_only: bool
    dynamic_typing: bool
    floating_point_range: t.sequence[FloatingPointRange, 1]
    integer_range: t.sequence[IntegerRange, 1]


@dataclass
class ListParametersResult(idl.IdlStruct, typename=M("ListParametersResult")):
    names: t.sequence[str]
    prefixes: t.sequence[str]


Time = p.msg_type("builtin_interfaces/msg/Time")


@dataclass
class ParameterEvent(idl.IdlStruct, typename=M("ParameterEvent")):
    stamp: Time
    node: str
    new_parameters: t.sequence[Parameter]
    changed_parameters: t.sequence[Parameter]
    deleted_parameters: t.sequence[Parameter]


@dataclass
class ListReq(idl.IdlStruct, typename=S("ListParameters_Request")):
    guid: t.uint64
    seq: t.int64
    prefixes: t.sequence[str]
    depth: t.uint64


@dataclass
class ListResp(idl.IdlStruct, typename=S("ListParameters_Response")):
    guid: t.uint64
    seq: t.int64
    result: ListParametersResult


@dataclass
class GetReq(idl.IdlStruct, typename=S("GetParameters_Request")):
    guid: t.uint64
    seq: t.int64
    names: t.sequence[str]


@dataclass
class GetResp(idl.IdlStruct, typename=S("GetParameters_Response")):
    guid: t.uint64
    seq: t.int64
    values: t.sequence[ParameterValue]


@dataclass
class DescReq(idl.IdlStruct, typename=S("DescribeParameters_Request")):
    guid: t.uint64
    seq: t.int64
    names: t.sequence[str]


@dataclass
class DescResp(idl.IdlStruct, typename=S("DescribeParameters_Response")):
    guid: t.uint64
    seq: t.int64
    descriptors: t.sequence[ParameterDescriptor]


@dataclass
class SetReq(idl.IdlStruct, typename=S("SetParameters_Request")):
    guid: t.uint64
    seq: t.int64
    parameters: t.sequence[Parameter]


@dataclass
class SetResp(idl.IdlStruct, typename=S("SetParameters_Response")):
    guid: t.uint64
    seq: t.int64
    results: t.sequence[SetParametersResult]


@dataclass
class SetAtomicReq(idl.IdlStruct, typename=S("SetParametersAtomically_Request")):
    guid: t.uint64
    seq: t.int64
    parameters: t.sequence[Parameter]


@dataclass
class SetAtomicResp(idl.IdlStruct, typename=S("SetParametersAtomically_Response")):
    guid: t.uint64
    seq: t.int64
    result: SetParametersResult


GUID = 0x1122334455667788
_seqs = itertools.count(1)

SERVICES = {
    "list_parameters": (ListReq, ListResp),
    "get_parameters": (GetReq, GetResp),
    "describe_parameters": (DescReq, DescResp),
    "set_parameters": (SetReq, SetResp),
    "set_parameters_atomically": (SetAtomicReq, SetAtomicResp),
}


def value(v):
    """A Python value as a ParameterValue (bool, int, float, str)."""
    fields = dict(type=0, bool_value=False, integer_value=0, double_value=0.0, string_value="",
                  byte_array_value=[], bool_array_value=[], integer_array_value=[],
                  double_array_value=[], string_array_value=[])
    if isinstance(v, bool):
        fields.update(type=1, bool_value=v)
    elif isinstance(v, int):
        fields.update(type=2, integer_value=v)
    elif isinstance(v, float):
        fields.update(type=3, double_value=v)
    elif isinstance(v, str):
        fields.update(type=4, string_value=v)
    elif v is not None:
        raise TypeError(v)
    return ParameterValue(**fields)


def plain(v):
    """A ParameterValue as a Python value (None when NOT_SET)."""
    return {1: v.bool_value, 2: v.integer_value, 3: v.double_value, 4: v.string_value}.get(v.type)


class Service:
    def __init__(self, peer, node, service):
        from cyclonedds.pub import DataWriter
        from cyclonedds.sub import DataReader
        from cyclonedds.topic import Topic

        self.req_t, self.resp_t = SERVICES[service]
        self.name = service
        rq = Topic(peer.dp, f"rq/{node}/{service}Request", self.req_t, qos=peer.qos)
        rr = Topic(peer.dp, f"rr/{node}/{service}Reply", self.resp_t, qos=peer.qos)
        self.w = DataWriter(peer.dp, rq, qos=peer.qos)
        self.r = DataReader(peer.dp, rr, qos=peer.qos)
        self.matched = False

    def call(self, attempts=5, **fields):
        if not self.matched:
            if not (p.wait_matched(self.w, 20) and p.wait_matched(self.r, 20)):
                return {"error": f"{self.name}: server not discovered"}
            self.matched = True
        for _ in range(attempts):
            seq = next(_seqs)
            self.w.write(self.req_t(guid=GUID, seq=seq, **fields))
            deadline = time.monotonic() + 1.0
            while time.monotonic() < deadline:
                for s in p.take_within(self.r, 0.05, 10):
                    if s.guid == GUID and s.seq == seq:
                        return s
        return {"error": f"{self.name}: no reply to {attempts} requests in {attempts} s"}


class ParamClient:
    """`ros2 param` against one node (Cyclone mapping)."""

    def __init__(self, peer, node):
        self.peer = peer
        self.node = node.strip("/")
        self.services = {}

    def _srv(self, name):
        if name not in self.services:
            self.services[name] = Service(self.peer, self.node, name)
        return self.services[name]

    def warm_up(self):
        """Makes sure every service answers (a no-op call each), so later calls are not
        resent (a resent set would be applied twice)."""
        out = {}
        for name in SERVICES:
            if name == "list_parameters":
                r = self._srv(name).call(prefixes=[], depth=0)
            elif name in ("set_parameters", "set_parameters_atomically"):
                r = self._srv(name).call(parameters=[])
            else:
                r = self._srv(name).call(names=[])
            out[name] = not isinstance(r, dict)
        return out

    def list(self):
        r = self._srv("list_parameters").call(prefixes=[], depth=0)
        return r if isinstance(r, dict) else list(r.result.names)

    def get(self, names):
        r = self._srv("get_parameters").call(names=list(names))
        if isinstance(r, dict):
            return r
        return {n: plain(v) for n, v in zip(names, r.values)}

    def get_types(self, names):
        r = self._srv("get_parameters").call(names=list(names))
        return r if isinstance(r, dict) else [v.type for v in r.values]

    def describe(self, names):
        r = self._srv("describe_parameters").call(names=list(names))
        if isinstance(r, dict):
            return r
        rng = lambda rs: [[x.from_value, x.to_value, x.step] for x in rs]  # noqa: E731
        return [dict(name=x.name, type=x.type, description=x.description, read_only=x.read_only,
                     additional_constraints=x.additional_constraints,
                     floating_point_range=rng(x.floating_point_range),
                     integer_range=rng(x.integer_range)) for x in r.descriptors]

    def set(self, values):
        """values: list of (name, python value); one result dict per parameter."""
        params = [Parameter(name=n, value=value(v)) for n, v in values]
        r = self._srv("set_parameters").call(parameters=params)
        if isinstance(r, dict):
            return r
        return [dict(successful=x.successful, reason=x.reason) for x in r.results]

    def set_atomically(self, values):
        params = [Parameter(name=n, value=value(v)) for n, v in values]
        r = self._srv("set_parameters_atomically").call(parameters=params)
        if isinstance(r, dict):
            return r
        return dict(successful=r.result.successful, reason=r.result.reason)


def event_reader(peer):
    """A reader of /parameter_events with rclcpp's QoS (reliable, volatile, keep last
    1000): it sees the events published after it matched, like `ros2 topic echo`."""
    from cyclonedds.core import Policy, Qos
    from cyclonedds.sub import DataReader
    from cyclonedds.topic import Topic
    from cyclonedds.util import duration

    qos = Qos(
        Policy.Reliability.Reliable(duration(milliseconds=100)),
        Policy.Durability.Volatile,
        Policy.History.KeepLast(1000),
    )
    topic = Topic(peer.dp, "rt/parameter_events", ParameterEvent, qos=qos)
    return DataReader(peer.dp, topic, qos=qos)


def event_plain(e):
    conv = lambda ps: {x.name: plain(x.value) for x in ps}  # noqa: E731
    return dict(node=e.node, new=conv(e.new_parameters), changed=conv(e.changed_parameters),
                deleted=[x.name for x in e.deleted_parameters])


def main():
    node = sys.argv[1]
    peer = p.Peer()
    c = ParamClient(peer, node)
    out = {"list": c.list()}
    names = ["decision_period", "max_agents", "solver", "use_sim_time", "no_such_param"]
    out["get"] = c.get(names)
    out["get_types"] = c.get_types(names)
    out["describe"] = c.describe(["decision_period"])
    out["set"] = c.set([("decision_period", 0.3)])
    print(json.dumps(out))


if __name__ == "__main__":
    main()
