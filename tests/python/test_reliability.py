"""Containment of what the DDS library (rustdds) cannot survive, tried from outside.

- A paused process (SIGSTOP 0.3 s, SIGCONT: a debugger, `docker pause`, a suspended
  laptop) ends rustdds's event loop (`dp_event_loop poll failed: Interrupted system
  call`): the node's DDS-liveness watchdog sees the loop gone and re-executes the node,
  which talks again within 3 s.
"""

import os
import signal
import subprocess
import sys
import time

import pytest
import rtps_attack
from conftest import HERE, REPO, Lines, start_planner

SCENARIO = REPO / "params" / "scenarios" / "lane_change_1.yaml"


def peer(ns, mode):
    p = ns.popen([sys.executable, HERE / "reliability_peer.py", mode])
    lines = Lines(p)
    assert lines.wait_for(lambda d: d.get("ready"), 20), ns.logs()
    return lines


def pause(pid, seconds=0.3):
    """SIGSTOP, then SIGCONT after `seconds`; returns time.monotonic() of the SIGCONT."""
    os.kill(pid, signal.SIGSTOP)
    time.sleep(seconds)
    os.kill(pid, signal.SIGCONT)
    return time.monotonic()


def stops_on_sigint(proc):
    """The restarted node still ends on SIGINT (a signal is no reason to restart)."""
    assert proc.poll() is None
    proc.send_signal(signal.SIGINT)
    assert proc.wait(5) == 0


def after(t0, pred):
    return lambda d: d.get("t", 0.0) > t0 and pred(d)


def test_planner_talks_again_after_sigstop_sigcont(ns, bin_dir):
    planner = start_planner(ns, bin_dir)
    lines = peer(ns, "drive")
    assert lines.wait_for(lambda d: d.get("topic") == "status" and not d["fallback"], 20), ns.logs()
    resumed = pause(planner.pid)
    got = lines.wait_for(after(resumed + 0.1, lambda d: d.get("topic") == "cmd"), 3.0)
    assert got is not None, "no /ego/command within 3 s of SIGCONT\n" + ns.logs()
    normal = lines.wait_for(after(resumed, lambda d: d.get("topic") == "status" and not d["fallback"]), 3.0)
    assert normal is not None, "no normal decision within 3 s of SIGCONT\n" + ns.logs()
    print(f"planner: first command {got['t'] - resumed:.2f} s, normal decision {normal['t'] - resumed:.2f} s after SIGCONT")
    stops_on_sigint(planner)


def test_traffic_node_talks_again_after_sigstop_sigcont(ns, bin_dir):
    start_planner(ns, bin_dir, "--params-file", REPO / "params" / "planner.yaml",
                  "-p", f"scenario:={SCENARIO}")
    traffic = ns.popen([bin_dir / "pgame_traffic", "--ros-args", "--params-file", REPO / "params" / "traffic.yaml",
                        "-p", f"scenario:={SCENARIO}", "-p", "publish_clock:=false", "-p", "duration:=60.0"],
                       stdout=subprocess.DEVNULL)
    lines = peer(ns, "watch")
    assert lines.wait_for(lambda d: d.get("topic") == "status" and not d["fallback"], 20), ns.logs()
    resumed = pause(traffic.pid)
    got = lines.wait_for(after(resumed + 0.1, lambda d: d.get("topic") == "ego"), 3.0)
    assert got is not None, "no /ego/state within 3 s of SIGCONT\n" + ns.logs()
    normal = lines.wait_for(after(got["t"], lambda d: d.get("topic") == "status" and not d["fallback"]), 3.0)
    assert normal is not None, "the planner did not plan normally within 3 s of the states returning\n" + ns.logs()
    print(f"traffic: first state {got['t'] - resumed:.2f} s, normal decision {normal['t'] - resumed:.2f} s after SIGCONT")
    stops_on_sigint(traffic)


def rss_mb(pid):
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024
    except (FileNotFoundError, ProcessLookupError):
        pass
    return None


def children(pid):
    try:
        with open(f"/proc/{pid}/task/{pid}/children") as f:
            return [int(c) for c in f.read().split()]
    except FileNotFoundError:
        return []


def wait_child(pid, timeout, other_than=None):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        kids = [c for c in children(pid) if c != other_than]
        if kids:
            return kids[0]
        time.sleep(0.02)
    return None


