#!/usr/bin/env python3
"""Compares two runs of one table study situation by situation (e.g. the paper's intersection
drawn and as a lane graph): per column, the collisions and mean speeds of each, how many
situations end the same (bit for bit, and within 0.01 m/s), the collisions only one run has,
and the mean paired difference of the ego's mean speed with its standard error.

    python3 scripts/compare_tables.py A_DIR B_DIR [--names A,B]

Each DIR is a `pgame study --table N` output (table.json and episodes.csv, or
episodes.csv.gz). Standard library only; prints markdown.
"""

import csv
import gzip
import json
import math
import os
import sys


def episodes(d):
    path = os.path.join(d, "episodes.csv")
    f = open(path, newline="") if os.path.exists(path) else gzip.open(path + ".gz", "rt", newline="")
    with f:
        return {(r["method"], r["surrounding"], int(r["situation"])): r for r in csv.DictReader(f)}


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--names")]
    names = "A,B"
    for a in sys.argv[1:]:
        if a.startswith("--names="):
            names = a.split("=", 1)[1]
    if len(args) != 2:
        sys.exit(__doc__)
    na, nb = names.split(",")
    ta = json.load(open(os.path.join(args[0], "table.json")))
    tb = json.load(open(os.path.join(args[1], "table.json")))
    ea, eb = episodes(args[0]), episodes(args[1])
    print(f"| column | {na}: collisions (at fault), mean speed | {nb}: collisions (at fault), mean speed "
          f"| same outcome (bit for bit / speed within 0.01 m/s) | collision only {na} / only {nb} "
          f"| mean speed {nb} - {na}, m/s (SE) |")
    print("|---|---|---|---|---|---|")
    for a, b in zip(ta, tb):
        col = (a["method"], a["surrounding"])
        if col != (b["method"], b["surrounding"]):
            sys.exit(f"columns differ: {col} / {(b['method'], b['surrounding'])}")
        keys = [k for k in ea if k[:2] == col]
        missing = [k for k in keys if k not in eb]
        if missing:
            sys.exit(f"{col}: situation {missing[0][2]} only in {args[0]}")
        speed = lambda e, k: float(e[k]["ego_mean_speed"])
        same_outcome = lambda k: ea[k]["collision"] == eb[k]["collision"]
        exact = sum(1 for k in keys if same_outcome(k) and speed(ea, k) == speed(eb, k))
        near = sum(1 for k in keys if same_outcome(k) and abs(speed(ea, k) - speed(eb, k)) < 0.01)
        only_a = sum(1 for k in keys if ea[k]["collision"] == "true" and eb[k]["collision"] == "false")
        only_b = sum(1 for k in keys if ea[k]["collision"] == "false" and eb[k]["collision"] == "true")
        diffs = [speed(eb, k) - speed(ea, k) for k in keys]
        n = len(diffs)
        mu = sum(diffs) / n
        se = math.sqrt(sum((x - mu) ** 2 for x in diffs) / (n - 1) / n) if n > 1 else float("nan")
        print(f"| {col[0]} / {col[1]} | {a['collisions']} ({a['ego_at_fault_collisions']}), "
              f"{a['avg_ego_speed']:.3f} | {b['collisions']} ({b['ego_at_fault_collisions']}), "
              f"{b['avg_ego_speed']:.3f} | {exact} / {near} of {n} | {only_a} / {only_b} | "
              f"{mu:+.4f} ({se:.4f}) |")


if __name__ == "__main__":
    main()
