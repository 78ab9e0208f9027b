#!/bin/bash
# Submits a sweep to Slurm as an array of N shard tasks plus a merge job
# that runs after them (afterany: the merge itself reports missing runs).
#
#   scripts/slurm/submit.sh EXPERIMENT N OUTDIR MERGED.h5 [aquasim run options]
#
# Extra sbatch options (partition, time, account) go in SBATCH_OPTIONS, e.g.
#   SBATCH_OPTIONS="--partition=short --time=01:00:00" scripts/slurm/submit.sh ...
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
# shellcheck disable=SC2086
array=$(sbatch --parsable ${SBATCH_OPTIONS:-} --array="1-$shards" \
  "$here/aquasim-shard.sbatch" "$experiment" "$outdir" "$@")
array=${array%%;*}
# shellcheck disable=SC2086
merge=$(sbatch --parsable ${SBATCH_OPTIONS:-} --dependency="afterany:$array" \
  "$here/aquasim-merge.sbatch" "$outdir" "$merged")
echo "shards: job $array ($shards tasks) -> $outdir; merge: job ${merge%%;*} -> $merged"
