"""Opening aquasim results files (layout version 1, README.md "Results
files") with h5py: the check that a file is one, a signal's samples for one
run, the runs and their warnings, a table as columns with its units, the
swept numeric keys, and the command line and error exit the figure scripts
share.
"""
import sys

import h5py
import numpy as np

LAYOUT_VERSION = 1

# The /runs column of what a run did that its numbers should be read with
# (chatter, support lost, clipping, ...), several joined by "; ", "" for
# none. Files of aquasim versions before it have no such column: no warnings.
WARNINGS_COLUMN = "warnings"
WARNINGS_SEPARATOR = "; "


class ResultsError(Exception):
    """A file that is not a readable aquasim results file."""


def open_results(path):
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        raise ResultsError(f"{path}: cannot open as HDF5 ({e})") from e
    if f.attrs.get("format") != "aquasim-results":
        f.close()
        raise ResultsError(f"{path}: not an aquasim results file")
    version = int(f.attrs.get("layout_version", -1))
    if version != LAYOUT_VERSION:
        f.close()
        raise ResultsError(
            f"{path}: layout version {version}, this script reads {LAYOUT_VERSION}")
    try:
        check_runs_agree(f, path)
    except BaseException:
        f.close()
        raise
    return f


# Tables with a row per run, in /runs order (/parameters only with a sweep).
RUN_TABLES = ("metrics", "timing/wall_time", "parameters")
REQUIRED = ("runs", "metrics", "events", "time", "signals", "timing/wall_time")


def _length(f, path, name):
    dataset = f[name]
    if not isinstance(dataset, h5py.Dataset) or dataset.ndim != 1:
        raise ResultsError(f"{path}: /{name} is not a table (corrupted)")
    return dataset.shape[0]


def _column(f, path, name, column):
    try:
        return f[name][column]
    except (OSError, ValueError, KeyError) as e:
        raise ResultsError(f"{path}: /{name} has no readable '{column}' column ({e})") from e


def check_runs_agree(f, path):
    """Refuses (ResultsError) a file whose tables and signals disagree on
    the runs, as the program's reader does (src/io/results_file.cc): /metrics,
    /timing/wall_time and /parameters have a row per run of /runs, every
    signal is [runs, samples of /time], /metrics' run column is /runs' index
    row for row, the per-item table and the events name the file's runs in
    ascending order, and no run has more samples than /time."""
    for name in REQUIRED:
        if name not in f:
            raise ResultsError(f"{path}: an aquasim results file without /{name} (corrupted)")
    runs = _length(f, path, "runs")
    for name in RUN_TABLES:
        if name in f:
            rows = _length(f, path, name)
            if rows != runs:
                raise ResultsError(f"{path}: /{name} has {rows} rows for {runs} runs "
                                   "(corrupted: a table was cut or extended)")
    samples = _length(f, path, "time")
    for name, dataset in f["signals"].items():
        shape = getattr(dataset, "shape", None)
        if shape is None or len(shape) != 2:
            raise ResultsError(f"{path}: /signals/{name} is not a [run, sample] dataset "
                               "(corrupted)")
        if shape != (runs, samples):
            raise ResultsError(f"{path}: /signals/{name} is {shape[0]} x {shape[1]} for {runs} "
                               f"runs of {samples} samples (corrupted)")
    index = np.asarray(_column(f, path, "runs", "index"))
    # The warnings column is text where there is one (files of aquasim
    # versions before it have none: no warnings).
    if WARNINGS_COLUMN in (f["runs"].dtype.names or ()):
        if f["runs"].dtype[WARNINGS_COLUMN].kind not in "OSU":
            raise ResultsError(f"{path}: /runs' 'warnings' column is not text (corrupted)")
    recorded = np.asarray(_column(f, path, "runs", "samples"))
    if runs and int(recorded.max()) > samples:
        run = int(index[int(np.argmax(recorded))])
        raise ResultsError(f"{path}: /runs says run {run} recorded {int(recorded.max())} "
                           f"samples, /time holds {samples} (corrupted)")
    metrics = np.asarray(_column(f, path, "metrics", "run"))
    if not np.array_equal(metrics, index):
        row = int(np.flatnonzero(metrics != index)[0])
        raise ResultsError(f"{path}: /metrics row {row} is of run {int(metrics[row])}, /runs "
                           f"row {row} of run {int(index[row])} (corrupted)")
    item_table = text(f["metrics"].attrs.get("item_table", ""))
    for name in ["events"] + ([item_table] if item_table else []):
        if name not in f:
            raise ResultsError(f"{path}: /{name} is missing (corrupted)")
        if _length(f, path, name) == 0:
            continue
        named = np.asarray(_column(f, path, name, "run"))
        bad = ~np.isin(named, index)
        bad[1:] |= named[1:] < named[:-1]
        if bad.any():
            row = int(np.flatnonzero(bad)[0])
            raise ResultsError(f"{path}: /{name} row {row} names run {int(named[row])}, which "
                               "the file does not hold in that place (corrupted)")


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def signal(f, name, run, expected_unit=None):
    """Samples of one signal for one run (NaN padding removed)."""
    if name not in f["signals"]:
        raise ResultsError(f"signal '{name}' was not recorded "
                           f"(recorded: {', '.join(f['signals'])})")
    dataset = f["signals"][name]
    unit = text(dataset.attrs["unit"])
    if expected_unit is not None and unit != expected_unit:
        raise ResultsError(f"signal '{name}' is in {unit}, expected {expected_unit}")
    n = int(f["runs"]["samples"][run])
    return np.asarray(dataset[run, :n]), unit


