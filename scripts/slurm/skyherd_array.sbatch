#!/bin/bash
# One shard of a skyherd sweep per task of a Slurm job array (docs/slurm.md).
#
#   sbatch --array=0-7 scripts/slurm/skyherd_array.sbatch SWEEP.yaml OUT
#
# Task I of an array of N runs the runs with index % N == I (skyherd batch
# --shard-from-slurm reads SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT) into
# OUT/shard-I; `skyherd merge OUT/shard-* --out OUT` then combines them
# (scripts/slurm/submit_sweep.sh submits both, the merge after the array).
# A task that is stopped (time limit, preemption, node failure) resumes where
# it stopped when run again: resubmit the same array.
#
# Environment: SKYHERD_BIN (default: skyherd on PATH); SKYHERD_JOBS runs at
# once in the task (default: SLURM_CPUS_PER_TASK, else 1).
#SBATCH --job-name=skyherd-shard
#SBATCH --cpus-per-task=1
#SBATCH --output=skyherd-shard-%A_%a.out
set -euo pipefail
if [ $# -ne 2 ]; then
  echo "usage: sbatch --array=0-N-1 $0 SWEEP.yaml OUT" >&2
  exit 2
fi
sweep=$1
out=$2
bin=${SKYHERD_BIN:-skyherd}
jobs=${SKYHERD_JOBS:-${SLURM_CPUS_PER_TASK:-1}}
: "${SLURM_ARRAY_TASK_ID:?not an array task: submit with sbatch --array=0-N-1}"
echo "skyherd shard: task ${SLURM_ARRAY_TASK_ID} of ${SLURM_ARRAY_TASK_COUNT:-?} on $(hostname), -j ${jobs}"
exec "$bin" batch "$sweep" --out "$out/shard-${SLURM_ARRAY_TASK_ID}" --shard-from-slurm -j "$jobs" --no-plots
