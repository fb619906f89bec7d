"""Listens to /diagnostics for SECONDS (PyPI cyclonedds, ROS 2 naming) and prints one JSON
line: for each publishing writer (publication handle) the node-name statuses it sent,
{"<handle>": [{"name": ..., "level": ..., "clashes": ...}, ...]}.
  python3 name_peer.py SECONDS
"""

import json
import sys
import time

import pgame_dds as p
from cyclonedds.internal import InvalidSample


def main(seconds):
    peer = p.Peer()
    reader = peer.reader("/diagnostics")
    print(json.dumps({"ready": True}), flush=True)
    out = {}
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        for s in reader.take(N=50):
            if isinstance(s, InvalidSample):
                continue
            for st in s.status:
                if st.name.endswith(": node name"):
                    values = {kv.key: kv.value for kv in st.values}
                    out.setdefault(str(s.sample_info.publication_handle), []).append(
                        dict(name=st.name, level=int(st.level), clashes=int(values.get("name_clashes", "-1"))))
        time.sleep(0.05)
    print(json.dumps(out), flush=True)


if __name__ == "__main__":
    main(float(sys.argv[1]))
