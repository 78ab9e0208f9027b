#!/usr/bin/env python3
"""Draws the thesis's four-trace view of joint-actuator runs (Figures 6.1-6.5).

For every run in the results file: motor and joint position (top), motor and
joint speed (bottom) against time, motor scales on the left and joint scales
on the right, as in the thesis. Positions in revolutions, speeds in RPM
(converted from the file's SI units). --thesis-scales wraps positions as the
thesis's display did (motor mod 1000 rev, joint mod 1 rev) and fixes the
speed axes at +-4000 / +-40 RPM.

    plot_joint_response.py results.h5 -o figure.png
"""
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from aquasim import (ResultsError, fail, open_or_fail, runs,  # noqa: E402
                             script_arguments, signal, spread, swept_parameters, text)

RAD_PER_REV = 2 * math.pi
RAD_S_PER_RPM = math.pi / 30


def wrap(rev, modulus):
    """The thesis display's wrap: sign kept, magnitude mod `modulus`."""
    return np.where(rev < 0, -np.mod(-rev, modulus), np.mod(rev, modulus))


def draw_run(axes, f, run, label, thesis_scales):
    n = int(f["runs"]["samples"][run])
    t = np.asarray(f["time"][:n])
    motor_pos, _ = signal(f, "motor_position", run, "rad")
    joint_pos, _ = signal(f, "joint_position", run, "rad")
    motor_speed, _ = signal(f, "motor_speed", run, "rad/s")
    joint_speed, _ = signal(f, "joint_speed", run, "rad/s")
    motor_rev, joint_rev = motor_pos / RAD_PER_REV, joint_pos / RAD_PER_REV
    if thesis_scales:
        motor_rev, joint_rev = wrap(motor_rev, 1000.0), wrap(joint_rev, 1.0)

    top, bottom = axes
    top.plot(t, motor_rev, color="tab:red", lw=1, label="motor position")
    top.set_ylabel("motor position [rev]", color="tab:red")
    top_right = top.twinx()
    top_right.plot(t, joint_rev, color="tab:blue", lw=1, ls="--", label="joint position")
    top_right.set_ylabel("joint position [rev]", color="tab:blue")
    top.set_title(label, fontsize=9)

    bottom.plot(t, motor_speed / RAD_S_PER_RPM, color="tab:red", lw=1)
    bottom.set_ylabel("motor speed [RPM]", color="tab:red")
    bottom_right = bottom.twinx()
    bottom_right.plot(t, joint_speed / RAD_S_PER_RPM, color="tab:blue", lw=1, ls="--")
    bottom_right.set_ylabel("joint speed [RPM]", color="tab:blue")
    bottom.set_xlabel("time [s]")
    if thesis_scales:
        top.set_ylim(-1000, 1000)
        top_right.set_ylim(-1, 1)
        bottom.set_ylim(-4000, 4000)
        bottom_right.set_ylim(-40, 40)
    for axis in (top, bottom):
        axis.grid(True, ls=":", lw=0.5)


def main():
    parser = script_arguments(__doc__, max_runs=True)
    parser.add_argument("--thesis-scales", action="store_true",
                        help="wrap positions and fix speed axes as the thesis's display")
    parser.add_argument("--title", help="figure title (default: the experiment name)")
    args = parser.parse_args()
    with open_or_fail(args.results) as f:
        all_runs = list(runs(f))
        if not all_runs:
            fail(f"{args.results}: no runs")
        all_runs = spread(all_runs, args.max_runs)
        fig, axes = plt.subplots(2 * len(all_runs), 1, sharex=True,
                                 figsize=(8, 4.2 * len(all_runs)), squeeze=False)
        parameters = swept_parameters(f)
        try:
            for k, (index, run_id, status, message) in enumerate(all_runs):
                label = f"run {index} ({run_id}): {status}"
                swept = ", ".join(f"{key.split('.')[-1]} = {values[index]:g}"
                                  for key, values in parameters)
                if swept:
                    label = f"{swept} - {label}"
                if message:
                    label += f" - {message}"
                draw_run(axes[2 * k: 2 * k + 2, 0], f, index, label, args.thesis_scales)
        except ResultsError as e:
            fail(f"{args.results}: {e}")
        name = text(f["experiment"].attrs["name"])
        fig.suptitle(args.title or name)
        fig.tight_layout()
        fig.savefig(args.output, dpi=120)
    print(args.output)


if __name__ == "__main__":
    main()
