"""Independent peer for `~/get_type_description` (PyPI cyclonedds): calls one node's
type_description_interfaces/srv/GetTypeDescription for each request given, in the
rmw_cyclonedds_cpp mapping (the {guid, seq} header), and one of them again in the bare
(enhanced) mapping. The IDL types below mirror type_description_interfaces (Jazzy).

Usage: type_description_peer.py NODE REQUESTS_JSON  (a list of {type_name, type_hash,
include_type_sources}); prints one JSON line: {"cyclone": [...], "bare": {...}}.
Or: type_description_peer.py --user-data SECONDS: what every other participant's writers
and readers (topics, services, `ros_discovery_info`) announce in DCPSPublication /
DCPSSubscription: USER_DATA (REP 2011 puts `typehash=RIHS01_...;` there) and the history
policy; one JSON line, a list of endpoints.
"""

import dataclasses
import json
import sys
import time
from dataclasses import dataclass

import cyclonedds.idl as idl
import cyclonedds.idl.types as t
from cyclonedds.pub import DataWriter
from cyclonedds.sub import DataReader
from cyclonedds.topic import Topic

import pgame_dds as p


def M(name):
    return f"type_description_interfaces::msg::dds_::{name}_"


def S(name):
    return f"type_description_interfaces::srv::dds_::{name}_"


@dataclass
class FieldType(idl.IdlStruct, typename=M("FieldType")):
    type_id: t.uint8
    capacity: t.uint64
    string_capacity: t.uint64
    nested_type_name: t.bounded_str[255]


@dataclass
class Field(idl.IdlStruct, typename=M("Field")):
    name: str
    type: FieldType
    default_value: str


@dataclass
class IndividualTypeDescription(idl.IdlStruct, typename=M("IndividualTypeDescription")):
    type_name: t.bounded_str[255]
    fields: t.sequence[Field]


@dataclass
class TypeDescription(idl.IdlStruct, typename=M("TypeDescription")):
    type_description: IndividualTypeDescription
    referenced_type_descriptions: t.sequence[IndividualTypeDescription]


@dataclass
class TypeSource(idl.IdlStruct, typename=M("TypeSource")):
    type_name: str
    encoding: str
    raw_file_contents: str


@dataclass
class KeyValue(idl.IdlStruct, typename=M("KeyValue")):
    key: str
    value: str


@dataclass
class Req(idl.IdlStruct, typename=S("GetTypeDescription_Request")):
    guid: t.uint64
    seq: t.int64
    type_name: str
    type_hash: str
    include_type_sources: bool


@dataclass
class Resp(idl.IdlStruct, typename=S("GetTypeDescription_Response")):
    guid: t.uint64
    seq: t.int64
    successful: bool
    failure_reason: str
    type_description: TypeDescription
    type_sources: t.sequence[TypeSource]
    extra_information: t.sequence[KeyValue]


@dataclass
class BareReq(idl.IdlStruct, typename=S("GetTypeDescription_Request")):
    type_name: str
    type_hash: str
    include_type_sources: bool


@dataclass
class BareResp(idl.IdlStruct, typename=S("GetTypeDescription_Response")):
    successful: bool
    failure_reason: str
    type_description: TypeDescription
    type_sources: t.sequence[TypeSource]
    extra_information: t.sequence[KeyValue]


GUID = 0x5566778811223344


def plain(resp):
    """A response as JSON data (the description in rosidl's dict layout)."""
    def individual(d):
        return {"type_name": d.type_name, "fields": [
            {"name": f.name, "type": dataclasses.asdict(f.type), "default_value": f.default_value}
            for f in d.fields]}
    td = resp.type_description
    return {
        "successful": resp.successful,
        "failure_reason": resp.failure_reason,
        "type_description": {
            "type_description": individual(td.type_description),
            "referenced_type_descriptions": [individual(d) for d in td.referenced_type_descriptions],
        },
        "type_sources": [dataclasses.asdict(s) for s in resp.type_sources],
        "extra_information": {kv.key: kv.value for kv in resp.extra_information},
    }


def endpoints(peer, node, req_t, resp_t):
    rq = Topic(peer.dp, f"rq/{node}/get_type_descriptionRequest", req_t, qos=peer.qos)
    rr = Topic(peer.dp, f"rr/{node}/get_type_descriptionReply", resp_t, qos=peer.qos)
    w, r = DataWriter(peer.dp, rq, qos=peer.qos), DataReader(peer.dp, rr, qos=peer.qos)
    ok = p.wait_matched(w, 20) and p.wait_matched(r, 20)
    time.sleep(0.3)  # the server's reply writer matches this peer's reader a little later
    return ok, w, r


def user_data(seconds):
    from cyclonedds.builtin import (BuiltinDataReader, BuiltinTopicDcpsPublication,
                                    BuiltinTopicDcpsSubscription)
    from cyclonedds.core import Policy
    from cyclonedds.internal import InvalidSample

    peer = p.Peer()
    readers = [BuiltinDataReader(peer.dp, BuiltinTopicDcpsPublication),
               BuiltinDataReader(peer.dp, BuiltinTopicDcpsSubscription)]
    own = str(peer.dp.guid)
    seen = {}
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        for r in readers:
            for s in r.take(N=200):
                if isinstance(s, InvalidSample) or str(s.participant_key) == own:
                    continue
                try:
                    data = bytes(s.qos[Policy.Userdata].data)
                except (KeyError, TypeError, AttributeError):
                    data = b""
                try:
                    history = str(s.qos[Policy.History])
                except (KeyError, TypeError):
                    history = None
                seen[str(s.key)] = dict(topic=s.topic_name, type=s.type_name,
                                        participant=str(s.participant_key),
                                        writer=r is readers[0],
                                        user_data=data.decode("utf-8", "replace"),
                                        history=history)
        time.sleep(0.05)
    print(json.dumps(list(seen.values())))


def main():
    if sys.argv[1] == "--user-data":
        user_data(float(sys.argv[2]))
        return
    node = sys.argv[1].strip("/")
    requests = json.loads(sys.argv[2])
    peer = p.Peer()
    out = {"cyclone": [], "bare": None}
    ok, w, r = endpoints(peer, node, Req, Resp)
    out["matched"] = ok
    seq = 0
    for q in requests:
        got = None
        for _ in range(5):  # resent (new sequence number) when no reply comes within 1 s
            seq += 1
            w.write(Req(guid=GUID, seq=seq, **q))
            deadline = time.monotonic() + 1.0
            while got is None and time.monotonic() < deadline:
                got = next((s for s in p.take_within(r, 0.05, 10)
                            if s.guid == GUID and s.seq == seq), None)
            if got is not None:
                break
        out["cyclone"].append(None if got is None else plain(got))
    if requests:
        ok, bw, br = endpoints(peer, node, BareReq, BareResp)
        bw.write(BareReq(**requests[0]))
        got = p.take_within(br, 5.0, 1)
        out["bare"] = plain(got[0]) if got else None
    print(json.dumps(out))


main()
