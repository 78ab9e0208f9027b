"""A results file as pandas tables and xarray arrays (see __init__.py)."""
from .files import WARNINGS_COLUMN, ResultsError, open_results, text, warnings, warnings_by_run


def _pandas():
    try:
        import pandas
    except ImportError as e:  # pragma: no cover - depends on the machine
        raise ResultsError("pandas is needed for tables (Debian: python3-pandas)") from e
    return pandas


def _frame(dataset):
    """A compound dataset as a DataFrame, text columns decoded."""
    pandas = _pandas()
    data = dataset[:]
    columns = {}
    for name in data.dtype.names:
        values = data[name]
        if values.dtype.kind in "OSU":
            values = [text(v) for v in values]
        columns[name] = values
    return pandas.DataFrame(columns)


class Results:
    """An open aquasim results file. A context manager; close() closes it."""

    def __init__(self, path):
        self.path = path
        self.file = open_results(path)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self):
        self.file.close()

    @property
    def name(self):
        """The experiment's name."""
        return text(self.file["experiment"].attrs["name"])

    @property
    def resolved(self):
        """Every key of run 0 with its value (YAML text)."""
        return text(self.file["experiment/resolved"][()])

    def parameters(self):
        """The swept keys' values, one row per run, indexed by run (empty
        columns without a sweep)."""
        runs = _frame(self.file["runs"])[["index"]].rename(columns={"index": "run"})
        if "parameters" in self.file:
            runs = runs.join(_frame(self.file["parameters"]))
        return runs.set_index("run")

    def metric_units(self):
        """{metric: unit} of the run metrics and the per-item metrics."""
        units = {}
        for table in ("metrics", self.item_table()):
            if table and table in self.file:
                dataset = self.file[table]
                units.update({n: text(dataset.attrs[n]) for n in dataset.dtype.names
                              if n in dataset.attrs})
        return units

    def runs(self):
        """One row per run, indexed by run: id, status, message, warnings
        (what the run did that its numbers should be read with, several
        joined by "; ", "" for none; "" for every run of a file written before
        aquasim had warnings), samples, end_time and the solver's statistics,
        then the swept keys (named by their key paths), then the run metrics.
        df.attrs["units"] holds the metrics' units."""
        frame = _frame(self.file["runs"]).rename(columns={"index": "run"}).set_index("run")
        if WARNINGS_COLUMN not in frame.columns:
            frame.insert(list(frame.columns).index("message") + 1, WARNINGS_COLUMN, "")
        frame = frame.join(self.parameters())
        if "metrics" in self.file:
            metrics = _frame(self.file["metrics"]).set_index("run")
            clash = [c for c in metrics.columns if c in frame.columns]
            frame = frame.join(metrics.rename(columns={c: f"{c} (metric)" for c in clash}))
        frame.attrs["units"] = self.metric_units()
        return frame

    def warnings(self, run=None):
        """The warnings of run `run` (its index) as a list of texts ([] for
        none); without `run`, {run: [texts]} for every run. A file written
        before aquasim had warnings has none."""
        return warnings_by_run(self.file) if run is None else warnings(self.file, run)

    def item_table(self):
        """The per-item table's name (move_metrics, leg_metrics) or None."""
        if "metrics" not in self.file:
            return None
        return text(self.file["metrics"].attrs.get("item_table", "")) or None

    def items(self):
        """The per-item metrics (per move, per leg), one row per run and
        item, with each run's swept keys joined on."""
        name = self.item_table()
        if name is None or name not in self.file:
            raise ResultsError(f"{self.path}: no per-item metrics table")
        frame = _frame(self.file[name])
        frame = frame.join(self.parameters(), on="run")
        frame.attrs["units"] = self.metric_units()
        return frame

    def signal_names(self):
        return list(self.file["signals"])

    def signal(self, name):
        """One signal of every run as an xarray.DataArray with dims (run,
        time), coordinates run (the runs' indices) and time [s], attrs units
        and description; NaN after a run's last sample."""
        try:
            import xarray
        except ImportError as e:  # pragma: no cover - depends on the machine
            raise ResultsError("xarray is needed for signals (Debian: python3-xarray)") from e
        if name not in self.file["signals"]:
            raise ResultsError(f"{self.path}: signal '{name}' was not recorded "
                               f"(recorded: {', '.join(self.file['signals'])})")
        dataset = self.file["signals"][name]
        runs = self.file["runs"]["index"][:]
        time = self.file["time"][:]
        return xarray.DataArray(
            dataset[:], dims=("run", "time"), name=name,
            coords={"run": runs, "time": ("time", time, {"units": "s"})},
            attrs={"units": text(dataset.attrs["unit"]),
                   "description": text(dataset.attrs.get("description", ""))})

    def signals(self, names=None):
        """Several signals (all by default) as an xarray.Dataset."""
        import xarray
        names = self.signal_names() if names is None else names
        return xarray.Dataset({n: self.signal(n) for n in names})

    def events(self):
        """The events, one row each: run, time [s], kind, index, value."""
        return _frame(self.file["events"])
