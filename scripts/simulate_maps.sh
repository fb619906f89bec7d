#!/usr/bin/env bash
# `pgame simulate --map` on the maps written here and on public maps nobody here wrote
# (tests/data), SEEDS seeds each, with the planner and with the IDM/MOBIL baseline as the ego,
# 60 s at 20 vehicles/km/lane; tabulates summary.json into OUT/table.md (totals per map).
#   scripts/simulate_maps.sh [PGAME_BIN] [OUT] [SEEDS]
# PGAME_BIN defaults to target/release/pgame, OUT to results/simulate_maps, SEEDS to 5.
set -euo pipefail
cd "$(dirname "$0")/.."
bin="${1:-target/release/pgame}"
out="${2:-results/simulate_maps}"
seeds="${3:-5}"
mkdir -p "$out"
: > "$out/stdout.txt"
maps=(params/maps/paper_highway.osm params/maps/motorway_ramps.osm params/maps/t_junction.xml
  tests/data/commonroad/DEU_A9-3_1_T-1.xml tests/data/commonroad/USA_US101-3_3_T-1.xml
  tests/data/lanelet2/mapping_example.osm tests/data/lanelet2/autoware_intersection.osm
  tests/data/opendrive/Town01.xodr tests/data/opendrive/multi_intersections.xodr
  tests/data/opendrive/fabriksgatan_traffic_lights.xodr)
for m in "${maps[@]}"; do
  for ego in planner idm-mobil; do
    for seed in $(seq 1 "$seeds"); do
      d="$out/runs/$(basename "$m")/$ego/$seed"
      "$bin" simulate --map "$m" --ego "$ego" --seed "$seed" --duration 60 \
        --traffic-density 20 --no-figures --out "$d" | tee -a "$out/stdout.txt"
      rm -f "$d/log.csv"
    done
  done
done
python3 - "$out" "$seeds" "${maps[@]}" <<'PY'
import json, sys
out, seeds, maps = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
rows = [f"| map | ego | runs | route m (mean) | traffic | collisions (ego at fault) | ego off-map steps | traffic off-map steps | mean speed (m/s) | forks crossed | routes completed | hard brakes (minimal-risk) |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|"]
for m in maps:
    name = m.split("/")[-1]
    for ego in ["planner", "idm-mobil"]:
        rs = [json.load(open(f"{out}/runs/{name}/{ego}/{s}/summary.json")) for s in range(1, seeds + 1)]
        tot = lambda k: sum(r[k] for r in rs)
        rows.append(
            f"| {name} | {rs[0]['ego']} | {len(rs)} | {tot('route_length') / len(rs):.0f} | {tot('traffic_vehicles')} | "
            f"{tot('collision_count')} ({tot('ego_at_fault_collisions')}) | {tot('off_road_steps')} | "
            f"{tot('traffic_off_road_steps')} | {tot('ego_mean_speed') / len(rs):.2f} | {tot('junctions_crossed')} | "
            f"{sum(r['ego_route_completed'] for r in rs)} | {tot('hard_brakes')} ({tot('hard_brakes_minimal_risk')}) |")
open(f"{out}/table.md", "w").write("\n".join(rows) + "\n")
print("\n".join(rows))
PY
