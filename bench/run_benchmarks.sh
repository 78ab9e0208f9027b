#!/usr/bin/env bash
# Runs aquasim's benchmarks and prints the numbers recorded in
# docs/performance.md: single-run cost (Google Benchmark), sweep throughput of
# a 1 000-run gain grid at -j 1 and -j 2 (runs/s, parallel efficiency, bytes
# written, MB/s), peak RSS at 100 and 10 000 runs, the drop test and the
# walking servo robot (one run, and a 100-run gait study at -j 1 and -j 2).
# Usage: bench/run_benchmarks.sh [BUILD_DIR]   (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
aquasim=$build/src/aquasim
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

echo "== machine"
echo "$(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
echo
echo "== single run (Figure 6.5b, Euler 1 ms, 60 s simulated)"
# This VM's speed drifts: 10 repetitions, reporting the median and the minimum.
"$build/bench/aquasim_bench" --benchmark_repetitions=10 --benchmark_report_aggregates_only=true \
  --benchmark_min_time=0.3 --benchmark_enable_random_interleaving=true \
  --benchmark_filter='Fig65b' 2>/dev/null | grep -E 'median|Benchmark'
"$build/bench/aquasim_bench" --benchmark_repetitions=10 --benchmark_min_time=0.3 \
  --benchmark_filter='Fig65b' 2>/dev/null | grep -E '^BM_' | grep -v -E 'mean|median|stddev|cv' |
  awk '{name=$1; t=$2; if (!(name in min) || t < min[name]) min[name]=t} END {for (n in min) print n, "minimum", min[n], "ms"}'
"$build/bench/aquasim_bench" --benchmark_filter='WriteRun' 2>/dev/null | grep -E '^BM_' 
echo
measure() {  # measure LABEL ARGS...: wall s, peak RSS kB
  local label=$1; shift
  /usr/bin/time -f "%e %M" -o "$out/time" "$aquasim" "$@" -q
  read -r wall rss < "$out/time"
  echo "$label $wall $rss"
}
echo "== sweep throughput: 1000-run gain grid"
for jobs in 1 2; do
  read -r _ wall rss < <(measure j$jobs run bench/gain_grid.yaml -o "$out/grid.h5" -j $jobs)
  bytes=$(stat -c %s "$out/grid.h5")
  echo "-j $jobs: wall $wall s, $(awk "BEGIN{printf \"%.1f\", 1000/$wall}") runs/s," \
       "file $bytes bytes ($(awk "BEGIN{printf \"%.1f\", $bytes/1e6/$wall}") MB/s), peak RSS $rss kB"
  eval "wall_$jobs=$wall"
done
echo "parallel efficiency at 2 threads: $(awk "BEGIN{printf \"%.0f\", 100*$wall_1/(2*$wall_2)}") %"
raw=$((1000 * 11 * 6001 * 8))
echo "raw signal bytes: $raw (compression ratio $(awk "BEGIN{printf \"%.2f\", $raw/$bytes}"))"
echo
echo "== peak memory against the number of runs (one signal, 0.1 s)"
for n in 10 100; do
  cat > "$out/mem_$n.yaml" <<YAML
extends: $PWD/bench/memory_grid.yaml
sweep:
  grid:
    model.driver.error_gain: {linspace: [100, 250, $n]}
    model.driver.velocity_gain: {linspace: [2, 12, $n]}
YAML
  read -r _ wall rss < <(measure n$n run "$out/mem_$n.yaml" -o "$out/mem.h5" -j 2)
  echo "$((n * n)) runs: wall $wall s, peak RSS $rss kB, file $(stat -c %s "$out/mem.h5") bytes"
done

echo
echo "== hexapod drop test (single thread) and a 1000-run drop-height study"
"$build/bench/aquasim_bench" --benchmark_filter='DropTest' --benchmark_repetitions=5 \
  --benchmark_report_aggregates_only=true 2>/dev/null | grep -E 'median'
for jobs in 1 2; do
  read -r _ wall rss < <(measure dh$jobs run bench/drop_height_1000.yaml -o "$out/dh.h5" -j $jobs)
  echo "-j $jobs: wall $wall s, $(awk "BEGIN{printf \"%.0f\", 1000/$wall}") runs/s, peak RSS $rss kB, file $(stat -c %s "$out/dh.h5") bytes"
done

echo
echo "== the servo robot walking (single thread) and a 100-run gait study"
"$build/bench/aquasim_bench" --benchmark_filter='BM_Walk' --benchmark_repetitions=5 \
  --benchmark_report_aggregates_only=true 2>/dev/null | grep -E 'median'
for jobs in 1 2; do
  read -r _ wall rss < <(measure walk$jobs run bench/walking/gait_study_100.yaml -o "$out/walk.h5" -j $jobs)
  echo "-j $jobs: wall $wall s, $(awk "BEGIN{printf \"%.1f\", 100/$wall}") runs/s, peak RSS $rss kB"
  eval "walk_$jobs=$wall"
done
echo "parallel efficiency at 2 threads: $(awk "BEGIN{printf \"%.0f\", 100*$walk_1/(2*$walk_2)}") %"
