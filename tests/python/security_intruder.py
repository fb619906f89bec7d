"""An unsecured Cyclone DDS participant that spoofs the nodes' inputs for SECONDS seconds at
20 Hz: /ego/state and /traffic/vehicles the planner would reject and count (non-finite
position, zero body size) and /ego/command with a NaN acceleration the traffic node would
log ("non-finite command ignored"), so that any sample a node accepts shows. Prints
{"written": n, "matched": {...}}: what it sent and whether any node's reader matched it.

    python3 security_intruder.py SECONDS
"""

import json
import sys
import time

import pgame_dds as p

seconds = float(sys.argv[1])
peer = p.Peer()
writers = {t: peer.writer(t) for t in ("/ego/state", "/traffic/vehicles", "/ego/command")}
nan = float("nan")
written = 0
matched = {t: False for t in writers}
end = time.monotonic() + seconds
while time.monotonic() < end:
    for t, w in writers.items():
        matched[t] = matched[t] or w.get_publication_matched_status().current_count > 0
    writers["/ego/state"].write(p.new("pgame_msgs/msg/VehicleState", id=1, x=nan, y=1.75,
                                      speed=20.0, length=4.5, width=1.8))
    bad = p.new("pgame_msgs/msg/VehicleState", id=77, x=30.0, y=1.75, speed=20.0,
                length=0.0, width=0.0)
    writers["/traffic/vehicles"].write(p.new("pgame_msgs/msg/VehicleStateArray", vehicles=[bad]))
    cmd = p.new("ackermann_msgs/msg/AckermannDriveStamped")
    cmd.drive.acceleration = nan
    writers["/ego/command"].write(cmd)
    written += 1
    time.sleep(0.05)
print(json.dumps({"written": written, "matched": matched}))
