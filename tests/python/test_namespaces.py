"""Two vehicles on one ROS domain, without a single remap: a planner and a traffic node in
`/car1` (lane-change scenario 1) and another pair in `/car2` (scenario 2), each started with
`-r __ns:=/carN` only. Every topic and service of a node moves with its namespace (the
planner's parameter services are private, `/carN/pgame_planner/...`); only `/clock`,
`/diagnostics`, `/parameter_events` and `/rosout` stay at the root, as in every ROS 2 node
(absolute names by convention: one simulator's clock, one diagnostics aggregator); an independent
Cyclone DDS peer reads the endpoints announced, and each traffic node's ego is driven by
its own planner (its lane changes are the scenario's, without a collision).

Realtime, without sim time: two simulators would both publish the absolute `/clock`."""

import json

from conftest import HERE, REPO

CARS = {"car1": "lane_change_1.yaml", "car2": "lane_change_2.yaml"}
DURATION = 10.0

MOVED = {  # topic (relative) -> (type, the sides announced: writer True, reader False)
    "ego/state": ("pgame_msgs::msg::dds_::VehicleState_", {True, False}),
    "traffic/vehicles": ("pgame_msgs::msg::dds_::VehicleStateArray_", {True, False}),
    "ego/command": ("ackermann_msgs::msg::dds_::AckermannDriveStamped_", {True, False}),
    "planner/status": ("pgame_msgs::msg::dds_::PlannerStatus_", {True, False}),
    "planner/path": ("nav_msgs::msg::dds_::Path_", {True}),
    "planner/markers": ("visualization_msgs::msg::dds_::MarkerArray_", {True}),
}


def test_two_vehicles_in_two_namespaces_drive_their_own_egos(ns, bin_dir, tmp_path):
    traffic = {}
    for car, scenario in CARS.items():
        scenario = REPO / "params" / "scenarios" / scenario
        ns.popen([bin_dir / "pgame_planner", "--ros-args", "-r", f"__ns:=/{car}",
                  "--params-file", REPO / "params" / "planner.yaml", "-p", f"scenario:={scenario}"])
    for car, scenario in CARS.items():
        scenario = REPO / "params" / "scenarios" / scenario
        traffic[car] = ns.popen([bin_dir / "pgame_traffic", "--ros-args", "-r", f"__ns:=/{car}",
                                 "--params-file", REPO / "params" / "traffic.yaml",
                                 "-p", f"scenario:={scenario}", "-p", "publish_clock:=false",
                                 "-p", f"duration:={DURATION}", "-p", f"summary_dir:={tmp_path / car}"])
    wanted = [f"rt/{car}/{t}" for car in CARS for t in MOVED]
    wanted += [f"rq/{car}/pgame_planner/get_parametersRequest" for car in CARS]
    endpoints = ns.peer(HERE / "graph_peer.py", *wanted, timeout=60)
    for car in CARS:
        assert traffic[car].wait(60) == 0, ns.logs()

    topics = {e["topic"] for e in endpoints}
    assert set(wanted) <= topics, sorted(topics)
    for car in CARS:
        for t, (ty, expected) in MOVED.items():
            # The planner and the traffic node, each on its side of the topic.
            sides = {e["writer"] for e in endpoints if e["topic"] == f"rt/{car}/{t}" and e["type"] == ty}
            assert sides == expected, (car, t, [e for e in endpoints if e["topic"] == f"rt/{car}/{t}"])
        for srv in ("get_parameters", "set_parameters", "list_parameters", "get_type_description"):
            assert f"rq/{car}/pgame_planner/{srv}Request" in topics, srv
            assert f"rq/{car}/pgame_traffic/{srv}Request" in topics, srv
    at_root = {t for t in topics if t.startswith("rt/") and not t.startswith(("rt/car1/", "rt/car2/"))}
    assert at_root <= {"rt/clock", "rt/diagnostics", "rt/parameter_events", "rt/rosout"}, sorted(at_root)

    summaries = {car: json.loads((tmp_path / car / "summary.json").read_text()) for car in CARS}
    for car, s in summaries.items():
        assert s["collision_count"] == 0, (car, s)
        assert s["duration"] >= DURATION - 1e-9, (car, s)
        # Lane changes happen only on the planner's commands: each ego got its own planner's.
        assert s["ego_lane_changes"] and s["ego_lane_changes"][0]["from_lane"] == 1, (car, s)
        assert s["ego_lane_changes"][0]["to_lane"] == 2, (car, s)
