#!/usr/bin/env python3
"""How a search reached its answer, from the /search tables of its results.

A bisection: the criterion's value at every run against the searched
parameter (accepted and rejected points, the threshold, the answer) and the
bracket narrowing round by round. A bisection under a sweep (one search per
swept setting): the boundary itself, the answer with its final bracket
against the swept key over every evaluated point, and each search's bracket
width by round. A minimisation: the objective at every evaluation by round,
start by start (infeasible points apart), the best feasible value so far,
the constraints' violation, and each start's path through the box. Runs
with warnings are ringed, with the warnings' texts in a footnote and on
stderr.

    plot_search.py results/searches/fig6_5b_gains.h5 -o progress.png
"""
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from aquasim import (checked_output, fail, open_or_fail, save_figure,  # noqa: E402
                     script_arguments, search_tables, style, swept_parameters, table, text,
                     warnings_by_run)

ACCEPTED = dict(marker="o", color="tab:green", ls="none", ms=4)
REJECTED = dict(marker="x", color="tab:red", ls="none", ms=5)


def criterion_parts(words):
    """('energy_rise', '<=', 1.0) from 'energy_rise <= 1'; (None, None, None)
    for 'status ok'."""
    match = re.match(r"(\w+).*?(<=|>=)\s*(\S+)$", words)
    if not match or words == "status ok":
        return None, None, None
    return match.group(1), match.group(2), float(match.group(3))


def metric_unit(f, metric):
    for name in ("metrics", "move_metrics", "leg_metrics"):
        units = table(f, name)[1] if name in f else {}
        if metric in units:
            return units[metric]
    return ""


def value_scale(ax, values):
    """Log scale for a positive criterion spanning decades (an energy rise of
    1e-11 J below the boundary and 1e3 J past it)."""
    finite = values[np.isfinite(values)]
    if finite.size and finite.min() > 0 and finite.max() / finite.min() > 1e3:
        ax.set_yscale("log")


def bisection_points(ax, rows, parameter, ylabel, threshold):
    x, y = rows[parameter], rows["value"]
    ok = rows["accepted"].astype(bool)
    ax.plot(x[ok], y[ok], label="criterion holds", **ACCEPTED)
    ax.plot(x[~ok], y[~ok], label="criterion fails", **REJECTED)
    style.mark_warned(ax, x, y, rows["warned"])
    for xi, yi, r in zip(x, y, rows["round"]):
        ax.annotate(str(int(r)), (xi, yi), textcoords="offset points", xytext=(3, 3), fontsize=6)
    if threshold is not None:
        ax.axhline(threshold, color="0.4", ls="--", lw=0.8, label="threshold")
    value_scale(ax, y)
    ax.set_xlabel(style.parameter_label(parameter))
    ax.set_ylabel(ylabel)
    ax.set_title("every run (label: its round)")


def bracket_by_round(ax, rows, parameter):
    rounds = rows["round"]
    last = [np.flatnonzero(rounds == r)[-1] for r in np.unique(rounds)]
    low, high = rows["bracket_low"][last], rows["bracket_high"][last]
    ax.fill_between(np.unique(rounds), low, high, step="post", color="tab:blue", alpha=0.25,
                    label="bracket after the round")
    ok = rows["accepted"].astype(bool)
    ax.plot(rounds[ok], rows[parameter][ok], **ACCEPTED)
    ax.plot(rounds[~ok], rows[parameter][~ok], **REJECTED)
    ax.set_xlabel("round")
    ax.set_ylabel(style.parameter_label(parameter))
    ax.set_title("the bracket narrowing")
    ax.legend()


def plot_bisection(f, search):
    parameter = search["parameters"][0]
    metric, _, threshold = criterion_parts(search["criterion"])
    ylabel = style.metric_label(metric, metric_unit(f, metric)) if metric else "status"
    evaluations, answers = search["evaluations"], search["answers"]
    swept = [(k, v) for k, v in swept_parameters(f) if k != parameter]
    if len(answers["search"]) > 1 and swept:
        return plot_boundary(search, parameter, swept[0], ylabel, threshold)
    rows = {k: v[evaluations["search"] == 0] for k, v in evaluations.items()}
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    bisection_points(axes[0], rows, parameter, ylabel, threshold)
    answer = answers[parameter][0]
    axes[0].axvline(answer, color="tab:blue", lw=0.8, label=f"answer {answer:.6g}")
    axes[0].legend()
    bracket_by_round(axes[1], rows, parameter)
    fig.suptitle(f"{text(f['experiment'].attrs['name'])}: {search['criterion']} — "
                 f"{style.setting(parameter, answer)} "
                 f"(bracket [{answers['bracket_low'][0]:.6g}, {answers['bracket_high'][0]:.6g}], "
                 f"{int(answers['evaluations'][0])} runs)")
    return fig


