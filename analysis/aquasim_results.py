"""Reading aquasim results files (layout version 1, see README.md).

Shared by the analysis scripts: opens a file, checks it is an aquasim
results file, and yields each run's samples with their units.
"""
import sys

import h5py
import numpy as np

LAYOUT_VERSION = 1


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
    return f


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
    """(index, id, status, message) for every run in the file."""
    table = f["runs"][:]
    for row in table:
        yield (int(row["index"]), text(row["id"]), text(row["status"]),
               text(row["message"]))


def fail(message):
    print(f"error: {message}", file=sys.stderr)
    sys.exit(1)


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
