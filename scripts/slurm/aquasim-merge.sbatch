#!/bin/bash
# The merge job after a shard array (submit it with --dependency=afterany on
# the array): joins OUTDIR/shard-*-of-N.h5 into MERGED. It checks that every
# run is there exactly once, so a failed or missing shard stops it with the
# runs it lacks named (rerun those tasks, then this job).
#
#   sbatch --dependency=afterany:JOBID scripts/slurm/aquasim-merge.sbatch OUTDIR MERGED
#SBATCH --job-name=aquasim-merge
#SBATCH --cpus-per-task=1
set -euo pipefail
if [[ $# -ne 2 ]]; then
  echo "usage: sbatch $0 OUTDIR MERGED.h5" >&2
  exit 2
fi
shopt -s nullglob
shards=("$1"/shard-*-of-*.h5)
if [[ ${#shards[@]} -eq 0 ]]; then
  echo "no shard files in $1" >&2
  exit 2
fi
exec "${AQUASIM:-aquasim}" merge "${shards[@]}" -o "$2"
