"""An ego driven only by what the planner publishes: pgame_traffic with `ego_plant:=command`
(a kinematic bicycle applying the latest /ego/command, clamped and rate-limited, after an
optional latency) in lockstep with pgame_planner over DDS. Compared with the lane-driver run
of `pgame simulate` (today's behaviour; its game models the same vehicle): the same lane
changes, no off-road step, peak heading error below 15 deg, steering within and never at its
limit, at most two steering sign changes per lane change (turn in, turn out; a change the
game itself starts and aborts adds its own) and none while holding the lane.

The planner stitches its decisions to its last plan (src/planner/stitch.rs): while the plant
is within the tolerance of the lane driver's execution of the plan, the game starts from that
execution, so the command-driven ego decides exactly as the lane-driver ego does."""

import csv
import json
import math
import signal
import subprocess

import pytest

from conftest import REPO

SCENARIOS = REPO / "params" / "scenarios"
MAX_STEER = 0.3490658503988659
DEADBAND = 0.001  # rad


def road_heading(name, s):
    """Heading of the scenario's road at station s (lane_change_4: 60 m straight, then a
    curve of 0.002 1/m; the others straight)."""
    return 0.002 * max(0.0, s - 60.0) if name == "lane_change_4" else 0.0


def road_steer(name, s, d, lf, lr):
    """Steady steering that holds a lane at (s, d): atan((lf + lr) * kappa(d))."""
    if name != "lane_change_4" or s < 60.0:
        return 0.0
    k = 0.002 / (1.0 - 0.002 * d)
    return math.atan((lf + lr) * k)


def sign_changes(values):
    last, n = 0.0, 0
    for v in values:
        if abs(v) <= DEADBAND:
            continue
        if last and math.copysign(1.0, v) != last:
            n += 1
        last = math.copysign(1.0, v)
    return n


def game_aborts(out, ego):
    """Lane changes the game itself started and then aborted, from a run's decisions (the
    lane choice is counted from the lane the ego is in): a change from lane L towards T is
    aborted when a later decision, before the change has reached T, goes back to L."""
    change, aborts = None, 0
    for r in ego_rows(out, ego):
        if r["decision"] != "1":
            continue
        lane = int(r["lane"])
        target = lane + {"left": 1, "keep": 0, "right": -1}[r["lane_choice"]]
        if change is None:
            change = (lane, target) if target != lane else None
        elif target == change[0]:
            aborts += 1
            change = None if target == lane else (lane, target)
        elif lane == change[1] and target == lane:
            change = None
    return aborts


def ego_rows(out, ego):
    return [r for r in csv.DictReader((out / "log.csv").open()) if r["id"] == str(ego)]


def figures(name, out, ego, lf, lr):
    rows = ego_rows(out, ego)
    # Where the road's curvature steps (lane_change_4 at s = 60 m) the tracking law's
    # lookahead crosses it: that steering transient is the road's, not a lane change's.
    rel = [(float(r["time"]), float(r["steer"]) - road_steer(name, float(r["s"]), float(r["d"]), lf, lr))
           for r in rows if name != "lane_change_4" or abs(float(r["s"]) - 60.0) > 40.0]
    s = json.loads((out / "summary.json").read_text())
    end = rel[-1][0]
    last = s["ego_lane_changes"][-1]["time"] if s["ego_lane_changes"] else 0.0
    return dict(
        lanes=[(c["from_lane"], c["to_lane"]) for c in s["ego_lane_changes"]],
        collisions=s["ego_collisions"],
        off_road=s["ego_off_road_steps"],
        heading=max(abs(float(r["heading"]) - road_heading(name, float(r["s"]))) for r in rows),
        steer=max(abs(float(r["steer"])) for r in rows),
        changes=sign_changes(v for _, v in rel),
        aborts=game_aborts(out, ego),
        holding=sign_changes(v for t, v in rel if t >= end - 4.0) if end - last >= 8.0 else None,
    )


def lockstep(ns, bin_dir, scenario, out, planner_args=(), traffic_args=()):
    planner = ns.popen([bin_dir / "pgame_planner", "--ros-args", "--params-file",
                        REPO / "params" / "planner.yaml", "-p", "use_sim_time:=true",
                        "-p", f"scenario:={scenario}", *planner_args])
    try:
        ns.run([bin_dir / "pgame_traffic", "--ros-args", "--params-file", REPO / "params" / "traffic.yaml",
                "-p", f"scenario:={scenario}", "-p", "mode:=lockstep", "-p", f"summary_dir:={out}",
                *traffic_args], timeout=300)
    finally:
        # One planner per run: a second lockstep run in the same namespace must not also be
        # driven by this one (its commands would interleave with the new planner's).
        planner.send_signal(signal.SIGINT)
        try:
            planner.wait(timeout=10)
        except subprocess.TimeoutExpired:
            planner.kill()
            planner.wait()


def reference(ns, bin_dir, scenario, out, lf=None, lr=None):
    """The lane-driver run of `pgame simulate` (today's behaviour), its game modelling the
    vehicle as the planner's vehicle.* do."""
    geometry = [] if lf is None else ["--vehicle-lf", lf, "--vehicle-lr", lr]
    ns.run([bin_dir / "pgame", "simulate", "--scenario", scenario, "--out", out, "--no-figures",
            "--reproducible", *geometry], timeout=300)


