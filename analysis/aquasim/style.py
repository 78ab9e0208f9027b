"""One look for every figure the analysis scripts draw: swept settings and
metrics named by their symbols with units (G_e, G_v, G_i; K, D; drop height
[m]) instead of key paths and column names, panel titles from the swept
setting (never a run's hash), constrained layout (no title overlapping a
panel), a sensible least span for axes of near-constant signals, every run
drawn or an explicit selection announced, runs with warnings marked ("⚠
warning (clipping)" in their label, a ring around their points) with the
warnings' texts in a footnote of the figure and on stderr, and vector output
by the file's extension (.pdf, .svg) as well as .png.
"""
import sys
import textwrap

import numpy as np

# Swept keys by their symbols: key path (or its last part) -> (symbol, unit).
_SYMBOLS = {
    "error_gain": ("G_e", ""),
    "velocity_gain": ("G_v", ""),
    "current_gain": ("G_i", "V/A"),
    "drop_height": ("drop height", "m"),
    "stiffness": ("K", "N·m/rad"),
    "damping": ("D", "N·m·s/rad"),
    "update_period": ("Δt", "s"),
    "control_period": ("T_c", "s"),
    "roll_deg": ("initial roll", "deg"),
    "pitch_deg": ("initial pitch", "deg"),
    "roll_rate": ("initial roll rate", "rad/s"),
    "pitch_rate": ("initial pitch rate", "rad/s"),
    "yaw_rate": ("initial yaw rate", "rad/s"),
    "model.joints.rotor_inertia.scale": ("rotor inertia / NPS model's", ""),
    "model.ground.angle_deg": ("slope", "deg"),
    "model.ground.height": ("step height", "m"),
    "forward_speed": ("v", "m/s"),
    "duty_factor": ("β", ""),
    "substeps": ("substeps", ""),
    "rtol": ("rtol", ""),
}
# Where a key sits, when it says more than the symbol (a knee's gain).
_PLACES = {"shoulder": "shoulder", "knee1": "knee 1", "knee2": "knee 2"}

# Metric columns by their names in words (unit from the file).
_METRICS = {
    "sequence_time": "time to finish the moves",
    "clipped_fraction": "fraction of ticks clipped",
    "peak_current": "peak |I_a|",
    "rms_error": "RMS position error",
    "overshoot_percent": "overshoot",
    "completion_time": "completion time",
    "settling_time": "settling time",
    "sag": "sag below the stance",
    "peak_vertical_force": "peak vertical force",
    "lowest_height": "lowest body height",
    "final_height": "final body height",
    "peak_source_voltage": "peak |V_s|",
    "tracking_rms": "RMS tracking error",
    "impact_energy": "energy absorbed at touchdown",
    "energy_rise": "energy rise after touchdown",
}


def use():
    """The shared matplotlib settings (call before making figures)."""
    import matplotlib
    matplotlib.rcParams.update({
        "figure.constrained_layout.use": True,
        "font.size": 9, "axes.titlesize": 9, "axes.labelsize": 9, "legend.fontsize": 7,
        "xtick.labelsize": 8, "ytick.labelsize": 8,
        "axes.grid": True, "grid.linestyle": ":", "grid.linewidth": 0.5,
        "savefig.dpi": 120, "lines.linewidth": 1.2,
    })


def parameter_symbol(key):
    """(symbol, unit) of a swept key path."""
    last = key.split(".")[-1]
    symbol, unit = _SYMBOLS.get(key) or _SYMBOLS.get(last) or (last.replace("_", " "), "")
    for part, words in _PLACES.items():
        if f".{part}." in key:
            symbol = f"{symbol} ({words})"
    return symbol, unit


def parameter_label(key):
    """An axis label for a swept key: 'G_v', 'drop height [m]'."""
    symbol, unit = parameter_symbol(key)
    return f"{symbol} [{unit}]" if unit else symbol


def setting(key, value):
    """'G_v = 5', 'drop height = 0.3 m'."""
    symbol, unit = parameter_symbol(key)
    number = f"{value:g}" if isinstance(value, (float, int, np.floating, np.integer)) else value
    return f"{symbol} = {number}" + (f" {unit}" if unit else "")


def run_setting(parameters, index):
    """The swept settings of run `index` ('G_e = 150, G_v = 5'), '' without a sweep."""
    return ", ".join(setting(key, values[index]) for key, values in parameters)


def run_name(parameters, index, row=None):
    """'run 3 (G_e = 150, G_v = 5)', 'run 0' without a sweep (the swept
    values from row `row` of the tables, by default the run's index)."""
    setting = run_setting(parameters, index if row is None else row)
    return f"run {index}" + (f" ({setting})" if setting else "")


