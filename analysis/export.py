#!/usr/bin/env python3
"""Writes a results file's run table (or its per-item table, or its events)
as CSV or JSON for spreadsheets and other tools: one row per run with its
index, id, status, message, warnings (what the run did that its numbers
should be read with, several joined by "; ", "" for none and for files
written before aquasim had warnings), the swept keys and the metrics (the
table aquasim.Results.runs() gives); each CSV column named "name [unit]"
where it has a unit, JSON with the units under "units".

    export.py fig6_3.h5 -o fig6_3.csv
    export.py fig6_3.h5 --table items --format json -o moves.json
"""
import argparse
import json
import math
import sys

from aquasim import Results, ResultsError, checked_output, fail, write_or_fail


def rows_of(results, which):
    if which == "runs":
        return results.runs()
    if which == "items":
        return results.items()
    return results.events()


def as_json(frame, units):
    """JSON: {"units": {column: unit}, "rows": [{column: value}, ...]}, NaN as null."""
    records = []
    for row in frame.reset_index().to_dict(orient="records"):
        records.append({k: (None if isinstance(v, float) and math.isnan(v) else
                            v.item() if hasattr(v, "item") else v) for k, v in row.items()})
    return json.dumps({"units": units, "rows": records}, indent=1, allow_nan=False) + "\n"


def as_csv(frame, units):
    """CSV: one header row, each column named "name [unit]" where it has a unit."""
    frame = frame.rename(columns={c: f"{c} [{units[c]}]" for c in frame.columns if units.get(c)})
    return frame.to_csv(index=False, lineterminator="\n")


# The formats by name, each a function (table, units by column) -> text. A
# new format is one entry here (docs/design-notes.md, "What adding a part
# takes"): --format offers every key.
FORMATS = {"csv": as_csv, "json": as_json}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("results", help="aquasim results file (HDF5)")
    parser.add_argument("-o", "--output", help="file to write (default: standard output)")
    parser.add_argument("--format", choices=sorted(FORMATS), default="csv")
    parser.add_argument("--table", choices=("runs", "items", "events"), default="runs",
                        help="runs (default), the per-item metrics, or the events")
    args = parser.parse_args(argv)
    if args.output is not None:
        checked_output("--output", args.output, [args.results])
    try:
        with Results(args.results) as results:
            frame = rows_of(results, args.table)
            units = {"end_time": "s", "time": "s"}
            if args.table != "events":
                units.update(results.metric_units())
    except ResultsError as e:
        fail(str(e))
    if args.table == "runs":
        frame = frame.reset_index()
    text = FORMATS[args.format](frame, units)
    if args.output is not None:
        write_or_fail("--output", args.output, text, [args.results])
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()
