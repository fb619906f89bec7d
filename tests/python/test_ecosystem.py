"""The ecosystem's messages over DDS against an independent peer whose types are typed by
hand from the upstream .msg files (autoware_idl.py): the ego from nav_msgs/Odometry, the
others from autoware_perception_msgs PredictedObjects / TrackedObjects, the plan out as
autoware_planning_msgs/Trajectory (and the commands as autoware_control_msgs/Control). A
lane-change situation, the ego driven by the commands it receives; bad objects rejected and
counted; a predicted path read as one more hypothesis of the beliefs."""

from conftest import HERE, start_planner


def run(ns, bin_dir, kind, seconds):
    source = {"predicted": "predicted_objects", "tracked": "tracked_objects",
              "braking": "predicted_objects"}[kind]
    start_planner(ns, bin_dir, "-p", "input.ego:=odometry", "-p", f"input.objects:={source}",
                  "-p", "output.control:=true", "-p", "ego_desired_speed:=30.0")
    r = ns.peer(HERE / "ecosystem_peer.py", "drive", str(seconds), kind, timeout=60 + seconds)
    print(r)
    return r


def check_rejections(r):
    d = r["diag"]
    assert int(d["rejected_non_finite"]) >= 1, d
    assert int(d["rejected_bad_size"]) >= 1, d
    assert int(d["rejected_unsupported"]) >= 1, d
    assert int(d["rejected_oversized"]) >= 100, d
    assert r["rejected_vehicles"] >= 103, r


def test_odometry_and_predicted_objects_in_trajectory_out(ns, bin_dir):
    r = run(ns, bin_dir, "predicted", 8)
    assert r["matched"], r
    assert "ego: nav_msgs/msg/Odometry on /localization/kinematic_state" in r["inputs"], r
    assert "objects: autoware_perception_msgs/msg/PredictedObjects on " \
           "/perception/object_recognition/objects" in r["inputs"], r
    # one Trajectory per decision (2 Hz), each the decision's path with its acceleration
    assert r["trajectories"] >= 10 and r["checked"] >= 10, r
    assert r["mismatches"] == [], r
    assert r["points"] > 1 and r["speeds_match"], r
    # a Control per command (20 Hz), each with the command's steering, speed and acceleration
    assert r["controls"] > 5 * r["trajectories"], r
    assert r["controls_matched"] > 5 * r["trajectories"] and r["controls_differing"] == [], r
    # the slow car ahead: the ego changed lanes on the planner's commands
    assert r["lane_changes"] > 0 and abs(r["final_y"] - 7.5) > 3.0, r
    check_rejections(r)


def test_tracked_objects(ns, bin_dir):
    r = run(ns, bin_dir, "tracked", 4)
    assert r["matched"], r
    assert "objects: autoware_perception_msgs/msg/TrackedObjects on " \
           "/perception/object_recognition/tracking/objects" in r["inputs"], r
    assert r["checked"] >= 4 and r["mismatches"] == [], r
    check_rejections(r)


def test_a_predicted_path_that_brakes_is_believed_when_the_car_brakes(ns, bin_dir):
    # The car ahead brakes at 2 m/s^2 from 1 s on and its predicted path says so: the
    # hypothesis that it follows its path keeps the weight while constant speed, which
    # agreed with the path before, loses it, and the game holds the car to the path's
    # braking; the right-lane car, with no path, never has the hypothesis.
    r = run(ns, bin_dir, "braking", 6)
    assert r["matched"] and r["checked"] >= 8, r
    ahead, right = r["beliefs"]["1"], r["beliefs"]["2"]
    assert len(ahead) >= 8 and right, r
    assert all(0.0 < p <= 1.0 for _, p, _, _ in ahead), ahead
    kind, p_path, held, p_constant = ahead[-1]
    assert kind == "predicted_path" and p_path > 0.9 and held and p_constant < 0.05, ahead
    # the first decision has only the prior: the path's share, no evidence yet
    assert ahead[0][0] == "player" and ahead[0][1] == 0.25, ahead
    assert all(p == 0.0 and k != "predicted_path" for k, p, _, _ in right), right


def test_the_fallback_trajectory_ends_at_a_stop_point(ns, bin_dir):
    # The odometry stops after 2 s: the fallbacks' trajectories are their braking paths
    # carried on to a point of speed 0 (checked by the peer for every fallback trajectory).
    start_planner(ns, bin_dir, "-p", "input.ego:=odometry", "-p", "input.objects:=predicted_objects")
    r = ns.peer(HERE / "ecosystem_peer.py", "drive", "4.5", "predicted", "reliable", "2.0", timeout=70)
    print(r)
    assert r["matched"] and r["mismatches"] == [], r
    assert "ego state stale" in " ".join(r["fallback_reasons"]), r
    assert r["fallback_stops"] >= 2, r
