#!/usr/bin/env python3
"""Draws the thesis's four-trace view of joint-actuator runs (Figures 6.1-6.5).

For every run in the results file: motor and joint position (top), motor and
joint speed (bottom) against time, motor scales on the left and joint scales
on the right, as in the thesis. The gear is rigid (joint = motor / ratio), so
the two traces are one curve: it is drawn once, read on either scale. Positions
in revolutions, speeds in RPM (converted from the file's SI units). The title
gives the driver's gains, or the open loop's voltage. --thesis-scales wraps
positions as the thesis's display did (motor mod 1000 rev, joint mod 1 rev,
then two traces) and fixes the speed axes at +-4000 / +-40 RPM.

    plot_joint_response.py results.h5 -o figure.png
"""
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from aquasim import (ResultsError, checked_output, fail, open_or_fail, runs,  # noqa: E402
                     save_figure, script_arguments, signal, style, swept_parameters, text,
                     warnings_by_run)
from aquasim.yaml_text import experiment_text  # noqa: E402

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
    style.row_title([top], label)
    ratio = gear_ratio(motor_rev, joint_rev)
    if ratio is not None and not thesis_scales:
        # One curve, the joint's scale the motor's divided by the ratio.
        draw_on_both_scales(top, t, motor_rev, ratio, "position θ", "rev")
        draw_on_both_scales(bottom, t, motor_speed / RAD_S_PER_RPM, ratio, "speed ω", "RPM")
        bottom.set_xlabel("time [s]")
        return
    top_right = top.twinx()
    top_right.plot(t, joint_rev, color="tab:blue", lw=1, ls="--", label="joint θ_L (right)")
    top.plot(t, motor_rev, color="tab:red", lw=1, label="motor θ_m (left)")
    top.set_ylabel("motor position θ_m [rev]", color="tab:red")
    top_right.set_ylabel("joint position θ_L [rev]", color="tab:blue")
    lines = top.get_lines() + top_right.get_lines()
    top.legend(lines, [line.get_label() for line in lines], loc="upper left")

    bottom_right = bottom.twinx()
    bottom_right.plot(t, joint_speed / RAD_S_PER_RPM, color="tab:blue", lw=1, ls="--")
    bottom.plot(t, motor_speed / RAD_S_PER_RPM, color="tab:red", lw=1)
    bottom.set_ylabel("motor speed ω_m [RPM]", color="tab:red")
    bottom_right.set_ylabel("joint speed ω_L [RPM]", color="tab:blue")
    bottom.set_xlabel("time [s]")
    if thesis_scales:
        top.set_ylim(-1000, 1000)
        top_right.set_ylim(-1, 1)
        bottom.set_ylim(-4000, 4000)
        bottom_right.set_ylim(-40, 40)
    top_right.grid(False)
    bottom_right.grid(False)


def gear_ratio(motor, joint):
    """The ratio n when the joint trace is the motor's divided by n (a
    rigid gear: to 1e-9 of the motor's range), else None."""
    span = float(np.max(np.abs(motor))) if len(motor) else 0.0
    moving = np.abs(joint) > 1e-12 * max(span, 1e-300)
    if span == 0.0 or not moving.any():
        return None
    ratio = float(np.median(motor[moving] / joint[moving]))
    if not np.isfinite(ratio) or ratio == 0.0:
        return None
    return ratio if np.max(np.abs(motor - ratio * joint)) <= 1e-9 * span else None


def draw_on_both_scales(ax, t, motor, ratio, quantity, unit):
    """The motor's trace, read in motor units on the left and joint units
    (divided by the ratio) on the right."""
    symbol = quantity.split()[-1]
    ax.plot(t, motor, color="tab:red", lw=1)
    ax.set_ylabel(f"motor {quantity}_m [{unit}]", color="tab:red")
    right = ax.secondary_yaxis("right", functions=(lambda m: m / ratio, lambda j: j * ratio))
    right.set_ylabel(f"joint {symbol}_L = {symbol}_m / {ratio:g} [{unit}]", color="tab:blue",
                     labelpad=8)


def gains(f, path):
    """'G_e = 150, G_v = 5, G_i = 0.5 V/A' of run 0's driver (not swept
    keys); for an open loop, which uses none of them, its voltage."""
    try:
        experiment = experiment_text(f, path)
    except ResultsError:
        return ""
    command = (experiment or {}).get("command") or {}
    if command.get("type") == "open_loop":
        voltage = command.get("source_voltage")
        return "open loop" + (f", V_s = {voltage:g} V" if isinstance(voltage, (int, float)) else "")
    try:
        driver = experiment["model"]["driver"]
    except (KeyError, TypeError):
        return ""
    swept = {key for key, _ in swept_parameters(f)}
    parts = [style.setting(f"model.driver.{name}", driver[name])
             for name in ("error_gain", "velocity_gain", "current_gain")
             if name in driver and f"model.driver.{name}" not in swept]
    return ", ".join(parts)


def main():
    style.use()
    parser = script_arguments(__doc__, max_runs=True)
    parser.add_argument("--thesis-scales", action="store_true",
                        help="wrap positions and fix speed axes as the thesis's display")
    parser.add_argument("--title", help="figure title (default: the experiment name)")
    args = parser.parse_args()
    inputs = [args.results]
    checked_output("--output", args.output, inputs, figure=True)
    with open_or_fail(args.results) as f:
        all_runs = list(runs(f))
        if not all_runs:
            fail(f"{args.results}: no runs")
        try:
            all_runs = style.choose_runs(all_runs, args.runs, args.max_runs)
        except ValueError as e:
            fail(f"{args.results}: {e}")
        fig, axes = plt.subplots(2 * len(all_runs), 1, sharex=True,
                                 figsize=(8, 4.2 * len(all_runs)), squeeze=False)
        parameters = swept_parameters(f)
        warned = warnings_by_run(f)
        notes = style.WarningNotes()
        try:
            for k, (index, run_id, status, message) in enumerate(all_runs):
                setting = style.run_setting(parameters, index)
                label = setting or f"run {index}"
                if status != "ok":
                    label += f" - {status}" + (f": {message}" if message else "")
                label = style.warned_label(label, warned[index])
                notes.add(style.run_name(parameters, index), warned[index])
                draw_run(axes[2 * k: 2 * k + 2, 0], f, index, label, args.thesis_scales)
        except ResultsError as e:
            fail(f"{args.results}: {e}")
        name = text(f["experiment"].attrs["name"])
        driver = gains(f, args.results)
        fig.suptitle(args.title or (f"{name}: {driver}" if driver else name))
        notes.not_drawn(warned, [r[0] for r in all_runs])
        notes.draw(fig)
        save_figure(fig, "--output", args.output, inputs)
    print(args.output)


if __name__ == "__main__":
    main()
