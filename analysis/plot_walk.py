#!/usr/bin/env python3
"""Walking figures of a hexapod gait experiment, a row per run: the footfall
(gait) diagram, feet pinned (bars) against the plan's support (thin lines);
the body's path seen from above with the footprints of the pinned feet;
body height, roll and pitch; the static stability margin; and the armature
currents of the three joint types (each type's six motors). A run's title
says its status, and a run with warnings (chatter, support lost, statically
unstable, clipping, ...) is marked "⚠ warning (KINDS)" there, with the
warnings' texts in the figure's footnote and on stderr.

    plot_walk.py results.h5 -o figure.png [--max-runs N (at most 6)] [--runs A,B,...]
"""
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from aquasim import (ResultsError, checked_output, fail, open_or_fail, runs,  # noqa: E402
                     save_figure, script_arguments, signal, style, swept_parameters, text,
                     warnings_by_run)

DEG = 180 / math.pi
JOINT_TYPES = {1: "shoulder", 2: "knee 1", 3: "knee 2"}


def footfall(ax, f, index, t):
    """Bars where each foot is pinned; the plan's support as a thin line."""
    for leg in range(1, 7):
        contact, _ = signal(f, f"leg{leg}_contact", index, "1")
        planned, _ = signal(f, f"leg{leg}_planned_support", index, "1")
        down = contact > 0.5
        ax.fill_between(t, leg - 0.35, leg + 0.35, where=down, step="post", color="tab:blue",
                        alpha=0.8, lw=0)
        ax.plot(t, np.where(planned > 0.5, leg + 0.42, np.nan), color="k", lw=0.8)
    ax.set_yticks(range(1, 7))
    ax.set_ylim(0.4, 6.6)
    ax.invert_yaxis()
    ax.set_ylabel("leg (bar: pinned, line: planned)")


def path(ax, f, index):
    """The body centre from above, with the pinned feet's footprints."""
    x, _ = signal(f, "body_x", index, "m")
    y, _ = signal(f, "body_y", index, "m")
    ax.plot(x, y, color="k", lw=1.2, label="body centre")
    for leg in range(1, 7):
        contact, _ = signal(f, f"leg{leg}_contact", index, "1")
        fx, _ = signal(f, f"leg{leg}_foot_x", index, "m")
        fy, _ = signal(f, f"leg{leg}_foot_y", index, "m")
        down = contact > 0.5
        ax.plot(fx[down], fy[down], ".", ms=2, label=f"leg {leg}")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.legend(fontsize=6, ncol=2, markerscale=4)


def attitude(ax, f, index, t):
    height, _ = signal(f, "height", index, "m")
    roll, _ = signal(f, "roll", index, "rad")
    pitch, _ = signal(f, "pitch", index, "rad")
    ax.plot(t, (height - height[0]) * 1000, label="height - start [mm]")
    ax.plot(t, roll * DEG * 100, label="roll [0.01 deg]")
    ax.plot(t, pitch * DEG * 100, label="pitch [0.01 deg]")
    ax.set_ylabel("body")
    ax.legend(fontsize=6)


def margin(ax, f, index, t):
    m, _ = signal(f, "stability_margin", index, "m")
    ax.plot(t, m, color="tab:green")
    ax.axhline(0.0, color="tab:red", lw=0.8)
    ax.set_ylabel("stability margin [m]")


def currents(ax, f, index, t):
    colors = {1: "tab:blue", 2: "tab:orange", 3: "tab:purple"}
    for joint, name in JOINT_TYPES.items():
        for leg in range(1, 7):
            current, _ = signal(f, f"leg{leg}_current{joint}", index, "A")
            ax.plot(t, current, color=colors[joint], lw=0.6, alpha=0.7,
                    label=name if leg == 1 else None)
    ax.set_ylabel("armature current [A]")
    ax.legend(fontsize=6)


def title_of(f, index, status, message, parameters, run_warnings=()):
    swept = ", ".join(f"{key.split('.')[-1]} = {v[index]:g}" for key, v in parameters)
    head = f"{swept} - " if swept else ""
    title = f"{head}run {index}: {status}" + (f" ({message})" if message else "")
    return style.warned_label(title, run_warnings)


def main():
    style.use()
    args = script_arguments(__doc__, "aquasim results file of a hexapod gait experiment",
                            max_runs=True).parse_args()
    inputs = [args.results]
    checked_output("--output", args.output, inputs, figure=True)
    with open_or_fail(args.results) as f:
        try:  # at most 6 rows: the figure is 22 inches wide already
            chosen = style.choose_runs(list(runs(f)), args.runs, args.max_runs, limit=6)
        except ValueError as e:
            fail(f"{args.results}: {e}")
        parameters = swept_parameters(f)
        warned = warnings_by_run(f)
        notes = style.WarningNotes()
        fig, axes = plt.subplots(len(chosen), 5, figsize=(22, 3.6 * len(chosen)), squeeze=False)
        try:
            for k, (index, _, status, message) in enumerate(chosen):
                n = int(f["runs"]["samples"][index])
                t = np.asarray(f["time"][:n])
                row = axes[k]
                footfall(row[0], f, index, t)
                path(row[1], f, index)
                attitude(row[2], f, index, t)
                margin(row[3], f, index, t)
                currents(row[4], f, index, t)
                row[0].set_title(title_of(f, index, status, message, parameters, warned[index]),
                                 fontsize=8, loc="left")
                notes.add(style.run_name(parameters, index), warned[index])
                for ax in (row[0], row[2], row[3], row[4]):
                    ax.set_xlabel("time [s]")
                for ax in row:
                    ax.grid(True, ls=":", lw=0.5)
        except ResultsError as e:
            fail(f"{args.results}: {e}")
        fig.suptitle(text(f["experiment"].attrs["name"]))
        notes.not_drawn(warned, [r[0] for r in chosen])
        notes.draw(fig)
        save_figure(fig, "--output", args.output, inputs)
    print(args.output)


if __name__ == "__main__":
    main()
