"""The planner node against an independent Cyclone DDS peer (PyPI cyclonedds, ROS 2
naming): commands at the control rate, status and path at the decision rate, bad input,
staleness, parameters."""

import math
import signal
import subprocess
import sys
import time

from conftest import HERE, REPO, Lines, start_planner

STEER_MAX = math.radians(20) + 1e-6


def bounded(c):
    # Within the action bounds [-3, 3], or the safety envelope's minimal-risk braking at
    # envelope.ego_brake (6 m/s^2 by default, on when no scenario is set).
    return all(math.isfinite(c[k]) for k in ("a", "steer", "speed")) and -6.0 <= c["a"] <= 3.0 \
        and abs(c["steer"]) <= STEER_MAX


def decision_commands(r):
    """The commands stamped at decision instants (those a status shares the stamp of)."""
    decided = {round(s["stamp"], 6) for s in r["statuses"]}
    return [c for c in r["commands"] if round(c["stamp"], 6) in decided]


def test_peer_gets_commands_at_20_hz_and_status_and_path_at_the_decision_rate(ns, bin_dir):
    start_planner(ns, bin_dir)
    r = ns.peer(HERE / "planner_peer.py", "drive", "5", timeout=60)
    assert r["matched"]
    cmds = r["commands"]
    assert len(cmds) >= 70, f"only {len(cmds)} commands in 5 s"
    assert all(bounded(c) for c in cmds), cmds
    stamps = [c["stamp"] for c in cmds]
    gaps = [b - a for a, b in zip(stamps, stamps[1:])]
    assert all(abs(g - 0.05) < 1e-6 for g in gaps), gaps  # every tick of the 20 Hz grid, once
    arrivals = sorted(c["t"] for c in cmds)
    periods = sorted(b - a for a, b in zip(arrivals, arrivals[1:]))
    median = periods[len(periods) // 2]
    assert abs(median - 0.05) < 0.005, median  # 20 Hz measured at the peer
    dec = decision_commands(r)
    dgaps = [b["stamp"] - a["stamp"] for a, b in zip(dec, dec[1:])]
    assert len(dec) >= 7 and all(abs(g - 0.5) < 1e-6 for g in dgaps), dgaps
    # /planner/path: every decision, the ego's planned rollout: its poses at the planning
    # steps are PlannerStatus.predictions[0], point for point.
    normal = [s for s in r["statuses"] if not s["fallback"]]
    paths = {round(q["stamp"], 6): q for q in r["paths"]}
    checked = 0
    for s in normal:
        q = paths.get(round(s["stamp"], 6))
        if q is None:
            continue
        pred = s["ego_prediction"]
        assert pred["id"] == 0 and q["frame"] == "road"
        at = {round(o["t"] - s["stamp"], 6): o for o in q["poses"]}
        for k, (x, y, phi) in enumerate(zip(pred["x"], pred["y"], pred["phi"])):
            o = at[round((k + 1) * pred["dt"], 6)]
            assert (o["x"], o["y"]) == (x, y), (k, o, x, y)
            assert abs(2 * math.atan2(o["qz"], o["qw"]) - phi) < 1e-9
        checked += 1
    assert checked >= 6, (len(normal), len(r["paths"]))
    for s in normal:
        assert s["target_lane"] == 1 + s["lane_change"] and s["route"] == ""
        assert s["reference_speed"] == 30.0  # the ego's desired speed from its state
        assert s["envelope_bound"] in (False, True)
        assert len(s["envelope_binding_ids"]) == len(s["envelope_rules"])
    assert len(normal) >= 6
    # Tracks and beliefs (parameter `intentions`, on without a scenario): one belief per
    # other vehicle of the game, a distribution over the driver kinds (no predicted path: a
    # VehicleStateArray carries none).
    for s in normal:
        assert len(s["beliefs"]) == s["num_agents"] - 1, s["beliefs"]
        for b in s["beliefs"]:
            p = (b["p_player"], b["p_follower"], b["p_constant_speed"], b["p_predicted_path"])
            assert all(0.0 <= x <= 1.0 for x in p) and abs(sum(p) - 1.0) < 1e-9, b
            assert b["most_likely"] in ("player", "follower", "constant_speed"), b
            assert b["p_predicted_path"] == 0.0, b
            assert math.isfinite(b["desired_speed"]) and b["desired_speed"] > 0.0, b
            assert b["id"] != 0 and b["predicted"] in (False, True), b
            # trust (the envelope's) only for a likely player
            assert b["trusted"] in (False, True), b
            assert not b["trusted"] or (b["most_likely"] == "player" and b["p_player"] >= 0.8), b
    assert all(b["updates"] >= 3 for b in normal[-1]["beliefs"]), normal[-1]["beliefs"]
    s = normal[-1]
    assert s["num_agents"] == 4  # ego + the 3 cars of the scene
    assert s["ne_gap"] == 0.0 and math.isfinite(s["potential"])
    assert s["predictions"] == 4 and s["solver"] and s["manoeuvre"]
    assert s["rejected_vehicles"] == 0
    assert 0 < s["solve_time"] < s["time_budget"]


def test_bad_traffic_is_rejected_and_counted_while_commands_continue(ns, bin_dir):
    start_planner(ns, bin_dir)
    r = ns.peer(HERE / "planner_peer.py", "drive", "4", "nan,inf,dup", timeout=60)
    cmds = r["commands"]
    assert len(cmds) >= 5 and all(bounded(c) for c in cmds)
    last = [s for s in r["statuses"] if not s["fallback"]][-1]
    assert last["num_agents"] == 4  # the three good cars still planned with
    assert last["rejected_vehicles"] > 0
    inputs = [st for st in r["diagnostics"][-1]["status"] if st["name"] == "pgame_planner: inputs"][0]
    kv = {v["key"]: v["value"] for v in inputs["values"]}
    assert int(kv["rejected_non_finite"]) > 0
    assert int(kv["rejected_duplicate_id"]) > 0
    assert inputs["level"] == 1  # WARN

    r = ns.peer(HERE / "planner_peer.py", "drive", "3", "oversized", timeout=60)
    assert len(r["commands"]) >= 4 and all(bounded(c) for c in r["commands"])
    inputs = [st for st in r["diagnostics"][-1]["status"] if st["name"] == "pgame_planner: inputs"][0]
    kv = {v["key"]: v["value"] for v in inputs["values"]}
    assert int(kv["rejected_oversized"]) >= 100


def test_vehicles_the_msg_calls_invalid_are_rejected_per_kind_and_an_ego_off_the_road_falls_back(ns, bin_dir):
    start_planner(ns, bin_dir)
    r = ns.peer(HERE / "planner_peer.py", "drive", "3", "sizes,heading,lanes,offroad,strings", timeout=60)
    cmds = r["commands"]
    assert len(cmds) >= 5 and all(bounded(c) for c in cmds)
    last = [s for s in r["statuses"] if not s["fallback"]][-1]
    assert last["num_agents"] == 4  # the three good cars still planned with
    inputs = [st for st in r["diagnostics"][-1]["status"] if st["name"] == "pgame_planner: inputs"][0]
    kv = {v["key"]: int(v["value"]) for v in inputs["values"] if v["key"].startswith("rejected_")}
    for kind in ("bad_size", "bad_heading", "bad_lane", "off_road", "long_string"):
        assert kv[f"rejected_{kind}"] > 0, kv
    # Per array: 4 sizes, 1 heading, 2 lanes, 1 off the road, 2 strings.
    assert kv["rejected_bad_size"] == 4 * kv["rejected_off_road"], kv
    assert kv["rejected_bad_lane"] == 2 * kv["rejected_off_road"], kv

    r = ns.peer(HERE / "planner_peer.py", "drive", "3", "egooff", timeout=60)
    assert len(r["commands"]) >= 5 and all(bounded(c) for c in r["commands"])
    off = [s for s in r["statuses"] if s["fallback"] and "ego state rejected" in s["fallback_reason"]]
    assert off and "off the" in off[-1]["fallback_reason"], [s["fallback_reason"] for s in r["statuses"]]
    assert r["statuses"][-1]["fallback"]


def test_stale_traffic_triggers_fallback_and_recovery(ns, bin_dir):
    start_planner(ns, bin_dir)
    listener = ns.popen([sys.executable, HERE / "planner_peer.py", "listen"])
    lines = Lines(listener)
    assert lines.wait_for(lambda d: d.get("ready"), 20)
    traffic_cmd = [sys.executable, REPO / "launch_scripts" / "publish_traffic.py", "--backend", "cyclonedds"]
    traffic = ns.popen(traffic_cmd)
    assert lines.wait_for(lambda d: "fallback" in d and not d["fallback"], 20), "never planned normally"
    traffic.send_signal(signal.SIGKILL)
    killed = time.monotonic()
    fb = lines.wait_for(lambda d: d.get("fallback") and "stale" in d["reason"], 10)
    assert fb, "no fallback after the traffic died"
    # timeout (1.0 s) + one decision period (0.5 s), plus delivery slack
    assert fb["t"] - killed <= 1.5 + 0.2, fb["t"] - killed
    assert fb["a"] == -3.0
    ns.popen(traffic_cmd)
    back = lines.wait_for(lambda d: "fallback" in d and not d["fallback"], 20)
    assert back, "did not resume normal planning after restart"


def test_params_file_and_overrides_take_effect_and_services_answer_cyclone(ns, bin_dir, tmp_path):
    f = tmp_path / "p.yaml"
    f.write_text("/**:\n  ros__parameters:\n    decision_period: 0.25\n    time_budget: 0.1\n"
                 "/pgame_planner:\n  ros__parameters:\n    max_agents: 3\n")
    start_planner(ns, bin_dir, "--params-file", f, "-p", "max_agents:=2",
                  env={"RMW_IMPLEMENTATION": "rmw_cyclonedds_cpp"})
    r = ns.peer(HERE / "planner_peer.py", "drive", "3", timeout=60)
    stamps = [c["stamp"] for c in decision_commands(r)]
    gaps = [b - a for a, b in zip(stamps, stamps[1:])]
    assert len(gaps) >= 6 and all(abs(g - 0.25) < 1e-6 for g in gaps), gaps
    assert max(s["num_agents"] for s in r["statuses"]) == 2

    q = ns.peer(HERE / "rcl_params.py", "/pgame_planner", timeout=60)
    assert "decision_period" in q["list"] and "road.lane_width" in q["list"], q
    assert q["get"].get("decision_period") == 0.25, q
    assert q["get"]["max_agents"] == 2
    assert q["get"]["use_sim_time"] is False
    assert q["get_types"][-1] == 0  # unknown -> NOT_SET
    assert q["describe"][0]["type"] == 3 and q["describe"][0]["read_only"]
    assert "decision" in q["describe"][0]["description"]
    assert q["set"][0]["successful"] is False and "read-only" in q["set"][0]["reason"]


def test_bad_parameter_value_fails_start_up_naming_it(ns, bin_dir, tmp_path):
    r = ns.run([bin_dir / "pgame_planner", "--ros-args", "-p", "decision_period:=-1.0"],
               timeout=30, check=False)
    assert r.returncode != 0
    assert "`decision_period`" in r.stderr and "out of range (0, 5]" in r.stderr, r.stderr
    r = ns.run([bin_dir / "pgame_planner", "--ros-args", "-p", "solver:=magic"], timeout=30, check=False)
    assert r.returncode != 0 and "`solver`" in r.stderr and "available" in r.stderr, r.stderr
    f = tmp_path / "bad.yaml"
    f.write_text("/**:\n  ros__parameters:\n    max_agents: many\n")
    r = ns.run([bin_dir / "pgame_planner", "--ros-args", "--params-file", f], timeout=30, check=False)
    assert r.returncode != 0 and "`max_agents`" in r.stderr and "integer" in r.stderr, r.stderr


def test_node_name_and_topic_remapping(ns, bin_dir):
    start_planner(ns, bin_dir, "-r", "__node:=planner2", "-r", "__ns:=/car1", "-r", "ego/command:=cmd",
                  env={"RMW_IMPLEMENTATION": "rmw_cyclonedds_cpp"})
    echo = ns.popen([bin_dir / "pgame", "topic", "echo", "/car1/cmd", "--json", "--once", "--timeout", "20"])
    ns.popen([sys.executable, REPO / "launch_scripts" / "publish_traffic.py", "--backend", "cyclonedds"])
    out, _ = echo.communicate(timeout=40)
    assert echo.returncode == 0, ns.logs()
    cmd = __import__("json").loads(out.strip().splitlines()[-1])
    assert -3.0 <= cmd["drive"]["acceleration"] <= 3.0
    q = ns.peer(HERE / "rcl_params.py", "/car1/planner2", timeout=60)
    assert q["get"].get("decision_period") == 0.5, q


def test_solve_past_the_budget_publishes_the_best_solution_so_far_in_the_cycle(ns, bin_dir):
    """40 agents (ego + 39 cars in three lanes) with a 1 ms budget: the exact solver cannot
    finish in most cycles, so those publish the best profile so far, flagged, not the
    fallback. A cycle whose solve does finish in time (possible on a fast machine) must say
    so: optimal and within the budget."""
    start_planner(ns, bin_dir, "-p", "time_budget:=0.001", "-p", "max_agents:=40",
                  "-p", "interaction_range:=0.0")
    r = ns.peer(HERE / "planner_peer.py", "drive", "5", "dense", timeout=90)
    cmds = decision_commands(r)
    assert len(cmds) >= 7 and all(bounded(c) for c in r["commands"]), cmds
    stamps = [c["stamp"] for c in cmds]
    assert all(abs(b - a - 0.5) < 1e-6 for a, b in zip(stamps, stamps[1:])), stamps
    normal = [s for s in r["statuses"] if not s["fallback"]]
    assert len(normal) >= 6, [s["fallback_reason"] for s in r["statuses"]]
    overrun = [s for s in normal if s["budget_exceeded"]]
    assert overrun, [s["solver_status"] for s in normal]
    for s in normal:
        assert s["num_agents"] == 40, s["num_agents"]
        if s["budget_exceeded"]:
            assert s["solver_status"] == "budget_exhausted", s["solver_status"]
        else:
            assert s["solver_status"] == "optimal", s["solver_status"]
        assert s["optimality_gap"] >= 0.0 and math.isfinite(s["potential"])
        # published within the cycle: budget + grace (0.1 s) at most
        assert s["solve_time"] < 0.001 + 0.1, s["solve_time"]
    assert normal[-1]["deadline_overruns"] >= len(overrun)


def test_a_solve_that_overruns_is_covered_by_the_fallback_at_every_instant(ns, bin_dir):
    """Best-response dynamics is not anytime: on 40 route vehicles of the intersection game
    an unoptimised build needs longer than a period per solve. Each decision instant still
    gets exactly one bounded command within its cycle: the solution when it came within
    the budget + grace, else the watchdog's fallback ("deadline")."""
    scenario = REPO / "params" / "scenarios" / "intersection.yaml"
    start_planner(ns, bin_dir, "-p", f"scenario:={scenario}", "-p", "solver:=brd", "-p", "max_agents:=40",
                  "-p", "time_budget:=0.01", "-p", "interaction_range:=0.0")
    r = ns.peer(HERE / "planner_peer.py", "drive", "5", "routes:39", timeout=90)
    cmds = decision_commands(r)
    assert len(cmds) >= 7 and all(bounded(c) for c in r["commands"]), cmds
    stamps = [c["stamp"] for c in cmds]
    assert all(abs(b - a - 0.5) < 1e-6 for a, b in zip(stamps, stamps[1:])), stamps  # each instant once
    assert all(c["wall"] - c["stamp"] < 0.5 for c in cmds), [c["wall"] - c["stamp"] for c in cmds]
    statuses = list(r["statuses"])
    while statuses and "never received" in statuses[0]["fallback_reason"]:
        statuses.pop(0)  # decided before the peer's first scene arrived
    assert len(statuses) >= 6
    for s in statuses:
        assert not s["fallback"] or s["fallback_reason"].startswith("deadline"), s["fallback_reason"]
        assert s["fallback"] or (s["num_agents"] == 40 and s["solver"] == "brd")
