"""Live parameters over DDS: an independent Cyclone DDS peer (the rmw_cyclonedds_cpp
service mapping, as `ros2 param` uses it) writes the planner's parameters while it plans,
reads them back, watches /parameter_events and sees the planner's behaviour change;
bad values and read-only parameters are refused with a reason and change nothing."""

from conftest import HERE, start_planner


def merged(events, key):
    out = {}
    for e in events:
        out.update(e[key])
    return out


def test_parameters_change_live_with_checks_events_and_effect(ns, bin_dir):
    start_planner(ns, bin_dir, env={"RMW_IMPLEMENTATION": "rmw_cyclonedds_cpp"})
    r = ns.peer(HERE / "param_peer.py", "/pgame_planner", timeout=120)
    assert r["matched"] and all(r["warm_up"].values()), r["warm_up"]

    # (the start-up announcement reaches subscribers that were there first:
    # test_conformance.py; this peer joins later, on a volatile topic, as in rclcpp)

    b = r["before"]
    assert (b["solver"], b["ego_desired_speed"], b["weights.pair"]) == ("", 30.0, 4.0), b
    before = r["before_statuses"]
    assert len(before) == 3 and all(s["solver"] == "pfo" for s in before), before
    assert all(s["a"] > 0 for s in before), before  # 25 m/s, desired 30: speeds up

    # accepted writes: in the get, in a ParameterEvent, and in what the planner does
    assert [x["successful"] for x in r["set"]] == [True, True, True], r["set"]
    assert merged(r["set_events"], "changed") == {
        "solver": "brd", "ego_desired_speed": 10.0, "weights.pair": 8.0}, r["set_events"]
    a = r["after"]
    assert (a["solver"], a["ego_desired_speed"], a["weights.pair"]) == ("brd", 10.0, 8.0), a
    after = r["after_statuses"]
    assert len(after) == 3, r["after_statuses"]
    assert all(s["a"] < 0 for s in after), after  # desired 10 m/s now: brakes

    # refused writes: each reason names the parameter and why; the running values stay
    reasons = [x["reason"] for x in r["bad"]]
    assert not any(x["successful"] for x in r["bad"]), r["bad"]
    assert "`time_budget`" in reasons[0] and "decision_period" in reasons[0], reasons[0]
    assert "`fallback_deceleration`" in reasons[1] and "[2, 3]" in reasons[1], reasons[1]
    assert "`max_agents` is of type integer" in reasons[2] and "string" in reasons[2], reasons[2]
    assert "`solver`" in reasons[3] and "available" in reasons[3], reasons[3]
    assert "`decision_period` is read-only" in reasons[4], reasons[4]
    assert "`use_sim_time` is read-only" in reasons[5], reasons[5]
    assert "unknown parameter `no_such_param`" in reasons[6], reasons[6]
    assert "`weights.pair` is of type double" in reasons[7] and "integer" in reasons[7], reasons[7]
    assert "`max_speed`" in reasons[8] and "[50, 150]" in reasons[8], reasons[8]
    assert not r["atomic_bad"]["successful"] and "`time_budget`" in r["atomic_bad"]["reason"]
    assert r["atomic_ok"]["successful"], r["atomic_ok"]
    ab = r["after_bad"]
    assert ab["fallback_deceleration"] == 3.0 and ab["decision_period"] == 0.5, ab
    assert ab["solver"] == "brd" and ab["ego_desired_speed"] == 10.0, ab
    assert (ab["max_agents"], ab["time_budget"]) == (3, 0.1), ab  # only the good atomic set
    assert merged(r["bad_events"], "changed") == {"max_agents": 3, "time_budget": 0.1}, r["bad_events"]
    assert len(r["after_bad_statuses"]) == 2, "the new budget is not in force"

    d = {x["name"]: x for x in r["describe"]}
    for n in ("decision_period", "use_sim_time", "scenario"):
        assert d[n]["read_only"], d[n]
    for n in ("weights.pair", "time_budget"):
        assert not d[n]["read_only"], d[n]
