#!/usr/bin/env python3
"""Side-by-side drop tests of two hexapod joint models (issue 8): the
servo-driven hexapod and the thesis's spring-damper legs under the same
drops (experiments/studies/servo_drop_height.yaml and
spring_damper_drops.yaml): sag, settling time and peak vertical ground force
against the drop height, one line per joint model. Runs with warnings are
ringed, with the warnings' texts in a footnote and on stderr.

    plot_joint_models.py SERVO.h5 SPRINGS.h5 -o joint_models.png
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import numpy as np  # noqa: E402

from aquasim import (checked_output, fail, open_or_fail, save_figure, style,  # noqa: E402
                     swept_parameters, table, text, warnings_by_run)

KEY = "model.initial.drop_height"
PANELS = (("sag", "sag [m]", "linear"), ("settling_time", "settling time [s]", "linear"),
          ("peak_vertical_force", "peak vertical force [N]", "log"))


def series(path, notes):
    """(label, drop heights, {metric: values}, warned runs) of one study
    file; its runs' warnings added to `notes`."""
    with open_or_fail(path) as f:
        swept = dict(swept_parameters(f))
        if KEY not in swept:
            fail(f"{path}: not a drop-height study (no swept {KEY})")
        metrics, _ = table(f, "metrics")
        if not metrics:
            fail(f"{path}: no run metrics")
        joints = "servo" if "peak_current" in metrics else "spring-damper"
        name = text(f["experiment"].attrs["name"])
        by_run = warnings_by_run(f)  # in /runs order, as the metrics
        parameters = swept_parameters(f)
        for row, (index, texts) in enumerate(by_run.items()):
            notes.add(f"{name} {style.run_name(parameters, index, row)}", texts)
        warned = np.array([bool(w) for w in by_run.values()], dtype=bool)
        return f"{joints} ({name})", swept[KEY], metrics, warned


def main():
    style.use()
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("results", nargs=2, help="the two studies' results files")
    parser.add_argument("-o", "--output", required=True, help="figure file")
    args = parser.parse_args()
    inputs = args.results
    checked_output("--output", args.output, inputs, figure=True)
    notes = style.WarningNotes()
    lines = [series(path, notes) for path in args.results]
    fig, axes = plt.subplots(1, len(PANELS), figsize=(13, 3.8))
    for ax, (metric, ylabel, scale) in zip(axes, PANELS):
        for label, heights, metrics, warned in lines:
            ax.plot(heights, metrics[metric], "o-", label=label)
            style.mark_warned(ax, heights, metrics[metric], warned)
        ax.set_xlabel("drop height [m]")
        ax.set_ylabel(ylabel)
        ax.set_yscale(scale)
        ax.grid(True, ls=":", lw=0.5)
    axes[0].legend(fontsize=8)
    fig.suptitle("Hexapod drop tests: servo joints against spring-damper joints")
    notes.draw(fig)
    save_figure(fig, "--output", args.output, inputs)
    print(args.output)


if __name__ == "__main__":
    main()
