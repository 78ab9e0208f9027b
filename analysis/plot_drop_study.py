#!/usr/bin/env python3
"""Study plots of hexapod drop tests: with one swept parameter, sag, peak
vertical force, settling time and lowest height against it; with two, heat
maps of settling time and sag over the pair (e.g. K x D). Failed runs are
marked (x), runs with warnings ringed, with the warnings' texts in a
footnote and on stderr. --runs draws only the runs listed (a note names
those left out).

    plot_drop_study.py results.h5 -o study.png [--runs A,B-C]
"""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from aquasim import (checked_output, fail, open_or_fail, save_figure,  # noqa: E402
                     script_arguments, style, swept_parameters, table, text,
                     warnings_by_run)

LINES = [("sag", "final sag below the stance"), ("peak_vertical_force", "peak vertical force"),
         ("settling_time", "settling time"), ("lowest_height", "lowest body height")]
MAPS = [("settling_time", "settling time"), ("sag", "final sag")]


def main():
    style.use()
    args = script_arguments(__doc__, "aquasim results file of a hexapod sweep").parse_args()
    inputs = [args.results]
    checked_output("--output", args.output, inputs, figure=True)
    with open_or_fail(args.results) as f:
        metrics, units = table(f, "metrics")
        if "sag" not in metrics:
            fail(f"{args.results}: not a hexapod drop test")
        parameters = swept_parameters(f)
        ok = np.array([text(s) == "ok" for s in f["runs"]["status"]])
        name = text(f["experiment"].attrs["name"])
        by_run = warnings_by_run(f)  # in /runs order, as the metrics
        indices = f["runs"]["index"][:]
        try:
            keep = style.chosen_rows(indices, args.runs)
        except ValueError as e:
            fail(f"{args.results}: {e}")
    metrics, ok = {name: column[keep] for name, column in metrics.items()}, ok[keep]
    parameters = [(key, values[keep]) for key, values in parameters]
    all_runs, by_run = by_run, {i: t for (i, t), k in zip(by_run.items(), keep) if k}
    warned = np.array([bool(w) for w in by_run.values()], dtype=bool)
    notes = style.WarningNotes()
    notes.not_drawn(all_runs, list(by_run))
    for row, (index, texts) in enumerate(by_run.items()):
        notes.add(style.run_name(parameters, index, row), texts)
    if not parameters:
        fail(f"{args.results}: no numeric swept parameter to plot against")

    if len(parameters) >= 2:
        (kx, x), (ky, y) = parameters[:2]
        xs, ys = np.unique(x), np.unique(y)
        fig, axes = plt.subplots(1, len(MAPS), figsize=(6 * len(MAPS), 4.6))
        for ax, (metric, title) in zip(axes, MAPS):
            grid = np.full((len(ys), len(xs)), np.nan)
            for i in range(len(x)):
                if ok[i]:
                    grid[np.searchsorted(ys, y[i]), np.searchsorted(xs, x[i])] = metrics[metric][i]
            image = ax.pcolormesh(xs, ys, grid, shading="nearest", cmap="viridis")
            fig.colorbar(image, ax=ax, label=style.metric_label(metric, units))
            # Each cell's value, legible on the colour map.
            if grid.size <= 200:
                middle = np.nanmean(grid) if np.isfinite(grid).any() else 0.0
                for (row, col), value in np.ndenumerate(grid):
                    if np.isfinite(value):
                        ax.text(xs[col], ys[row], f"{value:.3g}", ha="center", va="center",
                                fontsize=6, color="white" if value < middle else "black")
            for i in np.flatnonzero(~ok):
                ax.plot(x[i], y[i], "rx")
            style.mark_warned(ax, x, y, warned)  # the title names the ring
            ax.set_xlabel(style.parameter_label(kx))
            ax.set_ylabel(style.parameter_label(ky))
            ax.set_title(f"{title} (x: failed run" + (", ring: warning)" if warned.any() else ")"))
    else:
        key, x = parameters[0]
        order = np.argsort(x)
        fig, axes = plt.subplots(1, len(LINES), figsize=(4.2 * len(LINES), 3.6))
        for ax, (metric, title) in zip(axes, LINES):
            y = metrics[metric]
            ax.plot(x[order], y[order], "o-")
            if (~ok).any():
                ax.plot(x[~ok], np.nan_to_num(y[~ok]), "rx", label="failed run")
            if style.mark_warned(ax, x, y, warned) or (~ok).any():
                ax.legend()
            ax.set_xlabel(style.parameter_label(key))
            ax.set_ylabel(style.metric_label(metric, units))
            ax.set_title(title)
    fig.suptitle(name + style.subset_label(indices, keep))
    notes.draw(fig)
    save_figure(fig, "--output", args.output, inputs)
    print(args.output)


if __name__ == "__main__":
    main()
