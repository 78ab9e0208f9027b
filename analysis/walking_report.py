#!/usr/bin/env python3
"""The measured numbers of docs/walking.md, from the walking experiments'
results files (experiments/walking/NAME.yaml -> RESULTS/NAME.h5).

Each table of the document sits between `<!-- generated: NAME -->` and
`<!-- end generated -->` and is made here from RESULTS/NAME.h5. --check
exits 1 (and says which table) when the document's tables differ from what
the current results give; --update rewrites them. A row of a run with
warnings (the /runs `warnings` column: chatter, support lost, statically
unstable, clipping, ...) is marked ⚠N, and the table's footnotes say, for
each mark, the run and its warnings.

    walking_report.py --results results/walking --check docs/walking.md
    walking_report.py --results results/walking --update docs/walking.md
"""
import argparse
import math
import os
import re
import sys

from aquasim import (ResultsError, checked_output, fail, open_results, table,  # noqa: E402
                     text, warnings, write_or_fail)
from aquasim.doc_tables import TableWarnings  # noqa: E402

BLOCK = re.compile(r"(<!-- generated: (\w+) -->\n)(.*?)(<!-- end generated -->)", re.S)
DEG = 180 / math.pi
READ = []  # the results files the tables were made from


def opened(path):
    READ.append(path)
    return open_results(path)


def parameter(f, run, key):
    """A swept parameter's value for a run, as text ('' if not swept)."""
    if "parameters" not in f or key not in f["parameters"].dtype.names:
        return ""
    value = f["parameters"][key][run]
    return text(value) if not isinstance(value, float) else f"{value:g}"


def status_of(f, run, mark=""):
    """'ok', 'failed: MESSAGE', with a warning mark after the status word."""
    status = text(f["runs"]["status"][run]) + mark
    message = text(f["runs"]["message"][run])
    return status if not message else f"{status}: {message}"


def run_warnings(f, run):
    """Row `run`'s warnings ([] for none, and in files without them)."""
    return warnings(f, int(f["runs"]["index"][run]))


def who(f, run, label=""):
    """'run 3 (15)': the run a footnote is about, with its row's label."""
    index = int(f["runs"]["index"][run])
    return f"run {index}" + (f" ({label})" if label else "")


def rows_table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return "\n".join(lines) + "\n"


def walk_row(m, run):
    return [f"{m['commanded_speed'][run] * 100:.1f}",
            f"{m['mean_speed'][run] * 100:.3f}",
            f"{m['speed_error'][run] * 100:+.2f}",
            f"{m['lateral_drift'][run] * 1000:.3g}",
            f"{m['heading_drift'][run] * DEG:.3g}",
            f"{m['heave_pp'][run] * 1000:.2f}",
            f"{m['pitch_pp'][run] * DEG:.3f}",
            f"{m['min_stability_margin'][run]:.3f}",
            f"{m['cost_of_transport'][run]:.2f}"]


WALK_HEADER = ["v commanded [cm/s]", "v reached [cm/s]", "error [%]", "lateral drift [mm]",
               "heading drift [deg]", "heave p-p [mm]", "pitch p-p [deg]", "min margin [m]",
               "cost of transport"]


def single_walk(f):
    """A one-run walk: speed, drift, oscillation, margin, cost; energy."""
    m, _ = table(f, "metrics")
    legs, _ = table(f, "leg_metrics")
    notes = TableWarnings(source=os.path.basename(f.filename))
    row = walk_row(m, 0)
    row[0] += notes.mark(who(f, 0), run_warnings(f, 0))
    out = rows_table(WALK_HEADER, [row]) + notes.footnotes()
    duty = ", ".join(f"{d:.3f}" for d in legs["duty_factor"])
    energy = m["electrical_energy"][0]
    parts = [("copper", "copper_loss"), ("brushes", "brush_loss"), ("friction", "friction_loss"),
             ("joints' work", "joint_work"), ("K_b - K_t", "emf_constant_difference")]
    shares = ", ".join(f"{name} {m[key][0] / energy * 100:.1f} %" for name, key in parts)
    out += (f"\nRealised duty factor, legs 1-6: {duty}. Electrical energy "
            f"{energy:.0f} J: {shares}. Peak current: shoulder "
            f"{m['peak_current_shoulder'][0]:.2f} A, knee 1 {m['peak_current_knee1'][0]:.2f} A, "
            f"knee 2 {m['peak_current_knee2'][0]:.2f} A; early touchdowns "
            f"{m['early_touchdowns'][0]:.0f} of {m['lift_offs'][0]:.0f} steps.\n")
    return out


