#!/usr/bin/env python3
"""A 3D replay of hexapod runs in the browser: one self-contained HTML file
(no server, nothing fetched when it opens) holding the runs' recorded poses,
joint angles, contacts and ground forces, and the viewer (three.js and
uPlot, bundled from viewer/ at build time). Open it from disk.

    view.py results.h5 -o view.html [--run N | --runs A,B,...]
            [--plot SIGNAL[,SIGNAL...]]... [--leg N] [--force-scale M_PER_N]
            [--experiment-dir DIR]

--runs takes indices and ranges (0,3,5 or 0-9). Without --plot the page
plots height, roll and pitch, leg N's vertical force and (servo joints) its
armature currents. A height map is read from its file, relative to the
experiment file: --experiment-dir gives that folder when it is not the
current directory's. Exit 1 on a file that is not hexapod results, a run
not in it, a missing height map, a --force-scale that is not a finite
positive number, or an output that names an input (the results file, the
viewer, a height map) or is not a regular file (a directory, /dev/null, a
FIFO); the output is then not written (aquasim/outputs.py).
"""
import argparse
import json
import math
import os
import re
import sys

from aquasim import ResultsError, checked_output, fail, open_results, style, write_or_fail
from aquasim.replay import default_plots, replay_payload

HERE = os.path.dirname(os.path.abspath(__file__))


def viewer_script():
    """The bundled viewer: $AQUASIM_VIEWER_JS, the installed copy next to
    this script, or the build tree's ($AQUASIM_BUILD_DIR, default build/)."""
    candidates = []
    if os.environ.get("AQUASIM_VIEWER_JS"):
        candidates.append(os.environ["AQUASIM_VIEWER_JS"])
    candidates.append(os.path.join(HERE, "viewer", "aquasim-viewer.js"))
    build = os.environ.get("AQUASIM_BUILD_DIR", os.path.join(HERE, "..", "build"))
    candidates.append(os.path.join(build, "viewer", "aquasim-viewer.js"))
    for path in candidates:
        if os.path.isfile(path):
            with open(path, encoding="utf-8") as f:
                return path, f.read()
    fail("the viewer is not built (looked for " + ", ".join(candidates) + "): build it with "
         "`make build` (needs Node.js, npm and viewer/node_modules: scripts/bootstrap.sh) or "
         "set AQUASIM_VIEWER_JS")


# Characters that could end or confuse the script element the JSON sits in
# (`</script>`, `<!--`, `-->`) or a JavaScript reader (U+2028, U+2029), as
# JSON escapes: JSON.parse gives the same text back.
JSON_ESCAPES = str.maketrans({"<": "\\u003c", ">": "\\u003e", "&": "\\u0026",
                              "\u2028": "\\u2028", "\u2029": "\\u2029"})


def script_json(payload):
    """The payload as JSON that is inert inside <script type=application/json>:
    no <, >, & or line separators, and no NaN or Infinity (not JSON)."""
    try:
        data = json.dumps(payload, separators=(",", ":"), allow_nan=False)
    except ValueError as e:
        fail(f"the replay data holds a number JSON cannot carry ({e})")
    return data.translate(JSON_ESCAPES)


def page(payload, script):
    data = script_json(payload)
    title = f"aquasim replay: {payload['source']['name']} ({payload['source']['file']})"
    title = title.replace("&", "&amp;").replace("<", "&lt;")
    script = re.sub(r"</(script)", r"<\\/\1", script, flags=re.IGNORECASE)
    return ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            f"<title>{title}</title><meta name=\"generator\" content=\"aquasim view.py\">"
            "<meta name=\"viewport\" content=\"width=device-width\"></head><body>\n"
            f"<script type=\"application/json\" id=\"aquasim-replay\">{data}</script>\n"
            f"<script>{script}</script>\n</body></html>\n")


def arguments():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("results", help="aquasim results file (HDF5) of a hexapod experiment")
    parser.add_argument("-o", "--output", required=True, help="the page to write (.html)")
    which = parser.add_mutually_exclusive_group()
    which.add_argument("--run", type=int, help="the run to replay (default 0)")
    which.add_argument("--runs", help="runs to replay side by side or overlaid (0,3,5 or 0-9)")
    parser.add_argument("--plot", action="append", default=[],
                        help="signals to plot together (one unit), comma-separated; repeatable")
    parser.add_argument("--leg", type=int, default=1, choices=range(1, 7),
                        help="the leg whose force and currents the default plots show (1)")
    parser.add_argument("--force-scale", type=float, default=1e-3, metavar="M_PER_N",
                        help="force arrows' length per newton [m/N] (default 1e-3: 1 m per 1000 N)")
    parser.add_argument("--experiment-dir", action="append", default=[],
                        help="folder of the experiment file, where a height map is looked up")
    return parser.parse_args()


def main():
    args = arguments()
    if not (math.isfinite(args.force_scale) and args.force_scale > 0):
        fail(f"--force-scale {args.force_scale}: must be a finite number > 0 [m/N]")
    try:
        runs = style.run_list(args.runs) if args.runs else [args.run or 0]
    except ValueError as e:
        fail(str(e))
    script_path, script = viewer_script()
    inputs = [args.results, script_path]
    checked_output("--output", args.output, inputs)
    try:
        with open_results(args.results) as f:
            plots = ([p.split(",") for p in args.plot] if args.plot
                     else default_plots(f, args.leg))
            search = args.experiment_dir + [os.getcwd()]
            payload = replay_payload(f, args.results, runs, plots, args.force_scale, search,
                                     read=inputs)
    except ResultsError as e:
        fail(str(e))
    written = write_or_fail("--output", args.output, page(payload, script), inputs)
    size = os.path.getsize(written)
    print(f"{args.output}: {len(runs)} run(s), {size / 1e6:.2f} MB", file=sys.stderr)


if __name__ == "__main__":
    main()