def criterion_by_setting(ax, search, parameter, swept, ylabel, threshold):
    """The criterion's value against the searched parameter, one line per
    swept setting (coloured by it)."""
    key, per_run = swept
    evaluations = search["evaluations"]
    settings = per_run[search["answers"]["run"].astype(int)]
    colours = plt.cm.viridis((settings - settings.min()) / (np.ptp(settings) or 1))
    for s, colour in zip(search["answers"]["search"], colours):
        rows = evaluations["search"] == s
        order = np.argsort(evaluations[parameter][rows])
        ax.plot(evaluations[parameter][rows][order], evaluations["value"][rows][order], ".-",
                lw=0.7, ms=3, color=colour)
    if threshold is not None:
        ax.axhline(threshold, color="0.4", ls="--", lw=0.8, label="threshold")
        ax.legend()
    value_scale(ax, evaluations["value"])
    mappable = plt.cm.ScalarMappable(cmap="viridis",
                                     norm=plt.Normalize(settings.min(), settings.max()))
    ax.figure.colorbar(mappable, ax=ax, label=style.parameter_label(key))
    ax.set_xlabel(style.parameter_label(parameter))
    ax.set_ylabel(ylabel)
    ax.set_title("the criterion at every run, one line per search")


def plot_boundary(search, parameter, swept, ylabel, threshold):
    """One bisection per swept setting: the boundary across the sweep."""
    key, per_run = swept
    evaluations, answers = search["evaluations"], search["answers"]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    ax = axes[0]
    x = per_run[evaluations["run"].astype(int)]
    ok = evaluations["accepted"].astype(bool)
    ax.plot(x[ok], evaluations[parameter][ok], label="criterion holds", **ACCEPTED)
    ax.plot(x[~ok], evaluations[parameter][~ok], label="criterion fails", **REJECTED)
    style.mark_warned(ax, x, evaluations[parameter], evaluations["warned"])
    at = per_run[answers["run"].astype(int)]
    order = np.argsort(at)
    ax.fill_between(at[order], answers["bracket_low"][order], answers["bracket_high"][order],
                    color="tab:blue", alpha=0.3)
    ax.plot(at[order], answers[parameter][order], "-", color="tab:blue", label="boundary (answer)")
    ax.set_xlabel(style.parameter_label(key))
    ax.set_ylabel(style.parameter_label(parameter))
    ax.set_ylim(np.nanmin(evaluations[parameter]), 1.25 * np.nanmax(answers["bracket_high"]))
    ax.set_title(f"where `{search['criterion']}` stops holding")
    ax.legend()
    criterion_by_setting(axes[1], search, parameter, swept, ylabel, threshold)
    fig.suptitle(f"boundary of {style.parameter_symbol(parameter)[0]} against "
                 f"{style.parameter_symbol(key)[0]} ({len(evaluations['run'])} runs)")
    return fig


def minimisation_progress(ax, rows, objective, unit):
    feasible = rows["violation"] <= 0
    for start in np.unique(rows["start"]):
        mine = (rows["start"] == start) & feasible
        ax.plot(rows["round"][mine], rows["value"][mine], ".", ms=4, label=f"start {start}")
    ax.plot(rows["round"][~feasible], rows["value"][~feasible], "x", color="0.6", ms=3,
            label="infeasible")
    style.mark_warned(ax, rows["round"], rows["value"], rows["warned"])
    rounds = np.unique(rows["round"])
    best = [np.nanmin(np.where(rows["round"] == r, rows["best"], np.inf)) for r in rounds]
    ax.step(rounds, np.where(np.isfinite(best), best, np.nan), where="post", color="k",
            label="best feasible so far")
    finite = rows["value"][feasible & np.isfinite(rows["value"])]
    if finite.size:
        ax.set_ylim(finite.min() - 0.05 * np.ptp(finite) - 1e-9, np.percentile(finite, 90))
    ax.set_xlabel("round")
    ax.set_ylabel(style.metric_label(objective, unit))
    ax.set_title("objective at each evaluation")
    ax.legend(ncol=2)


