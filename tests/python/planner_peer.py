"""Independent peer for planner tests (PyPI cyclonedds, ROS 2 naming).

Modes (first argument):
  drive SECONDS [BAD]   publish a scene at 20 Hz (ego + 3 cars, BAD = comma list of
                        nan,inf,dup,oversized mixed in, or what VehicleState.msg calls
                        invalid: sizes (0, -0, denormal, 40 m), heading (4 pi), lanes
                        (beyond the road, disagreeing with y), offroad (1 km), strings
                        (long route and frame_id); egooff: the ego 1 km off the road
                        from the middle of the run on; or `dense`: ego + 39 cars in
                        three lanes; or `routes:N`: ego + N vehicles on the four straight
                        routes of params/scenarios/intersection.yaml), collect what the
                        planner sends (commands, statuses with their stamp and the
                        ego's prediction, /planner/path); print one JSON summary.
  listen                print one JSON line per /planner/status as it arrives, with
                        time.monotonic() of receipt, until interrupted.
"""

import json
import math
import os
import sys
import time

import pgame_dds as p

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "launch_scripts"))
import publish_traffic  # noqa: E402  (scene generator shared with the helper script)

from cyclonedds.internal import InvalidSample  # noqa: E402


def valid(samples):
    return [s for s in samples if not isinstance(s, InvalidSample)]


def stamp_s(h):
    return h.stamp.sec + h.stamp.nanosec * 1e-9


def invalid_cars(bad):
    """Vehicles VehicleState.msg calls invalid (each kind of `bad`), near the ego's lane 1."""
    base = dict(x=40.0, y=7.5, speed=20.0, phi=0.0, beta=0.0, length=4.5, width=1.8, lane=1, route="",
                desired_speed=20.0)
    out = []
    if "sizes" in bad:
        out += [dict(base, id=60, length=0.0), dict(base, id=61, width=-0.0),
                dict(base, id=62, length=5e-324), dict(base, id=63, length=40.0)]
    if "heading" in bad:
        out.append(dict(base, id=64, phi=4.0 * math.pi))
    if "lanes" in bad:
        out += [dict(base, id=65, lane=7), dict(base, id=66, lane=0)]
    if "offroad" in bad:
        out.append(dict(base, id=67, y=1000.0, lane=-1))
    if "strings" in bad:
        out += [dict(base, id=68, route="r" * 100), dict(base, id=69, frame_id="f" * 300)]
    return out


def drive(seconds, bad):
    peer = p.Peer()
    ego_w, tr_w = peer.writer("/ego/state"), peer.writer("/traffic/vehicles")
    cmd_r, st_r, dg_r = peer.reader("/ego/command"), peer.reader("/planner/status"), peer.reader("/diagnostics")
    path_r = peer.reader("/planner/path")
    ok = all(p.wait_matched(e, 20) for e in (ego_w, tr_w, cmd_r, st_r, dg_r, path_r))
    paths = []
    ego = dict(id=0, x=0.0, y=7.5, speed=25.0, phi=0.0, beta=0.0, length=4.5, width=1.8,
               lane=1, route="", desired_speed=30.0)
    cmds, statuses, diags = [], [], []
    start = time.monotonic()
    k = 0
    while time.monotonic() - start < seconds:
        t = time.monotonic() - start
        routes = next((int(b.split(":")[1]) for b in bad if b.startswith("routes:")), 0)
        if not routes:
            ego["x"] = 25.0 * t  # the ego drives on at its speed; the cars stay within range
        hdr = p.new("std_msgs/msg/Header", frame_id="road")
        if routes:
            # Straight routes of a 4 m lane, 40 m approach intersection at (0, 0): station s
            # is at these points (see src/road/intersection.rs).
            at = {"south_straight": lambda s: (2.0, -44.0 + s, 1.5708),
                  "west_straight": lambda s: (-44.0 + s, -2.0, 0.0),
                  "east_straight": lambda s: (44.0 - s, 2.0, 3.1416),
                  "north_straight": lambda s: (-2.0, 44.0 - s, -1.5708)}
            names = list(at)
            ego.update(route="south_straight", lane=-1, speed=5.0, desired_speed=5.0, station=30.0)
            ego["x"], ego["y"], ego["phi"] = at["south_straight"](30.0)
            cars = []
            for j in range(1, routes + 1):
                r, st = names[j % 4], 2.0 + 8.0 * (j // 4)
                x, y, phi = at[r](st)
                cars.append(dict(id=j, x=x, y=y, speed=5.0, phi=phi, beta=0.0, length=4.5, width=1.8,
                                 lane=-1, route=r, station=st, desired_speed=5.0))
        elif "dense" in bad:
            cars = [dict(id=k, x=ego["x"] - 230.0 + 12.0 * k, y=((k % 3) + 0.5) * 5.0, speed=25.0,
                         phi=0.0, beta=0.0, length=4.5, width=1.8, lane=k % 3, route="",
                         desired_speed=20.0 + (k % 5) * 2.0) for k in range(1, 40)]
        else:
            cars = publish_traffic.scene(t, ego, bad, 100) + invalid_cars(bad)
        if "egooff" in bad:
            ego["y"], ego["lane"] = (1000.0, -1) if t > seconds / 2 else (7.5, 1)
        ego_w.write(p.new("pgame_msgs/msg/VehicleState", header=hdr, **ego))
        tr_w.write(p.new("pgame_msgs/msg/VehicleStateArray", header=hdr,
                         vehicles=[p.new("pgame_msgs/msg/VehicleState",
                                         header=p.new("std_msgs/msg/Header", frame_id=c.pop("frame_id"))
                                         if "frame_id" in c else hdr, **c) for c in cars]))
        for c in valid(cmd_r.take(N=50)):
            cmds.append(dict(t=time.monotonic(), wall=time.time(), stamp=stamp_s(c.header), a=c.drive.acceleration,
                             steer=c.drive.steering_angle, speed=c.drive.speed))
        for s in valid(st_r.take(N=50)):
            plain = p.to_plain(s)
            plain["stamp"] = stamp_s(s.header)
            plain["ego_prediction"] = plain["predictions"][0] if plain["predictions"] else None
            statuses.append(plain)
        for m in valid(path_r.take(N=50)):
            paths.append(dict(stamp=stamp_s(m.header), frame=m.header.frame_id,
                              poses=[dict(t=stamp_s(q.header), x=q.pose.position.x, y=q.pose.position.y,
                                          qz=q.pose.orientation.z, qw=q.pose.orientation.w) for q in m.poses]))
        diags += [p.to_plain(d) for d in valid(dg_r.take(N=50))]
        k += 1
        time.sleep(max(0.0, start + k * 0.05 - time.monotonic()))
    for s in statuses:
        s["predictions"] = len(s["predictions"])
    print(json.dumps(dict(matched=ok, commands=cmds, statuses=statuses, diagnostics=diags[-3:], paths=paths),
                     default=lambda x: None))


def listen():
    peer = p.Peer()
    st_r, cmd_r = peer.reader("/planner/status"), peer.reader("/ego/command")
    print(json.dumps({"ready": True}), flush=True)
    try:
        while True:
            for s in valid(st_r.take(N=20)):
                print(json.dumps(dict(t=time.monotonic(), fallback=s.fallback, reason=s.fallback_reason,
                                      decision=s.decision, a=s.acceleration)), flush=True)
            cmd_r.take(N=20)
            time.sleep(0.01)
    except KeyboardInterrupt:
        pass


if sys.argv[1] == "drive":
    drive(float(sys.argv[2]), set(filter(None, (sys.argv[3] if len(sys.argv) > 3 else "").split(","))))
else:
    listen()
