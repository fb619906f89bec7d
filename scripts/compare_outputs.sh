#!/usr/bin/env bash
# Compares what two `pgame` binaries write, for a change that must not change behaviour:
#   bash scripts/compare_outputs.sh BEFORE_BIN AFTER_BIN [OUT_DIR]
# Runs, with each binary, `pgame simulate --reproducible --no-figures` on every scenario of
# params/scenarios/ with three ego plants (the lane driver; the command plant; the command
# plant with 0.1 s latency and another wheelbase), and small runs of Tables I-III and the
# highway study; then compares every output file. Wall-clock fields (decision and solve
# times, timing.json) and the binaries' names in a study's manifest.json (commit, command)
# are left out of the comparison; everything else must be equal.
# Prints one line per differing file and exits 1 if there is any.
set -euo pipefail
cd "$(dirname "$0")/.."
before=$(realpath "$1")
after=$(realpath "$2")
out=${3:-$(mktemp -d)}
mkdir -p "$out"

run() {
  local bin=$1 dir=$2
  mkdir -p "$dir"
  for f in params/scenarios/*.yaml; do
    local n
    n=$(basename "$f" .yaml)
    # intersection_envelope*.yaml are envelope parameters for `pgame study --envelope`.
    case $n in intersection_envelope*) continue ;; esac
    local i=0
    for plant in "--ego-plant lane-driver" "--ego-plant command" \
      "--ego-plant command --command-latency 0.1 --vehicle-lf 1.2 --vehicle-lr 1.6"; do
      # shellcheck disable=SC2086
      "$bin" simulate --scenario "$f" --out "$dir/sim/$n.$i" --reproducible --no-figures $plant \
        > "$dir/sim/$n.$i.stdout" 2>&1 || echo "exit $?" >> "$dir/sim/$n.$i.stdout"
      i=$((i + 1))
    done
  done
  "$bin" study --table 1 --episodes 30 --jobs 1 --out "$dir/t1" > /dev/null
  "$bin" study --table 2 --episodes 40 --jobs 1 --out "$dir/t2" > /dev/null
  "$bin" study --table 3 --episodes 40 --jobs 1 --out "$dir/t3" > /dev/null
  "$bin" study --table 1 --envelope params/scenarios/intersection_envelope.yaml --episodes 40 \
    --first 5000 --jobs 1 --out "$dir/t1_envelope" > /dev/null
  "$bin" study --highway --density 1800 --episodes 6 --duration 30 --jobs 1 --out "$dir/hw" \
    > /dev/null
}

mkdir -p "$out/before/sim" "$out/after/sim"
run "$before" "$out/before"
run "$after" "$out/after"

python3 - "$out/before" "$out/after" <<'PY'
import csv, json, os, re, sys

TIMED = re.compile(r"(decision|_ms|elapsed|wall|solve_time|started|finished)", re.I)
a_root, b_root = sys.argv[1], sys.argv[2]


def strip_json(x):
    if isinstance(x, dict):
        return {k: strip_json(v) for k, v in x.items() if not TIMED.search(k)}
    if isinstance(x, list):
        return [strip_json(v) for v in x]
    return x


def load(path):
    if path.endswith("timing.json"):
        return None
    if path.endswith(".json"):
        data = strip_json(json.load(open(path)))
        if path.endswith("manifest.json"):
            # A study's manifest names the binary (its path, its commit): they differ by design.
            for key in ("commit", "command"):
                data.pop(key, None)
        return data
    if path.endswith(".csv"):
        rows = list(csv.reader(open(path)))
        if not rows:
            return rows
        keep = [i for i, h in enumerate(rows[0]) if not TIMED.search(h)]
        return [[r[i] for i in keep if i < len(r)] for r in rows]
    text = open(path, errors="replace").read()
    # Printed decision times: "decision ms median 0.53 max 0.72", "0.077/0.176 ms".
    text = re.sub(r"decision ms median [0-9.]+ max [0-9.]+", "T", text)
    text = re.sub(r"[0-9]+\.[0-9]+ ?/ ?[0-9]+\.[0-9]+( ms)?", "T", text)
    return text


diffs = 0
files = 0
for root, _, names in os.walk(a_root):
    for name in sorted(names):
        pa = os.path.join(root, name)
        rel = os.path.relpath(pa, a_root)
        pb = os.path.join(b_root, rel)
        files += 1
        if not os.path.exists(pb):
            print(f"only before: {rel}")
            diffs += 1
        elif load(pa) != load(pb):
            print(f"differs: {rel}")
            diffs += 1
for root, _, names in os.walk(b_root):
    for name in names:
        rel = os.path.relpath(os.path.join(root, name), b_root)
        if not os.path.exists(os.path.join(a_root, rel)):
            print(f"only after: {rel}")
            diffs += 1
print(f"{files} files compared, {diffs} differ")
sys.exit(1 if diffs else 0)
PY
