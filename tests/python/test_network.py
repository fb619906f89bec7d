"""Two hosts: the planner in one network namespace, the traffic node in another, joined by
a veth pair (the DDS transport really crosses a link), with random UDP loss on that link
from nftables (`numgen random mod 10 < N drop` on arrival from the other host, both
directions; this kernel has no netem qdisc, so no delay either).

What is measured, and where: a Cyclone peer on each side (reliability_peer.py watch).
- The traffic node's side (host B) sees what reaches the vehicle: `/ego/command` (20 Hz,
  the control rate) and `/planner/status` (one per decision, every decision_period =
  0.5 s). The decision period is measured on `/planner/status` at B: the median time
  between arrivals of consecutive decisions (status stamps), and the command stream by
  its rate and largest gap at B.
- The planner's side (host A) sees the planner's reaction when the link dies (100 % loss):
  its fallback (status `fallback`) must come within state_timeout + one decision period
  of the link's loss, and normal decisions must reach B again within 3 s of its return.
Asserted: at 10 %, 20 % and 30 % loss the commands keep coming at B (>= 15 of the 20 per
second, no gap beyond MAX_GAP[loss]), at 10 % the median decision period within 5 % of 0.5 s;
100 % (the planner's fallback); the return (normal decisions at A and at B within 3 s).

The measuring peers announce a 60 s participant lease, re-announced every second
(WATCH_URI), instead of Cyclone's default 10 s lease re-announced every 8 s: RustDDS
0.15.1 (the planner) expires a remote participant one lease after the last SPDP sample it
received, and re-discovers it only from an SPDP sample with a new sequence number, which
Cyclone never sends (its periodic SPDP is the same sample, sequence number 1). With the
default lease, one lost announcement makes the planner drop the measuring peer for minutes,
so the measurement would be of that (docs/known-issues.md; reproduced
by `test_outage_longer_than_a_cyclone_lease`). pgame's two nodes are both RustDDS (50 s lease,
a new SPDP sample every 10 s) and do not meet it.
"""

import queue
import statistics
import subprocess
import sys
import time

import pytest
from conftest import HERE, REPO, Lines, set_udp_loss, start_planner

SCENARIO = REPO / "params" / "scenarios" / "lane_change_1.yaml"
PERIOD = 0.5          # decision_period (params/planner.yaml)
STATE_TIMEOUT = 1.0   # state_timeout (params/planner.yaml)
WINDOW = 12.0         # seconds of traffic per loss rate
# s: the largest command gap at B allowed, per loss rate in tenths (see keeps_coming).
MAX_GAP = {1: STATE_TIMEOUT, 2: 1.5, 3: 3.0}
# The measuring peers' participant lease (see the module docstring): long, re-announced often.
WATCH_URI = ("<CycloneDDS><Domain><Discovery><LeaseDuration>60s</LeaseDuration>"
             "<SPDPInterval>1s</SPDPInterval></Discovery></Domain></CycloneDDS>")


def watch(ns, uri=WATCH_URI):
    """A Cyclone peer in `ns` printing what it receives; `uri` its CYCLONEDDS_URI (None: the
    Cyclone defaults, 10 s lease)."""
    p = ns.popen([sys.executable, HERE / "reliability_peer.py", "watch"],
                 env={"CYCLONEDDS_URI": uri} if uri else None)
    lines = Lines(p)
    assert lines.wait_for(lambda d: d.get("ready"), 20), ns.logs()
    return lines


def collect(lines, seconds):
    """Every JSON line the peer prints during the next `seconds`."""
    import json

    out, end = [], time.monotonic() + seconds
    while (left := end - time.monotonic()) > 0:
        try:
            line = lines.q.get(timeout=left)
        except queue.Empty:
            break
        if line is None:
            break
        try:
            out.append(json.loads(line))
        except json.JSONDecodeError:
            pass
    return out


def drain(lines):
    """Discards what the peer printed so far; returns it (parsed)."""
    import json

    out = []
    while True:
        try:
            line = lines.q.get_nowait()
        except queue.Empty:
            return out
        try:
            out.append(json.loads(line))
        except (TypeError, json.JSONDecodeError):
            pass


