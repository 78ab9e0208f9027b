#!/bin/bash
# Submits a sweep to Slurm as an array of N shard tasks plus a merge job
# that runs after them (afterany: the merge itself reports missing runs).
#
#   scripts/slurm/submit.sh EXPERIMENT N OUTDIR MERGED.h5 [aquasim run options]
#
# Extra sbatch options (partition, time, memory, account, cores a task, log
# files) go in SBATCH_OPTIONS, e.g.
#   SBATCH_OPTIONS="--partition=short --time=01:00:00 --mem=2G --cpus-per-task=4 \
#     --output=logs/%x-%A_%a.out" scripts/slurm/submit.sh ...
# The merge job takes SBATCH_MERGE_OPTIONS instead when set (it runs on one
# core, and its time and memory are not a task's), else SBATCH_OPTIONS.
# A task asking for more cores than any node of the partition has is refused
# here (it would pend forever).
set -euo pipefail
if [[ $# -lt 4 ]]; then
  echo "usage: $0 EXPERIMENT N OUTDIR MERGED.h5 [aquasim run options]" >&2
  exit 2
fi
experiment=$1
shards=$2
outdir=$3
merged=$4
shift 4
if ! [[ $shards =~ ^[1-9][0-9]*$ ]]; then
  echo "N must be a positive whole number, not '$shards'" >&2
  exit 2
fi
here=$(cd "$(dirname "$0")" && pwd)
# Cores a task asks for (SBATCH_OPTIONS' --cpus-per-task / -c, else the
# shard script's 1) against the largest node of the partition: more than any
# node has would pend forever (Reason=PartitionConfig) with no word to you.
cpus=1
read -r -a sbatch_options <<< "${SBATCH_OPTIONS:-}"
partition=()
for ((i = 0; i < ${#sbatch_options[@]}; i++)); do
  option=${sbatch_options[i]}
  case $option in
    --cpus-per-task=*) cpus=${option#*=} ;;
    -c|--cpus-per-task) cpus=${sbatch_options[i + 1]:-1} ;;
    -c*) cpus=${option#-c} ;;
    --partition=*) partition=(--partition "${option#*=}") ;;
    -p|--partition) partition=(--partition "${sbatch_options[i + 1]:-}") ;;
  esac
done
if most=$(sinfo -h "${partition[@]}" -o %c 2>/dev/null | sort -n | tail -1) && [[ -n $most ]]; then
  if ((cpus > most)); then
    echo "each task asks for $cpus cores (--cpus-per-task), but the largest node of the" \
         "partition has $most: the tasks would never start; lower --cpus-per-task in" \
         "SBATCH_OPTIONS" >&2
    exit 2
  fi
fi
# shellcheck disable=SC2086
array=$(sbatch --parsable ${SBATCH_OPTIONS:-} --array="1-$shards" \
  "$here/aquasim-shard.sbatch" "$experiment" "$outdir" "$@")
array=${array%%;*}
# shellcheck disable=SC2086
merge=$(sbatch --parsable ${SBATCH_MERGE_OPTIONS-${SBATCH_OPTIONS:-}} --dependency="afterany:$array" \
  "$here/aquasim-merge.sbatch" "$outdir" "$merged")
echo "shards: job $array ($shards tasks) -> $outdir; merge: job ${merge%%;*} -> $merged"