def search_box(search, rows):
    """{parameter: (low, high)}: the box the minimisation searched, from the
    program's own numbers in its plan ('over P in [LOW, HIGH] ...'); where
    the plan does not say, the span of the evaluated points."""
    box = {}
    for parameter in search["parameters"]:
        match = re.search(re.escape(parameter) + r" in \[([^,\]]+), ([^\]]+)\]", search["plan"])
        try:
            box[parameter] = (float(match.group(1)), float(match.group(2)))
        except (AttributeError, ValueError):
            values = rows[parameter][np.isfinite(rows[parameter])]
            box[parameter] = (values.min(), values.max()) if values.size else (0.0, 1.0)
    return box


def start_paths(ax, rows, parameter, box):
    low, high = box
    for start in np.unique(rows["start"]):
        mine = rows["start"] == start
        ax.plot(rows["round"][mine], rows[parameter][mine], "-", lw=0.8)
    ax.set_ylim(low, high)
    ax.set_xlabel("round")
    ax.set_ylabel(style.parameter_label(parameter))
    ax.set_title(f"{style.parameter_symbol(parameter)[0]} of each start")


def plot_minimisation(f, search):
    # The objective and the box as the program wrote them in /search, not
    # read again from the experiment's YAML text (where a reader of other
    # rules could take [050, 0400] for [40, 256]).
    objective = search["criterion"].split()[1]  # 'minimise METRIC [subject to ...]'
    evaluations, answers = search["evaluations"], search["answers"]
    rows = {k: v[evaluations["search"] == 0] for k, v in evaluations.items()}
    box = search_box(search, rows)
    parameters = search["parameters"]
    columns = max(3, len(parameters))
    fig, axes = plt.subplots(2, columns, figsize=(4 * columns, 7), squeeze=False)
    minimisation_progress(axes[0][0], rows, objective, metric_unit(f, objective))
    ax = axes[0][1]
    violating = rows["violation"] > 0
    ax.plot(rows["round"][violating], rows["violation"][violating], "x", color="tab:red", ms=3)
    ax.set_yscale("log")
    ax.set_xlabel("round")
    ax.set_ylabel("constraint violation")
    ax.set_title(f"{int(violating.sum())} of {violating.size} evaluations infeasible")
    axes[0][2].axis("off")
    axes[0][2].text(0, 0.5, answer_words(search, answers, objective), va="center", fontsize=8)
    for column in range(3, columns):
        axes[0][column].axis("off")
    for column, parameter in enumerate(parameters):
        start_paths(axes[1][column], rows, parameter, box[parameter])
    for column in range(len(parameters), columns):
        axes[1][column].axis("off")
    fig.suptitle(f"{text(f['experiment'].attrs['name'])}: {search['criterion']}")
    return fig


def answer_words(search, answers, objective):
    if not answers["found"][0]:
        return "no feasible point found"
    lines = [f"best: {objective} = {answers['value'][0]:.6g}"]
    lines += [style.setting(p, round(float(answers[p][0]), 4)) for p in search["parameters"]]
    lines += [f"run {int(answers['run'][0])}, {int(answers['evaluations'][0])} runs "
              f"in {int(answers['rounds'][0])} rounds"]
    return "\n".join(lines)


def main():
    style.use()
    args = script_arguments(__doc__).parse_args()
    if args.runs:
        # A bisection's bracket by round, a boundary, a minimiser's path: each
        # is drawn from every evaluation, so a subset would draw a false one.
        fail("--runs: a search's figure draws every evaluation (its bracket, boundary or path "
             "comes from them all); `aquasim info --runs` shows single runs", code=2)
    inputs = [args.results]
    checked_output("--output", args.output, inputs, figure=True)
    with open_or_fail(args.results) as f:
        search = search_tables(f)
        if search is None:
            fail(f"{args.results}: no /search tables (not a search's results)")
        if not len(search["evaluations"].get("run", [])):
            fail(f"{args.results}: the search has no evaluations")
        # The evaluations of runs with warnings, ringed in the panels.
        by_run = warnings_by_run(f)
        runs = search["evaluations"]["run"].astype(int)
        search["evaluations"]["warned"] = np.array([bool(by_run.get(int(r))) for r in runs],
                                                   dtype=bool)
        notes = style.WarningNotes()
        parameters = swept_parameters(f)
        for row, (index, texts) in enumerate(by_run.items()):
            notes.add(style.run_name(parameters, index, row), texts)
        draw = plot_bisection if search["kind"] == "bisect" else plot_minimisation
        fig = draw(f, search)
        notes.draw(fig)
    save_figure(fig, "--output", args.output, inputs)
    print(args.output)


if __name__ == "__main__":
    main()
