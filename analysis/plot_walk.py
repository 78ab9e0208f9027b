#!/usr/bin/env python3
"""Walking figures of a hexapod gait experiment, two rows of three panels per
run: the footfall (gait) diagram, feet pinned (bars) against the plan's
support (thin lines); the body's path seen from above (+x right) with the
footprints of the pinned feet; the static stability margin; then the body's
height change [mm], its roll and pitch [deg], and the armature currents of
the three joint types (each type's six motors). A run's title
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


def heave(ax, f, index, t):
    height, _ = signal(f, "height", index, "m")
    ax.plot(t, (height - height[0]) * 1000, color="tab:blue")
    ax.set_ylabel("body height - start [mm]")


def attitude(ax, f, index, t):
    roll, _ = signal(f, "roll", index, "rad")
    pitch, _ = signal(f, "pitch", index, "rad")
    ax.plot(t, roll * DEG, label="roll")
    ax.plot(t, pitch * DEG, label="pitch")
    ax.set_ylabel("body attitude [deg]")
    # A straight walk's 1e-15 deg of roll is rounding, not motion.
    style.least_span(ax, np.concatenate((roll, pitch)) * DEG, 0.02)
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
        try:  # at most 6 runs: 40 inches of figure
            chosen = style.choose_runs(list(runs(f)), args.runs, args.max_runs, limit=6)
        except ValueError as e:
            fail(f"{args.results}: {e}")
        parameters = swept_parameters(f)
        warned = warnings_by_run(f)
        notes = style.WarningNotes()
        fig, axes = plt.subplots(2 * len(chosen), 3, figsize=(15, 6.6 * len(chosen)),
                                 squeeze=False)
        try:
            for k, (index, _, status, message) in enumerate(chosen):
                n = int(f["runs"]["samples"][index])
                t = np.asarray(f["time"][:n])
                first, second = axes[2 * k], axes[2 * k + 1]
                footfall(first[0], f, index, t)
                path(first[1], f, index)
                margin(first[2], f, index, t)
                heave(second[0], f, index, t)
                attitude(second[1], f, index, t)
                currents(second[2], f, index, t)
                title = title_of(f, index, status, message, parameters, warned[index])
                first[0].set_title(style.wrapped_to_figure(title, fig, 9), fontsize=9, loc="left")
                notes.add(style.run_name(parameters, index), warned[index])
                for ax in (first[0], first[2], *second):
                    ax.set_xlabel("time [s]")
                for ax in (*first, *second):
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
