#!/usr/bin/env python3
"""How much the rotors' inertia changes the servo hexapod (Chapter VII.B's
"added mass"; docs/reproduction.md): the inertialess servo drops
(experiments/studies/servo_drop_height.yaml) and the same drops with the
rotors' reflected inertia (servo_rotor_drops.yaml) side by side against the
drop height, and the inertia swept from 0.1 to 2 times the NPS Aquarobot
model's in a 0.3 m drop (servo_rotor_inertia.yaml; scale 0 is the
inertialess robot). Panels: peak vertical ground force and peak motor
current (log scales), lowest height below the standing one, and the
kinetic energy the touchdowns absorb.

    plot_rotor_inertia.py INERTIALESS.h5 ROTORS.h5 SWEEP.h5 -o rotor_inertia.png
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from aquasim import (checked_output, fail, open_or_fail, save_figure, style,  # noqa: E402
                     swept_parameters, table)

HEIGHT = "model.initial.drop_height"
SCALE = "model.joints.rotor_inertia.scale"
SWEEP_DROP = 0.3  # [m], the inertia sweep's drop height
PANELS = (("peak_vertical_force", "peak vertical force [N]", "log"),
          ("peak_current", "peak motor current [A]", "log"),
          ("dip", "lowest height below standing [mm]", "linear"),
          ("impact_energy", "energy absorbed at touchdown [J]", "linear"))


def study(path, key):
    """(swept values, {metric: values}) of one study file, with `dip`
    (final minus lowest height, mm) and `impact_energy` (0 without rotors)."""
    with open_or_fail(path) as f:
        swept = dict(swept_parameters(f))
        if key not in swept:
            fail(f"{path}: no swept {key}")
        metrics, _ = table(f, "metrics")
        if not metrics or "peak_current" not in metrics:
            fail(f"{path}: not a servo drop study (no peak_current metric)")
    values = np.asarray(swept[key], dtype=float)
    out = {name: np.asarray(metrics[name], dtype=float)
           for name in ("peak_vertical_force", "peak_current")}
    out["dip"] = 1000.0 * (np.asarray(metrics["final_height"]) -
                           np.asarray(metrics["lowest_height"]))
    out["impact_energy"] = np.asarray(metrics.get("impact_energy", np.zeros(len(values))),
                                      dtype=float)
    return values, out


def main():
    style.use()
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("inertialess", help="servo_drop_height results")
    parser.add_argument("rotors", help="servo_rotor_drops results")
    parser.add_argument("sweep", help="servo_rotor_inertia results")
    parser.add_argument("-o", "--output", required=True, help="figure file")
    args = parser.parse_args()
    inputs = [args.inertialess, args.rotors, args.sweep]
    checked_output("--output", args.output, inputs, figure=True)
    bare_h, bare = study(args.inertialess, HEIGHT)
    rot_h, rot = study(args.rotors, HEIGHT)
    scales, swept = study(args.sweep, SCALE)
    at = np.flatnonzero(np.isclose(bare_h, SWEEP_DROP))
    if at.size == 0:
        fail(f"{args.inertialess}: no {SWEEP_DROP} m drop for the sweep's scale 0")
    fig, axes = plt.subplots(2, len(PANELS), figsize=(15, 7))
    for col, (metric, label, scale) in enumerate(PANELS):
        top, bottom = axes[0, col], axes[1, col]
        top.plot(bare_h, bare[metric], "o-", label="inertialess servos")
        top.plot(rot_h, rot[metric], "s-", label="with rotor inertia (NPS values)")
        top.set_xlabel("drop height [m]")
        xs = np.concatenate(([0.0], scales))
        ys = np.concatenate(([bare[metric][at[0]]], swept[metric]))
        bottom.plot(xs, ys, "d-", color="C2")
        bottom.plot([0.0], ys[:1], "o", color="C0", label="inertialess (scale 0)")
        bottom.set_xlabel(f"rotor inertia / NPS model's ({SWEEP_DROP:g} m drop)")
        for ax in (top, bottom):
            ax.set_ylabel(label)
            ax.set_yscale(scale if metric != "impact_energy" else "linear")
            ax.grid(True, ls=":", lw=0.5)
    axes[0, 0].legend(fontsize=8)
    axes[1, 0].legend(fontsize=8)
    fig.suptitle("Servo hexapod drops: what the rotors' reflected inertia changes")
    save_figure(fig, "--output", args.output, inputs)
    print(args.output)


if __name__ == "__main__":
    main()
