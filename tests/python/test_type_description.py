"""`~/get_type_description` (REP 2016) over DDS: an independent Cyclone DDS peer asks the
planner and the traffic node for the description of every type they use; each answer's
RIHS01 hash (REP 2011) must equal the one computed here from the .msg/.srv files by an
independent implementation of rosidl's algorithm (rep2016.py), which itself reproduces
hashes rosidl generated for Jazzy. A wrong hash and an unknown type are refused with a
reason; `include_type_sources` returns the .msg text."""

import json
import re
import subprocess

import pytest

from conftest import HERE, REPO, start_planner

import rep2016


def all_types():
    """Every type the nodes use: their own, the standard messages, the services they serve."""
    names = [f"pgame_msgs/msg/{f.stem}" for f in sorted((REPO / "msg" / "msg").glob("*.msg"))]
    for f in sorted(rep2016.STD.glob("*/*")):
        if f.suffix in (".msg", ".srv"):
            names.append(f"{f.parent.name}/{f.suffix[1:]}/{f.stem}")
    return names


def test_independent_implementation_reproduces_rosidl():
    for name, want in rep2016.ROSIDL_JAZZY.items():
        assert rep2016.type_hash(name) == want, name


def call(ns, node, requests):
    return ns.peer(HERE / "type_description_peer.py", node, json.dumps(requests), timeout=120)


def test_planner_serves_every_type_with_rosidls_hash(ns, bin_dir):
    start_planner(ns, bin_dir)
    names = all_types()
    assert "pgame_msgs/msg/PlannerStatus" in names and "rcl_interfaces/srv/SetParameters" in names
    reqs = [dict(type_name=n, type_hash="", include_type_sources=False) for n in names]
    vs = rep2016.type_hash("pgame_msgs/msg/VehicleStateArray")
    reqs += [
        dict(type_name="pgame_msgs/msg/VehicleStateArray", type_hash=vs, include_type_sources=True),
        dict(type_name="pgame_msgs/msg/VehicleStateArray", type_hash="RIHS01_" + "0" * 64,
             include_type_sources=False),
        dict(type_name="nope_msgs/msg/Nothing", type_hash="", include_type_sources=False),
    ]
    r = call(ns, "/pgame_planner", reqs)
    assert r["matched"], r
    answers = r["cyclone"]
    assert None not in answers, [n for n, a in zip(names, answers) if a is None]
    for name, a in zip(names, answers):
        assert a["successful"], (name, a["failure_reason"])
        want = rep2016.type_hash(name)
        # the description as served hashes to rosidl's value, and the node says the same
        assert a["type_description"]["type_description"]["type_name"] == name
        assert rep2016.rihs01(a["type_description"]) == want, name
        assert a["extra_information"].get("type_hash") == want, name
        assert a["type_sources"] == [], name
    for name, want in rep2016.ROSIDL_JAZZY.items():
        a = answers[names.index(name)]
        assert rep2016.rihs01(a["type_description"]) == want, name

    with_sources, wrong_hash, unknown = answers[len(names):]
    assert with_sources["successful"], with_sources
    srcs = {s["type_name"]: s for s in with_sources["type_sources"]}
    assert set(srcs) == {"pgame_msgs/msg/VehicleStateArray", "pgame_msgs/msg/VehicleState",
                         "std_msgs/msg/Header", "builtin_interfaces/msg/Time"}, srcs.keys()
    assert all(s["encoding"] == "msg" for s in srcs.values())
    for n, s in srcs.items():
        assert s["raw_file_contents"] == rep2016.source_path(n).read_text(), n
    assert not wrong_hash["successful"] and "mismatch" in wrong_hash["failure_reason"], wrong_hash
    assert not unknown["successful"] and "nope_msgs/msg/Nothing" in unknown["failure_reason"], unknown

    # the same service answers a bare (enhanced-mapping) request too
    bare = r["bare"]
    assert bare is not None and bare["successful"], bare
    assert rep2016.rihs01(bare["type_description"]) == rep2016.type_hash(names[0])


