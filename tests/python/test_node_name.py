"""One name, one node: a planner that discovers another participant announcing its own
fully qualified node name (on `ros_discovery_info`) logs an ERROR and reports it on
/diagnostics (status "<name>: node name", level ERROR); a planner under another name sees
no clash. Two planners here under one name, one under another, in one namespace."""

import json
import sys

from conftest import HERE, start_planner


def test_two_planners_under_one_name_report_it_and_a_third_does_not(ns, bin_dir):
    same = [start_planner(ns, bin_dir) for _ in range(2)]
    other = start_planner(ns, bin_dir, "-r", "__node:=pgame_planner_b")
    # Discovery, then a few decisions (fallbacks: no inputs here) with their diagnostics.
    seen = ns.peer(HERE / "name_peer.py", "12", timeout=40)
    seen.pop("ready", None)
    last = {h: s[-1] for h, s in seen.items() if s}
    mine = {h: s for h, s in last.items() if s["name"] == "pgame_planner: node name"}
    theirs = {h: s for h, s in last.items() if s["name"] == "pgame_planner_b: node name"}
    print(json.dumps(last))
    assert len(mine) == 2, f"expected both same-named planners' diagnostics: {last}\n{ns.logs()}"
    assert all(s["level"] == 2 and s["clashes"] == 1 for s in mine.values()), f"{mine}\n{ns.logs()}"
    assert len(theirs) == 1, f"{last}\n{ns.logs()}"
    assert all(st["level"] == 0 and st["clashes"] == 0 for h in theirs for st in seen[h]), f"{seen}"
    for p in same + [other]:
        p.err_file.seek(0)
    logs = [p.err_file.read() for p in same + [other]]
    for log in logs[:2]:
        assert "ERROR" in log and "is also used by participant" in log, log[-3000:]
        # each ERROR once: not again as ros2-client's echo of the /rosout record
        assert "[rosout]" not in log, log[-3000:]
    assert "is also used by participant" not in logs[2], logs[2][-3000:]
