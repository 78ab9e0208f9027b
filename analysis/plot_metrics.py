#!/usr/bin/env python3
"""Metrics-versus-parameter summary of a joint-actuator study.

For a sweep: the run metrics (time to finish the move list, clipped
fraction, peak current, RMS error) and the per-move metrics (overshoot in %
of the move, completion time, settling time) against the first swept
parameter, one line per move. For a single run: the per-move metrics as bars
under a line of its run metrics (a metric that is zero for every move says
so in its panel instead of drawing nothing). --runs draws only the runs
listed (a note names those left out).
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


def only_rows(keep, indices, run_metrics, status, parameters, moves, by_run):
    """The tables cut to the runs kept (--runs); the move table's `run`
    becomes the kept run's row."""
    row_of = {int(i): row for row, i in enumerate(np.asarray(indices)[keep])}
    kept_moves = np.isin(moves["run"].astype(int), list(row_of))
    moves = {name: column[kept_moves] for name, column in moves.items()}
    moves["run"] = np.array([row_of[int(r)] for r in moves["run"]], dtype=int)
    return ({name: column[keep] for name, column in run_metrics.items()},
            [s for s, k in zip(status, keep) if k],
            [(key, values[keep]) for key, values in parameters], moves,
            {i: t for (i, t), k in zip(by_run.items(), keep) if k})


def run_summary(run_metrics, run_units):
    """The single run's metrics in a line: 'time to finish the moves 38.64 s,
    driver clipped 50.6 % of the time, ...' (a fraction in %, NaN as not
    reached)."""
    parts = []
    for metric, title in RUN_METRICS:
        value = float(run_metrics[metric][0])
        if not np.isfinite(value):
            shown = "not reached"
        elif metric.endswith("_fraction"):
            shown = f"{100 * value:.3g} % of the time"
        else:
            unit = run_units.get(metric, "")
            shown = f"{value:.4g}" + (f" {unit}" if unit and unit != "1" else "")
        parts.append(f"{title} {shown}")
    return ", ".join(parts)


def draw_single_run(moves, move_units):
    """The per-move metrics of one run as bars, a row of panels."""
    fig, axes = plt.subplots(1, len(MOVE_METRICS), figsize=(12, 3.8), squeeze=False)
    labels = [f"{s:+g}" for s in moves["size"]]
    for ax, (metric, title) in zip(axes[0], MOVE_METRICS):
        values = np.asarray(moves[metric], dtype=float)
        ax.bar(range(len(labels)), np.nan_to_num(values), tick_label=labels, color="tab:blue")
        if np.all(values[np.isfinite(values)] == 0.0):
            ax.set_ylim(0.0, 1.0)
            ax.text(0.5, 0.5, f"no {title}: 0 in every move", transform=ax.transAxes,
                    ha="center", va="center", fontsize=9)
        unreached = [labels[i] for i in np.flatnonzero(~np.isfinite(values))]
        if unreached:
            ax.text(0.02, 0.97, "not reached: " + ", ".join(unreached), transform=ax.transAxes,
                    ha="left", va="top", fontsize=7)
        ax.set_title(f"{title} per move")
        ax.set_xlabel("move [rev]")
        ax.set_ylabel(label(metric, move_units))
    return fig


def draw_sweep(parameter, status, warned, run_metrics, run_units, moves, move_units):
    """The run metrics (top) and per-move metrics (bottom, a line a move)
    against the first swept parameter."""
    fig, axes = plt.subplots(2, 4, figsize=(15, 6.5))
    key, x = parameter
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
        for move in range(int(moves["move"].max()) + 1):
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
    axes[1][3].axis("off")
    return fig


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
        indices = f["runs"]["index"][:]
        try:
            keep = style.chosen_rows(indices, args.runs)
        except ValueError as e:
            fail(f"{args.results}: {e}")
    notes = style.WarningNotes()
    notes.not_drawn(by_run, [int(i) for i, k in zip(indices, keep) if k])
    run_metrics, status, parameters, moves, by_run = only_rows(
        keep, indices, run_metrics, status, parameters, moves, by_run)
    warned = list(by_run.values())
    for row, (index, texts) in enumerate(by_run.items()):
        notes.add(style.run_name(parameters, index, row), texts)

    if parameters:
        fig = draw_sweep(parameters[0], status, warned, run_metrics, run_units, moves,
                         move_units)
        fig.suptitle(f"{name}: metrics against {style.parameter_symbol(parameters[0][0])[0]}"
                     + style.subset_label(indices, keep))
    else:
        fig = draw_single_run(moves, move_units)
        summary = run_summary(run_metrics, run_units)
        if warned[0]:
            summary += " " + style.warning_mark(warned[0]) + " (note below)"
        fig.suptitle(f"{name}: metrics\n{summary}")
    notes.draw(fig)
    save_figure(fig, "--output", args.output, inputs)
    print(args.output)

if __name__ == "__main__":
    main()
