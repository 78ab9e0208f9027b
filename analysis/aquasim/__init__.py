"""Reading aquasim results files (HDF5, layout version 1) into pandas and
xarray, and the helpers the analysis scripts share.

    import aquasim
    with aquasim.Results("fig6_3.h5") as r:
        runs = r.runs()              # DataFrame: one row per run, status, swept keys, metrics
        moves = r.items()            # DataFrame: the per-move (per-leg) table, with the run's keys
        speed = r.signal("motor_speed")   # xarray.DataArray (run, time), attrs units
        events = r.events()          # DataFrame: run, time, kind, index, value

From a clone the package is analysis/aquasim (the analysis scripts import it
as their neighbour); installed, it is in PREFIX/lib/python3/dist-packages
(on Python's path for PREFIX /usr, the Debian package's) and next to the
installed scripts. Needs h5py and numpy; runs() and the tables need pandas,
signal() xarray (Debian: python3-pandas, python3-xarray).
"""
from .files import (LAYOUT_VERSION, ResultsError, fail, open_or_fail, open_results, runs,
                    script_arguments, search_tables, signal, spread, swept_parameters, table, text)
from .frames import Results
from . import style

__all__ = ["LAYOUT_VERSION", "Results", "ResultsError", "fail", "open_or_fail", "open_results",
           "runs", "script_arguments", "search_tables", "signal", "spread", "style",
           "swept_parameters", "table", "text"]