def metric_label(name, units):
    """An axis label for a metric column: 'overshoot [%]', 'sag below the stance [m]'."""
    unit = units.get(name, "") if isinstance(units, dict) else units
    words = _METRICS.get(name, name.replace("_", " "))
    return f"{words} [{unit}]" if unit and unit != "1" else words


def wrapped_to_figure(text, fig, size):
    """`text` wrapped into lines that fit the figure's width at font size
    `size` [pt] (a failed run's message is long)."""
    import textwrap
    # A character of a proportional font is about 0.55 of its size wide.
    width = int(0.9 * fig.get_figwidth() * 72 / (0.55 * size))
    return "\n".join(textwrap.wrap(text, width)) or text


def row_title(axes_row, title):
    """A title over a row of panels: centred over the row's middle panel and
    wrapped to the figure's width, so a failed run's long message is never
    clipped at the figure's edge."""
    ax = axes_row[len(axes_row) // 2]
    ax.set_title(wrapped_to_figure(title, ax.figure, ax.title.get_fontsize()))


def least_span(ax, values, span):
    """Widen the y axis to at least `span` around the data, so numerical
    noise of 1e-15 does not fill the panel."""
    finite = np.asarray(values)[np.isfinite(values)]
    if finite.size == 0:
        return
    low, high = finite.min(), finite.max()
    if high - low < span:
        middle = 0.5 * (high + low)
        ax.set_ylim(middle - span / 2, middle + span / 2)


def run_list(selection):
    """The run indices of a --runs value, '0,3,5', '2-6' or '0,4-6', in
    order, each once; ValueError for other text."""
    runs = []
    for part in selection.split(","):
        part = part.strip()
        if not part:
            continue
        try:
            if "-" in part[1:]:
                first, last = part.split("-", 1)
                runs.extend(range(int(first), int(last) + 1))
            else:
                runs.append(int(part))
        except ValueError:
            raise ValueError(f"--runs {selection}: expected run indices such as 0,3,5 or 2-6") \
                from None
    if not runs:
        raise ValueError(f"--runs {selection!r}: no runs given")
    return list(dict.fromkeys(runs))


def ranges(indices):
    """'0-2, 5, 7-9' of sorted run indices."""
    parts, start = [], None
    for i, index in enumerate(indices):
        if start is None:
            start = index
        if i + 1 == len(indices) or indices[i + 1] != index + 1:
            parts.append(f"{start}" if start == index else f"{start}-{index}")
            start = None
    return ", ".join(parts)


def chosen_rows(indices, selection):
    """Which of a file's runs (their indices, in /runs order) a summary
    figure draws: all without --runs; with it a boolean mask of those
    listed, and a note on stderr naming the runs left out. ValueError for a
    run not in the file."""
    indices = [int(i) for i in indices]
    if not selection:
        return np.ones(len(indices), dtype=bool)
    wanted = run_list(selection)
    missing = sorted(set(wanted) - set(indices))
    if missing:
        raise ValueError(f"no run {', '.join(map(str, missing))} in the file "
                         f"(runs {ranges(sorted(indices))})")
    mask = np.array([i in wanted for i in indices], dtype=bool)
    left_out = [i for i, keep in zip(indices, mask) if not keep]
    if left_out:
        print(f"note: drawing {int(mask.sum())} of {len(indices)} runs (--runs); left out: "
              f"{ranges(sorted(left_out))}", file=sys.stderr)
    return mask


def subset_label(indices, keep):
    """' (runs 0-20 of 154)' for a figure drawing a subset, else ''."""
    if keep.all():
        return ""
    chosen = [int(i) for i, k in zip(indices, keep) if k]
    return f" (runs {ranges(chosen)} of {len(keep)})"


def choose_runs(all_runs, selection, most, limit=None):
    """The runs to draw: those listed in `selection` ('0,3,5', '2-6'), else
    all when at most `most` (and the figure's own `limit`), else that many
    spread over the file with a note on stderr."""
    capped = limit is not None and limit < most
    most = min(most, limit) if limit is not None else most
    if selection:
        wanted = run_list(selection)
        chosen = [r for r in all_runs if r[0] in wanted]
        missing = sorted(set(wanted) - {r[0] for r in chosen})
        if missing:
            raise ValueError(f"no run {', '.join(map(str, missing))} in the file "
                             f"(runs {all_runs[0][0]}-{all_runs[-1][0]})")
        return chosen
    if len(all_runs) <= most:
        return all_runs
    from .files import spread
    chosen = spread(all_runs, most)
    more = f"at most {most} in this figure" if capped else "--max-runs N for more"
    print(f"note: drawing {len(chosen)} of {len(all_runs)} runs, spread over the file "
          f"(--runs A,B,... to choose, {more})", file=sys.stderr)
    return chosen


# Runs with warnings (the /runs `warnings` column: what a run that ended did
# that its numbers should be read with): a mark in their label, a ring
# around their points in summary plots, the texts in the figure's footnote.
WARNING_SIGN = "⚠"
WARNING_COLOR = "#b35900"  # dark orange: apart from failed runs' red
WARNED_POINTS = dict(marker="o", ls="none", ms=11, mfc="none", mec=WARNING_COLOR, mew=1.4)
FOOTNOTE_SIZE = 7
FOOTNOTE_LINES = 12  # warnings in a footnote; stderr has all


def warning_kinds(texts):
    """The kinds of warnings ('chatter', 'clipping'), each once, in order: a
    warning's text up to its first colon."""
    kinds = []
    for line in texts:
        kind = line.split(":", 1)[0].strip()
        if kind and kind not in kinds:
            kinds.append(kind)
    return kinds


def warning_mark(texts):
    """'⚠ warning (chatter, support lost)' for a run with warnings, '' without."""
    if not texts:
        return ""
    return f"{WARNING_SIGN} warning ({', '.join(warning_kinds(texts))})"


def warned_label(label, texts):
    """A run's label with its warning mark: 'G_e = 150 ⚠ warning (clipping)'."""
    mark = warning_mark(texts)
    return f"{label} {mark}" if mark else label


class WarningNotes:
    """The warnings of the runs a figure draws: add() each run as it is
    drawn; draw(fig) puts their texts in the figure's footnote (below the
    panels, inside the layout) and on stderr ("note: run 3 (slope = 15 deg)
    has a warning: chatter: ..."). Nothing for a figure whose runs have
    none."""

    def __init__(self):
        self.entries = []
        self.undrawn = []  # runs with warnings the figure leaves out

    def not_drawn(self, by_run, drawn):
        """Notes the runs of `by_run` ({run: [texts]}) with warnings that are
        not among the `drawn` runs (indices): the footnote names them."""
        shown = set(drawn)
        self.undrawn += [run for run, texts in by_run.items() if texts and run not in shown]

    def add(self, who, texts):
        """Records run `who` ('run 3 (slope = 15 deg)') with its warnings;
        returns whether it has any."""
        if texts:
            self.entries.append((who, list(texts)))
        return bool(texts)

    def __bool__(self):
        return bool(self.entries or self.undrawn)

    def lines(self):
        return [f"{who}: {line}" for who, texts in self.entries for line in texts]

    def footnote(self, width, most=FOOTNOTE_LINES):
        """The footnote's text, wrapped to `width` characters: the first
        `most` warnings, then how many more stderr lists."""
        runs = len(self.entries)
        head = (f"{WARNING_SIGN} {runs} run{'s' if runs != 1 else ''} with warnings "
                "(their numbers should be read with them):" if runs else
                f"{WARNING_SIGN} runs with warnings:")
        lines = self.lines()
        body = [textwrap.fill(line, width, subsequent_indent="    ") for line in lines[:most]]
        if len(lines) > most:
            body.append(f"... and {len(lines) - most} more warnings (all of them on stderr, and "
                        "in `aquasim info`)")
        if self.undrawn:
            body.append(textwrap.fill(self.undrawn_words(), width, subsequent_indent="    "))
        return "\n".join([head] + body)

    def undrawn_words(self):
        runs = ", ".join(str(r) for r in self.undrawn)
        return (f"runs with warnings not drawn here: {runs} (--runs to draw them; "
                "`aquasim info` lists their warnings)")

    def draw(self, fig):
        if not self:
            return None
        for who, texts in self.entries:
            for line in texts:
                print(f"note: {who} has a warning: {line}", file=sys.stderr)
        if self.undrawn:
            print(f"note: {self.undrawn_words()}", file=sys.stderr)
        # About 0.55 em per character of the footnote's font.
        width = max(40, int(fig.get_figwidth() * 72 / (0.55 * FOOTNOTE_SIZE)) - 4)
        return fig.supxlabel(self.footnote(width), x=0.005, ha="left", fontsize=FOOTNOTE_SIZE,
                             color=WARNING_COLOR, multialignment="left")


def mark_warned(ax, x, y, warned):
    """Rings the points of runs with warnings (boolean mask `warned`),
    labelled for the legend; returns whether there were any."""
    warned = np.asarray(warned, dtype=bool)
    if not warned.any():
        return False
    label = f"{WARNING_SIGN} warning (note below)"
    if label in ax.get_legend_handles_labels()[1]:
        label = None  # once in the legend
    ax.plot(np.asarray(x)[warned], np.nan_to_num(np.asarray(y, dtype=float)[warned]),
            label=label, **WARNED_POINTS)
    return True