def test_traffic_node_answers(ns, bin_dir):
    ns.popen([bin_dir / "pgame_traffic", "--ros-args", "-p",
              f"scenario:={REPO / 'params/scenarios/lane_change_1.yaml'}", "-p", "duration:=60.0"],
             stdout=subprocess.DEVNULL)
    names = ["ackermann_msgs/msg/AckermannDriveStamped", "rosgraph_msgs/msg/Clock",
             "pgame_msgs/msg/VehicleStateArray", "type_description_interfaces/srv/GetTypeDescription"]
    reqs = [dict(type_name=n, type_hash=rep2016.type_hash(n), include_type_sources=False)
            for n in names]
    r = call(ns, "/pgame_traffic", reqs)
    assert r["matched"], r
    for name, a in zip(names, r["cyclone"]):
        assert a is not None and a["successful"], (name, a)
        assert rep2016.rihs01(a["type_description"]) == rep2016.type_hash(name), name


def announced_type(dds_type):
    """`pkg/msg/Name` or `pkg/srv/Name` of a DDS type name (`pkg::msg::dds_::Name_`,
    `pkg::srv::dds_::Name_Request_`): a service's request and reply announce the service."""
    pkg, kind, _, name = dds_type.split("::")
    name = name[:-1]
    if kind == "srv":
        name = re.sub(r"_(Request|Response)$", "", name)
    return f"{pkg}/{kind}/{name}"


def test_endpoints_announce_their_type_hash_and_depth_in_discovery(ns, bin_dir):
    """REP 2011: `typehash=RIHS01_<hex>;` in every endpoint's USER_DATA (topics, services,
    ros_discovery_info), rosidl's hash of its type; and the history each endpoint keeps, as
    rmw_cyclonedds_cpp reads them for `ros2 topic info -v` (without them it warns "Failed to
    parse type hash" per endpoint and shows INVALID and KEEP_LAST (1)). Both nodes."""
    start_planner(ns, bin_dir)
    ns.popen([bin_dir / "pgame_traffic", "--ros-args", "-p",
              f"scenario:={REPO / 'params/scenarios/lane_change_1.yaml'}", "-p", "duration:=60.0"],
             stdout=subprocess.DEVNULL)
    eps = ns.peer(HERE / "type_description_peer.py", "--user-data", "6", timeout=60)
    topics = {e["topic"] for e in eps}
    assert {"rt/planner/status", "rt/ego/command", "rt/traffic/vehicles", "rt/rosout",
            "rt/parameter_events", "ros_discovery_info", "rt/clock",
            "rq/pgame_planner/get_type_descriptionRequest",
            "rr/pgame_planner/set_parametersReply",
            "rq/pgame_traffic/get_parametersRequest"} <= topics, topics
    assert len({e["participant"] for e in eps}) == 2, eps
    # one /parameter_events writer per node
    events = [e["participant"] for e in eps if e["topic"] == "rt/parameter_events" and e["writer"]]
    assert sorted(set(events)) == sorted(events) and len(events) == 2, events
    for e in eps:
        m = re.fullmatch(r"typehash=(RIHS01_[0-9a-f]{64});", e["user_data"])
        assert m, e
        assert m.group(1) == rep2016.type_hash(announced_type(e["type"])), e
        assert e["history"] is not None and e["history"].startswith("Policy.History.KeepLast"), e

    planner = {e["participant"] for e in eps if e["topic"].startswith("rq/pgame_planner/")}

    def depth(topic, writer):
        found = [e["history"] for e in eps if e["topic"] == topic and e["writer"] == writer
                 and e["participant"] in planner]
        assert len(found) == 1, (topic, writer, found)
        return int(re.search(r"depth=(\d+)", found[0]).group(1))

    # as the node declares them: topics keep 10, /parameter_events and /rosout 1000 (rclcpp's
    # and rcl's profiles)
    assert depth("rt/planner/status", True) == 10
    assert depth("rt/traffic/vehicles", False) == 10
    assert depth("rt/parameter_events", True) == 1000
    assert depth("rt/rosout", True) == 1000