def runs(f):
    """(index, id, status, message) for every run in the file (its warnings:
    warnings(f, index))."""
    table = f["runs"][:]
    for row in table:
        yield (int(row["index"]), text(row["id"]), text(row["status"]),
               text(row["message"]))


def split_warnings(line):
    """The warnings of one /runs `warnings` text, as a list ([] for "")."""
    line = text(line).strip()
    return [w.strip() for w in line.split(WARNINGS_SEPARATOR) if w.strip()] if line else []


def warnings_by_run(f):
    """{run index: [warning texts]} of every run in the file ([] for a run
    without warnings, and for every run of a file without the column)."""
    dataset = f["runs"]
    index = [int(i) for i in dataset["index"]]
    if WARNINGS_COLUMN not in (dataset.dtype.names or ()):
        return {i: [] for i in index}
    return {i: split_warnings(line) for i, line in zip(index, dataset[WARNINGS_COLUMN])}


def warnings(f, run):
    """The warnings of run `run` (its /runs index) as a list of texts, e.g.
    ["clipping: the drivers were at their 75 V clip in 11.7 % of their updates
    (more than 1 %)"]; [] for none and for a file written before aquasim had
    warnings."""
    index = np.asarray(f["runs"]["index"])
    rows = np.flatnonzero(index == run)
    if rows.size == 0:
        raise ResultsError(f"no run {run} in the file"
                           + (f" (runs {int(index.min())}-{int(index.max())})" if index.size
                              else " (it holds no runs)"))
    names = f["runs"].dtype.names or ()
    if WARNINGS_COLUMN not in names:
        return []
    return split_warnings(f["runs"][WARNINGS_COLUMN][int(rows[0])])


def fail(message, code=1):
    """Print the error and exit: 1 for a file that cannot be drawn, 2 for a
    command line that asks for what the script does not do."""
    print(f"error: {message}", file=sys.stderr)
    sys.exit(code)


def table(f, name):
    """A compound dataset as {column: numpy array}, with its units."""
    if name not in f:
        return {}, {}
    data = f[name][:]
    columns = {field: data[field] for field in data.dtype.names}
    units = {field: text(f[name].attrs[field]) for field in data.dtype.names
             if field in f[name].attrs}
    return columns, units


def swept_parameters(f):
    """[(key path, values per run)] of the numeric swept keys."""
    if "parameters" not in f:
        return []
    data = f["parameters"][:]
    return [(field, data[field]) for field in data.dtype.names if data[field].dtype.kind == "f"]


def search_tables(f):
    """The /search group of a search's results file as a dict: kind
    ('bisect' | 'minimize'), criterion (its words), parameters (searched key
    paths), plan, evaluations and answers ({column: array}); None for a file
    without a search."""
    if "search" not in f:
        return None
    group = f["search"]
    return {
        "kind": text(group.attrs["kind"]),
        "criterion": text(group.attrs["criterion"]),
        "parameters": [p for p in text(group.attrs["parameters"]).split(",") if p],
        "plan": text(group.attrs.get("plan", "")),
        "evaluations": table(f, "search/evaluations")[0],
        "answers": table(f, "search/answers")[0],
    }


def script_arguments(doc, results_help="aquasim results file (HDF5)", max_runs=False):
    """The command line every figure script takes: RESULTS -o FIGURE
    [--max-runs N]. Returns (args, open results file); exits 1 on a file that
    is not aquasim results."""
    import argparse
    parser = argparse.ArgumentParser(description=doc.split("\n\n")[0])
    parser.add_argument("results", help=results_help)
    parser.add_argument("-o", "--output", required=True, help="figure file (.png, .pdf, .svg)")
    if max_runs:
        parser.add_argument("--max-runs", type=int, default=12,
                            help="draw at most this many runs, spread over the file (default 12;"
                                 " a note says when runs are left out)")
    parser.add_argument("--runs", help="draw these runs only (indices, e.g. 0,3,5 or 2-6; a note "
                                       "names those left out)")
    return parser


def open_or_fail(path):
    try:
        return open_results(path)
    except ResultsError as e:
        fail(str(e))


def spread(items, most):
    """At most `most` of `items`, evenly spread, first and last included."""
    if len(items) <= most:
        return items
    picks = np.unique(np.linspace(0, len(items) - 1, most).round().astype(int))
    return [items[i] for i in picks]
