"""Independent peer acting as a sim-time bridge (PyPI cyclonedds, ROS 2 naming): it owns
the world and the clock, and drives the ego by the planner's commands, in lockstep.

  run SECONDS ORDER [marked]
                      at each control instant t (every 50 ms of sim time) publish the
                      states of t and /clock = t in ORDER (a comma list of ego, traffic,
                      clock; e.g. `ego,clock,traffic`: the traffic last), back to back
                      without a pause (`alternate`: the traffic first at even steps, last
                      at odd ones; `pauseMS` in the list: a pause of MS milliseconds there,
                      e.g. a perception output that comes after the clock); wait for the /ego/command stamped t; apply it to
                      the ego (kinematic bicycle) and advance the world by 50 ms. The
                      traffic: a slow car ahead in the ego's lane, one in the left lane
                      and one behind on the right; the one ahead alternately brakes and
                      accelerates (2 m/s^2, 2 s each), the others keep their speeds. Prints one JSON line:
                      every command (stamp, acceleration, steering, speed) in order, and
                      the late inputs any status reported. `marked`: the traffic of step k
                      also holds a car of id 1000 + k (always 40 m behind the ego in the
                      right lane), so each status's predictions name the instant whose
                      traffic its decision used (`decided_on`: decision stamp, and the k of
                      every marker among its predictions).
"""

import json
import math
import sys
import time

import pgame_dds as p

from cyclonedds.internal import InvalidSample

DT = 0.05
LF = LR = 1.5


def valid(samples):
    return [s for s in samples if not isinstance(s, InvalidSample)]


def stamp(t_ns):
    return p.new("builtin_interfaces/msg/Time", sec=t_ns // 1_000_000_000, nanosec=t_ns % 1_000_000_000)


def ns_of(s):
    return s.sec * 1_000_000_000 + s.nanosec


def state(vid, x, y, v, phi, hdr, desired=float("nan")):
    return p.new("pgame_msgs/msg/VehicleState", header=hdr, id=vid, x=x, y=y, speed=v, phi=phi, beta=0.0,
                 length=4.5, width=1.8, lane=-1, route="", station=float("nan"), desired_speed=desired)


MARKER = 1000


def run(seconds, order, marked=False):
    peer = p.Peer()
    ego_w, tr_w, clk_w = peer.writer("/ego/state"), peer.writer("/traffic/vehicles"), peer.writer("/clock")
    cmd_r, st_r = peer.reader("/ego/command"), peer.reader("/planner/status")
    writers = dict(ego=ego_w, traffic=tr_w, clock=clk_w)
    used = writers.values() if order == ["alternate"] else [writers[w] for w in order if w in writers]
    ok = all(p.wait_matched(e, 20) for e in list(used) + [cmd_r, st_r])
    # matched here is half of discovery: the planner's status writer learns of this reader
    # on its own, and a reliable volatile writer drops what it writes before that. A moment
    # for the other half, so that the first decision's status is not lost to discovery.
    time.sleep(1.0)
    ego = dict(x=0.0, y=7.5, phi=0.0, v=25.0)
    others = [dict(id=1, x=35.0, y=7.5, v=18.0), dict(id=2, x=10.0, y=12.5, v=24.0),
              dict(id=3, x=-25.0, y=2.5, v=27.0)]
    commands, late, decided_on, beliefs = [], [], [], []

    def statuses():
        for s in valid(st_r.take(N=50)):
            if getattr(s, "late_inputs", None):
                late.append([ns_of(s.header.stamp), list(s.late_inputs)])
            if not s.fallback:
                decided_on.append([ns_of(s.header.stamp),
                                   sorted(q.id - MARKER for q in s.predictions if q.id >= MARKER)])
            # what the tracks made of the traffic: each belief, bit for bit
            beliefs.append([ns_of(s.header.stamp), sorted(
                [b.id, b.p_player, b.p_follower, b.p_constant_speed, b.desired_speed, b.updates]
                for b in s.beliefs if b.id < MARKER)])

    steps = int(round(seconds / DT))
    for k in range(steps + 1):
        t_ns = k * 50_000_000
        hdr = p.new("std_msgs/msg/Header", stamp=stamp(t_ns), frame_id="road")

        def publish():
            # `alternate`: the traffic before the ego and the clock at even steps, after them
            # at odd ones
            step_order = order if order != ["alternate"] else (
                ["traffic", "ego", "clock"] if k % 2 == 0 else ["ego", "clock", "traffic"])
            for what in step_order:
                if what == "ego":
                    ego_w.write(state(0, ego["x"], ego["y"], ego["v"], ego["phi"], hdr, 30.0))
                elif what == "traffic":
                    cars = [state(o["id"], o["x"], o["y"], o["v"], 0.0, hdr) for o in others]
                    if marked:
                        cars.append(state(MARKER + k, ego["x"] - 40.0, 2.5, ego["v"], 0.0, hdr))
                    tr_w.write(p.new("pgame_msgs/msg/VehicleStateArray", header=hdr, vehicles=cars))
                elif what.startswith("pause"):
                    time.sleep(int(what[len("pause"):]) * 1e-3)
                else:
                    clk_w.write(p.new("rosgraph_msgs/msg/Clock", clock=stamp(t_ns)))

        publish()
        cmd, deadline, again = None, time.monotonic() + 10.0, time.monotonic() + 0.5
        while cmd is None and time.monotonic() < deadline:
            for c in valid(cmd_r.take(N=50)):
                if ns_of(c.header.stamp) == t_ns:
                    cmd = c
            if cmd is None:
                if time.monotonic() > again:  # a lost sample: the same instant again
                    publish()
                    again = time.monotonic() + 0.5
                time.sleep(0.0005)
        statuses()
        if cmd is None:
            break
        a, delta = cmd.drive.acceleration, cmd.drive.steering_angle
        commands.append([t_ns, a, delta, cmd.drive.speed])
        # advance 50 ms in 5 sub-steps: the ego on the command, the others at constant speed
        for _ in range(5):
            h = DT / 5
            beta = math.atan(LR / (LF + LR) * math.tan(delta))
            ego["x"] += ego["v"] * math.cos(ego["phi"] + beta) * h
            ego["y"] += ego["v"] * math.sin(ego["phi"] + beta) * h
            ego["phi"] += ego["v"] / LR * math.sin(beta) * h
            ego["v"] = max(0.0, ego["v"] + a * h)
            for o in others:
                o["x"] += o["v"] * h
                o["v"] += o.get("a", 0.0) * h
        # the slow car ahead brakes and speeds up in turns (the ego's decisions follow it)
        others[0]["a"] = 2.0 if (k // 40) % 2 else -2.0
    time.sleep(0.2)
    statuses()
    print(json.dumps(dict(matched=ok, steps=steps + 1, commands=commands, late=late, final_y=ego["y"],
                          decided_on=decided_on, beliefs=sorted(beliefs))))


if __name__ == "__main__":
    if sys.argv[1] == "run":
        run(float(sys.argv[2]), sys.argv[3].split(","), marked="marked" in sys.argv[4:])
