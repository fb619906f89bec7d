"""`pgame simulate --mcap FILE`, read back with independent readers: the PyPI `mcap`
package for the container (profile, schemas, channels, messages) and cyclonedds' CDR
decoder, with types built from the same .msg files, for every message; the decoded
states equal the simulation log (log.csv) of the same run."""

import csv
import subprocess

import pytest

from conftest import REPO

import mcap.reader as mcap_reader  # PyPI mcap, installed by scripts/test.sh
import pgame_dds as p


def test_simulate_writes_an_mcap_that_decodes_to_the_log(bin_dir, tmp_path):
    out, bag = tmp_path / "run", tmp_path / "run.mcap"
    subprocess.run([bin_dir / "pgame", "simulate", "--scenario",
                    REPO / "params/scenarios/lane_change_1.yaml", "--out", out, "--duration", "3",
                    "--no-figures", "--reproducible", "--mcap", bag], check=True, cwd=REPO,
                   capture_output=True, timeout=120)
    with open(bag, "rb") as f:
        reader = mcap_reader.make_reader(f)
        header = reader.get_header()
        summary = reader.get_summary()
        messages = [(c.topic, s.name, m.log_time, m.data) for s, c, m in reader.iter_messages()]
    assert header.profile == "ros2"
    schemas = {s.name: s for s in summary.schemas.values()}
    assert set(schemas) == {"rosgraph_msgs/msg/Clock", "pgame_msgs/msg/VehicleState",
                            "pgame_msgs/msg/VehicleStateArray"}
    for s in schemas.values():
        assert s.encoding == "ros2msg"
    array_schema = schemas["pgame_msgs/msg/VehicleStateArray"].data.decode()
    assert array_schema.startswith((REPO / "msg/msg/VehicleStateArray.msg").read_text().rstrip())
    assert "MSG: pgame_msgs/VehicleState\n" in array_schema and "MSG: std_msgs/Header\n" in array_schema
    assert {c.message_encoding for c in summary.channels.values()} == {"cdr"}

    rows = list(csv.DictReader(open(out / "log.csv")))
    times = sorted({float(r["time"]) for r in rows})
    by_topic = {}
    for topic, ty, t, data in messages:
        by_topic.setdefault(topic, []).append((t, p.msg_type(ty).deserialize(data)))
    assert set(by_topic) == {"/clock", "/ego/state", "/traffic/vehicles"}
    assert all(len(v) == len(times) for v in by_topic.values()), {k: len(v) for k, v in by_topic.items()}
    for t, clock in by_topic["/clock"]:
        assert t == clock.clock.sec * 10**9 + clock.clock.nanosec

    decoded = {}
    for topic in ("/ego/state", "/traffic/vehicles"):
        for t, m in by_topic[topic]:
            for v in [m] if topic == "/ego/state" else m.vehicles:
                stamp = v.header.stamp.sec * 10**9 + v.header.stamp.nanosec
                assert stamp == t
                decoded[(round(t / 1e9, 6), v.id)] = v
    assert len(decoded) == len(rows)
    for r in rows:
        v = decoded[(round(float(r["time"]), 6), int(r["id"]))]
        for field, col in (("x", "x"), ("y", "y"), ("speed", "v"), ("phi", "heading")):
            assert getattr(v, field) == pytest.approx(float(r[col]), rel=1e-9, abs=1e-6), (r, field)
        assert v.lane == (int(r["lane"]) - 1 if r["lane"] else -1), r
        assert v.length > 0 and v.width > 0
    ego_ids = {m.id for _, m in by_topic["/ego/state"]}
    assert len(ego_ids) == 1 and ego_ids.isdisjoint(
        {v.id for _, m in by_topic["/traffic/vehicles"] for v in m.vehicles})
