#!/usr/bin/env python3
"""The measured numbers of docs/reproduction.md, from the thesis experiments'
results files.

Each table of the document sits between `<!-- generated: NAME -->` and
`<!-- end generated -->`, and is made here from results/NAME.h5. --check
exits 1 (and says which table) when the document's tables differ from what
the current results give; --update rewrites them.

    reproduction.py --results results --check docs/reproduction.md
    reproduction.py --results results --update docs/reproduction.md
"""
import argparse
import math
import os
import re
import sys

import numpy as np
import yaml

from aquasim import (ResultsError, fail, open_results, swept_parameters,  # noqa: E402
                             table, text)

RPM = math.pi / 30
BLOCK = re.compile(r"(<!-- generated: (\w+) -->\n)(.*?)(<!-- end generated -->)", re.S)


def no_load_table(f):
    """Figure 6.1: the no-load speed against the closed form."""
    metrics, _ = table(f, "metrics")
    model = yaml.safe_load(text(f["experiment/resolved"][()]))["model"]
    motor, load, n = model["motor"], model["load"], model["gear"]["ratio"]
    kt, kb, r = motor["torque_constant"], motor["back_emf_constant"], motor["armature_resistance"]
    fc = motor["coulomb_friction"] + load["coulomb_friction"] / n
    fv = motor["viscous_friction"] + load["viscous_friction"] / n ** 2
    j = motor["inertia"] + load["inertia"] / n ** 2
    vs = 75.0
    va = vs - motor["brush_drop_max"] * (1 - 0.5 ** (vs / motor["brush_drop_half_voltage"]))
    steady = (kt * va / r - fc) / (kt * kb / r + fv)
    tau = j / (fv + kt * kb / r)
    final = float(metrics["final_motor_speed"][0])
    rows = [
        ("motor speed at 5 s", f"{final / RPM:.1f} RPM", f"{steady / RPM:.1f} RPM (no-load speed)"),
        ("joint speed at 5 s", f"{final / RPM / 200:.2f} RPM", f"{steady / RPM / 200:.2f} RPM"),
        ("time to 63 % of it", f"{metrics['time_to_63_percent'][0]:.3f} s", f"{tau:.3f} s (J/(Fv + K_t K_b/R))"),
        ("time to 95 % of it", f"{metrics['time_to_95_percent'][0]:.3f} s", f"{tau * math.log(20):.3f} s"),
    ]
    lines = ["| quantity | simulated | closed form |", "| --- | --- | --- |"]
    lines += [f"| {a} | {b} | {c} |" for a, b, c in rows]
    return "\n".join(lines) + "\n"


def study_table(f):
    """A move-list experiment: one row per run."""
    metrics, _ = table(f, "metrics")
    moves, _ = table(f, "move_metrics")
    status = [text(s) for s in f["runs"]["status"]]
    parameters = swept_parameters(f)
    header = [key.split(".")[-1] for key, _ in parameters] + [
        "status", "moves done [s]", "max overshoot [%]", "overshoot +1/4 rev [%]",
        "mean completion [s]", "sign changes", "clipped [%]"]
    lines = ["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
    for run in range(len(status)):
        rows = moves["run"] == run
        values = [f"{values[run]:g}" for _, values in parameters] + [
            status[run],
            f"{metrics['sequence_time'][run]:.3f}",
            f"{np.max(moves['overshoot_percent'][rows]):.2f}",
            f"{moves['overshoot_percent'][rows][0]:.2f}",
            f"{np.nanmean(moves['completion_time'][rows]):.3f}",
            f"{int(np.sum(moves['error_sign_changes'][rows]))}",
            f"{100 * metrics['clipped_fraction'][run]:.1f}",
        ]
        lines.append("| " + " | ".join(values) + " |")
    return "\n".join(lines) + "\n"


def drop_table(f):
    """A drop test: status and the landing metrics."""
    metrics, _ = table(f, "metrics")
    runs = f["runs"][:]
    header = ["status", "reason", "first touchdown [s]", "lowest height [m]", "final height [m]",
              "sag [m]", "settling [s]", "final roll [deg]", "contact changes"]
    lines = ["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
    for run in range(len(runs)):
        message = text(runs["message"][run]) or "-"
        values = [text(runs["status"][run]), message,
                  f"{metrics['first_touchdown_time'][run]:.3f}",
                  f"{metrics['lowest_height'][run]:.4f}", f"{metrics['final_height'][run]:.4f}",
                  f"{metrics['sag'][run]:.4f}", f"{metrics['settling_time'][run]:.2f}",
                  f"{math.degrees(metrics['final_roll'][run]):.2f}",
                  f"{int(metrics['contact_changes'][run])}"]
        lines.append("| " + " | ".join(values) + " |")
    if "peak_current" in metrics:  # servo joints: the drives' side too
        header = ["peak vertical force [N]", "peak current [A]", "peak V_s [V]",
                  "clipped fraction", "counter overflows", "tracking max [rad]"]
        lines += ["", "| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
        for run in range(len(runs)):
            values = [f"{metrics['peak_vertical_force'][run]:.4g}",
                      f"{metrics['peak_current'][run]:.4g}",
                      f"{metrics['peak_source_voltage'][run]:.4g}",
                      f"{metrics['clipped_fraction'][run]:.3g}",
                      f"{int(metrics['counter_overflows'][run])}",
                      f"{metrics['tracking_max'][run]:.3g}"]
            lines.append("| " + " | ".join(values) + " |")
    if "impact_energy" in metrics:  # rotor inertia: the rotors' side
        header = ["energy absorbed at touchdown [J]", "peak inertial torque [N*m]"]
        lines += ["", "| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
        for run in range(len(runs)):
            values = [f"{metrics['impact_energy'][run]:.4g}",
                      f"{metrics['peak_inertial_torque'][run]:.4g}"]
            lines.append("| " + " | ".join(values) + " |")
    return "\n".join(lines) + "\n"


def generate(results, name):
    path = os.path.join(results, f"{name}.h5")
    try:
        f = open_results(path)
    except ResultsError as e:
        fail(str(e))
    with f:
        if name == "fig6_1_no_load":
            return no_load_table(f)
        if name.startswith("droptest"):
            return drop_table(f)
        return study_table(f)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--results", default="results", help="directory of NAME.h5 files")
    action = parser.add_mutually_exclusive_group(required=True)
    action.add_argument("--check", metavar="DOC")
    action.add_argument("--update", metavar="DOC")
    args = parser.parse_args()
    document = args.check or args.update
    with open(document) as f:
        old = f.read()
    stale = []

    def replace(match):
        fresh = generate(args.results, match.group(2))
        if fresh != match.group(3):
            stale.append(match.group(2))
        return match.group(1) + fresh + match.group(4)

    new = BLOCK.sub(replace, old)
    if not BLOCK.search(old):
        fail(f"{document}: no generated tables")
    if args.update:
        with open(document, "w") as f:
            f.write(new)
        print(f"{document}: {len(stale)} table(s) updated")
    elif stale:
        print(f"{document}: tables differ from the current results: {', '.join(stale)} "
              "(make reproduction updates them)", file=sys.stderr)
        sys.exit(1)
    else:
        print(f"{document}: every table matches the current results")


if __name__ == "__main__":
    main()