def test_one_datagram_cannot_take_the_planners_memory(ns, bin_dir):
    """One 120-byte DATA_FRAG announcing a 2^32-1 byte sample, sent to each of the
    planner's unicast ports: rustdds allocates the whole sample at the first fragment; under the node's memory ceiling
    (RLIMIT_DATA, 1 GiB by default) the allocation fails at once, the node aborts and
    launch_scripts/supervise.sh starts it again: it stays under 500 MB and commands flow
    again within 3 s."""
    sup = ns.popen(["bash", REPO / "launch_scripts" / "supervise.sh", bin_dir / "pgame_planner"],
                   stdout=subprocess.DEVNULL)
    planner = wait_child(sup.pid, 10)
    assert planner, ns.logs()
    lines = peer(ns, "drive")
    assert lines.wait_for(lambda d: d.get("topic") == "status" and not d["fallback"], 20), ns.logs()
    ports = rtps_attack.unicast_ports(ns, planner)
    assert ports, "no unicast port of the planner found"
    datagram = rtps_attack.huge_data_frag()
    assert len(datagram) == 120
    rtps_attack.send(ns, datagram, ports)
    sent = time.monotonic()
    peak = 0.0
    restarted = None
    while time.monotonic() - sent < 3.0 and restarted is None:
        peak = max(peak, rss_mb(planner) or 0.0)
        kid = wait_child(sup.pid, 0.05, other_than=planner)
        if kid and rss_mb(planner) is None:
            restarted = kid
            restart_s = time.monotonic() - sent
    assert peak < 500, f"planner RSS reached {peak:.0f} MB"
    assert restarted, "the datagram did not stop the planner (did it reach rustdds?)\n" + ns.logs()
    assert "memory allocation of 4294967295 bytes failed" in ns.logs(20000), ns.logs()
    # A command of the new planner (the old one may have sent one while the datagram was
    # on its way).
    got = lines.wait_for(after(sent + restart_s, lambda d: d.get("topic") == "cmd"), sent + 3.0 - time.monotonic())
    assert got is not None, "no /ego/command within 3 s of the datagram\n" + ns.logs()
    print(f"peak RSS {peak:.0f} MB, new planner {restart_s:.2f} s and its first command "
          f"{got['t'] - sent:.2f} s after the datagram")


# --- time that cannot be held hostage (use_sim_time) ---------------------------------


def sim_planner(ns, bin_dir, qos="best_effort", events=""):
    start_planner(ns, bin_dir, "-p", "use_sim_time:=true")
    p = ns.popen([sys.executable, HERE / "reliability_peer.py", "sim", qos, events])
    lines = Lines(p)
    assert lines.wait_for(lambda d: d.get("ready"), 20), ns.logs()
    return lines


def normal_status(d):
    return d.get("topic") == "status" and not d["fallback"]


def event(lines, name, timeout=20):
    got = lines.wait_for(lambda d: d.get("topic") == "event" and d["name"] == name, timeout)
    assert got, f"event {name} not seen"
    return got["t"]


@pytest.mark.parametrize("qos", ["best_effort", "reliable"])
def test_planner_follows_best_effort_and_reliable_clock_publishers(ns, bin_dir, qos):
    lines = sim_planner(ns, bin_dir, qos)
    first = lines.wait_for(normal_status, 15)
    assert first, f"no normal decision with a {qos} /clock\n" + ns.logs()
    assert first["stamp"] >= 100.0  # stamped in sim time


def test_clock_jump_back_is_a_new_episode(ns, bin_dir):
    lines = sim_planner(ns, bin_dir, events="back@4:50")
    assert lines.wait_for(normal_status, 15), ns.logs()
    t = event(lines, "back")
    got = lines.wait_for(after(t, lambda d: normal_status(d) and d["stamp"] < 60.0), 3.0)
    assert got, "no normal decision in the new episode within 3 s of the jump\n" + ns.logs()
    print(f"back jump: normal decision {got['t'] - t:.2f} s after, stamped {got['stamp']:.2f} s")
    assert "new episode" in ns.logs(20000)