def check(name, got, want, all_criteria=True):
    what = f"{name}: {got} (lane driver: {want})"
    assert got["lanes"] == want["lanes"] and got["lanes"], what
    assert got["off_road"] == 0, what
    assert got["heading"] < math.radians(15.0), what
    assert got["steer"] < MAX_STEER - 1e-3, what
    if got["holding"] is not None:
        assert got["holding"] == 0, what
    if all_criteria:
        assert got["collisions"] == 0, what
        # Two per lane change (turn in, turn out). A change the game itself starts and aborts
        # adds its own turn in and back: lane_change_1 with vehicle.lf/lr 1.2/1.6 turns left
        # at 1.5 s, the game chooses 'keep' (back to lane 1) and -1 m/s^2 at 2.0 s from
        # d = 3.08 m, and left again at 3.0 s, in the lane driver's run as over DDS (the same
        # decisions, stitched): 3 sign changes for one lane change. Counted from the lane
        # driver's decisions (the DDS ego's log has no lane choice).
        allowed = 2 * (len(got["lanes"]) + want["aborts"])
        assert got["changes"] <= allowed, what


@pytest.mark.parametrize("name", ["lane_change_1", "lane_change_2", "lane_change_3", "lane_change_4"])
def test_the_command_driven_ego_changes_lanes_as_today(ns, bin_dir, tmp_path, name):
    scenario = SCENARIOS / f"{name}.yaml"
    reference(ns, bin_dir, scenario, tmp_path / "ref")
    want = figures(name, tmp_path / "ref", 1, 1.5, 1.5)
    lockstep(ns, bin_dir, scenario, tmp_path / "dds")
    got = figures(name, tmp_path / "dds", 1, 1.5, 1.5)
    print(name, got)
    check(name, got, want)


# Every plant and latency the issue names, on every lane-change scenario (a lockstep run
# takes about a second): the planner's vehicle.* say what the plant is, as a user would set
# them, and the reference's game models the same vehicle.
PLANTS = [(f"lane_change_{n}", lf, lr, latency) for n in (1, 2, 3, 4)
          for lf, lr in ((1.2, 1.6), (2.5, 2.5)) for latency in (0.0, 0.05, 0.1)]


@pytest.mark.parametrize("name,lf,lr,latency", PLANTS)
def test_other_plants_with_latency(ns, bin_dir, tmp_path, name, lf, lr, latency):
    scenario = SCENARIOS / f"{name}.yaml"
    reference(ns, bin_dir, scenario, tmp_path / "ref", lf, lr)
    want = figures(name, tmp_path / "ref", 1, lf, lr)
    geometry = ["-p", f"vehicle.lf:={lf}", "-p", f"vehicle.lr:={lr}"]
    lockstep(ns, bin_dir, scenario, tmp_path / "dds", planner_args=geometry,
             traffic_args=[*geometry, "-p", f"command_latency:={latency}"])
    got = figures(name, tmp_path / "dds", 1, lf, lr)
    print(name, lf, lr, latency, got)
    check(name, got, want)


def test_a_minute_among_idm_mobil_traffic(ns, bin_dir, tmp_path):
    """60 s of highway_traffic.yaml (IDM/MOBIL cars, a truck, an inattentive driver; the ego
    with its safety envelope), the ego driven by /ego/command. The reference is the same
    lockstep run with `ego_plant:=lane_driver`: on this scenario the node's game is not
    `pgame simulate`'s (it picks its players itself: interaction_range, max_agents), and
    even the lane-driver ego changes 2 -> 3 over DDS where the simulator's goes 2 -> 1 -> 2."""
    scenario = SCENARIOS / "highway_traffic.yaml"
    lockstep(ns, bin_dir, scenario, tmp_path / "ref",
             traffic_args=["-p", "duration:=60.0", "-p", "ego_plant:=lane_driver"])
    want = figures("highway_traffic", tmp_path / "ref", 1, 1.5, 1.5)
    print("highway_traffic, lane driver", want)
    lockstep(ns, bin_dir, scenario, tmp_path / "dds", traffic_args=["-p", "duration:=60.0"])
    got = figures("highway_traffic", tmp_path / "dds", 1, 1.5, 1.5)
    print("highway_traffic", got)
    assert float(ego_rows(tmp_path / "dds", 1)[-1]["time"]) > 59.0
    check("highway_traffic", got, want)


def test_the_command_driven_ego_crosses_the_intersection(ns, bin_dir, tmp_path):
    """On the intersection the ego is a route vehicle: the command's acceleration (float32 on
    the wire) through the actuator; it crosses without a collision, as today."""
    scenario = SCENARIOS / "intersection.yaml"
    reference(ns, bin_dir, scenario, tmp_path / "ref")
    lockstep(ns, bin_dir, scenario, tmp_path / "dds")
    a = json.loads((tmp_path / "ref" / "summary.json").read_text())
    b = json.loads((tmp_path / "dds" / "summary.json").read_text())
    assert a["collision_count"] == 0 and b["collision_count"] == 0, b
    assert abs(b["ego_final_speed"] - a["ego_final_speed"]) < 0.05, (a, b)
    rows = ego_rows(tmp_path / "dds", 1)
    assert float(rows[-1]["s"]) - float(rows[0]["s"]) > 40.0
