"""`/planner/markers` (visualization_msgs/MarkerArray) read by an independent Cyclone DDS
peer with the upstream Jazzy Marker layout typed out by hand (markers_peer.py): per
decision a DELETEALL first, a footprint per vehicle of the scene at its size and pose, a
trajectory per prediction point for point, the text with the solver status above the ego,
and the vehicles that bound the safety envelope outlined in red."""

import math

from conftest import HERE, start_planner

DELETEALL, CUBE, LINE_STRIP, TEXT = 3, 1, 4, 9
# The ego's footprint is the game's model (vehicle.length/width), not its message's.
EGO_LENGTH, EGO_WIDTH = 4.7, 1.95


def run(ns, bin_dir, scene, seconds="4"):
    start_planner(ns, bin_dir, "-p", f"vehicle.length:={EGO_LENGTH}", "-p", f"vehicle.width:={EGO_WIDTH}")
    r = ns.peer(HERE / "markers_peer.py", scene, seconds, timeout=60)
    assert r["matched"]
    assert r["arrays"], "no /planner/markers received"
    by_stamp = {round(a["stamp"], 6): a["markers"] for a in r["arrays"]}
    pairs = [(s, by_stamp.get(round(s["stamp"], 6))) for s in r["statuses"] if not s["fallback"]]
    pairs = [(s, m) for s, m in pairs if m is not None]
    assert len(pairs) >= 4, (len(r["statuses"]), len(r["arrays"]))
    return r, pairs


def of(markers, ns):
    return [m for m in markers if m["ns"] == ns]


def test_markers_show_every_vehicle_its_prediction_and_the_solver_status(ns, bin_dir):
    r, pairs = run(ns, bin_dir, "plain")
    scene = {v["id"]: v for v in r["scene"]}
    for a in r["arrays"]:  # every array, the fallback's too
        assert a["markers"][0]["action"] == DELETEALL and a["markers"][0]["ns"] == ""
        assert all(m["action"] == 0 for m in a["markers"][1:])
        assert all(m["header"]["frame_id"] == "road" for m in a["markers"])
    for s, markers in pairs:
        feet = of(markers, "footprints")
        assert sorted(m["id"] for m in feet) == sorted(scene), feet
        for m in feet:
            v = scene[m["id"]]
            size = (EGO_LENGTH, EGO_WIDTH) if m["id"] == 0 else (v["length"], v["width"])
            assert m["type"] == CUBE
            assert (m["scale"]["x"], m["scale"]["y"]) == size, (m["id"], m["scale"])
            assert (m["pose"]["position"]["x"], m["pose"]["position"]["y"]) == (v["x"], v["y"])
            q = m["pose"]["orientation"]
            assert abs(2 * math.atan2(q["z"], q["w"]) - v["phi"]) < 1e-9
            assert m["scale"]["z"] > 0 and 0 < m["color"]["a"] <= 1
        trajs = of(markers, "trajectories")
        preds = {p["id"]: p for p in s["predictions"]}
        assert len(preds) == s["num_agents"] == 4
        assert sorted(m["id"] for m in trajs) == sorted(preds)
        for m in trajs:
            pr = preds[m["id"]]
            assert m["type"] == LINE_STRIP and m["scale"]["x"] > 0
            assert len(m["points"]) == len(pr["x"]) == 8  # the horizon's steps
            assert [(q["x"], q["y"]) for q in m["points"]] == list(zip(pr["x"], pr["y"]))
        # Coloured by agent: the ego in its own colour, every player differently here.
        colours = {m["id"]: tuple(m["color"][c] for c in "rgb") for m in trajs}
        assert len(set(colours.values())) == 4, colours
        assert {m["id"]: tuple(m["color"][c] for c in "rgb") for m in feet} == colours
        text = of(markers, "ego_text")
        assert len(text) == 1 and text[0]["type"] == TEXT
        assert s["solver_status"] in text[0]["text"] and s["manoeuvre"] in text[0]["text"], text
        assert (text[0]["pose"]["position"]["x"], text[0]["pose"]["position"]["y"]) == (0.0, 7.5)
        assert text[0]["pose"]["position"]["z"] > 1.5
        assert not s["envelope_bound"] and not of(markers, "envelope")
    # The ego's colour does not change from decision to decision.
    ego = {tuple(m["color"][c] for c in "rgb") for _, mk in pairs for m in of(mk, "trajectories") if m["id"] == 0}
    assert len(ego) == 1


def test_a_binding_envelope_outlines_the_leader_in_red_and_names_its_rule(ns, bin_dir):
    r, pairs = run(ns, bin_dir, "envelope")
    leader = next(v for v in r["scene"] if v["id"] == 5)
    bound = [(s, m) for s, m in pairs if s["envelope_bound"]]
    assert len(bound) >= 3, [s["envelope_bound"] for s, _ in pairs]
    for s, markers in bound:
        assert 5 in s["envelope_binding_ids"], s["envelope_binding_ids"]
        outlines = of(markers, "envelope")
        assert sorted(m["id"] for m in outlines) == sorted(
            i for i in s["envelope_binding_ids"] if i in {v["id"] for v in r["scene"]})
        m = next(m for m in outlines if m["id"] == 5)
        assert m["type"] == LINE_STRIP
        assert (m["color"]["r"], m["color"]["g"], m["color"]["b"]) == (1.0, 0.0, 0.0)
        xs = [q["x"] for q in m["points"]]
        ys = [q["y"] for q in m["points"]]
        assert len(m["points"]) == 5 and m["points"][0] == m["points"][-1]
        # Around the leader's footprint, outside it.
        assert min(xs) < leader["x"] - leader["length"] / 2 and max(xs) > leader["x"] + leader["length"] / 2
        assert min(ys) < leader["y"] - leader["width"] / 2 and max(ys) > leader["y"] + leader["width"] / 2
        texts = {t["id"]: t["text"] for t in of(markers, "ego_text")}
        rule = s["envelope_rules"][s["envelope_binding_ids"].index(5)]
        assert f"{rule} (vehicle 5)" in texts[1], texts
        assert s["solver_status"] in texts[0]


def test_pgame_topic_echo_decodes_the_markers(ns, bin_dir):
    import json
    import sys

    start_planner(ns, bin_dir)
    echo = ns.popen([bin_dir / "pgame", "topic", "echo", "/planner/markers", "--json", "-n", "3", "--timeout", "20"])
    ns.popen([sys.executable, HERE / "markers_peer.py", "plain", "10"])
    out, _ = echo.communicate(timeout=40)
    assert echo.returncode == 0, ns.logs()
    arrays = [json.loads(line)["markers"] for line in out.strip().splitlines()]
    assert len(arrays) == 3
    for markers in arrays:
        assert markers[0]["action"] == DELETEALL
        assert {m["ns"] for m in markers[1:]} <= {"footprints", "trajectories", "ego_text"}
        assert all(m["type"] in (CUBE, LINE_STRIP, TEXT) for m in markers[1:])
    feet = {m["id"] for m in arrays[-1] if m["ns"] == "footprints"}
    assert feet == {0, 1, 2, 3}, feet
