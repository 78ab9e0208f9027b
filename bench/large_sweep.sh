#!/usr/bin/env bash
# Large sweeps (issue: scale out): for 10^3, 10^4 and 10^5 short runs of
# bench/large_sweep.yaml at -j 2, prints the time to expand and check the
# sweep (`validate`) and to plan it (`plan`), the run's wall time and peak
# RSS (checkpointed, the default, and --no-checkpoint), and the file's size
# against its raw data: the samples the runs recorded (8 bytes each), with
# compression on (level 1, the default), and against the [run, sample]
# array the file holds (shorter runs NaN-padded to the longest possible),
# with compression off. Numbers go to docs/performance.md.
# Usage: bench/large_sweep.sh [BUILD_DIR] [COUNTS...]   (default: build 1000 10000 100000)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
shift || true
counts=("$@")
[[ ${#counts[@]} -gt 0 ]] || counts=(1000 10000 100000)
aquasim=$build/src/aquasim
python=$(scripts/find-python.sh)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

timed() {  # timed FILE CMD...: wall seconds and peak RSS kB into FILE
  local file=$1; shift
  /usr/bin/time -f "%e %M" -o "$file" "$@" >/dev/null 2>&1 || [[ $? -eq 1 ]]
}
echo "runs | validate s | plan s | run -j2 s | runs/s | peak RSS MB | --no-checkpoint s, MB | file MB | raw MB | raw/file | file/array (compression 0)"
for n in "${counts[@]}"; do
  sweep=(bench/large_sweep.yaml --set "sweep.random.count=$n")
  timed "$out/validate" "$aquasim" validate "${sweep[@]}"
  timed "$out/plan" "$aquasim" plan "${sweep[@]}"
  timed "$out/run" "$aquasim" run "${sweep[@]}" -o "$out/on.h5" -j 2 -q
  timed "$out/nockpt" "$aquasim" run "${sweep[@]}" -o "$out/direct.h5" -j 2 -q --no-checkpoint
  timed "$out/run0" "$aquasim" run "${sweep[@]}" -o "$out/off.h5" -j 2 -q \
    --set output.compression=0
  read -r validate _ < "$out/validate"
  read -r plan _ < "$out/plan"
  read -r wall rss < "$out/run"
  read -r direct_wall direct_rss < "$out/nockpt"
  "$python" - "$out/on.h5" "$out/off.h5" "$n" "$validate" "$plan" "$wall" "$rss" \
    "$direct_wall" "$direct_rss" <<'PY'
import os, sys
import h5py
on, off, n, validate, plan, wall, rss, direct_wall, direct_rss = sys.argv[1:]
with h5py.File(on, "r") as f:
    raw = int(f["runs"]["samples"].sum()) * len(f["signals"]) * 8
    rectangle = len(f["runs"]) * len(f["time"]) * len(f["signals"]) * 8
size_on, size_off = os.path.getsize(on), os.path.getsize(off)
print(f"{int(n)} | {float(validate):.2f} | {float(plan):.2f} | {float(wall):.2f} | "
      f"{int(n) / float(wall):.0f} | {int(rss) / 1024:.1f} | "
      f"{float(direct_wall):.2f}, {int(direct_rss) / 1024:.1f} | {size_on / 1e6:.1f} | {raw / 1e6:.1f} | "
      f"{raw / size_on:.2f} | {size_off / rectangle:.3f}")
PY
  rm -f "$out"/*.h5
done
