"""Independent peer for parameter ranges (PyPI cyclonedds, the rmw_cyclonedds_cpp
mapping): for each node given, lists and describes every parameter, then tries, for each
range a descriptor announces, a value just outside each end (and, for strings with a stated
length limit, one byte too long), and reads the values back. Prints one JSON line.
"""

import json
import math
import sys

import pgame_dds as p
import rcl_params as rp

INT_MAX = 2**63 - 1


def outside(d):
    """Values just outside the descriptor's range (typed as the parameter is)."""
    out = []
    for lo, hi, _ in d["floating_point_range"]:
        open_from = d["additional_constraints"].startswith("in (")
        out.append(float(lo) if open_from else float(lo) - max(1e-3, abs(lo) * 0.01))
        out.append(float(hi) + max(1e-3, abs(hi) * 0.01))
        out.append(math.nan)
    for lo, hi, _ in d["integer_range"]:
        out.append(int(lo) - 1)
        if hi < INT_MAX:
            out.append(int(hi) + 1)
    c = d["additional_constraints"]
    if d["type"] == 4 and "at most " in c:
        n = int(c.split("at most ")[1].split(" ")[0])
        out.append("a" * (n + 1))
    return out


def main():
    peer = p.Peer()
    result = {}
    for node in sys.argv[1:]:
        c = rp.ParamClient(peer, node)
        names = c.list()
        if isinstance(names, dict):
            result[node] = names
            continue
        desc = c.describe(names)
        before = c.get(names)
        # One set_parameters request: each write is judged on its own (one result each).
        writes = [(d["name"], v) for d in desc for v in outside(d)]
        r = c.set(writes)
        if isinstance(r, dict):
            result[node] = r
            continue
        tries = [dict(name=n, value=repr(v), result=x) for (n, v), x in zip(writes, r)]
        result[node] = dict(describe=desc, tries=tries, before=before, after=c.get(names))
    print(json.dumps(result))


main()
