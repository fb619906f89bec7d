#!/usr/bin/env python3
"""Publish a simple highway scene for the pgame planner: /ego/state and /traffic/vehicles
at a fixed rate. The ego follows /ego/command (longitudinally: it integrates the commanded
acceleration); the other vehicles drive at constant speed in their lanes.

Uses rclpy with pgame_msgs when they are installed (a colcon-built workspace), otherwise
the PyPI `cyclonedds` package with ROS 2 naming (types generated from msg/*.msg).

    python3 launch_scripts/publish_traffic.py --duration 10
    python3 launch_scripts/publish_traffic.py --bad nan,inf,dup,oversized

Prints one JSON line at the end: how many scenes were sent and commands received.
"""

import argparse
import json
import math
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

LANE_WIDTH = 5.0


def scene(t, ego, bad, n_oversized):
    """Ego message fields and the list of traffic vehicle dicts at time t."""
    cars = [
        dict(id=1, x=30.0 + 22.0 * t, lane=1, speed=22.0),
        dict(id=2, x=-25.0 + 24.0 * t, lane=0, speed=24.0),
        dict(id=3, x=60.0 + 20.0 * t, lane=2, speed=20.0),
    ]
    out = [
        dict(id=c["id"], x=c["x"], y=(c["lane"] + 0.5) * LANE_WIDTH, speed=c["speed"], phi=0.0,
             beta=0.0, length=4.5, width=1.8, lane=c["lane"], route="", desired_speed=c["speed"])
        for c in cars
    ]
    base = dict(phi=0.0, beta=0.0, length=4.5, width=1.8, lane=1, route="", desired_speed=25.0)
    if "nan" in bad:
        out.append(dict(base, id=90, x=float("nan"), y=7.5, speed=20.0))
    if "inf" in bad:
        out.append(dict(base, id=91, x=50.0, y=7.5, speed=float("inf")))
    if "dup" in bad:
        out.append(dict(base, id=1, x=80.0, y=2.5, lane=0, speed=20.0))
    if "oversized" in bad and n_oversized:
        out = [dict(base, id=100 + k, x=10.0 * k, y=2.5, speed=20.0) for k in range(n_oversized)]
    return out


class CycloneBackend:
    def __init__(self):
        import pgame_dds as p

        self.p = p
        self.peer = p.Peer()
        self.ego_w = self.peer.writer("/ego/state")
        self.tr_w = self.peer.writer("/traffic/vehicles")
        self.cmd_r = self.peer.reader("/ego/command")

    def stamp(self, t):
        sec = int(math.floor(t))
        return self.p.new("builtin_interfaces/msg/Time", sec=sec, nanosec=int((t - sec) * 1e9))

    def publish(self, t, ego, cars):
        p = self.p
        hdr = p.new("std_msgs/msg/Header", stamp=self.stamp(t), frame_id="road")
        self.ego_w.write(p.new("pgame_msgs/msg/VehicleState", header=hdr, **ego))
        vs = [p.new("pgame_msgs/msg/VehicleState", header=hdr, **c) for c in cars]
        self.tr_w.write(p.new("pgame_msgs/msg/VehicleStateArray", header=hdr, vehicles=vs))

    def commands(self):
        from cyclonedds.internal import InvalidSample

        return [
            (s.drive.acceleration, s.drive.steering_angle)
            for s in self.cmd_r.take(N=100)
            if not isinstance(s, InvalidSample)
        ]


class RclpyBackend:
    def __init__(self):
        import rclpy
        from ackermann_msgs.msg import AckermannDriveStamped
        from pgame_msgs.msg import VehicleState, VehicleStateArray

        rclpy.init()
        self.rclpy = rclpy
        self.VS, self.VSA = VehicleState, VehicleStateArray
        self.node = rclpy.create_node("pgame_traffic_script")
        self.ego_w = self.node.create_publisher(VehicleState, "/ego/state", 10)
        self.tr_w = self.node.create_publisher(VehicleStateArray, "/traffic/vehicles", 10)
        self.got = []
        self.node.create_subscription(
            AckermannDriveStamped, "/ego/command",
            lambda m: self.got.append((m.drive.acceleration, m.drive.steering_angle)), 10)

    def publish(self, t, ego, cars):
        def msg(d):
            m = self.VS()
            for k, v in d.items():
                setattr(m, k, v)
            m.header.stamp.sec = int(t)
            m.header.stamp.nanosec = int((t - int(t)) * 1e9)
            m.header.frame_id = "road"
            return m

        self.ego_w.publish(msg(ego))
        arr = self.VSA()
        arr.header = msg(ego).header
        arr.vehicles = [msg(c) for c in cars]
        self.tr_w.publish(arr)

    def commands(self):
        self.rclpy.spin_once(self.node, timeout_sec=0)
        got, self.got = self.got, []
        return got


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rate", type=float, default=20.0, help="publication rate [Hz]")
    ap.add_argument("--duration", type=float, default=0.0, help="stop after this many seconds (0 = until interrupted)")
    ap.add_argument("--bad", default="", help="comma list of bad inputs to mix in: nan,inf,dup,oversized")
    ap.add_argument("--oversized", type=int, default=100, help="array length for --bad oversized")
    ap.add_argument("--backend", choices=["auto", "rclpy", "cyclonedds"], default="auto")
    ap.add_argument("--print-commands", action="store_true", help="print each received command")
    a = ap.parse_args()
    bad = set(filter(None, a.bad.split(",")))

    backend = None
    if a.backend in ("auto", "rclpy"):
        try:
            backend = RclpyBackend()
        except ImportError:
            if a.backend == "rclpy":
                raise
    if backend is None:
        backend = CycloneBackend()

    ego = dict(id=0, x=0.0, y=1.5 * LANE_WIDTH, speed=25.0, phi=0.0, beta=0.0, length=4.5,
               width=1.8, lane=1, route="", desired_speed=30.0)
    accel = 0.0
    n_sent = 0
    cmds = []
    start = time.monotonic()
    dt = 1.0 / a.rate
    try:
        while a.duration <= 0 or time.monotonic() - start < a.duration:
            t = time.monotonic() - start
            backend.publish(time.time(), ego, scene(t, ego, bad, a.oversized))
            n_sent += 1
            for c in backend.commands():
                cmds.append(c)
                accel = c[0]
                if a.print_commands:
                    print(json.dumps({"t": round(t, 3), "acceleration": c[0], "steering_angle": c[1]}), flush=True)
            ego["speed"] = max(0.0, ego["speed"] + accel * dt)
            ego["x"] += ego["speed"] * dt
            next_t = start + n_sent * dt
            time.sleep(max(0.0, next_t - time.monotonic()))
    except KeyboardInterrupt:
        pass
    print(json.dumps({"scenes": n_sent, "commands": len(cmds)}), flush=True)


if __name__ == "__main__":
    main()
