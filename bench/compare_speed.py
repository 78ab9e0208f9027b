#!/usr/bin/env python3
"""Side-by-side speed of two aquasim builds: runs both builds' benchmark
programs (bench/aquasim_bench) in alternation, round after round, so that
both see the same drifts of a shared machine, and reports per benchmark the
minimum time of each build and the change.

    bench/compare_speed.py OLD_BUILD_DIR NEW_BUILD_DIR [--rounds N] [--filter REGEX]

The default benchmarks are the single runs the model-restructuring work must
not slow down: Figure 6.5b with Euler and with CVODE (continuous controller
form), and the hexapod drop test (steps/s) with Euler and with CVODE. The
minimum of interleaved runs is the least noisy estimate of a program's own
cost on a machine whose speed drifts (docs/performance.md).
Exit code 0; the table goes to stdout.
"""
import argparse
import json
import os
import subprocess
import sys

DEFAULT_FILTER = ("BM_Fig65bRun$|BM_Fig65bContinuousCvode/1$|BM_DropTest/10000$|"
                  "BM_DropTestContinuousCvode/0/0$")


def run_once(build, pattern, min_time):
    program = os.path.join(build, "bench", "aquasim_bench")
    if not os.access(program, os.X_OK):
        sys.exit(f"compare_speed.py: no benchmark program {program} (configured with -DAQUASIM_BUILD_BENCHMARKS=OFF?)")
    out = subprocess.run([program, f"--benchmark_filter={pattern}",
                          f"--benchmark_min_time={min_time}", "--benchmark_format=json"],
                         stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, check=True)
    return {b["name"]: b["real_time"] for b in json.loads(out.stdout)["benchmarks"]}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("--rounds", type=int, default=7)
    parser.add_argument("--filter", default=DEFAULT_FILTER)
    parser.add_argument("--min-time", default="0.3")
    args = parser.parse_args()
    best = {"old": {}, "new": {}}
    for round_number in range(args.rounds):
        # Alternate which build goes first, so neither always runs warm.
        order = (("old", args.old), ("new", args.new))
        if round_number % 2:
            order = order[::-1]
        for label, build in order:
            for name, time in run_once(build, args.filter, args.min_time).items():
                best[label][name] = min(time, best[label].get(name, float("inf")))
    print(f"{'benchmark':40} {'old ms':>9} {'new ms':>9} {'change':>8}   "
          f"(minimum of {args.rounds} interleaved rounds)")
    for name, old in best["old"].items():
        new = best["new"].get(name)
        if new is None:
            continue
        print(f"{name:40} {old:9.3f} {new:9.3f} {100 * (new / old - 1):+7.1f} %")


if __name__ == "__main__":
    main()