def speed_duty(f):
    m, _ = table(f, "metrics")
    legs, _ = table(f, "leg_metrics")
    notes = TableWarnings(source=os.path.basename(f.filename))
    rows = []
    for run in range(len(m["mean_speed"])):
        duty = legs["duty_factor"][legs["run"] == run]
        pattern = parameter(f, run, "model.joints.gait.pattern")
        label = f"{pattern} {m['commanded_speed'][run] * 100:.1f} cm/s"
        rows.append([pattern + notes.mark(who(f, run, label), run_warnings(f, run)),
                     f"{m['commanded_speed'][run] * 100:.1f}",
                     f"{duty.mean():.3f}",
                     f"{m['speed_error'][run] * 100:+.2f}",
                     f"{m['min_stability_margin'][run]:.3f}",
                     f"{m['peak_current_knee1'][run]:.2f}",
                     f"{m['rms_current_knee1'][run]:.2f}",
                     f"{m['electrical_energy'][run]:.0f}",
                     f"{m['cost_of_transport'][run]:.2f}"])
    return rows_table(["pattern", "v [cm/s]", "duty factor", "speed error [%]", "min margin [m]",
                       "knee 1 peak [A]", "knee 1 RMS [A]", "energy [J]", "cost of transport"],
                      rows) + notes.footnotes()


def gains(f):
    m, _ = table(f, "metrics")
    notes = TableWarnings(source=os.path.basename(f.filename))
    rows = []
    for run in range(len(m["mean_speed"])):
        gain = parameter(f, run, "model.joints.knee1.error_gain")
        rows.append([gain + notes.mark(who(f, run, f"G_e {gain}"), run_warnings(f, run)),
                     f"{m['tracking_rms'][run] * 1000:.2f}",
                     f"{m['tracking_max'][run] * 1000:.2f}",
                     f"{m['peak_current'][run]:.2f}",
                     f"{m['peak_source_voltage'][run]:.1f}",
                     f"{m['clipped_fraction'][run]:.4f}",
                     f"{m['electrical_energy'][run]:.0f}",
                     f"{m['speed_error'][run] * 100:+.3f}"])
    return rows_table(["G_e", "tracking RMS [mrad]", "tracking max [mrad]", "peak current [A]",
                       "peak V_s [V]", "clipped", "energy [J]", "speed error [%]"], rows) + \
        notes.footnotes()


def terrain(f, key, label, words):
    m, _ = table(f, "metrics")
    notes = TableWarnings(source=os.path.basename(f.filename))
    rows = []
    for run in range(len(m["mean_speed"])):
        value = parameter(f, run, key) or text(f["runs"]["id"][run])
        width = parameter(f, run, "model.ground.width")
        wide = width not in ("", "0")
        mark = notes.mark(who(f, run, words.format(value) + (f", width {width} m" if wide else "")),
                          run_warnings(f, run))
        rows.append([value + (f" (width {width})" if wide else ""), status_of(f, run, mark),
                     f"{m['walk_distance'][run]:.2f}",
                     f"{m['min_stability_margin'][run]:.3f}",
                     f"{m['negative_margin_time'][run]:.3f}",
                     f"{m['early_touchdowns'][run]:.0f} / {m['late_touchdowns'][run]:.0f}",
                     f"{m['peak_current'][run]:.1f}",
                     f"{m['cost_of_transport'][run]:.2f}"])
    return rows_table([label, "status", "distance [m]", "min margin [m]",
                       "negative margin [s]", "early / late touchdowns", "peak current [A]",
                       "cost of transport"], rows) + notes.footnotes()