def periods(events, topic):
    """Arrival gaps between consecutive distinct messages of `topic` (by stamp)."""
    seen, times = set(), []
    for e in events:
        if e.get("topic") == topic and e["stamp"] not in seen:
            seen.add(e["stamp"])
            times.append(e["t"])
    return [b - a for a, b in zip(times, times[1:])]


def test_planner_and_traffic_node_on_two_hosts_over_a_lossy_link(two_hosts, bin_dir):
    a, b = two_hosts
    start_planner(a, bin_dir, "--params-file", REPO / "params" / "planner.yaml", "-p", f"scenario:={SCENARIO}")
    b.popen([bin_dir / "pgame_traffic", "--ros-args", "--params-file", REPO / "params" / "traffic.yaml",
             "-p", f"scenario:={SCENARIO}", "-p", "publish_clock:=false", "-p", "duration:=600.0"],
            stdout=subprocess.DEVNULL)
    at_a, at_b = watch(a), watch(b)
    first = at_b.wait_for(lambda d: d.get("topic") == "status" and not d["fallback"], 30)
    assert first is not None, "no normal decision reached the traffic node's host\n" + a.logs() + b.logs()

    def measure(tenths):
        """WINDOW seconds at `tenths`/10 loss: what reached host B, what A published."""
        set_udp_loss((a, b), tenths)
        drain(at_b)
        drain(at_a)
        ev = collect(at_b, WINDOW)
        sent = drain(at_a)
        dec, cmd, sent_cmd = periods(ev, "status"), periods(ev, "cmd"), periods(sent, "cmd")
        f = dict(decision_median=statistics.median(dec) if dec else None,
                 decision_max=max(dec, default=None),
                 command_median=statistics.median(cmd) if cmd else None,
                 command_max_gap=max(cmd, default=None),
                 commands_per_s=len(cmd) / WINDOW,
                 fallbacks=sum(1 for e in ev if e.get("topic") == "status" and e["fallback"]),
                 published_decisions_per_s=len(periods(sent, "status")) / WINDOW,
                 published_commands_per_s=len(sent_cmd) / WINDOW,
                 # what A's own peer saw (no loss on the host): a stall of the planner itself
                 published_command_max_gap=max(sent_cmd, default=None))
        print(f"{tenths * 10} % loss: " + ", ".join(f"{k} {v:.3f}" for k, v in f.items() if v is not None))
        return f

    def keeps_coming(f, max_gap):
        """At least 15 of the 20 commands a second reach B, none later than `max_gap` after
        the one before. Under loss a gap exceeds the 0.05 s period: a lost reliable sample
        comes only when repaired (a heartbeat, a NACK and the resend, each lossy too), and
        the reader delivers in order, so the samples behind it wait as well. What was seen
        in 12 s windows: at 10 % up to 0.4 s, at 20 % up to 0.7 s (also over 120 s), at
        30 % 0.45-1.05 s in most runs and 0.95 s over 300 s, but 1.85 s once (a CI run: the
        planner still published 19.9 a second). So the bound at 30 % (3 s) is for a stream
        that stops or waits on repairs for seconds, not for the tail of one repair."""
        return f["commands_per_s"] >= 15.0 and (f["command_max_gap"] or 99.0) <= max_gap

    f10 = measure(1)
    assert keeps_coming(f10, MAX_GAP[1]), f"10 % loss: {f10}"
    assert abs(f10["decision_median"] - PERIOD) <= 0.05 * PERIOD, f"10 % loss: {f10}"
    for tenths in (2, 3):
        f = measure(tenths)
        assert keeps_coming(f, MAX_GAP[tenths]), f"{tenths * 10} % loss: {f}"

    # The link dies: the planner (host A) falls back within state_timeout + one period.
    drain(at_a)
    set_udp_loss((a, b), 10)
    lost = time.monotonic()
    fb = at_a.wait_for(lambda d: d.get("topic") == "status" and d["fallback"], STATE_TIMEOUT + PERIOD + 2.0)
    assert fb is not None, "no fallback on the planner's host after the link died\n" + a.logs()
    took = fb["t"] - lost
    print(f"100 % loss: fallback after {took:.2f} s ({fb['reason']})")
    # The peer polls every 50 ms: allow that on top of the bound.
    assert took <= STATE_TIMEOUT + PERIOD + 0.06, f"fallback {took:.2f} s after the link died"
    time.sleep(3.0)

    # The link returns: normal decisions reach the traffic node's host within 3 s.
    drain(at_b)
    set_udp_loss((a, b), 0)
    back = time.monotonic()
    normal = at_b.wait_for(lambda d: d.get("topic") == "status" and not d["fallback"] and d["t"] > back, 20.0)
    returned = normal["t"] - back if normal else None
    # The planner's own return (it needs the states from B, over the link as well).
    at_a_normal = at_a.wait_for(lambda d: d.get("topic") == "status" and not d["fallback"] and d["t"] > back, 1.0)
    returned_a = at_a_normal["t"] - back if at_a_normal else None
    print(f"link back: normal decisions at the planner's host after {returned_a} s, "
          f"at the traffic node's host after {returned} s")

    assert returned is not None and returned <= 3.0, f"normal decisions at B {returned} s after the link returned"
    assert returned_a is not None and returned_a <= 3.0, f"normal decisions at A {returned_a} s after the link returned"


