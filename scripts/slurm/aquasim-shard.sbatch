#!/bin/bash
# One task of a Slurm job array: runs shard (task - first task + 1) of N,
# N = the array's task count, into OUTDIR/shard-K-of-N.h5. Checkpointed and
# --resume'd, so a requeued or preempted task continues where it stopped.
#
#   sbatch --array=1-8 scripts/slurm/aquasim-shard.sbatch EXPERIMENT OUTDIR [run options]
#
# The array must be a plain range (1-N or 0-(N-1)), no step or list.
# AQUASIM names the program (default: aquasim on PATH).
# One core a task by default (every node has one); ask for more with
# SBATCH_OPTIONS="--cpus-per-task=N" (submit.sh checks a node has them) and
# the task runs its shard on that many threads.
#SBATCH --job-name=aquasim-shard
#SBATCH --cpus-per-task=1
#SBATCH --requeue
set -euo pipefail
if [[ $# -lt 2 ]]; then
  echo "usage: sbatch --array=1-N $0 EXPERIMENT OUTDIR [aquasim run options]" >&2
  exit 2
fi
experiment=$1
outdir=$2
shift 2
task=${SLURM_ARRAY_TASK_ID:?not a Slurm array task (SLURM_ARRAY_TASK_ID unset)}
count=${SLURM_ARRAY_TASK_COUNT:?SLURM_ARRAY_TASK_COUNT unset}
first=${SLURM_ARRAY_TASK_MIN:-1}
shard=$((task - first + 1))
if ((shard < 1 || shard > count)); then
  echo "task $task is not in a plain array range of $count tasks from $first" >&2
  exit 2
fi
mkdir -p "$outdir"
exec "${AQUASIM:-aquasim}" run "$experiment" -o "$outdir/shard-$shard-of-$count.h5" \
  --shard "$shard/$count" --allow-empty-shard -j "${SLURM_CPUS_PER_TASK:-1}" --resume -q "$@"
