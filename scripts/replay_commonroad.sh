#!/usr/bin/env bash
# Drives the planning problem of every CommonRoad scenario with recorded trajectories in
# tests/data/commonroad through its recorded traffic, with the planner and with the IDM/MOBIL
# baseline, and tabulates result.json into OUT/table.md.
#   scripts/replay_commonroad.sh [PGAME_BIN] [OUT]
# PGAME_BIN defaults to target/release/pgame, OUT to results/replay_commonroad.
set -euo pipefail
cd "$(dirname "$0")/.."
bin="${1:-target/release/pgame}"
out="${2:-results/replay_commonroad}"
mkdir -p "$out"
scenarios=(USA_US101-3_3_T-1 USA_US101-4_1_T-1 USA_Lanker-1_1_T-1 USA_Peach-4_8_T-1
  DEU_A9-3_1_T-1 ARG_Carcarana-4_5_T-1 FRA_Anglet-1_1_T-1)
for s in "${scenarios[@]}"; do
  for ego in planner idm-mobil; do
    "$bin" replay "tests/data/commonroad/$s.xml" --ego "$ego" --no-figures --out "$out/$s/$ego" \
      | tee -a "$out/stdout.txt"
    rm -f "$out/$s/$ego/log.csv"
  done
done
python3 - "$out" "${scenarios[@]}" <<'PY'
import json, sys
out, names = sys.argv[1], sys.argv[2:]
rows = ["| scenario | ego | replayed / left out | corridor lanes, fit (m) | collisions (ego at fault) | off road | goal | mean speed (m/s) | hard brakes (minimal-risk) |",
        "|---|---|---|---|---|---|---|---|---|"]
for n in names:
    for ego in ["planner", "idm-mobil"]:
        r = json.load(open(f"{out}/{n}/{ego}/result.json"))
        goal = f"{r['goal_time']:.2f} s" if r["goal_reached"] else "not reached"
        rows.append(f"| {n} | {r['ego']} | {r['replayed_vehicles']} / {len(r['left_out'])} | "
                    f"{r['corridor_lanes']}, {r['corridor_fit_error']:.2f} | {r['collision_count']} "
                    f"({r['ego_at_fault_collisions']}) | {'yes' if r['off_road'] else 'no'} | {goal} | "
                    f"{r['ego_mean_speed']:.2f} | {r['hard_brakes']} ({r['hard_brakes_minimal_risk']}) |")
open(f"{out}/table.md", "w").write("\n".join(rows) + "\n")
print("\n".join(rows))
PY
