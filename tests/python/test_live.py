"""The planner's live view (`live.port`): a Foxglove WebSocket protocol client that is not
Foxglove's (live_peer.py: PyPI websockets and protobuf) connects while the planner drives the
traffic node's ego, subscribes, and decodes each decision's foxglove.SceneUpdate: every
vehicle of the scene as a box, the ego's planned path, the predictions, once per decision
(0.5 s of ROS time apart), with the status and the commands as JSON beside them. The same
view served by `pgame simulate --live`, stepping a scenario at a wall-clock rate."""

import json
import subprocess

from conftest import HERE, REPO, start_planner

SCENARIO = REPO / "params" / "scenarios" / "lane_change_1.yaml"
PORT = 8765  # the test's own network namespace: no other server can hold it


def test_a_websocket_client_sees_the_vehicles_and_the_plan_at_the_decision_rate(ns, bin_dir):
    start_planner(ns, bin_dir, "--params-file", REPO / "params" / "planner.yaml",
                  "-p", f"scenario:={SCENARIO}", "-p", f"live.port:={PORT}")
    ns.popen([bin_dir / "pgame_traffic", "--ros-args", "--params-file", REPO / "params" / "traffic.yaml",
              "-p", f"scenario:={SCENARIO}", "-p", "duration:=60.0"], stdout=subprocess.DEVNULL)
    r = ns.peer(HERE / "live_peer.py", str(PORT), "5", timeout=60)
    assert r["subprotocol"] == "foxglove.sdk.v1"
    assert r["server"]["name"] == "/pgame_planner", r["server"]
    channels = {c["topic"]: c for c in r["channels"]}
    assert channels["/live/scene"]["encoding"] == "protobuf"
    assert channels["/live/scene"]["schemaName"] == "foxglove.SceneUpdate"
    assert channels["/live/status"]["encoding"] == channels["/live/command"]["encoding"] == "json"

    statuses = {m["log_time"]: m["body"] for m in r["messages"]["/live/status"]}
    scenes = [m for m in r["messages"]["/live/scene"]
              if not statuses.get(m["log_time"], {"fallback": True})["fallback"]]
    assert len(scenes) >= 6, (len(r["messages"]["/live/scene"]), len(statuses))
    for m in scenes:
        s = statuses[m["log_time"]]
        update = m["body"]
        assert update["deletions"][0]["type"] == "ALL"
        entities = {e["id"]: e for e in update["entities"]}
        feet = {k: e for k, e in entities.items() if k.startswith("footprints/")}
        # lane-change scenario 1: the ego and four others, each a box of its size
        assert len(feet) == 5, sorted(entities)
        for e in feet.values():
            cube = e["cubes"][0]
            assert cube["size"]["x"] > 3 and cube["size"]["y"] > 1.5, cube
            assert e["frame_id"] == "road"
        # the ego's plan: the path from the ego forward, one point per path step
        path = entities["ego_path"]["lines"][0]["points"]
        ego_id = s["predictions"][0]["id"]  # the ego first
        ego = feet[f"footprints/{ego_id}"]["cubes"][0]["pose"]["position"]
        assert len(path) >= 8 and abs(path[0]["x"] - ego["x"]) < 5 and path[-1]["x"] > path[0]["x"] + 20
        # one trajectory per prediction of the status
        trajs = [k for k in entities if k.startswith("trajectories/")]
        assert sorted(trajs) == sorted(f"trajectories/{p['id']}" for p in s["predictions"]) and trajs
    # at the decision rate: each decision once, 0.5 s of ROS time apart
    times = sorted(m["log_time"] for m in scenes)
    gaps = [(b - a) / 1e9 for a, b in zip(times, times[1:])]
    assert all(abs(g / 0.5 - round(g / 0.5)) < 1e-3 and g > 0.25 for g in gaps), gaps
    assert sorted(gaps)[len(gaps) // 2] == 0.5, gaps
    decisions = [statuses[t]["decision"] for t in times]
    assert decisions == sorted(set(decisions)), decisions
    # the commands at the control rate (20 Hz: ten per decision, the decision's own included)
    commands = r["messages"]["/live/command"]
    assert len(commands) >= 8 * len(scenes), (len(commands), len(scenes))
    assert all(abs(c["body"]["drive"]["acceleration"]) <= 10 for c in commands)

    # the Foxglove layout shows these very channels
    layout = json.loads((REPO / "launch_scripts" / "foxglove_layout.json").read_text())
    panels = layout["configById"]
    assert panels["3D!pgame"]["topics"]["/live/scene"]["visible"]
    assert panels["RawMessages!live_status"]["topicPath"] == "/live/status"
    plotted = {p["value"].split(".")[0] for p in panels["Plot!command"]["paths"]}
    assert {"/live/command", "/ego/command"} <= plotted
    assert {"/live/scene", "/live/status", "/live/command"} <= set(channels)


def test_pgame_simulate_live_serves_the_same_view(ns, bin_dir, tmp_path):
    # lane-change scenario 1 at 2x real time: 10 s of simulated time in about 5 s
    sim = ns.popen([bin_dir / "pgame", "simulate", "--scenario", SCENARIO, "--out", tmp_path,
                    "--no-figures", "--duration", "10", "--live", "--live-port", str(PORT),
                    "--live-rate", "2"])
    r = ns.peer(HERE / "live_peer.py", str(PORT), "3", timeout=60)
    sim.wait(30)
    assert sim.returncode == 0, ns.logs()
    assert (tmp_path / "summary.json").exists()
    assert r["subprotocol"] == "foxglove.sdk.v1" and r["server"]["name"] == "pgame simulate", r["server"]
    channels = {c["topic"]: c for c in r["channels"]}
    assert channels["/live/scene"]["schemaName"] == "foxglove.SceneUpdate"
    assert channels["/live/status"]["encoding"] == channels["/live/command"]["encoding"] == "json"
    statuses = {m["log_time"]: m["body"] for m in r["messages"]["/live/status"]}
    scenes = r["messages"]["/live/scene"]
    # a decision's scene goes out before its status: the client's window may close between
    # the two, so the last scene alone may come without its status
    tail = [m["log_time"] for m in scenes if m["log_time"] not in statuses]
    assert tail in ([], [scenes[-1]["log_time"]]), (tail, sorted(statuses))
    scenes = [m for m in scenes if m["log_time"] in statuses]
    # 3 s of wall time at 2x: about 12 decisions
    assert len(scenes) >= 8 and all(m["log_time"] in statuses for m in scenes), (len(scenes), len(statuses))
    for m in scenes:
        s = statuses[m["log_time"]]
        entities = {e["id"]: e for e in m["body"]["entities"]}
        feet = {k: e for k, e in entities.items() if k.startswith("footprints/")}
        assert len(feet) == 5, sorted(entities)  # the ego and four others
        assert not s["fallback"] and s["solver"] == "pfo" and s["ne_gap"] == 0.0, s
        ego_id = s["predictions"][0]["id"]
        ego = feet[f"footprints/{ego_id}"]["cubes"][0]["pose"]["position"]
        path = entities["ego_path"]["lines"][0]["points"]
        assert len(path) >= 8 and abs(path[0]["x"] - ego["x"]) < 1e-6 and path[-1]["x"] > path[0]["x"] + 20
        # each player's equilibrium action rolled out from its state: one trajectory each
        trajs = sorted(k for k in entities if k.startswith("trajectories/"))
        assert trajs == sorted(f"trajectories/{p['id']}" for p in s["predictions"]) and trajs
        assert all(len(p["x"]) == 9 for p in s["predictions"]), s["predictions"]  # T = 8 steps
    times = sorted(m["log_time"] for m in scenes)
    gaps = {(b - a) / 1e9 for a, b in zip(times, times[1:])}
    assert gaps == {0.5}, gaps  # every decision of the simulated time, once
    commands = r["messages"]["/live/command"]
    assert len(commands) >= 8 * len(scenes), (len(commands), len(scenes))
    assert all(abs(c["body"]["drive"]["acceleration"]) <= 10 for c in commands)
