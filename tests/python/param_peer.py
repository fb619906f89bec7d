"""Independent peer for the live-parameter test (PyPI cyclonedds, ROS 2 naming, the
rmw_cyclonedds_cpp service mapping): drives a scene at 20 Hz while it reads and writes
the planner's parameters like `ros2 param` and watches /parameter_events,
/planner/status and /ego/command. Prints one JSON summary.

The scene: the ego at 25 m/s in lane 1 without a stated desired speed (so the planner's
`ego_desired_speed` applies), one car far behind in lane 0.
"""

import json
import sys
import threading
import time

import pgame_dds as p
import rcl_params as rp
from cyclonedds.internal import InvalidSample


def valid(samples):
    return [s for s in samples if not isinstance(s, InvalidSample)]


class Scene:
    def __init__(self, peer):
        self.ego_w, self.tr_w = peer.writer("/ego/state"), peer.writer("/traffic/vehicles")
        self.st_r, self.cmd_r = peer.reader("/planner/status"), peer.reader("/ego/command")
        self.matched = all(p.wait_matched(e, 20) for e in (self.ego_w, self.tr_w, self.st_r, self.cmd_r))
        self.lock = threading.Lock()
        self.statuses, self.commands = [], []
        self.stop = False
        self.thread = threading.Thread(target=self.run, daemon=True)
        self.thread.start()

    def run(self):
        start = time.monotonic()
        k = 0
        while not self.stop:
            t = time.monotonic() - start
            hdr = p.new("std_msgs/msg/Header", frame_id="road")
            ego = dict(id=0, x=25.0 * t, y=7.5, speed=25.0, phi=0.0, beta=0.0, length=4.5, width=1.8,
                       lane=1, route="", desired_speed=0.0)
            car = dict(id=1, x=25.0 * t - 80.0, y=2.5, speed=25.0, phi=0.0, beta=0.0, length=4.5,
                       width=1.8, lane=0, route="", desired_speed=25.0)
            self.ego_w.write(p.new("pgame_msgs/msg/VehicleState", header=hdr, **ego))
            self.tr_w.write(p.new("pgame_msgs/msg/VehicleStateArray", header=hdr,
                                  vehicles=[p.new("pgame_msgs/msg/VehicleState", header=hdr, **car)]))
            now = time.monotonic()
            with self.lock:
                for s in valid(self.st_r.take(N=20)):
                    self.statuses.append(dict(t=now, solver=s.solver, fallback=s.fallback,
                                              a=s.acceleration, potential=s.potential,
                                              budget=s.time_budget))
                for c in valid(self.cmd_r.take(N=20)):
                    self.commands.append(dict(t=now, a=c.drive.acceleration))
            k += 1
            time.sleep(max(0.0, start + k * 0.05 - time.monotonic()))

    def wait(self, pred, since, n=1, timeout=10.0):
        """The first `n` statuses received after `since` once `n` of them satisfy pred."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            with self.lock:
                hits = [s for s in self.statuses if s["t"] > since and pred(s)]
            if len(hits) >= n:
                return hits[:n]
            time.sleep(0.02)
        return []


def events(reader, timeout):
    out = []
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        out += [rp.event_plain(e) for e in valid(reader.take(N=50))]
        time.sleep(0.02)
    return out


def main():
    node = sys.argv[1] if len(sys.argv) > 1 else "/pgame_planner"
    peer = p.Peer()
    ev_r = rp.event_reader(peer)
    client = rp.ParamClient(peer, node)
    scene = Scene(peer)
    out = dict(matched=scene.matched, warm_up=client.warm_up())
    names = ["solver", "ego_desired_speed", "weights.pair", "time_budget", "max_agents",
             "fallback_deceleration", "decision_period"]
    t0 = time.monotonic()
    out["before_statuses"] = scene.wait(lambda s: not s["fallback"], t0, n=3)
    out["before"] = client.get(names)

    t_set = time.monotonic()
    out["set"] = client.set([("solver", "brd"), ("ego_desired_speed", 10.0), ("weights.pair", 8.0)])
    out["set_events"] = events(ev_r, 0.5)
    out["after_statuses"] = scene.wait(lambda s: s["solver"] == "brd" and not s["fallback"], t_set, n=3)
    out["after"] = client.get(names)

    t_bad = time.monotonic()
    out["bad"] = client.set([
        ("time_budget", 0.7),            # not shorter than decision_period
        ("fallback_deceleration", 0.01), # a brake that cannot stop the car: below [2, 3]
        ("max_agents", "many"),          # wrong type
        ("solver", "magic"),             # unknown solver
        ("decision_period", 0.3),        # read-only
        ("use_sim_time", True),          # read-only
        ("no_such_param", 1.0),          # not declared
        ("weights.pair", 9),             # integer for a double: rclcpp refuses it too
        ("max_speed", 5e-324),           # would reject every real vehicle: below [50, 150]
    ])
    out["atomic_bad"] = client.set_atomically([("max_agents", 3), ("time_budget", 0.9)])
    out["atomic_ok"] = client.set_atomically([("max_agents", 3), ("time_budget", 0.1)])
    out["bad_events"] = events(ev_r, 0.5)
    out["after_bad"] = client.get(names)
    out["after_bad_statuses"] = scene.wait(lambda s: abs(s["budget"] - 0.1) < 1e-12, t_bad, n=2)
    out["describe"] = client.describe(["decision_period", "weights.pair", "use_sim_time", "scenario",
                                       "time_budget"])
    scene.stop = True
    scene.thread.join(2)
    with scene.lock:
        out["commands"] = scene.commands
    print(json.dumps(out))


main()
