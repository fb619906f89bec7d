#!/bin/bash
# A pgame table study as a Slurm job array: one task per shard (SLURM_ARRAY_TASK_ID ->
# --shard I/N, N the array's size), each writing $STUDY_OUT/shard-I. A requeued (preempted)
# task resumes its shard from the shard's episodes.csv. Submit it from the repository root
# with pgame on PATH (or PGAME=target/release/pgame), then the merge step after it:
#
#   export STUDY_OUT=$PWD/study-table1-envelope PGAME=$PWD/target/release/pgame
#   jid=$(sbatch --parsable deploy/slurm/study.sbatch)
#   sbatch --dependency=afterok:$jid deploy/slurm/merge.sbatch
#
# Arguments after the script name replace the study's (default: Table I's envelope columns
# on situations 10000..109999, seed 1), e.g.
#   sbatch deploy/slurm/study.sbatch --table 1 --methods finite_pfo_rss --first 0 --episodes 20000
#SBATCH --job-name=pgame-study
#SBATCH --array=0-7
#SBATCH --cpus-per-task=2
#SBATCH --mem=2G
#SBATCH --time=04:00:00
#SBATCH --requeue
#SBATCH --output=pgame-study-%A_%a.out
set -euo pipefail
cd "${SLURM_SUBMIT_DIR:-.}"
: "${STUDY_OUT:=$PWD/study-out}"
export STUDY_OUT
if [ $# -eq 0 ]; then
  set -- --table 1 --methods finite_pfo_rss,continuous_pfo_rss \
    --envelope params/scenarios/intersection_envelope.yaml \
    --first 10000 --episodes 100000 --seed 1
fi
exec deploy/run-shard.sh "$@" --jobs "${SLURM_CPUS_PER_TASK:-2}"
