#!/usr/bin/env python3
"""The measured numbers of docs/reproduction.md, from the thesis experiments'
results files.

Each table of the document sits between `<!-- generated: NAME -->` and
`<!-- end generated -->`, and is made here from results/NAME.h5 (a NAME with
a directory, `searches/error_gain_no_overshoot`, from that file under the
results directory: a search's answers and evaluations). --check
exits 1 (and says which table) when the document's tables differ from what
the current results give; --update rewrites them. A row of a run with
warnings (the /runs `warnings` column) is marked ⚠N, and the table's
footnotes say, for each mark, the run and its warnings; a search's table
notes every evaluated run that warned.

    reproduction.py --results results --check docs/reproduction.md
    reproduction.py --results results --update docs/reproduction.md
"""
import argparse
import math
import os
import re
import sys

import numpy as np

from aquasim import (ResultsError, checked_output, fail, open_results,  # noqa: E402
                     search_tables, style, swept_parameters, table, text, warnings_by_run,
                     write_or_fail)
from aquasim.doc_tables import TableWarnings  # noqa: E402
from aquasim.yaml_text import experiment_text  # noqa: E402

RPM = math.pi / 30
BLOCK = re.compile(r"(<!-- generated: ([\w/]+) -->\n)(.*?)(<!-- end generated -->)", re.S)


SEARCH_WARNINGS = "The search's runs with warnings (a mark in a row: that row's run):"


def warned(f):
    """(TableWarnings for the file's tables, [(run index, name, warnings)] in
    /runs order): each run with its swept settings ('run 3 (G_v = 5)')."""
    parameters = swept_parameters(f)
    runs = [(index, style.run_name(parameters, index, row), texts)
            for row, (index, texts) in enumerate(warnings_by_run(f).items())]
    return TableWarnings(source=os.path.basename(f.filename)), runs


def no_load_table(f, path):
    """Figure 6.1: the no-load speed against the closed form."""
    metrics, _ = table(f, "metrics")
    model = experiment_text(f, path)["model"]
    motor, load, n = model["motor"], model["load"], model["gear"]["ratio"]
    kt, kb, r = motor["torque_constant"], motor["back_emf_constant"], motor["armature_resistance"]
    fc = motor["coulomb_friction"] + load["coulomb_friction"] / n
    fv = motor["viscous_friction"] + load["viscous_friction"] / n ** 2
    j = motor["inertia"] + load["inertia"] / n ** 2
    vs = 75.0
    va = vs - motor["brush_drop_max"] * (1 - 0.5 ** (vs / motor["brush_drop_half_voltage"]))
    steady = (kt * va / r - fc) / (kt * kb / r + fv)
    tau = j / (fv + kt * kb / r)
    final = float(metrics["final_motor_speed"][0])
    rows = [
        ("motor speed at 5 s", f"{final / RPM:.1f} RPM", f"{steady / RPM:.1f} RPM (no-load speed)"),
        ("joint speed at 5 s", f"{final / RPM / 200:.2f} RPM", f"{steady / RPM / 200:.2f} RPM"),
        ("time to 63 % of it", f"{metrics['time_to_63_percent'][0]:.3f} s", f"{tau:.3f} s (J/(Fv + K_t K_b/R))"),
        ("time to 95 % of it", f"{metrics['time_to_95_percent'][0]:.3f} s", f"{tau * math.log(20):.3f} s"),
    ]
    notes, runs = warned(f)
    mark = notes.mark(runs[0][1], runs[0][2])
    lines = [f"| quantity | simulated{mark} | closed form |", "| --- | --- | --- |"]
    lines += [f"| {a} | {b} | {c} |" for a, b, c in rows]
    return "\n".join(lines) + "\n" + notes.footnotes()


