"""Independent peer for the namespace test (PyPI cyclonedds): reads the DDS endpoints the
other participants announce (DCPSPublication / DCPSSubscription) until every DDS topic name
given on the command line has been seen, or 30 s. Prints one JSON line: the endpoints as
{topic, type, writer}."""

import json
import sys
import time

from cyclonedds.builtin import (BuiltinDataReader, BuiltinTopicDcpsPublication,
                                BuiltinTopicDcpsSubscription)
from cyclonedds.internal import InvalidSample

import pgame_dds as p


def main():
    wanted = set(sys.argv[1:])
    peer = p.Peer()
    own = str(peer.dp.guid)
    readers = [(BuiltinDataReader(peer.dp, BuiltinTopicDcpsPublication), True),
               (BuiltinDataReader(peer.dp, BuiltinTopicDcpsSubscription), False)]
    seen = {}
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline:
        for reader, writer in readers:
            for s in reader.take(N=1000):
                if isinstance(s, InvalidSample) or str(s.participant_key) == own:
                    continue
                seen[(s.topic_name, s.type_name, writer)] = True
        if wanted <= {t for t, _, _ in seen}:
            time.sleep(0.5)  # the rest of the nodes' endpoints
            for reader, writer in readers:
                for s in reader.take(N=1000):
                    if not isinstance(s, InvalidSample) and str(s.participant_key) != own:
                        seen[(s.topic_name, s.type_name, writer)] = True
            break
        time.sleep(0.05)
    print(json.dumps([dict(topic=t, type=ty, writer=w) for t, ty, w in sorted(seen)]))


main()
