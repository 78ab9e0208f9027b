#!/usr/bin/env bash
# aquasim's command line against its peers (MuJoCo drops, SciPy Figure
# 6.5b), interleaved, with the ratios of docs/performance.md "Against the
# peers". Installs the peers' Debian packages (libmujoco-dev, python3-scipy)
# through the bootstrap, builds the MuJoCo peer next to the build, runs
# bench/compare_peers.py with a Python that has h5py.
# Usage: bench/compare_peers.sh [BUILD_DIR] [--rounds N]   (default build, 3 rounds)
set -euo pipefail
cd "$(dirname "$0")/.."
build=build
if [ $# -gt 0 ] && [ "${1#--}" = "$1" ]; then build=$1; shift; fi
AQUASIM_EXTRA_PACKAGES="libmujoco-dev python3-scipy" scripts/bootstrap.sh
if [ ! -x "$build/src/aquasim" ]; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release
  cmake --build "$build" -j"$(nproc)" --target aquasim
fi
mkdir -p "$build/bench/peers"
peer=$build/bench/peers/mujoco_drops
if [ ! -x "$peer" ] || [ bench/peers/mujoco_drops.c -nt "$peer" ]; then
  cc -O2 -Wall -Wextra -Wpedantic bench/peers/mujoco_drops.c -o "$peer" -lmujoco -lm
fi
python=$(scripts/find-python.sh)
exec "$python" bench/compare_peers.py --aquasim "$build/src/aquasim" --mujoco "$peer" --scipy "$@"
