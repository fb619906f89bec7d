"""Streaming peer for the reliability tests (PyPI cyclonedds, ROS 2 naming).

Prints one JSON line per sample as it arrives, with time.monotonic() of receipt (the same
clock as the test's, so the test can relate arrivals to the signals it sends):
  {"ready": true}                               once its readers are created
  {"t": ..., "topic": "cmd", "stamp": ..., "a": ...}
  {"t": ..., "topic": "status", "fallback": ..., "reason": ..., "stamp": ...}
  {"t": ..., "topic": "ego", "x": ..., "stamp": ...}
Modes (first argument):
  drive   also publishes a highway scene at 20 Hz (ego + 3 cars) for a planner alone
  watch   only listens (a traffic node provides the scene)
  sim QOS [EVENTS]
          like drive, in sim time: publishes /clock (QOS best_effort or reliable) at 20 Hz,
          sim time from 100 s on at wall speed, the scene stamped with it; EVENTS (comma
          separated, times in wall seconds after start) script clock anomalies:
            back@T:S    at T the clock jumps back by S seconds (a simulator restart)
            fwd@T:S     at T it jumps forward by S seconds
            wild@T      at T one /clock sample at int32-max seconds, then normal again
            silent@T:D  from T for D seconds no /clock (the scene keeps coming, stamped
                        with the time the clock would show)
            late@T      the clock starts only at T (the scene before it, stamped with the
                        sim time to come), then the scene only every 2 s
          Prints {"t": ..., "topic": "event", "name": ...} when an event happens.
  blank   publishes only hostile /traffic/vehicles arrays at 20 Hz, in turn: empty, all
          vehicles invalid (NaN), too long (rejected whole); prints nothing more
  endpoints SECONDS
          collects the DDS readers and writers other participants announce for SECONDS
          (built-in DCPSSubscription/DCPSPublication topics) and prints them as one JSON
          list of {"topic", "type", "reader", "reliable"}.
Runs until interrupted (SIGINT).
"""

import json
import sys
import time

import pgame_dds as p
import publish_traffic
from cyclonedds.internal import InvalidSample


def stamp_s(h):
    return h.stamp.sec + h.stamp.nanosec * 1e-9


def emit(**kw):
    print(json.dumps(kw), flush=True)


def parse_events(spec):
    out = []
    for item in filter(None, spec.split(",")):
        name, _, rest = item.partition("@")
        at, _, arg = rest.partition(":")
        out.append((name, float(at), float(arg) if arg else 0.0))
    return out


def sim(qos_name, events):
    from cyclonedds.core import Policy, Qos
    from cyclonedds.pub import DataWriter

    peer = p.Peer()
    cmd_r, st_r = peer.reader("/ego/command"), peer.reader("/planner/status")
    ego_w, tr_w = peer.writer("/ego/state"), peer.writer("/traffic/vehicles")
    if qos_name == "best_effort":
        qos = Qos(Policy.Reliability.BestEffort, Policy.Durability.Volatile, Policy.History.KeepLast(1))
    else:
        qos = peer.qos
    clock_w = DataWriter(peer.dp, peer.topic("/clock", "rosgraph_msgs/msg/Clock"), qos=qos)
    emit(ready=True)
    ego = dict(id=0, x=0.0, y=7.5, speed=25.0, phi=0.0, beta=0.0, length=4.5, width=1.8,
               lane=1, route="", desired_speed=30.0)
    start = time.monotonic()
    offset = 100.0  # sim time = wall time since start + offset
    pending = sorted(events, key=lambda e: e[1])
    silent_until = -1.0
    clock_from = next((at for name, at, _ in pending if name == "late"), 0.0)
    k = 0
    while True:
        now = time.monotonic()
        t = now - start
        wild = False
        while pending and pending[0][1] <= t:
            name, _, arg = pending.pop(0)
            if name == "back":
                offset -= arg
            elif name == "fwd":
                offset += arg
            elif name == "wild":
                wild = True
            elif name == "silent":
                silent_until = t + arg
            emit(t=now, topic="event", name=name)
        st = t + offset
        sec = int(st)
        stamp = p.new("builtin_interfaces/msg/Time", sec=sec, nanosec=int((st - sec) * 1e9))
        if wild:
            clock_w.write(p.new("rosgraph_msgs/msg/Clock",
                                clock=p.new("builtin_interfaces/msg/Time", sec=2**31 - 1, nanosec=0)))
        elif t >= silent_until and t >= clock_from:
            clock_w.write(p.new("rosgraph_msgs/msg/Clock", clock=stamp))
        ego["x"] = 25.0 * t
        hdr = p.new("std_msgs/msg/Header", frame_id="road", stamp=stamp)
        cars = publish_traffic.scene(t, ego, set(), 0)
        # late: once the clock runs, the scene only every 2 s (the first decision must
        # make do with what came before the clock)
        if not clock_from or t < clock_from or k % 40 == 0:
            ego_w.write(p.new("pgame_msgs/msg/VehicleState", header=hdr, **ego))
            tr_w.write(p.new("pgame_msgs/msg/VehicleStateArray", header=hdr,
                             vehicles=[p.new("pgame_msgs/msg/VehicleState", header=hdr, **c) for c in cars]))
        for c in cmd_r.take(N=50):
            if not isinstance(c, InvalidSample):
                emit(t=time.monotonic(), topic="cmd", stamp=stamp_s(c.header), a=c.drive.acceleration)
        for s in st_r.take(N=50):
            if not isinstance(s, InvalidSample):
                emit(t=time.monotonic(), topic="status", fallback=s.fallback, reason=s.fallback_reason,
                     stamp=stamp_s(s.header))
        k += 1
        time.sleep(max(0.0, start + k * 0.05 - time.monotonic()))