def rotor_walks(f):
    """The walks with rotor inertia against the same walks without
    (tripod_flat.h5 and wave_5cms.h5 next to this file)."""
    m, _ = table(f, "metrics")
    folder = os.path.dirname(f.filename)
    notes = TableWarnings()
    rows = []
    for run, (gait, name) in enumerate((("tripod 10 cm/s", "tripod_flat"),
                                        ("wave 5 cm/s", "wave_5cms"))):
        with opened(os.path.join(folder, f"{name}.h5")) as g:
            bare, _ = table(g, "metrics")
            bare_mark = notes.mark(f"{name}.h5 {who(g, 0, gait + ', no rotor inertia')}",
                                   run_warnings(g, 0))
        mark = notes.mark(f"{os.path.basename(f.filename)} {who(f, run, gait + ', NPS rotors')}",
                          run_warnings(f, run))
        for label, source, k, impact in (("none" + bare_mark, bare, 0, "0"),
                                         ("NPS" + mark, m, run,
                                          f"{m['impact_energy'][run]:.0f}")):
            rows.append([gait, label,
                         f"{source['mean_speed'][k] * 100:.3f}",
                         f"{source['min_stability_margin'][k]:.3f}",
                         f"{source['heave_pp'][k] * 1000:.2f}",
                         f"{source['peak_current'][k]:.1f}",
                         f"{source['rms_current_knee1'][k]:.2f}",
                         f"{source['tracking_rms'][k] * 1000:.2f}",
                         f"{source['late_touchdowns'][k]:.0f} / {source['lift_offs'][k]:.0f}",
                         f"{source['contact_changes'][k]:.0f}", impact,
                         f"{source['cost_of_transport'][k]:.2f}"])
    return rows_table(["gait", "rotor inertia", "v reached [cm/s]", "min margin [m]",
                       "heave p-p [mm]", "peak current [A]", "knee 1 RMS [A]",
                       "tracking RMS [mrad]", "late touchdowns / steps", "contact changes",
                       "impact energy [J]", "cost of transport"], rows) + notes.footnotes()


TABLES = {
    "rotor_walks": rotor_walks,
    "tripod_flat": single_walk,
    "wave_5cms": single_walk,
    "rough_terrain": single_walk,
    "turn": single_walk,
    "speed_duty": speed_duty,
    "gains_walking": gains,
    "slope": lambda f: terrain(f, "model.ground.angle_deg", "slope [deg]", "slope {} deg"),
    "step": lambda f: terrain(f, "model.ground.height", "step [m]", "step {} m"),
}


def make(name, results):
    path = os.path.join(results, f"{name}.h5")
    try:
        with opened(path) as f:
            return TABLES[name](f)
    except (ResultsError, KeyError) as e:
        fail(f"{path}: {e}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--results", required=True, help="folder of the walking results files")
    mode = parser.add_mutually_exclusive_group(required=True)
    mode.add_argument("--check", metavar="DOC", help="exit 1 if DOC's tables are out of date")
    mode.add_argument("--update", metavar="DOC", help="rewrite DOC's tables")
    args = parser.parse_args()
    document = args.check or args.update
    if args.update:
        # Rewritten in place, so read too; never a device, FIFO or directory.
        checked_output("--update", document)
    with open(document, encoding="utf-8") as stream:
        original = stream.read()
    stale = []

    def replace(match):
        name = match.group(2)
        if name not in TABLES:
            fail(f"{document}: no table called '{name}'")
        fresh = make(name, args.results)
        if fresh != match.group(3):
            stale.append(name)
        return match.group(1) + fresh + match.group(4)

    updated = BLOCK.sub(replace, original)
    if args.check:
        if stale:
            print(f"{document}: out of date: {', '.join(stale)}", file=sys.stderr)
            sys.exit(1)
        print(f"{document}: every table matches")
        return
    write_or_fail("--update", document, updated, READ)
    print(f"{document}: {len(stale)} table(s) updated" if stale else f"{document}: up to date")


if __name__ == "__main__":
    main()
