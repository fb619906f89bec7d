#!/usr/bin/env bash
# Closed-loop demo without any ROS installation: pgame_planner and pgame_traffic as two
# processes talking ROS 2 over DDS on this machine, running the default scenario
# (lane-change scenario 1) in sim time, with a live one-line status and a final summary.
#   bash launch_scripts/demo.sh [SCENARIO] [SPEEDUP]
# Uses ROS_DOMAIN_ID (default 42) so it does not disturb other ROS 2 systems on domain 0.
set -euo pipefail
cd "$(dirname "$0")/.."
SCENARIO="${1:-params/scenarios/lane_change_1.yaml}"
SPEEDUP="${2:-2}"
BIN="${PGAME_BIN_DIR:-}"
if [ -z "$BIN" ]; then
  # Only what the demo runs: the two nodes and a lean `pgame` (with `topic`), without the
  # studies' and figures' dependencies (candle, clarabel, plotters, rayon). The full CLI:
  # cargo build --release --locked --bins.
  # RustDDS and ros2-client with pgame's patches (patches/), then the build.
  bash scripts/patch-crates.sh
  cargo build --release --locked --no-default-features --features ros --bins >&2
  BIN="${CARGO_TARGET_DIR:-target}/release"
fi
export ROS_DOMAIN_ID="${ROS_DOMAIN_ID:-42}"
OUT="$(mktemp -d)"
cleanup() { kill -TERM ${PLANNER:-} ${ECHO:-} 2>/dev/null || true; wait 2>/dev/null || true; }
trap cleanup EXIT
mkfifo "$OUT/status.fifo"
# Under supervision: an abnormal end (the memory ceiling stopping a runaway allocation in
# the DDS library, see docs/known-issues.md) restarts the planner.
bash launch_scripts/supervise.sh "$BIN/pgame_planner" --ros-args --params-file params/planner.yaml \
  -p use_sim_time:=true -p scenario:="$SCENARIO" 2>"$OUT/planner.log" &
PLANNER=$!
"$BIN/pgame" topic echo /planner/status --json >"$OUT/status.fifo" 2>/dev/null &
ECHO=$!
python3 launch_scripts/status_line.py <"$OUT/status.fifo" &
LINE=$!
echo "pgame demo: $SCENARIO at ${SPEEDUP}x, ROS_DOMAIN_ID=$ROS_DOMAIN_ID (logs in $OUT)"
"$BIN/pgame_traffic" --ros-args --params-file params/traffic.yaml \
  -p scenario:="$SCENARIO" -p speedup:="$SPEEDUP" -p summary_dir:="$OUT" 2>"$OUT/traffic.log"
kill -TERM "$PLANNER" 2>/dev/null || true  # the supervisor passes it on to the planner
kill -TERM "$ECHO" 2>/dev/null || true  # background jobs ignore SIGINT
wait "$LINE" 2>/dev/null || true
wait 2>/dev/null || true
trap - EXIT
python3 - "$OUT/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
changes = ", ".join(f"{c['from_lane']}->{c['to_lane']} at {c['time']:.2f} s" for c in s["ego_lane_changes"]) or "none"
print(f"summary: {s['duration']:.1f} s simulated, {s['collision_count']} collision(s), "
      f"ego mean speed {s['ego_mean_speed']:.2f} m/s, final speed {s['ego_final_speed']:.2f} m/s, "
      f"final lane {s['ego_final_lane']}, lane changes: {changes}")
PY
