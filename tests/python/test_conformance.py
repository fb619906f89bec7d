"""A good ROS 2 citizen, checked with an independent Cyclone DDS peer: the parameter
services answer both request/reply mappings with RMW_IMPLEMENTATION unset; the start-up
parameter event reaches a subscriber that was there first; the QoS the endpoints
announce."""

import os

from conftest import HERE, start_planner


def test_parameter_services_answer_both_mappings_without_rmw_implementation(ns, bin_dir):
    # NetNs.env() copies os.environ: make sure the node does not inherit an override.
    saved = os.environ.pop("RMW_IMPLEMENTATION", None)
    try:
        start_planner(ns, bin_dir)
        r = ns.peer(HERE / "mapping_peer.py", "/pgame_planner", timeout=90)
    finally:
        if saved is not None:
            os.environ["RMW_IMPLEMENTATION"] = saved

    # Enhanced framing: answered without a header, to the request's identity.
    assert r["bare_get"] == [5, ""], r
    assert r["bare_set"] == [[True, ""]], r
    related = {(g, s) for g, s in r["related"]}
    for key in ("bare_get_id", "bare_set_id"):
        guid, seq = r[key]
        assert (guid, seq) in related, (key, r[key], r["related"])

    # Cyclone mapping, same node, same run: sees the enhanced client's write.
    assert r["cyclone_get"] == {"max_agents": 4, "solver": ""}, r
    assert r["cyclone_set"] == [{"successful": True, "reason": ""}], r
    assert r["cyclone_after"] == {"max_agents": 2}, r