def study_table(f):
    """A move-list experiment: one row per run."""
    metrics, _ = table(f, "metrics")
    moves, _ = table(f, "move_metrics")
    status = [text(s) for s in f["runs"]["status"]]
    parameters = swept_parameters(f)
    header = [key.split(".")[-1] for key, _ in parameters] + [
        "status", "moves done [s]", "max overshoot [%]", "overshoot +1/4 rev [%]",
        "mean completion [s]", "sign changes", "clipped [%]"]
    notes, runs = warned(f)
    lines = ["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
    for run in range(len(status)):
        rows = moves["run"] == run
        values = [f"{values[run]:g}" for _, values in parameters] + [
            status[run] + notes.mark(runs[run][1], runs[run][2]),
            f"{metrics['sequence_time'][run]:.3f}",
            f"{np.max(moves['overshoot_percent'][rows]):.2f}",
            f"{moves['overshoot_percent'][rows][0]:.2f}",
            f"{np.nanmean(moves['completion_time'][rows]):.3f}",
            f"{int(np.sum(moves['error_sign_changes'][rows]))}",
            f"{100 * metrics['clipped_fraction'][run]:.1f}",
        ]
        lines.append("| " + " | ".join(values) + " |")
    return "\n".join(lines) + "\n" + notes.footnotes()


def drop_table(f):
    """A drop test: status and the landing metrics."""
    metrics, _ = table(f, "metrics")
    runs = f["runs"][:]
    header = ["status", "reason", "first touchdown [s]", "lowest height [m]", "final height [m]",
              "sag [m]", "settling [s]", "final roll [deg]", "contact changes"]
    notes, named = warned(f)
    lines = ["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
    for run in range(len(runs)):
        message = text(runs["message"][run]) or "-"
        values = [text(runs["status"][run]) + notes.mark(named[run][1], named[run][2]), message,
                  f"{metrics['first_touchdown_time'][run]:.3f}",
                  f"{metrics['lowest_height'][run]:.4f}", f"{metrics['final_height'][run]:.4f}",
                  f"{metrics['sag'][run]:.4f}", f"{metrics['settling_time'][run]:.2f}",
                  f"{math.degrees(metrics['final_roll'][run]):.2f}",
                  f"{int(metrics['contact_changes'][run])}"]
        lines.append("| " + " | ".join(values) + " |")
    if "peak_current" in metrics:  # servo joints: the drives' side too
        header = ["peak vertical force [N]", "peak current [A]", "peak V_s [V]",
                  "clipped fraction", "counter overflows", "tracking max [rad]"]
        lines += ["", "| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
        for run in range(len(runs)):
            values = [f"{metrics['peak_vertical_force'][run]:.4g}",
                      f"{metrics['peak_current'][run]:.4g}",
                      f"{metrics['peak_source_voltage'][run]:.4g}",
                      f"{metrics['clipped_fraction'][run]:.3g}",
                      f"{int(metrics['counter_overflows'][run])}",
                      f"{metrics['tracking_max'][run]:.3g}"]
            lines.append("| " + " | ".join(values) + " |")
    if "impact_energy" in metrics:  # rotor inertia: the rotors' side
        header = ["energy absorbed at touchdown [J]", "peak inertial torque [N*m]"]
        lines += ["", "| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
        for run in range(len(runs)):
            values = [f"{metrics['impact_energy'][run]:.4g}",
                      f"{metrics['peak_inertial_torque'][run]:.4g}"]
            lines.append("| " + " | ".join(values) + " |")
    return "\n".join(lines) + "\n" + notes.footnotes()


def markdown(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
    return "\n".join(lines + ["| " + " | ".join(row) + " |" for row in rows]) + "\n"


def number(value, digits=5):
    return f"{value:.{digits}g}" if np.isfinite(value) else "-"


def bisection_table(f, search):
    """A bisection (one row per search: the swept settings, the answer, the
    final bracket, the runs it took)."""
    parameter = search["parameters"][0]
    answers = search["answers"]
    swept = [(k, v) for k, v in swept_parameters(f) if k != parameter]
    symbol = style.parameter_label(parameter)
    header = [style.parameter_label(k) for k, _ in swept] + [
        f"answer {symbol}", "final bracket", "criterion value", "runs", "rounds", "outcome"]
    notes, runs = warned(f)
    by_index = {index: (name, texts) for index, name, texts in runs}
    rows = []
    for i in range(len(answers["search"])):
        run = int(answers["run"][i])
        rows.append([f"{v[run]:g}" for _, v in swept] + [
            number(answers[parameter][i]),
            f"[{number(answers['bracket_low'][i])}, {number(answers['bracket_high'][i])}]",
            number(answers["value"][i], 3), str(int(answers["evaluations"][i])),
            str(int(answers["rounds"][i])),
            text(answers["outcome"][i]) + notes.mark(*by_index.get(run, ("", [])))])
    for _, name, texts in runs:  # every evaluated run that warned
        notes.mark(name, texts)
    return (f"Criterion: `{search['criterion']}`.\n\n" + markdown(header, rows)
            + notes.footnotes(SEARCH_WARNINGS))


def minimisation_table(f, search):
    """A minimisation: each start's first point and its best feasible point,
    then the answer."""
    parameters = search["parameters"]
    e, answers = search["evaluations"], search["answers"]
    symbols = [style.parameter_symbol(p)[0] for p in parameters]
    objective = search["criterion"].split()[1]  # 'minimise METRIC subject to ...'
    unit = next((u[objective] for u in (table(f, "metrics")[1], table(f, "move_metrics")[1])
                 if objective in u), "")
    header = ["start", "from (" + ", ".join(symbols) + ")", f"{objective} there [{unit}]",
              "best feasible (" + ", ".join(symbols) + ")", f"its {objective} [{unit}]", "runs"]
    notes, runs = warned(f)
    by_index = {index: (name, texts) for index, name, texts in runs}
    mark = lambda i: notes.mark(*by_index.get(int(e["run"][i]), ("", [])))  # noqa: E731
    rows = []
    for start in np.unique(e["start"][e["search"] == 0]):
        mine = np.flatnonzero((e["search"] == 0) & (e["start"] == start))
        first = mine[0]
        feasible = mine[e["violation"][mine] <= 0]
        best = feasible[np.argmin(e["value"][feasible])] if feasible.size else None
        at = lambda i: ", ".join(number(e[p][i], 4) for p in parameters)  # noqa: E731
        rows.append([str(int(start)), at(first) + mark(first), number(e["value"][first]),
                     at(best) + mark(best) if best is not None else "none",
                     number(e["value"][best]) if best is not None else "-", str(mine.size)])
    found = bool(answers["found"][0])
    words = ("Answer: " + ", ".join(f"{s} {answers[p][0]:.4g}" for s, p in zip(symbols, parameters))
             + f" at {answers['value'][0]:.5g} {unit} (run {int(answers['run'][0])}"
             + notes.mark(*by_index.get(int(answers["run"][0]), ("", []))) + ", "
             f"{int(answers['evaluations'][0])} runs in {int(answers['rounds'][0])} rounds)"
             if found else "No feasible point found")
    for _, name, texts in runs:  # every evaluated run that warned
        notes.mark(name, texts)
    return (f"Objective and constraints: {search['criterion']}.\n\n" + markdown(header, rows)
            + f"\n{words}.\n" + notes.footnotes(SEARCH_WARNINGS))


def generate(results, name, read):
    """The table NAME from RESULTS/NAME.h5 (its path appended to `read`)."""
    path = os.path.join(results, f"{name}.h5")
    read.append(path)
    try:
        with open_results(path) as f:
            search = search_tables(f)
            if search is not None:
                draw = bisection_table if search["kind"] == "bisect" else minimisation_table
                return draw(f, search)
            if name == "fig6_1_no_load":
                return no_load_table(f, path)
            if name.startswith("droptest"):
                return drop_table(f)
            return study_table(f)
    except ResultsError as e:
        fail(str(e))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--results", default="results", help="directory of NAME.h5 files")
    action = parser.add_mutually_exclusive_group(required=True)
    action.add_argument("--check", metavar="DOC")
    action.add_argument("--update", metavar="DOC")
    args = parser.parse_args()
    document = args.check or args.update
    if args.update:
        # Rewritten in place, so read too; never a device, FIFO or directory.
        checked_output("--update", document)
    with open(document) as f:
        old = f.read()
    stale = []
    read = []

    def replace(match):
        fresh = generate(args.results, match.group(2), read)
        if fresh != match.group(3):
            stale.append(match.group(2))
        return match.group(1) + fresh + match.group(4)

    new = BLOCK.sub(replace, old)
    if not BLOCK.search(old):
        fail(f"{document}: no generated tables")
    if args.update:
        write_or_fail("--update", document, new, read)
        print(f"{document}: {len(stale)} table(s) updated")
    elif stale:
        print(f"{document}: tables differ from the current results: {', '.join(stale)} "
              "(make docs updates them)", file=sys.stderr)
        sys.exit(1)
    else:
        print(f"{document}: every table matches the current results")


if __name__ == "__main__":
    main()
