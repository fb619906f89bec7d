"""Inputs from best-effort publishers (rclcpp's SensorDataQoS, common for localisation and
perception outputs): an independent Cyclone DDS peer publishes nav_msgs/Odometry and
autoware_perception_msgs/PredictedObjects best effort. With input.reliability:=best_effort
the planner decides on them; with the default (reliable) its readers do not match, every
status is the fallback for want of input, and the log says which publisher did not match
and which parameter would match it."""

import time

from conftest import HERE, start_planner


def run(ns, bin_dir, reliability, seconds):
    args = ["-p", "input.ego:=odometry", "-p", "input.objects:=predicted_objects"]
    if reliability:
        args += ["-p", f"input.reliability:={reliability}"]
    planner = start_planner(ns, bin_dir, *args)
    r = ns.peer(HERE / "ecosystem_peer.py", "drive", str(seconds), "predicted", "best_effort",
                timeout=60 + seconds)
    print(r)
    return planner, r


def test_a_best_effort_reader_decides_on_best_effort_publishers(ns, bin_dir):
    _, r = run(ns, bin_dir, "best_effort", 4)
    assert r["matched"], r
    assert r["inputs"].endswith("; best_effort"), r
    # decisions on the peer's states (at 2 Hz over 4 s, after the first samples came)
    assert r["decisions"] >= 5 and r["checked"] >= 5 and r["mismatches"] == [], r


def test_a_reliable_reader_does_not_match_them_and_says_so(ns, bin_dir):
    planner, r = run(ns, bin_dir, "", 3)
    assert r["outputs_matched"] and not r["inputs_matched"], r
    assert r["inputs"].endswith("; reliable"), r
    assert r["decisions"] == 0 and r["fallbacks"] >= 4, r
    assert r["fallback_reasons"] == ["ego state never received"], r
    deadline = time.monotonic() + 5
    while time.monotonic() < deadline and "does not match" not in ns.logs(tail=200_000):
        time.sleep(0.1)
    log = ns.logs(tail=200_000)
    warned = [l for l in log.splitlines() if "does not match" in l]
    # one WARN per best-effort writer (the odometry's and the objects'), naming the topic and
    # the parameter that matches it
    assert len(warned) == 2, log
    assert any("/localization/kinematic_state" in l for l in warned), warned
    assert any("/perception/object_recognition/objects" in l for l in warned), warned
    assert all("input.reliability:=best_effort" in l for l in warned), warned
    assert planner.poll() is None