def endpoints(seconds):
    from cyclonedds.builtin import BuiltinDataReader, BuiltinTopicDcpsPublication, BuiltinTopicDcpsSubscription
    from cyclonedds.core import Policy
    from cyclonedds.domain import DomainParticipant

    dp = DomainParticipant(p.domain_id())
    readers = [(BuiltinDataReader(dp, BuiltinTopicDcpsSubscription), True),
               (BuiltinDataReader(dp, BuiltinTopicDcpsPublication), False)]
    seen = {}
    start = time.monotonic()
    while time.monotonic() - start < seconds:
        for r, is_reader in readers:
            for e in r.take(N=100):
                if isinstance(e, InvalidSample) or e.participant_key == dp.guid:
                    continue
                rel = e.qos[Policy.Reliability] if Policy.Reliability in e.qos else None
                seen[str(e.key)] = dict(topic=e.topic_name, type=e.type_name, reader=is_reader,
                                        reliable=rel is not None and "Reliable" in type(rel).__name__)
        time.sleep(0.05)
    print(json.dumps(list(seen.values())), flush=True)


def blank():
    peer = p.Peer()
    tr_w = peer.writer("/traffic/vehicles")
    emit(ready=True)
    base = dict(id=50, x=40.0, y=7.5, speed=20.0, phi=0.0, beta=0.0, length=4.5, width=1.8,
                lane=1, route="", desired_speed=20.0)
    k = 0
    while True:
        hdr = p.new("std_msgs/msg/Header", frame_id="road")
        kind = k % 3
        if kind == 0:
            cars = []
        elif kind == 1:
            cars = [dict(base, id=50 + j, x=float("nan")) for j in range(3)]
        else:
            cars = [dict(base, id=100 + j, x=10.0 * j) for j in range(1000)]
        tr_w.write(p.new("pgame_msgs/msg/VehicleStateArray", header=hdr,
                         vehicles=[p.new("pgame_msgs/msg/VehicleState", header=hdr, **c) for c in cars]))
        k += 1
        time.sleep(0.05)


def main(mode, seconds):
    peer = p.Peer()
    cmd_r, st_r, ego_r = peer.reader("/ego/command"), peer.reader("/planner/status"), peer.reader("/ego/state")
    writers = (peer.writer("/ego/state"), peer.writer("/traffic/vehicles")) if mode == "drive" else None
    emit(ready=True)
    ego = dict(id=0, x=0.0, y=7.5, speed=25.0, phi=0.0, beta=0.0, length=4.5, width=1.8,
               lane=1, route="", desired_speed=30.0)
    start = time.monotonic()
    k = 0
    while seconds <= 0 or time.monotonic() - start < seconds:
        now = time.monotonic()
        if writers:
            t = now - start
            ego["x"] = 25.0 * t
            hdr = p.new("std_msgs/msg/Header", frame_id="road")
            cars = publish_traffic.scene(t, ego, set(), 0)
            writers[0].write(p.new("pgame_msgs/msg/VehicleState", header=hdr, **ego))
            writers[1].write(p.new("pgame_msgs/msg/VehicleStateArray", header=hdr,
                                   vehicles=[p.new("pgame_msgs/msg/VehicleState", header=hdr, **c) for c in cars]))
        for c in cmd_r.take(N=50):
            if not isinstance(c, InvalidSample):
                emit(t=time.monotonic(), topic="cmd", stamp=stamp_s(c.header), a=c.drive.acceleration)
        for s in st_r.take(N=50):
            if not isinstance(s, InvalidSample):
                emit(t=time.monotonic(), topic="status", fallback=s.fallback, reason=s.fallback_reason,
                     stamp=stamp_s(s.header), agents=s.num_agents)
        for e in ego_r.take(N=50):
            if not isinstance(e, InvalidSample) and (mode != "drive"):
                emit(t=time.monotonic(), topic="ego", x=e.x, stamp=stamp_s(e.header))
        k += 1
        time.sleep(max(0.0, start + k * 0.05 - time.monotonic()))


if __name__ == "__main__":
    try:
        if sys.argv[1] == "blank":
            blank()
        elif sys.argv[1] == "endpoints":
            endpoints(float(sys.argv[2]))
        elif sys.argv[1] == "sim":
            sim(sys.argv[2], parse_events(sys.argv[3] if len(sys.argv) > 3 else ""))
        else:
            main(sys.argv[1], float(sys.argv[2]) if len(sys.argv) > 2 else 0.0)
    except KeyboardInterrupt:
        pass
