"""Independent peer for the `/planner/map` test (PyPI cyclonedds, ROS 2 naming).

Joins LATE seconds after the planner started, subscribes to `/planner/map` reliable and
transient local (as RViz's map displays do), with the `visualization_msgs/msg/MarkerArray`
type written out by hand from the upstream Jazzy definitions (markers_peer.py), and prints
one JSON line: whether it matched and the arrays received within SECONDS.

    map_peer.py LATE SECONDS
"""

import json
import sys
import time

from cyclonedds.core import Policy, Qos
from cyclonedds.internal import InvalidSample
from cyclonedds.sub import DataReader
from cyclonedds.topic import Topic
from cyclonedds.util import duration

import pgame_dds as p
from markers_peer import MarkerArray


def main(late, seconds):
    time.sleep(late)
    peer = p.Peer()
    qos = Qos(
        Policy.Reliability.Reliable(duration(milliseconds=100)),
        Policy.Durability.TransientLocal,
        Policy.History.KeepLast(1),
    )
    reader = DataReader(peer.dp, Topic(peer.dp, "rt/planner/map", MarkerArray, qos=qos), qos=qos)
    matched = p.wait_matched(reader, 20)
    arrays = []
    end = time.monotonic() + seconds
    while time.monotonic() < end and not arrays:
        for a in reader.take(N=4):
            if not isinstance(a, InvalidSample):
                arrays.append(p.to_plain(a)["markers"])
        time.sleep(0.05)
    print(json.dumps(dict(matched=matched, arrays=arrays), default=lambda x: None))


if __name__ == "__main__":
    main(float(sys.argv[1]), float(sys.argv[2]))
