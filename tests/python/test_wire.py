"""Wire compatibility: every Rust message type round-trips unchanged through an
independent Cyclone DDS peer whose types are generated from pgame's .msg files."""

from conftest import HERE

import pgame_dds as p


def test_every_message_type_round_trips_through_cyclonedds(ns, bin_dir):
    n = 3
    for ty in p.ALL_TYPES:
        t = ty.replace("/msg/", "_").replace("/", "_")
        # No count: the peer's warm-up samples pass through the relay too; the harness ends
        # the relays when the test is done.
        ns.popen([bin_dir / "pgame", "topic", "relay", f"/wire/in/{t}", f"/wire/out/{t}", "--type", ty])
    results = ns.peer(HERE / "wire_peer.py", str(n), timeout=120)
    assert results == {ty: "ok" for ty in p.ALL_TYPES}


def test_topic_echo_prints_yaml_of_a_cyclonedds_message(ns, bin_dir):
    echo = ns.popen(
        [bin_dir / "pgame", "topic", "echo", "/ego/state", "--once", "--timeout", "20"]
    )
    ns.peer(HERE / "publish_once.py", timeout=60)
    out, err = echo.communicate(timeout=30)
    assert echo.returncode == 0, ns.logs()
    assert "id: 42" in out
    assert "route: south_north" in out
    assert "desired_speed: .nan" in out
    assert out.rstrip().endswith("---")


def test_topic_list_shows_peer_topics_with_ros_types(ns, bin_dir):
    pub = ns.popen(["python3", HERE / "publish_once.py", "--hold"])
    assert "holding" in pub.stdout.readline()
    r = ns.run([bin_dir / "pgame", "topic", "list", "--wait", "2"], timeout=30)
    ns.stop(pub)
    assert "/ego/state [pgame_msgs/msg/VehicleState]" in r.stdout, r.stdout
