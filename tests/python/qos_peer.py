"""Independent peer for "QoS as declared" (PyPI cyclonedds): subscribes to
/parameter_events with rclcpp's QoS *before* the node starts (prints {"ready": true} once
its reader exists), waits for the node's start-up announcement, and reads what the node's
participant announces in DCPSPublication / DCPSSubscription. Prints one JSON line.
"""

import json
from dataclasses import dataclass
import sys
import time

from cyclonedds.builtin import (BuiltinDataReader, BuiltinTopicDcpsPublication,
                                BuiltinTopicDcpsSubscription)
from cyclonedds.core import Policy
from cyclonedds.internal import InvalidSample

import cyclonedds.idl as idl
import cyclonedds.idl.types as t

import pgame_dds as p
import rcl_params as rp


@dataclass
class Log(idl.IdlStruct, typename=rp.M("Log")):
    stamp: rp.Time
    level: t.uint8
    name: str
    msg: str
    file: str
    function: str
    line: t.uint32


def rosout_reader(peer):
    """/rosout as rcl declares it (reliable, transient local, keep last 1000)."""
    from cyclonedds.core import Qos
    from cyclonedds.sub import DataReader
    from cyclonedds.topic import Topic
    from cyclonedds.util import duration

    qos = Qos(Policy.Reliability.Reliable(duration(milliseconds=100)),
              Policy.Durability.TransientLocal, Policy.History.KeepLast(1000))
    return DataReader(peer.dp, Topic(peer.dp, "rt/rosout", Log, qos=qos), qos=qos)


def policy(qos, kind):
    try:
        return str(qos[kind])
    except (KeyError, TypeError):
        return None


def endpoint(s, writer):
    return dict(topic=s.topic_name, type=s.type_name, writer=writer,
                participant=str(s.participant_key),
                durability=policy(s.qos, Policy.Durability),
                reliability=policy(s.qos, Policy.Reliability),
                history=policy(s.qos, Policy.History))


def take_all(reader):
    return [s for s in reader.take(N=1000) if not isinstance(s, InvalidSample)]


def main():
    node = sys.argv[1]
    peer = p.Peer()
    events = rp.event_reader(peer)
    rosout = rosout_reader(peer)
    pubs = BuiltinDataReader(peer.dp, BuiltinTopicDcpsPublication)
    subs = BuiltinDataReader(peer.dp, BuiltinTopicDcpsSubscription)
    print(json.dumps({"ready": True}), flush=True)
    seen, found = [], []
    deadline = time.monotonic() + 20
    while time.monotonic() < deadline and not found:
        for e in events.take(N=50):
            if not isinstance(e, InvalidSample):
                seen.append(rp.event_plain(e))
        found = [e for e in seen if e["node"] == node and e["new"]]
        time.sleep(0.02)
    time.sleep(1.0)  # the rest of the node's endpoints
    eps = [endpoint(s, True) for s in take_all(pubs)]
    eps += [endpoint(s, False) for s in take_all(subs)]
    own = str(peer.dp.guid)
    eps = [e for e in eps if e["participant"] != own]
    loggers = sorted({m.name for m in rosout.take(N=1000) if not isinstance(m, InvalidSample)})
    print(json.dumps(dict(events=seen, endpoints=eps, loggers=loggers)))


main()
