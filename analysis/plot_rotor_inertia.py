#!/usr/bin/env python3
"""How much the rotors' inertia changes the servo hexapod (Chapter VII.B's
"added mass"; docs/reproduction.md): the inertialess servo drops
(experiments/studies/servo_drop_height.yaml) and the same drops with the
rotors' reflected inertia (servo_rotor_drops.yaml) side by side against the
drop height, and the inertia swept from 0.1 to 2 times the NPS Aquarobot
model's in a 0.3 m drop (servo_rotor_inertia.yaml; scale 0 is the
inertialess robot). Panels: peak vertical ground force and peak motor
current (log scales), lowest height below the standing one, and the
kinetic energy the touchdowns absorb. Runs with warnings are ringed, with
the warnings' texts in a footnote and on stderr.

    plot_rotor_inertia.py INERTIALESS.h5 ROTORS.h5 SWEEP.h5 -o rotor_inertia.png
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from aquasim import (checked_output, fail, open_or_fail, save_figure, style,  # noqa: E402
                     swept_parameters, table, text, warnings_by_run)

HEIGHT = "model.initial.drop_height"
SCALE = "model.joints.rotor_inertia.scale"
SWEEP_DROP = 0.3  # [m], the inertia sweep's drop height
PANELS = (("peak_vertical_force", "peak vertical force [N]", "log"),
          ("peak_current", "peak motor current [A]", "log"),
          ("dip", "lowest height below standing [mm]", "linear"),
          ("impact_energy", "energy absorbed at touchdown [J]", "linear"))


def study(path, key, notes):
    """(swept values, {metric: values}, warned runs) of one study file, with
    `dip` (final minus lowest height, mm) and `impact_energy` (0 without
    rotors); its runs' warnings added to `notes`."""
    with open_or_fail(path) as f:
        swept = dict(swept_parameters(f))
        if key not in swept:
            fail(f"{path}: no swept {key}")
        metrics, _ = table(f, "metrics")
        if not metrics or "peak_current" not in metrics:
            fail(f"{path}: not a servo drop study (no peak_current metric)")
        name = text(f["experiment"].attrs["name"])
        parameters = swept_parameters(f)
        by_run = warnings_by_run(f)  # in /runs order, as the metrics
        for row, (index, texts) in enumerate(by_run.items()):
            notes.add(f"{name} {style.run_name(parameters, index, row)}", texts)
        warned = np.array([bool(w) for w in by_run.values()], dtype=bool)
    values = np.asarray(swept[key], dtype=float)
    out = {name: np.asarray(metrics[name], dtype=float)
           for name in ("peak_vertical_force", "peak_current")}
    out["dip"] = 1000.0 * (np.asarray(metrics["final_height"]) -
                           np.asarray(metrics["lowest_height"]))
    out["impact_energy"] = np.asarray(metrics.get("impact_energy", np.zeros(len(values))),
                                      dtype=float)
    return values, out, warned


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
    notes = style.WarningNotes()
    bare_h, bare, bare_warned = study(args.inertialess, HEIGHT, notes)
    rot_h, rot, rot_warned = study(args.rotors, HEIGHT, notes)
    scales, swept, swept_warned = study(args.sweep, SCALE, notes)
    at = np.flatnonzero(np.isclose(bare_h, SWEEP_DROP))
    if at.size == 0:
        fail(f"{args.inertialess}: no {SWEEP_DROP} m drop for the sweep's scale 0")
    fig, axes = plt.subplots(2, len(PANELS), figsize=(15, 7))
    for col, (metric, label, scale) in enumerate(PANELS):
        top, bottom = axes[0, col], axes[1, col]
        top.plot(bare_h, bare[metric], "o-", label="inertialess servos")
        top.plot(rot_h, rot[metric], "s-", label="with rotor inertia (NPS values)")
        style.mark_warned(top, bare_h, bare[metric], bare_warned)
        style.mark_warned(top, rot_h, rot[metric], rot_warned)
        top.set_xlabel("drop height [m]")
        xs = np.concatenate(([0.0], scales))
        ys = np.concatenate(([bare[metric][at[0]]], swept[metric]))
        bottom.plot(xs, ys, "d-", color="C2")
        bottom.plot([0.0], ys[:1], "o", color="C0", label="inertialess (scale 0)")
        style.mark_warned(bottom, xs, ys, np.concatenate(([bare_warned[at[0]]], swept_warned)))
        bottom.set_xlabel(f"rotor inertia / NPS model's ({SWEEP_DROP:g} m drop)")
        for ax in (top, bottom):
            ax.set_ylabel(label)
            ax.set_yscale(scale if metric != "impact_energy" else "linear")
            ax.grid(True, ls=":", lw=0.5)
    axes[0, 0].legend(fontsize=8)
    axes[1, 0].legend(fontsize=8)
    fig.suptitle("Servo hexapod drops: what the rotors' reflected inertia changes")
    notes.draw(fig)
    save_figure(fig, "--output", args.output, inputs)
    print(args.output)


if __name__ == "__main__":
    main()
