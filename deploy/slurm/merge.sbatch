#!/bin/bash
# The merge step of deploy/slurm/study.sbatch, submitted to run after the whole array:
#   sbatch --dependency=afterok:$jid deploy/slurm/merge.sbatch
# joins $STUDY_OUT/shard-* into $STUDY_OUT/merged.
#SBATCH --job-name=pgame-study-merge
#SBATCH --cpus-per-task=1
#SBATCH --mem=1G
#SBATCH --time=00:30:00
#SBATCH --output=pgame-study-merge-%j.out
set -euo pipefail
cd "${SLURM_SUBMIT_DIR:-.}"
: "${STUDY_OUT:=$PWD/study-out}"
exec "${PGAME:-pgame}" study merge "$STUDY_OUT"/shard-* --out "$STUDY_OUT/merged"
