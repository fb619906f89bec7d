#!/usr/bin/env bash
# Soak: the two nodes in closed loop for SOAK_SIM_S of simulated time (default 7200 s = 2 h)
# in lockstep (sim time advances as fast as the planner answers: the "speed-up" is whatever
# the machine gives), sampling the resident set size of each node every SOAK_SAMPLE_S wall
# seconds. Reports, per node, the RSS growth in MB per hour of simulated time (least-squares
# slope over the samples after the first SOAK_WARMUP (default half) of the sim time, so that
# the allocator's and the DDS caches' warm-up do not count; first, last and max RSS are
# reported too) and the panics in the logs (0 expected). Not in CI.
#
#   bash scripts/soak.sh                       # 2 h of sim time
#   SOAK_SIM_S=600 bash scripts/soak.sh        # a shorter one
#
# The scenario is params/scenarios/highway_traffic.yaml (the ego game with the envelope among
# IDM/MOBIL cars and a truck) on a road 40 m per simulated second long (2 h: 288 km), so the
# whole run stays on it. Runs in a
# private network namespace (needs root, unshare/nsenter) so no other DDS traffic interferes.
# Needs release binaries (cargo build --release --bins) or PGAME_BIN_DIR. Exits 1 if a
# node panicked, died, or the traffic node did not finish its episode.
set -euo pipefail
cd "$(dirname "$0")/.."
sim_s="${SOAK_SIM_S:-7200}"
sample_s="${SOAK_SAMPLE_S:-10}"
warmup="${SOAK_WARMUP:-0.5}"
bin="${PGAME_BIN_DIR:-target/release}"
out="${SOAK_DIR:-$(mktemp -d /tmp/pgame-soak.XXXXXX)}"
mkdir -p "$out"
for b in pgame_planner pgame_traffic; do
  [ -x "$bin/$b" ] || { echo "soak: no $bin/$b (cargo build --release --bins)" >&2; exit 2; }
done
if [ "$(id -u)" -ne 0 ] && [ -z "${SOAK_IN_NS:-}" ]; then
  echo "soak: needs root for a private network namespace" >&2
  exit 2
fi
if [ -z "${SOAK_IN_NS:-}" ]; then
  # Re-run this script inside a fresh network namespace with only a multicast-capable lo.
  exec unshare -n -- env SOAK_IN_NS=1 SOAK_DIR="$out" bash -c \
    'ip link set lo up && ip link set lo multicast on && ip route add 224.0.0.0/4 dev lo && exec bash "$0"' "$0"
fi

scenario="$out/soak_scenario.yaml"
road_m=$(( ${sim_s%.*} * 40 + 3000 ))
sed -e 's/^duration: .*/duration: '"$sim_s"'/' \
    -e 's/{length: 3000.0, curvature: 0.0}/{length: '"$road_m"'.0, curvature: 0.0}/' \
    params/scenarios/highway_traffic.yaml > "$scenario"
grep -q "length: $road_m.0" "$scenario" || { echo "soak: could not lengthen the road" >&2; exit 2; }

export ROS_DOMAIN_ID="${ROS_DOMAIN_ID:-77}"
export RUST_LOG="${RUST_LOG:-warn}"
export RUST_BACKTRACE=1
"$bin/pgame_planner" --ros-args --params-file params/planner.yaml \
  -p use_sim_time:=true -p "scenario:=$scenario" 2> "$out/planner.log" > /dev/null &
planner=$!
"$bin/pgame_traffic" --ros-args --params-file params/traffic.yaml \
  -p "scenario:=$scenario" -p mode:=lockstep -p ego_plant:=command \
  -p command_timeout:=60.0 -p "summary_dir:=$out" 2> "$out/traffic.log" > /dev/null &
traffic=$!
cleanup() {
  kill -INT "$planner" "$traffic" 2>/dev/null || true
  sleep 1
  kill -KILL "$planner" "$traffic" 2>/dev/null || true
}
trap cleanup EXIT

rss_kb() { awk '/^VmRSS:/ {print $2}' "/proc/$1/status" 2>/dev/null || echo ""; }
# The traffic node's log.csv has one line per step: its last time column is the sim time.
sim_now() { tail -n 1 "$out/log.csv" 2>/dev/null | cut -d, -f1 | grep -E '^[0-9.]+$' || echo 0; }
echo "wall_s,sim_s,planner_rss_kb,traffic_rss_kb" > "$out/rss.csv"
start=$(date +%s)
while kill -0 "$traffic" 2>/dev/null; do
  p=$(rss_kb "$planner"); t=$(rss_kb "$traffic")
  [ -n "$t" ] || break
  echo "$(( $(date +%s) - start )),$(sim_now),${p:-0},$t" >> "$out/rss.csv"
  sleep "$sample_s"
done
traffic_rc=0
wait "$traffic" || traffic_rc=$?
planner_alive=1
kill -0 "$planner" 2>/dev/null || planner_alive=0
wall=$(( $(date +%s) - start ))

python3 - "$out" "$warmup" "$wall" "$traffic_rc" "$planner_alive" <<'EOF'
import csv, json, pathlib, sys
out, warmup, wall, rc, alive = pathlib.Path(sys.argv[1]), float(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5])
rows = [r for r in csv.DictReader(open(out / "rss.csv")) if float(r["sim_s"]) > 0]
def slope(xs, ys):
    n = len(xs); mx = sum(xs) / n; my = sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx > 0 else float("nan")
sim_end = float(rows[-1]["sim_s"]) if rows else 0.0
kept = [r for r in rows if float(r["sim_s"]) >= warmup * sim_end]
report = {"wall_s": wall, "sim_s": sim_end, "speedup": sim_end / wall if wall else None,
          "samples": len(kept), "traffic_exit": rc, "planner_alive_at_end": bool(alive)}
for node in ("planner", "traffic"):
    xs = [float(r["sim_s"]) / 3600 for r in kept]
    ys = [int(r[f"{node}_rss_kb"]) / 1024 for r in kept]
    w = [float(r["wall_s"]) / 3600 for r in kept]
    if len(kept) >= 3:
        report[node] = {"rss_first_mb": round(ys[0], 2), "rss_last_mb": round(ys[-1], 2),
                        "rss_max_mb": round(max(ys), 2),
                        "growth_mb_per_sim_h": round(slope(xs, ys), 3),
                        "growth_mb_per_wall_h": round(slope(w, ys), 3)}
    text = (out / f"{node}.log").read_text(errors="replace")
    report.setdefault(node, {})["panics"] = text.count("panicked")
summary = out / "summary.json"
report["episode_finished"] = summary.exists()
if summary.exists():
    s = json.loads(summary.read_text())
    report["episode"] = {k: s[k] for k in ("duration", "ego_mean_speed", "collisions") if k in s}
print(json.dumps(report, indent=1))
(out / "soak.json").write_text(json.dumps(report, indent=1))
bad = rc != 0 or not alive or not summary.exists() or any(report[n]["panics"] for n in ("planner", "traffic"))
sys.exit(1 if bad else 0)
EOF
