"""`/planner/map` (visualization_msgs/MarkerArray, transient local) read by an independent
Cyclone DDS peer that joins after the planner started on a map: the lanelet bounds segment by
segment, the route's centrelines and the stop lines, each point where the map file puts it
(the file read here with the standard library, not by pgame's reader)."""

import xml.etree.ElementTree as ET
from pathlib import Path

from conftest import HERE, start_planner

LINE_STRIP, LINE_LIST = 4, 5
MAP = Path(__file__).resolve().parents[2] / "params/maps/t_junction.osm"


def read_osm(path):
    """Node coordinates (local_x, local_y), each lanelet's bound node lists, the stop lines."""
    root = ET.parse(path).getroot()
    nodes = {}
    for n in root.iter("node"):
        tags = {t.get("k"): t.get("v") for t in n.iter("tag")}
        nodes[n.get("id")] = (float(tags["local_x"]), float(tags["local_y"]))
    ways = {w.get("id"): [nd.get("ref") for nd in w.iter("nd")] for w in root.iter("way")}
    lanelets, stops = {}, []
    for r in root.iter("relation"):
        tags = {t.get("k"): t.get("v") for t in r.iter("tag")}
        members = {m.get("role"): m.get("ref") for m in r.iter("member") if m.get("type") == "way"}
        if tags.get("type") == "lanelet":
            lanelets[r.get("id")] = (ways[members["left"]], ways[members["right"]])
        if tags.get("type") == "regulatory_element" and "ref_line" in members:
            stops.append(ways[members["ref_line"]])
    return nodes, lanelets, stops


def test_the_map_is_latched_with_its_bounds_route_and_stop_lines(ns, bin_dir):
    nodes, lanelets, stops = read_osm(MAP)
    start_planner(ns, bin_dir, "-p", f"map:={MAP}",
                  "-p", "map.start_x:=-40.0", "-p", "map.start_y:=-1.75",
                  "-p", "map.goal_x:=40.0", "-p", "map.goal_y:=-1.75")
    r = ns.peer(HERE / "map_peer.py", "3", "10", timeout=60)
    assert r["matched"]
    assert len(r["arrays"]) == 1, "a late subscriber gets the one latched sample"
    markers = r["arrays"][0]
    assert all(m["header"]["frame_id"] == "map" for m in markers)
    by_ns = {}
    for m in markers:
        by_ns.setdefault(m["ns"], []).append(m)
    (bounds,) = by_ns["lanelet_bounds"]
    assert bounds["type"] == LINE_LIST and bounds["scale"]["x"] > 0
    pts = [(q["x"], q["y"]) for q in bounds["points"]]
    expected = sum(2 * (len(left) - 1) + 2 * (len(right) - 1) for left, right in lanelets.values())
    assert len(pts) == expected, (len(pts), expected)
    on_nodes = set(nodes.values())
    assert all(min(abs(x - a) + abs(y - b) for a, b in on_nodes) < 1e-6 for x, y in pts)
    # The route: eastbound 11, 12, 13 (y in [-3.5, 0]), from x = -40 to x = 40.
    route = sorted(by_ns["route"], key=lambda m: m["id"])
    assert [m["id"] for m in route] == [0, 1, 2]
    for m in route:
        assert m["type"] == LINE_STRIP
        assert all(-3.5 < q["y"] < 0 for q in m["points"]), m["points"]
    xs = [q["x"] for m in route for q in m["points"]]
    assert xs == sorted(xs) and xs[0] <= -40 and xs[-1] >= 40
    # The side road's stop line, from (0, -10) to (3.5, -10).
    (stop,) = by_ns["stop_lines"]
    got = sorted((round(q["x"], 6), round(q["y"], 6)) for q in stop["points"])
    want = sorted(nodes[n] for line in stops for n in line)
    assert got == want == [(0.0, -10.0), (3.5, -10.0)]