def test_clock_jump_forward_re_anchors_the_grid(ns, bin_dir):
    lines = sim_planner(ns, bin_dir, events="fwd@4:1000")
    assert lines.wait_for(normal_status, 15), ns.logs()
    t = event(lines, "fwd")
    got = lines.wait_for(after(t, lambda d: normal_status(d) and d["stamp"] > 1000.0), 3.0)
    assert got, "no normal decision after the forward jump within 3 s\n" + ns.logs()
    print(f"forward jump: normal decision {got['t'] - t:.2f} s after")
    assert "re-anchored" in ns.logs(20000) and "jumped forward" in ns.logs(20000)


def test_an_implausible_clock_sample_is_rejected(ns, bin_dir):
    lines = sim_planner(ns, bin_dir, events="wild@4")
    assert lines.wait_for(normal_status, 15), ns.logs()
    t = event(lines, "wild")
    # Decisions go on at the decision period: not silenced until sim time reaches 2^31 s.
    got = lines.wait_for(after(t + 1.0, normal_status), 3.0)
    assert got and got["stamp"] < 1e6, "decisions stopped after one int32-max /clock sample\n" + ns.logs()
    assert "rejected as implausible" in ns.logs(20000)


def test_a_silent_clock_gives_the_fallback_then_normal_again(ns, bin_dir):
    lines = sim_planner(ns, bin_dir, events="silent@4:4")
    assert lines.wait_for(normal_status, 15), ns.logs()
    t = event(lines, "silent")
    fb = lines.wait_for(after(t, lambda d: d.get("topic") == "status" and d["fallback"]), 1.5 + 0.1)
    assert fb, "no fallback within 1.5 s of the clock going silent\n" + ns.logs()
    assert "/clock silent" in fb["reason"], fb
    back = t + 4.0
    got = lines.wait_for(after(back, normal_status), back + 3.0 - time.monotonic())
    assert got, "no normal decision within 3 s of the clock returning\n" + ns.logs()
    print(f"silent clock: fallback {fb['t'] - t:.2f} s after, normal {got['t'] - back:.2f} s after it returned")


def test_inputs_before_the_first_clock_are_not_stale(ns, bin_dir):
    lines = sim_planner(ns, bin_dir, events="late@3")
    t = event(lines, "late")
    first = lines.wait_for(lambda d: d.get("topic") == "status", 5)
    assert first, ns.logs()
    assert "stale" not in first["reason"], first


def test_only_rosgraph_clock_is_on_rt_clock(ns, bin_dir):
    """One type on /clock: pgame's participants subscribe `rosgraph_msgs/msg/Clock` best
    effort, and nothing else there (ros2-client's spinner, which the nodes do not run, would
    add a `builtin_interfaces/msg/Time` reader)."""
    start_planner(ns, bin_dir, "-p", "use_sim_time:=true")
    ns.popen([bin_dir / "pgame_traffic", "--ros-args", "--params-file", REPO / "params" / "traffic.yaml",
              "-p", f"scenario:={SCENARIO}"], stdout=subprocess.DEVNULL)
    found = ns.peer(HERE / "reliability_peer.py", "endpoints", "3")
    clock = [e for e in found if e["topic"] == "rt/clock"]
    assert {e["type"] for e in clock} == {"rosgraph_msgs::msg::dds_::Clock_"}, clock
    readers = [e for e in clock if e["reader"]]
    assert len(readers) == 1 and not readers[0]["reliable"], clock  # the planner's, best effort
    assert any(not e["reader"] for e in clock), clock  # the traffic node's publisher


def test_a_blanking_publisher_leaves_every_decision_with_the_real_scene(ns, bin_dir):
    """Another participant publishes empty, all-invalid and too-long /traffic/vehicles
    arrays at the same rate as the real scene: no decision is planned without the three
    real cars (the ego + 3 in the game)."""
    start_planner(ns, bin_dir)
    lines = peer(ns, "drive")
    assert lines.wait_for(lambda d: normal_status(d) and d["agents"] == 4, 20), ns.logs()
    blanker = ns.popen([sys.executable, HERE / "reliability_peer.py", "blank"])
    assert Lines(blanker).wait_for(lambda d: d.get("ready"), 20)
    time.sleep(1.0)  # matched and blanking
    seen = []
    deadline = time.monotonic() + 4.0
    while time.monotonic() < deadline:
        d = lines.wait_for(lambda d: d.get("topic") == "status", deadline - time.monotonic())
        if d:
            seen.append(d)
    assert len(seen) >= 6, seen
    assert all(not d["fallback"] and d["agents"] == 4 for d in seen), seen
