"""Reading aquasim results files (HDF5, layout version 1) into pandas and
xarray, and the helpers the analysis scripts share.

    import aquasim
    with aquasim.Results("fig6_3.h5") as r:
        runs = r.runs()              # DataFrame: one row per run, status, swept keys, metrics
        moves = r.items()            # DataFrame: the per-move (per-leg) table, with the run's keys
        speed = r.signal("motor_speed")   # xarray.DataArray (run, time), attrs units
        events = r.events()          # DataFrame: run, time, kind, index, value
        r.warnings(3)                # run 3's warnings: ["clipping: ...", ...], [] for none

    with aquasim.open_results("slope.h5") as f:   # h5py, as the figure scripts read
        aquasim.warnings(f, 3)       # the same list; aquasim.warnings_by_run(f): {run: [...]}

From a clone the package is analysis/aquasim (the analysis scripts import it
as their neighbour); installed, it is in PREFIX/lib/python3/dist-packages
(on Python's path for PREFIX /usr, the Debian package's) and next to the
installed scripts. Needs h5py and numpy; runs() and the tables need pandas,
signal() xarray (Debian: python3-pandas, python3-xarray).

Opening a file checks that its tables agree on the runs (/runs, /metrics,
/parameters, /timing/wall_time and every signal have a row per run; the
per-item tables and the events name the file's runs) and raises
ResultsError naming the table and the counts otherwise. Writing goes
through write_output() (outputs.py): never over an input or a device, and
atomically.
"""
from .files import (LAYOUT_VERSION, ResultsError, fail, open_or_fail, open_results, runs,
                    script_arguments, search_tables, signal, split_warnings, spread,
                    swept_parameters, table, text, warnings, warnings_by_run)
from .frames import Results
from .outputs import (OutputError, checked_output, claim_output, save_figure, write_or_fail,
                      write_output)
from . import style

__all__ = ["LAYOUT_VERSION", "OutputError", "Results", "ResultsError", "checked_output",
           "claim_output", "fail", "open_or_fail", "open_results", "runs", "save_figure",
           "script_arguments", "search_tables", "signal", "split_warnings", "spread", "style",
           "swept_parameters", "table", "text", "warnings", "warnings_by_run", "write_or_fail",
           "write_output"]
