#!/usr/bin/env python3
"""Metrics-versus-parameter summary of a joint-actuator study.

For a sweep: the run metrics (time to finish the move list, clipped
fraction, peak current, RMS error) and the per-move metrics (overshoot in %
of the move, completion time, settling time) against the first swept
parameter, one line per move. For a single run: the per-move metrics as bars.
Failed runs are marked (x), runs with warnings ringed ("⚠ warning"), with
the warnings' texts in a footnote and on stderr.

    plot_metrics.py results.h5 -o summary.png
"""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from aquasim import (checked_output, fail, open_or_fail, save_figure,  # noqa: E402
                     script_arguments, style, swept_parameters, table, text,
                     warnings_by_run)

RUN_METRICS = [("sequence_time", "time to finish the moves"), ("clipped_fraction", "driver clipped"),
               ("peak_current", "peak |I_a|"), ("rms_error", "RMS position error")]
MOVE_METRICS = [("overshoot_percent", "overshoot"), ("completion_time", "completion time"),
                ("settling_time", "settling time")]


def label(name, units):
    return style.metric_label(name, units)


def main():
    style.use()
    args = script_arguments(__doc__).parse_args()
    inputs = [args.results]
    checked_output("--output", args.output, inputs, figure=True)
    with open_or_fail(args.results) as f:
        run_metrics, run_units = table(f, "metrics")
        moves, move_units = table(f, "move_metrics")
        if not moves:
            fail(f"{args.results}: no move metrics (not a move-list experiment)")
        name = text(f["experiment"].attrs["name"])
        parameters = swept_parameters(f)
        status = [text(s) for s in f["runs"]["status"]]
        by_run = warnings_by_run(f)  # in /runs order, as the metrics
    warned = list(by_run.values())
    notes = style.WarningNotes()
    for row, (index, texts) in enumerate(by_run.items()):
        notes.add(style.run_name(parameters, index, row), texts)

    move_count = int(moves["move"].max()) + 1
    fig, axes = plt.subplots(2, 4, figsize=(15, 6.5))
    if parameters:
        key, x = parameters[0]
        xlabel = style.parameter_label(key)
        order = np.argsort(x)
        ok = np.array([s == "ok" for s in status])
        for ax, (metric, title) in zip(axes[0], RUN_METRICS):
            y = run_metrics[metric]
            ax.plot(x[order], y[order], "o-", color="tab:blue")
            if (~ok).any():
                ax.plot(x[~ok], np.nan_to_num(y[~ok]), "x", color="tab:red", label="failed run")
            if style.mark_warned(ax, x, y, [bool(w) for w in warned]) or (~ok).any():
                ax.legend()
            ax.set_title(title)
            ax.set_xlabel(xlabel)
            ax.set_ylabel(label(metric, run_units))
        for ax, (metric, title) in zip(axes[1], MOVE_METRICS):
            for move in range(move_count):
                rows = moves["move"] == move
                runs = moves["run"][rows].astype(int)
                size = moves["size"][rows][0]
                xs = x[runs]
                o = np.argsort(xs)
                ax.plot(xs[o], moves[metric][rows][o], "o-", lw=1, ms=3, label=f"{size:+g} rev")
            ax.set_title(f"{title} per move")
            ax.set_xlabel(xlabel)
            ax.set_ylabel(label(metric, move_units))
        axes[1][0].legend(title="move")
    else:
        for ax in axes[0]:
            ax.axis("off")
        axes[0][0].text(0, 0.5, "\n".join(
            [f"{m}: {run_metrics[m][0]:.4g} {run_units.get(m, '')}" for m, _ in RUN_METRICS]
            + ([style.warning_mark(warned[0]) + " (note below)"] if warned[0] else [])),
            fontsize=10, va="center")
        labels = [f"{s:+g}" for s in moves["size"]]
        for ax, (metric, title) in zip(axes[1], MOVE_METRICS):
            ax.bar(range(len(labels)), moves[metric], tick_label=labels, color="tab:blue")
            ax.set_title(f"{title} per move")
            ax.set_xlabel("move [rev]")
            ax.set_ylabel(label(metric, move_units))
    axes[1][3].axis("off")
    fig.suptitle(f"{name}: metrics" +
                 (f" against {style.parameter_symbol(parameters[0][0])[0]}" if parameters else ""))
    notes.draw(fig)
    save_figure(fig, "--output", args.output, inputs)
    print(args.output)


if __name__ == "__main__":
    main()
