#!/usr/bin/env python3
"""Work-precision diagram of an integrator study (experiments/studies/
integrators.yaml): each run's largest deviation of a signal from the
reference run (the last case, the tightest CVODE run) against its wall time
and its right-hand-side evaluations, Euler and CVODE as separate series.

    plot_work_precision.py results.h5 -o work_precision.png [--signal NAME] [--table]

The signal defaults to joint_position (joint actuator) or height (hexapod);
--table also prints the numbers as a Markdown table (docs/performance.md).
Runs with warnings are ringed and their labels marked ⚠ (in the table too),
with the warnings' texts in a footnote and on stderr. --runs draws only the
runs listed (each still against the reference; a note names those left out).
"""
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from aquasim import (checked_output, fail, open_or_fail, save_figure,  # noqa: E402
                     script_arguments, signal, style, text, warnings_by_run)


def label(setting):
    """'{substeps: 2, type: euler}' -> ('euler', 'k=2')."""
    kind = re.search(r"type: (\w+)", setting)
    kind = kind.group(1) if kind else "?"
    if kind == "euler":
        return kind, "k=" + re.search(r"substeps: (\d+)", setting).group(1)
    rtol = re.search(r"rtol: ([\d.e+-]+)", setting)
    return kind, "rtol " + (rtol.group(1) if rtol else "?")


def main():
    style.use()
    parser = script_arguments(__doc__)
    parser.add_argument("--signal", help="signal compared (default: joint_position or height)")
    parser.add_argument("--table", action="store_true", help="print a Markdown table too")
    args = parser.parse_args()
    inputs = [args.results]
    checked_output("--output", args.output, inputs, figure=True)
    with open_or_fail(args.results) as f:
        if args.signal is None:
            names = set(f["signals"].keys()) if "signals" in f else set()
            args.signal = "joint_position" if "joint_position" in names else "height"
        if "parameters" not in f or "integrator" not in f["parameters"].dtype.names:
            fail(f"{args.results}: not an integrator study (no swept 'integrator')")
        settings = [text(v) for v in f["parameters"]["integrator"]]
        wall = f["timing/wall_time"][:]
        rhs = f["runs"]["rhs_evaluations"][:]
        reference, unit = signal(f, args.signal, len(settings) - 1)
        errors = []
        for run in range(len(settings) - 1):
            values, _ = signal(f, args.signal, run)
            n = min(len(values), len(reference))
            errors.append(np.max(np.abs(values[:n] - reference[:n])))
        name = text(f["experiment"].attrs["name"])
        steps = f["runs"]["steps"][:]
        by_run = warnings_by_run(f)  # in /runs order, as the settings
        indices = f["runs"]["index"][:]
        try:  # (the reference, the last run, is always compared with)
            keep = style.chosen_rows(indices, args.runs)
        except ValueError as e:
            fail(f"{args.results}: {e}")
    warned = [bool(w) for w in by_run.values()]
    notes = style.WarningNotes()
    notes.not_drawn(by_run, [int(i) for i, k in zip(indices, keep) if k])
    for row, (index, texts) in enumerate(by_run.items()):
        kind, what = label(settings[row])
        if keep[row] or row == len(settings) - 1:
            notes.add(f"run {index} ({kind} {what})", texts)
    sign = lambda i: f" {style.WARNING_SIGN}" if warned[i] else ""  # noqa: E731
    if args.table:
        print(f"| integrator | steps | RHS evaluations | wall time [ms] | max error [{unit}] |")
        print("| --- | --- | --- | --- | --- |")
        for i, error in enumerate(errors):
            if not keep[i]:
                continue
            kind, what = label(settings[i])
            print(f"| {kind} {what}{sign(i)} | {steps[i]} | {rhs[i]} | {1e3 * wall[i]:.2f} | "
                  f"{error:.2e} |")
        if notes:
            print()
        for line in notes.lines():
            print(f"- {style.WARNING_SIGN} {line}")
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for kind, marker in (("euler", "o-"), ("cvode", "s-")):
        rows = [i for i in range(len(errors)) if keep[i] and label(settings[i])[0] == kind]
        if not rows:
            continue
        for ax, cost in zip(axes, (wall, rhs)):
            ax.loglog([cost[i] for i in rows], [max(errors[i], 1e-16) for i in rows], marker,
                      label=kind)
            for i in rows:
                ax.annotate(label(settings[i])[1] + sign(i), (cost[i], max(errors[i], 1e-16)),
                            fontsize=7)
            style.mark_warned(ax, [cost[i] for i in rows],
                              [max(errors[i], 1e-16) for i in rows], [warned[i] for i in rows])
    axes[0].set_xlabel("wall time per run [s]")
    axes[1].set_xlabel("right-hand-side evaluations")
    for ax in axes:
        ax.set_ylabel(f"max |{args.signal} - reference| [{unit}]")
        ax.grid(True, which="both", ls=":", lw=0.5)
        ax.legend()
    fig.suptitle(f"{name}: work-precision (reference: {label(settings[-1])[1]}"
                 f"{sign(len(settings) - 1)}){style.subset_label(indices, keep)}")
    notes.draw(fig)
    save_figure(fig, "--output", args.output, inputs)
    print(args.output)


if __name__ == "__main__":
    main()
