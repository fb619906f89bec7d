#!/usr/bin/env bash
# Runs a node and starts it again when it dies abnormally: an abort (the memory ceiling,
# PGAME_MEMORY_LIMIT_MB, stopping a runaway allocation inside the DDS library), a crash,
# or exit 70 (the DDS-liveness watchdog could not re-execute it). See docs/known-issues.md.
#   bash launch_scripts/supervise.sh pgame_planner --ros-args ...
# Exit 0 (the node finished) and 2 (bad arguments or parameters: a restart would fail
# the same way) end the loop; SIGINT/SIGTERM to this script stop the node (SIGTERM: the
# planner shuts down cleanly on it) and the loop. Started as a background job of another
# script, bash ignores SIGINT (and cannot trap it): stop it with SIGTERM then.
# Restarts at most SUPERVISE_MAX_RESTARTS times (default 100) after SUPERVISE_DELAY s
# (default 0.2).
set -u
delay="${SUPERVISE_DELAY:-0.2}"
max="${SUPERVISE_MAX_RESTARTS:-100}"
child=
stop() {
  [ -n "$child" ] && kill -TERM "$child" 2>/dev/null && wait "$child"
  exit 0
}
trap stop INT TERM
restarts=0
while :; do
  "$@" &
  child=$!
  wait "$child"
  rc=$?
  child=
  if [ "$rc" -eq 0 ] || [ "$rc" -eq 2 ]; then
    exit "$rc"
  fi
  if [ "$restarts" -ge "$max" ]; then
    echo "supervise: $1 exited with status $rc; $restarts restarts already, giving up" >&2
    exit "$rc"
  fi
  restarts=$((restarts + 1))
  echo "supervise: $1 exited with status $rc; restart $restarts in $delay s" >&2
  sleep "$delay"
done
