#!/usr/bin/env bash
# The replay page's size and frame rate (docs/performance.md, "The 3D
# replay"): a 20 s drop sampled every 10 ms (thesis droptest_lisp, one run)
# and a 10-run overlay (studies/drop_height, runs 0-9), each played 3 times
# for 5 s in headless Chromium at 1280x900. Needs the build (make build) and
# scripts/bootstrap.sh's chromium and viewer/node_modules.
#   bench/viewer_fps.sh [ROUNDS] [SECONDS]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${AQUASIM_BUILD_DIR:-$root/build}"
python="$("$root/scripts/find-python.sh")"
rounds="${1:-3}"
seconds="${2:-5}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$build/src/aquasim" run "$root/experiments/thesis/droptest_lisp.yaml" -o "$work/drop.h5" -q
"$build/src/aquasim" run "$root/experiments/studies/drop_height.yaml" -o "$work/heights.h5" -q
"$python" "$root/analysis/view.py" "$work/drop.h5" -o "$work/drop.html"
"$python" "$root/analysis/view.py" "$work/heights.h5" --runs 0-9 -o "$work/overlay.html"
node "$root/bench/viewer_fps.mjs" --rounds "$rounds" --seconds "$seconds" "$work/drop.html" \
  > "$work/drop.jsonl"
node "$root/bench/viewer_fps.mjs" --rounds "$rounds" --seconds "$seconds" --layout overlay \
  "$work/overlay.html" > "$work/overlay.jsonl"
"$python" - "$work" <<'PY'
import json, os, statistics, sys
work = sys.argv[1]
print(f"{'page':<28} {'size MB':>8} {'ready ms':>8} {'frames/s':>20} {'median ms':>10} {'p95 ms':>8}")
for name, label in (("drop", "20 s drop, 10 ms samples"), ("overlay", "10-run overlay")):
    rows = [json.loads(line) for line in open(os.path.join(work, f"{name}.jsonl"))]
    fps = sorted(r["fps"] for r in rows)
    size = os.path.getsize(os.path.join(work, f"{name}.html")) / 1e6
    print(f"{label:<28} {size:>8.2f} {statistics.median(r['ready_ms'] for r in rows):>8.0f} "
          f"{statistics.median(fps):>8.1f} ({fps[0]:.1f}-{fps[-1]:.1f}) "
          f"{statistics.median(r['median_frame_ms'] for r in rows):>10.1f} "
          f"{statistics.median(r['p95_frame_ms'] for r in rows):>8.1f}")
PY
