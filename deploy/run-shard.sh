#!/bin/sh
# One shard of a pgame table study, run by a cluster's job engine.
#
# The shard index comes from the engine: JOB_COMPLETION_INDEX (a Kubernetes Indexed Job) or
# SLURM_ARRAY_TASK_ID (a Slurm job array, indices from 0). The number of shards is SHARDS,
# else SLURM_ARRAY_TASK_COUNT. The shard writes $STUDY_OUT/shard-I; the arguments are those
# of `pgame study` (table, methods, --first/--episodes of the whole range, seed, jobs).
# Running a shard again (a retried or preempted task) resumes it from its episodes.csv.
# PGAME names the binary (default: pgame on PATH).
#
#   SHARDS=8 STUDY_OUT=/data/study JOB_COMPLETION_INDEX=3 deploy/run-shard.sh --table 1 ...
#   pgame study merge /data/study/shard-* --out /data/study/merged
set -eu
pgame="${PGAME:-pgame}"
if [ -z "${STUDY_OUT:-}" ]; then
  echo "run-shard.sh: set STUDY_OUT to the directory every shard writes below" >&2
  exit 2
fi
if [ -n "${JOB_COMPLETION_INDEX:-}" ]; then
  index="$JOB_COMPLETION_INDEX"
elif [ -n "${SLURM_ARRAY_TASK_ID:-}" ]; then
  index="$SLURM_ARRAY_TASK_ID"
else
  echo "run-shard.sh: neither JOB_COMPLETION_INDEX (Kubernetes) nor SLURM_ARRAY_TASK_ID (Slurm) is set" >&2
  exit 2
fi
shards="${SHARDS:-${SLURM_ARRAY_TASK_COUNT:-}}"
if [ -z "$shards" ]; then
  echo "run-shard.sh: set SHARDS to the number of shards (the Job's completions, the array's size)" >&2
  exit 2
fi
exec "$pgame" study "$@" --shard "$index/$shards" --out "$STUDY_OUT/shard-$index"
