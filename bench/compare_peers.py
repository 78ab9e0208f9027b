#!/usr/bin/env python3
"""aquasim's command line against its peers, interleaved on one machine:
the 100-drop study (bench/peers/drops_*.yaml) against the same drops in
MuJoCo (bench/peers/mujoco_drops.c), and Figure 6.5b in the continuous
form (bench/peers/fig6_5b_continuous.yaml) against SciPy's solve_ivp
(bench/peers/scipy_fig6_5b.py). Each round runs every case once, in the
same order, so that every case sees the same drifts of a shared machine;
the table gives medians over the rounds, the ratios the issue's targets
are stated in, and the agreement checks (standing and lowest heights,
completion times) that make the comparison one of equal work.

    bench/compare_peers.py --aquasim build/src/aquasim --mujoco build/bench/peers/mujoco_drops
                           [--rounds 3] [--quick]

bench/compare_peers.sh builds the MuJoCo peer and calls this. Exit code 0,
or 1 when a peer disagrees with aquasim beyond the stated tolerances.
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

import h5py
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PEERS = os.path.join(ROOT, "bench", "peers")
HEIGHT_ONLY = "output.signals=[height]"
# Agreement tolerances: the MuJoCo robot's legs weigh 3.6 kg and its feet
# sink about 3.5 mm into a soft contact (mujoco_drops.c): standing heights
# within 1 cm; the lowest height of a drop within 3 cm (the light legs'
# inertia at impact). SciPy integrates the same equations: completion
# times within 2 ms (the completion test's crossing located to LSODA's
# tolerance, against aquasim's event located to CVODE's).
STANDING_TOLERANCE, LOWEST_TOLERANCE, COMPLETION_TOLERANCE = 0.01, 0.03, 0.002


def timed(command):
    start = time.perf_counter()
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    elapsed = time.perf_counter() - start
    if result.returncode != 0:
        sys.exit(f"compare_peers.py: {' '.join(command)}: exit {result.returncode}\n{result.stderr}")
    return elapsed, result.stdout


def aquasim_case(program, experiment, out, *settings, jobs=1):
    command = [program, "run", os.path.join(PEERS, experiment), "-o", out, "-q", "-j", str(jobs)]
    for setting in settings:
        command += ["--set", setting]
    return lambda: timed(command)[0]


def run_wall(path):
    """The simulation's own wall time of a one-run file (no start-up, no writing)."""
    with h5py.File(path, "r") as f:
        return float(f["timing/wall_time"][0])


def cases(args, scratch):
    out = lambda name: os.path.join(scratch, name)  # noqa: E731
    drops, cvode = "drops_euler.yaml", "drops_cvode.yaml"
    table = {
        "aquasim drops Euler, every signal, -j 1": aquasim_case(args.aquasim, drops, out("e.h5")),
        "aquasim drops Euler, height only, -j 1":
            aquasim_case(args.aquasim, drops, out("eh.h5"), HEIGHT_ONLY),
        "aquasim drops Euler, every signal, -j 2":
            aquasim_case(args.aquasim, drops, out("e2.h5"), jobs=2),
        "aquasim drops CVODE, every signal, -j 1": aquasim_case(args.aquasim, cvode, out("c.h5")),
        "aquasim drops CVODE, height only, -j 1":
            aquasim_case(args.aquasim, cvode, out("ch.h5"), HEIGHT_ONLY),
        "aquasim one-run experiment (Figure 6.5b), whole process": lambda: timed(
            [args.aquasim, "run", os.path.join(ROOT, "experiments", "thesis", "fig6_5b.yaml"),
             "-o", out("one.h5"), "-q"])[0],
    }
    continuous = os.path.join(PEERS, "fig6_5b_continuous.yaml")

    def continuous_run(name, *settings):
        def run():
            command = [args.aquasim, "run", continuous, "-o", out(name), "-q"]
            for setting in settings:
                command += ["--set", setting]
            timed(command)
            return run_wall(out(name))
        return run
    table["aquasim Figure 6.5b continuous, 1 ms grid (per run)"] = continuous_run("f1.h5")
    table["aquasim Figure 6.5b continuous, 10 ms grid (per run)"] = continuous_run(
        "f10.h5", "model.control_period=0.01")
    if args.mujoco:
        table["MuJoCo 100 drops, one thread (stepping)"] = lambda: mujoco_wall(args, scratch)
    if args.scipy:
        table["SciPy LSODA Figure 6.5b (per run)"] = lambda: scipy_wall(args, scratch)
    return table


def mujoco_wall(args, scratch):
    _, stdout = timed([args.mujoco, str(args.drops), "10"])
    with open(os.path.join(scratch, "mujoco.txt"), "w") as f:
        f.write(stdout)
    return float(stdout.strip().splitlines()[-1].split()[1])


def scipy_wall(args, scratch):
    _, stdout = timed([sys.executable, os.path.join(PEERS, "scipy_fig6_5b.py")])
    with open(os.path.join(scratch, "scipy.txt"), "w") as f:
        f.write(stdout)
    return float(stdout.strip().splitlines()[-1].split()[1])


