"""Deterministic lockstep under sim time: a bridge (an independent peer) that publishes the
ego state, then /clock, then the traffic (the traffic last, back to back, no pause) and
drives the ego by the commands it receives gets the same /ego/command stream, bit for bit,
from two runs of the same scenario with two fresh planners, and the same again when it
publishes the traffic first, or first and last in turns, and so do the beliefs on every
status: each decision waits for every input's sample of its instant, and the tracks take
each sample at its stamp, not at its arrival."""

from conftest import HERE, start_planner


def one_run(ns, bin_dir, order, seconds=8.0, *extra):
    planner = start_planner(ns, bin_dir, "-p", "use_sim_time:=true", "-p", "ego_desired_speed:=30.0")
    try:
        r = ns.peer(HERE / "lockstep_peer.py", "run", str(seconds), order, *extra, timeout=120)
        print({k: v for k, v in r.items() if k != "commands"}, len(r["commands"]), r["commands"][::20])
        return r
    finally:
        ns.stop(planner)


def test_traffic_published_last_gives_identical_commands_run_to_run(ns, bin_dir):
    a = one_run(ns, bin_dir, "ego,clock,traffic")
    b = one_run(ns, bin_dir, "ego,clock,traffic")
    c = one_run(ns, bin_dir, "traffic,ego,clock")
    d = one_run(ns, bin_dir, "alternate")
    for r in (a, b, c, d):
        assert r["matched"], r["matched"]
        assert len(r["commands"]) == r["steps"], (len(r["commands"]), r["steps"])
        # every decision had every input's sample of its instant
        assert r["late"] == [], r["late"][:3]
    for other, what in ((b, "a second run"), (c, "the traffic published first"),
                        (d, "the traffic first and last in turns")):
        diff = [(x, y) for x, y in zip(a["commands"], other["commands"]) if x != y]
        assert not diff, f"{what}: {len(diff)} of {len(a['commands'])} commands differ, first {diff[:3]}"
        # and the beliefs each status reports, bit for bit: what the tracks made of the
        # traffic. Tracks that take a sample at its arrival (the clock of the moment it
        # came, before or after /clock of its instant) fail here while the commands still
        # agree: such a planner gave 16 of 17 statuses different beliefs between two runs
        # of this very order.
        # Compared at the instants both runs received: a status written before the planner's
        # writer has discovered the peer's reader is lost to discovery, not to the planner
        # (at most one, the first, was ever seen missing), so one missing status is allowed.
        mine, theirs = dict((t, b) for t, b in a["beliefs"]), dict((t, b) for t, b in other["beliefs"])
        both = sorted(set(mine) & set(theirs))
        assert len(both) >= 16, (what, sorted(mine), sorted(theirs))
        diff = [(t, mine[t], theirs[t]) for t in both if mine[t] != theirs[t]]
        assert not diff, f"{what}: {len(diff)} of {len(both)} statuses' beliefs differ, first {diff[:1]}"
    # the scenario is not trivial: the ego's decisions follow the car ahead, which brakes
    # and speeds up in turns
    assert len({cmd[1] for cmd in a["commands"]}) >= 3, a["commands"][::10]


def test_a_decision_without_its_instants_traffic_says_so(ns, bin_dir):
    """No traffic at all: each decision waits its bounded time for the traffic of its
    instant, then goes out (the fallback: traffic never received) and names the late input."""
    r = one_run(ns, bin_dir, "ego,clock", seconds=1.0)
    assert r["matched"] and len(r["commands"]) == r["steps"], r
    decisions = [t for t, _ in r["late"]]
    assert decisions == [0, 500_000_000, 1_000_000_000], r["late"]
    assert all(late == ["objects"] for _, late in r["late"]), r["late"]


def test_each_decision_plans_with_the_traffic_of_its_instant(ns, bin_dir):
    """The traffic comes 20 ms after the ego and /clock (a perception output later than the
    localisation), and the traffic of each 50 ms step names its step (a car of id 1000 + k):
    every decision's game holds the car of its own instant, never the one of the step
    before (the bounded wait for each input's sample of the instant)."""
    r = one_run(ns, bin_dir, "ego,clock,pause20,traffic", 4.0, "marked")
    assert r["matched"] and len(r["commands"]) == r["steps"], r
    decided = r["decided_on"]
    assert len(decided) >= 8, decided
    wrong = [(t, ks) for t, ks in decided if ks != [t // 50_000_000]]
    assert not wrong, f"{len(wrong)} of {len(decided)} decisions on another instant's traffic: {wrong[:5]}"
