#!/usr/bin/env python3
"""Time plots of hexapod drop tests: body height, roll and pitch, and each
leg's vertical ground force with its contact, for every run in the file
(failed runs and runs with warnings marked in their titles, the warnings'
texts in a footnote).

    plot_droptest.py results.h5 -o figure.png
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


def main():
    style.use()
    args = script_arguments(__doc__, "aquasim results file of a hexapod experiment",
                            max_runs=True).parse_args()
    inputs = [args.results]
    checked_output("--output", args.output, inputs, figure=True)
    with open_or_fail(args.results) as f:
        try:
            all_runs = style.choose_runs(list(runs(f)), args.runs, args.max_runs)
        except ValueError as e:
            fail(f"{args.results}: {e}")
        parameters = swept_parameters(f)
        warned = warnings_by_run(f)
        notes = style.WarningNotes()
        fig, axes = plt.subplots(len(all_runs), 3, figsize=(14, 3.2 * len(all_runs)), squeeze=False)
        try:
            for k, (index, run_id, status, message) in enumerate(all_runs):
                n = int(f["runs"]["samples"][index])
                t = np.asarray(f["time"][:n])
                height, _ = signal(f, "height", index, "m")
                roll, _ = signal(f, "roll", index, "rad")
                pitch, _ = signal(f, "pitch", index, "rad")
                setting = style.run_setting(parameters, index)
                title = setting or f"run {index}"
                if status != "ok":
                    title += f" - {status}" + (f": {message}" if message else "")
                title = style.warned_label(title, warned[index])
                notes.add(style.run_name(parameters, index), warned[index])
                axes[k][0].plot(t, height, color="tab:blue")
                axes[k][0].set_ylabel("body height [m]")
                style.row_title(axes[k], title)
                axes[k][1].plot(t, roll * DEG, label="roll")
                axes[k][1].plot(t, pitch * DEG, label="pitch")
                axes[k][1].set_ylabel("attitude [deg]")
                axes[k][1].legend()
                # A level drop's 1e-15 deg of rounding is not motion.
                style.least_span(axes[k][1], np.concatenate((roll, pitch)) * DEG, 0.2)
                for leg in range(1, 7):
                    fz, _ = signal(f, f"leg{leg}_force_z", index, "N")
                    contact, _ = signal(f, f"leg{leg}_contact", index, "1")
                    axes[k][2].plot(t, -fz, lw=1, label=f"leg {leg}")
                    axes[k][2].fill_between(t, 0, np.where(contact > 0.5, -5 * leg, 0), alpha=0.15, step="post")
                axes[k][2].set_ylabel("upward ground force [N]")
                axes[k][2].legend(fontsize=6, ncol=3)
                for ax in axes[k]:
                    ax.set_xlabel("time [s]")
        except ResultsError as e:
            fail(f"{args.results}: {e}")
        fig.suptitle(text(f["experiment"].attrs["name"]))
        notes.not_drawn(warned, [r[0] for r in all_runs])
        notes.draw(fig)
        save_figure(fig, "--output", args.output, inputs)
    print(args.output)


if __name__ == "__main__":
    main()
