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
Runs until interrupted (SIGINT) or, with a second argument, for that many seconds.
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
                     stamp=stamp_s(s.header))
        for e in ego_r.take(N=50):
            if not isinstance(e, InvalidSample) and (mode != "drive"):
                emit(t=time.monotonic(), topic="ego", x=e.x, stamp=stamp_s(e.header))
        k += 1
        time.sleep(max(0.0, start + k * 0.05 - time.monotonic()))


if __name__ == "__main__":
    try:
        main(sys.argv[1], float(sys.argv[2]) if len(sys.argv) > 2 else 0.0)
    except KeyboardInterrupt:
        pass