OUTAGE = 16.0  # s: longer than Cyclone's default 10 s participant lease (+ RustDDS's 2 s check)
KNOWN_LIMIT = (
    "known limit (RustDDS 0.15.1): after a link outage longer than a Cyclone peer's lease "
    "(10 s by default) the planner's participant drops it and does not re-discover it: Cyclone "
    "re-announces its participant with the same SPDP sample (sequence number 1), which RustDDS's "
    "cache discards as a duplicate (docs/known-issues.md)")


def test_outage_longer_than_a_cyclone_lease(two_hosts, bin_dir):
    """The upstream reproduction: a Cyclone DDS peer with its default configuration (what
    rmw_cyclonedds_cpp nodes use) publishes the ego state and the traffic on host B; the
    planner on host A plans with them. The link dies for OUTAGE seconds and returns.
    Asserted: the planner warns that it dropped the peer (its lease expired). Then, if the
    planner plans normally again within 3 s (as it does with pgame's traffic node, a RustDDS
    participant, in the test above), the limit is gone and this test fails so that the
    docs/known-issues.md is updated; while it stays in its fallback, an expected failure."""
    a, b = two_hosts
    planner = start_planner(a, bin_dir, "--params-file", REPO / "params" / "planner.yaml",
                            "-p", f"scenario:={SCENARIO}")
    driver = b.popen([sys.executable, HERE / "reliability_peer.py", "drive"])  # Cyclone defaults
    at_b = Lines(driver)
    assert at_b.wait_for(lambda d: d.get("ready"), 20), b.logs()
    at_a = watch(a)
    assert at_a.wait_for(lambda d: d.get("topic") == "status" and not d["fallback"], 30), a.logs() + b.logs()

    set_udp_loss((a, b), 10)
    assert at_a.wait_for(lambda d: d.get("topic") == "status" and d["fallback"], 5.0), "no fallback in the outage"
    time.sleep(OUTAGE)
    drain(at_a)
    set_udp_loss((a, b), 0)
    back = time.monotonic()
    normal = at_a.wait_for(lambda d: d.get("topic") == "status" and not d["fallback"] and d["t"] > back, 15.0)
    took = normal["t"] - back if normal else None
    print(f"after a {OUTAGE:.0f} s outage: normal decisions at the planner's host after {took} s (waited 15 s)")

    planner.err_file.seek(0)
    warned = [l for l in planner.err_file.read().splitlines() if "Eclipse Cyclone DDS" in l and "dropped" in l]
    assert warned, "the planner did not warn that it dropped the Cyclone peer\n" + a.logs()
    print(warned[0])
    if took is None or took > 3.0:
        pytest.xfail(KNOWN_LIMIT + f"; normal decisions {took} s after the link returned")
    pytest.fail(f"normal decisions {took:.2f} s after the link returned: the known limit is gone, "
                "update docs/known-issues.md and this test")