def mujoco_agreement(scratch):
    """Largest differences of standing and lowest heights, drop by drop."""
    with open(os.path.join(scratch, "mujoco.txt")) as f:
        rows = [line.split() for line in f if line.startswith("drop")]
    peer = np.array([[float(r[1]), float(r[3]), float(r[5])] for r in rows])
    with h5py.File(os.path.join(scratch, "e.h5"), "r") as f:
        drop = f["parameters"]["model.initial.drop_height"][:]
        final, lowest = f["metrics"]["final_height"][:], f["metrics"]["lowest_height"][:]
    if len(drop) != len(peer) or not np.allclose(drop, peer[:, 0], atol=1e-6):
        sys.exit("compare_peers.py: the MuJoCo peer dropped from other heights")
    return np.max(np.abs(final - peer[:, 2])), np.max(np.abs(lowest - peer[:, 1]))


def scipy_agreement(scratch):
    with open(os.path.join(scratch, "scipy.txt")) as f:
        peer = np.array([float(line.split()[3]) for line in f if line.startswith("move")])
    with h5py.File(os.path.join(scratch, "f1.h5"), "r") as f:
        ours = f["move_metrics"]["completion_time"][:]
    if len(peer) != len(ours):
        sys.exit(f"compare_peers.py: SciPy completed {len(peer)} moves, aquasim {len(ours)}")
    return np.max(np.abs(peer - ours))


def report(medians, args):
    width = max(len(name) for name in medians)
    print(f"{'case':<{width}}  median [s]")
    for name, value in medians.items():
        print(f"{name:<{width}}  {value:.4f}")
    print()
    mujoco = medians.get("MuJoCo 100 drops, one thread (stepping)")
    ratio = lambda a, b: medians[a] / medians[b]  # noqa: E731
    lines = []
    if mujoco is not None:
        for case, target in (("Euler, every signal, -j 1", 20), ("Euler, height only, -j 1", 25),
                             ("CVODE, every signal, -j 1", 30), ("CVODE, height only, -j 1", 100)):
            value = mujoco / medians[f"aquasim drops {case}"]
            lines.append((f"MuJoCo / aquasim drops {case}", value, f">= {target}", value >= target))
    value = ratio("aquasim drops Euler, every signal, -j 1", "aquasim drops Euler, every signal, -j 2")
    lines.append(("-j 2 speed-up, every signal", value, ">= 1.85", value >= 1.85))
    value = ratio("aquasim Figure 6.5b continuous, 1 ms grid (per run)",
                  "aquasim Figure 6.5b continuous, 10 ms grid (per run)")
    lines.append(("Figure 6.5b continuous: 1 ms grid / 10 ms grid", value, "<= 2", value <= 2))
    value = medians["aquasim one-run experiment (Figure 6.5b), whole process"]
    lines.append(("one-run experiment, whole process [s]", value, "<= 0.040", value <= 0.040))
    if "SciPy LSODA Figure 6.5b (per run)" in medians:
        value = ratio("SciPy LSODA Figure 6.5b (per run)",
                      "aquasim Figure 6.5b continuous, 1 ms grid (per run)")
        lines.append(("SciPy / aquasim Figure 6.5b continuous (1 ms grid)", value, "", None))
    width = max(len(line[0]) for line in lines)
    print(f"{'ratio':<{width}}  {'value':>8}  target")
    for name, value, target, met in lines:
        verdict = "" if met is None else ("met" if met else "NOT met")
        print(f"{name:<{width}}  {value:8.2f}  {target} {verdict}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--aquasim", default=os.path.join(ROOT, "build", "src", "aquasim"))
    parser.add_argument("--mujoco", help="the MuJoCo peer program (bench/compare_peers.sh builds it)")
    parser.add_argument("--scipy", action="store_true", help="run the SciPy peer too")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--drops", type=int, default=100, help=argparse.SUPPRESS)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="aquasim-peers-") as scratch:
        table = cases(args, scratch)
        times = {name: [] for name in table}
        for round_ in range(args.rounds):
            for name, run in table.items():
                times[name].append(run())
            print(f"round {round_ + 1} of {args.rounds} done", file=sys.stderr)
        report({name: statistics.median(values) for name, values in times.items()}, args)
        failures = []
        if args.mujoco:
            standing, lowest = mujoco_agreement(scratch)
            print(f"\nMuJoCo agreement: standing height within {standing * 1000:.1f} mm "
                  f"(tolerance {STANDING_TOLERANCE * 1000:.0f}), lowest height within "
                  f"{lowest * 1000:.1f} mm (tolerance {LOWEST_TOLERANCE * 1000:.0f})")
            if standing > STANDING_TOLERANCE or lowest > LOWEST_TOLERANCE:
                failures.append("MuJoCo heights")
        if args.scipy:
            completion = scipy_agreement(scratch)
            print(f"SciPy agreement: completion times within {completion * 1000:.3f} ms "
                  f"(tolerance {COMPLETION_TOLERANCE * 1000:.0f})")
            if completion > COMPLETION_TOLERANCE:
                failures.append("SciPy completion times")
    if failures:
        print(f"compare_peers.py: peers disagree: {', '.join(failures)}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
