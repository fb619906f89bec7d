"""A good ROS 2 citizen, checked with an independent Cyclone DDS peer: the parameter
services answer both request/reply mappings with RMW_IMPLEMENTATION unset; the start-up
parameter event reaches a subscriber that was there first; the QoS the endpoints
announce."""

import os
import subprocess

from conftest import HERE, REPO, start_planner


def test_parameter_services_answer_both_mappings_without_rmw_implementation(ns, bin_dir):
    # NetNs.env() copies os.environ: make sure the node does not inherit an override.
    saved = os.environ.pop("RMW_IMPLEMENTATION", None)
    try:
        start_planner(ns, bin_dir)
        r = ns.peer(HERE / "mapping_peer.py", "/pgame_planner", timeout=90)
    finally:
        if saved is not None:
            os.environ["RMW_IMPLEMENTATION"] = saved

    # Enhanced framing: answered without a header, to the request's identity.
    assert r["bare_get"] == [5, ""], r
    assert r["bare_set"] == [[True, ""]], r
    related = {(g, s) for g, s in r["related"]}
    for key in ("bare_get_id", "bare_set_id"):
        guid, seq = r[key]
        assert (guid, seq) in related, (key, r[key], r["related"])

    # Cyclone mapping, same node, same run: sees the enhanced client's write.
    assert r["cyclone_get"] == {"max_agents": 4, "solver": ""}, r
    assert r["cyclone_set"] == [{"successful": True, "reason": ""}], r
    assert r["cyclone_after"] == {"max_agents": 2}, r


def test_every_parameter_has_a_range_and_writes_outside_are_refused(ns, bin_dir):
    start_planner(ns, bin_dir)
    ns.popen([bin_dir / "pgame_traffic", "--ros-args", "-p",
              f"scenario:={REPO / 'params/scenarios/lane_change_1.yaml'}", "-p", "duration:=60.0"],
             stdout=subprocess.DEVNULL)
    r = ns.peer(HERE / "range_peer.py", "/pgame_planner", "/pgame_traffic", timeout=90)
    for node in ("/pgame_planner", "/pgame_traffic"):
        n = r[node]
        assert "describe" in n, (node, n)
        desc = {d["name"]: d for d in n["describe"]}
        assert len(desc) > 10, desc.keys()
        for name, d in desc.items():
            ranges = d["floating_point_range"] + d["integer_range"]
            if name == "use_sim_time" or d["type"] == 1:  # bools
                assert not ranges, d
            elif d["type"] in (2, 3):  # integer, double: exactly one range, lo < hi
                assert len(ranges) == 1 and ranges[0][0] < ranges[0][1], d
                assert (d["type"] == 3) == bool(d["floating_point_range"]), d
            elif d["type"] == 4:  # strings: a length limit
                assert "at most " in d["additional_constraints"], d
        tried = {t["name"] for t in n["tries"]}
        assert tried == {k for k, d in desc.items() if d["type"] in (2, 3, 4)}, tried
        for t in n["tries"]:
            res = t["result"]
            assert not res["successful"], t
            assert f"`{t['name']}`" in res["reason"], t
            if not desc[t["name"]]["read_only"]:
                assert "out of range" in res["reason"] or "limit" in res["reason"], t
        assert n["after"] == n["before"], node
    p = r["/pgame_planner"]
    d = {x["name"]: x for x in p["describe"]}
    assert d["horizon_steps"]["integer_range"] == [[1, 40, 0]], d["horizon_steps"]
    assert d["state_timeout"]["floating_point_range"] == [[0.0, 5.0, 0.0]], d["state_timeout"]
    assert d["state_timeout"]["additional_constraints"].startswith("in (0, 5]"), d["state_timeout"]
    assert "at most 256 bytes" in d["frame_id"]["additional_constraints"], d["frame_id"]


def test_out_of_range_start_up_values_are_typed_errors(ns, bin_dir, tmp_path):
    r = ns.run([bin_dir / "pgame_planner", "--ros-args", "-p", "horizon_steps:=41"],
               timeout=20, check=False)
    assert r.returncode != 0, r
    assert "parameter `horizon_steps`: 41 is out of range [1, 40] (from -p)" in r.stderr, r.stderr
    f = tmp_path / "p.yaml"
    f.write_text("/**:\n  ros__parameters:\n    frame_id: " + "f" * 257 + "\n")
    r = ns.run([bin_dir / "pgame_planner", "--ros-args", "--params-file", f], timeout=20, check=False)
    assert r.returncode != 0 and "`frame_id`" in r.stderr and "256" in r.stderr, r.stderr
    r = ns.run([bin_dir / "pgame_traffic", "--ros-args", "-p", "scenario:=x", "-p",
                "command_latency:=2.0"], timeout=20, check=False)
    assert r.returncode != 0, r
    assert "parameter `command_latency`: 2.0 is out of range [0, 1]" in r.stderr, r.stderr


def test_start_up_event_reaches_an_earlier_subscriber_and_endpoints_announce_declared_qos(ns, bin_dir):
    import sys

    from conftest import Lines

    peer = ns.popen([sys.executable, HERE / "qos_peer.py", "/pgame_planner"])
    lines = Lines(peer)
    assert lines.wait_for(lambda d: d.get("ready"), 20), ns.logs()
    start_planner(ns, bin_dir)
    r = lines.wait_for(lambda d: "endpoints" in d, 40)
    assert r is not None, ns.logs()

    # The start-up announcement on a volatile topic, to a subscriber that was there first.
    start = [e for e in r["events"] if e["node"] == "/pgame_planner" and e["new"]]
    assert start, r["events"]
    assert {"solver", "weights.pair", "decision_period", "use_sim_time"} <= set(start[0]["new"])

    eps = r["endpoints"]
    planner = {e["participant"] for e in eps
               if e["topic"] == "rq/pgame_planner/list_parametersRequest" and not e["writer"]}
    assert len(planner) == 1, eps
    mine = [e for e in eps if e["participant"] in planner]
    by_topic = lambda t, w: [e for e in mine if e["topic"] == t and e["writer"] == w]  # noqa: E731
    volatile, reliable = "Policy.Durability.Volatile", "Policy.Reliability.Reliable"

    # Data topics and services: reliable, volatile (rclcpp's default profile).
    data = by_topic("rt/planner/status", True) + by_topic("rt/ego/command", True) + \
        by_topic("rt/ego/state", False) + by_topic("rt/traffic/vehicles", False) + \
        by_topic("rr/pgame_planner/get_parametersReply", True) + \
        by_topic("rq/pgame_planner/get_parametersRequest", False)
    assert len(data) == 6, mine
    for e in data:
        assert e["durability"] == volatile and e["reliability"].startswith(reliable), e
    # Logger names as rcl gives them: no leading slash.
    assert r["loggers"] == ["pgame_planner"], r["loggers"]
    # /rosout: transient local, as rcl declares it.
    rosout = by_topic("rt/rosout", True)
    assert rosout and all(e["durability"] == "Policy.Durability.TransientLocal" for e in rosout), rosout
    # /parameter_events: one writer per node, reliable, volatile, keep last 1000, as rclcpp's.
    events = by_topic("rt/parameter_events", True)
    assert len(events) == 1, events
    e = events[0]
    assert e["durability"] == volatile and e["reliability"].startswith(reliable), e
    assert e["history"] == "Policy.History.KeepLast(depth=1000)", e
