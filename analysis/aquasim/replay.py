"""The data of a 3D replay page (analysis/view.py): for each chosen run of a
hexapod results file its recorded pose, joint angles, contacts and ground
forces (float64, base64), its events, its warnings (texts, [] for none), its
leg geometry and its ground (the experiment's, with the run's swept keys
applied), plus the plots to draw.
The page (viewer/src) draws the legs from the angles through the model's
forward kinematics.
"""
import base64
import math
import os

import numpy as np

from .files import ResultsError, signal, text, warnings
from .ground import Ground, find_model_file, read_height_map
from .yaml_text import experiment_text, load

LEGS = range(1, 7)
BODY_SIGNALS = ["body_x", "body_y", "body_z", "roll", "pitch", "yaw"]
LEG_SIGNALS = [f"leg{n}_{s}" for n in LEGS for s in ("theta1", "theta2", "theta3", "contact")]
FORCE_SIGNALS = [f"leg{n}_force_{a}" for n in LEGS for a in "xyz"]
MARKED_EVENTS = ("touchdown", "release", "lift_off", "counter_overflow", "touchdown_off_plan")
GEOMETRY_DEFAULTS = {"l0": 0.375, "l1": 0.2, "l2": 0.52, "l3": 1.02}
BODY_DEFAULTS = {"radius": 0.3, "height": 0.5}
DEG = 180 / math.pi


def _b64(values, dtype="<f8"):
    return base64.b64encode(np.ascontiguousarray(values, dtype=dtype).tobytes()).decode("ascii")


def resolved_experiment(f, path):
    return experiment_text(f, path, "resolved")


def require_hexapod(f, path, experiment):
    kind = (experiment.get("model") or {}).get("type")
    if kind != "hexapod":
        raise ResultsError(f"{path}: runs of a '{kind}' model; the replay draws hexapod runs "
                           "(model.type: hexapod)")
    missing = [s for s in BODY_SIGNALS + LEG_SIGNALS if s not in f["signals"]]
    if missing:
        raise ResultsError(
            f"{path}: the replay needs the body pose, every joint angle and contact, and "
            f"{len(missing)} of them were not recorded ({', '.join(missing[:6])}"
            f"{', ...' if len(missing) > 6 else ''}); record them (output.signals: [body_*, "
            "roll, pitch, yaw, 'leg*_theta?', leg*_contact] or all signals)")


def _set_path(tree, dotted, value):
    keys = dotted.split(".")
    for k in keys[:-1]:
        tree = tree.setdefault(k, {})
    tree[keys[-1]] = value


def run_experiment(f, path, experiment, run):
    """The experiment of one run: the resolved one with its swept keys."""
    import copy
    resolved = copy.deepcopy(experiment)
    if "parameters" not in f:
        return resolved, []
    row = f["parameters"][run]
    label = []
    for name in row.dtype.names:
        value = row[name]
        if row.dtype[name].kind == "f":
            value = float(value)
            shown = f"{value:g}"
        else:
            value = load(value, f"{path}: /parameters '{name}' of run {run}")
            shown = value.get("type", str(value)) if isinstance(value, dict) else str(value)
        _set_path(resolved, name, value)
        label.append(f"{name.split('.')[-1]} {shown}")
    return resolved, label


def _extent(signals, geometry, margin=0.6):
    reach = sum(geometry.values()) + margin
    x, y = signals["body_x"], signals["body_y"]
    return (float(np.min(x)) - reach, float(np.max(x)) + reach,
            float(np.min(y)) - reach, float(np.max(y)) + reach)


def ground_payload(model, extent, search_dirs, read):
    spec = dict(model.get("ground") or {"type": "flat"})
    kind = spec.get("type", "flat")
    grid = None
    if kind == "height_map":
        found = find_model_file(spec["file"], search_dirs)
        if found is None:
            raise ResultsError(
                f"the height map '{spec['file']}' (model.ground.file, relative to the experiment "
                f"file) is not in {', '.join(search_dirs) or 'any folder'}; give its folder "
                "with --experiment-dir")
        read.append(found)
        grid = read_height_map(found, spec.get("dataset", "height"))
    ground = Ground(spec, grid)
    out = {"type": kind, "description": ", ".join(f"{k} {v}" for k, v in spec.items()),
           "extent": dict(zip(("x_min", "x_max", "y_min", "y_max"), extent))}
    if kind != "flat":
        x0, y0, dx, dy, heights = ground.sampled(extent)
        out["grid"] = {"nx": int(heights.shape[1]), "ny": int(heights.shape[0]), "x0": x0,
                       "y0": y0, "dx": dx, "dy": dy, "heights": _b64(heights, "<f4")}
    return out


def _events(f, run):
    if "events" not in f:
        return []
    table = f["events"][:]
    rows = table[table["run"] == run]
    out = []
    for r in rows:
        kind = text(r["kind"])
        if kind not in MARKED_EVENTS:
            continue
        index = int(r["index"])
        leg = index // 10 if kind == "counter_overflow" else index
        value = float(r["value"])
        out.append([float(r["time"]), kind, leg, value if math.isfinite(value) else None])
    return out


def run_payload(f, path, experiment, run, wanted, search_dirs, read):
    status = text(f["runs"]["status"][run])
    message = text(f["runs"]["message"][run])
    n = int(f["runs"]["samples"][run])
    if n == 0:
        raise ResultsError(f"{path}: run {run} recorded no samples ({status}: {message})")
    resolved, label = run_experiment(f, path, experiment, run)
    model = resolved.get("model") or {}
    legs = model.get("legs") or {}
    geometry = {k: float(legs.get(k, v)) for k, v in GEOMETRY_DEFAULTS.items()}
    body = model.get("body") or {}
    time = f["time"]
    times = time[run, :n] if time.ndim == 2 else time[:n]
    signals, units = {}, {}
    for name in wanted:
        if name in f["signals"]:
            signals[name], units[name] = signal(f, name, run)
    extent = _extent(signals, geometry)
    return {
        "index": run, "id": text(f["runs"]["id"][run]), "status": status, "message": message,
        "warnings": warnings(f, int(f["runs"]["index"][run])), "samples": n,
        "label": ", ".join(label), "time": _b64(times),
        "geometry": {**geometry, **{k: float(body.get(k, v)) for k, v in BODY_DEFAULTS.items()}},
        "ground": ground_payload(model, extent, search_dirs, read),
        "units": units, "signals": {k: _b64(v) for k, v in signals.items()},
        "events": _events(f, run),
    }


def default_plots(f, leg):
    """Height, roll and pitch, a leg's vertical force and (servo joints) its
    armature currents: whichever were recorded."""
    have = set(f["signals"])
    plots = []
    if "height" in have:
        plots.append(["height"])
    plots.append([s for s in ("roll", "pitch") if s in have])
    if f"leg{leg}_force_z" in have:
        plots.append([f"leg{leg}_force_z"])
    currents = [f"leg{leg}_current{j}" for j in (1, 2, 3) if f"leg{leg}_current{j}" in have]
    if currents:
        plots.append(currents)
    return [p for p in plots if p]


def plot_specs(f, path, plots):
    """Each plot's title, unit (rad shown in deg) and signals; one unit per
    plot."""
    specs = []
    for names in plots:
        for name in names:
            if name not in f["signals"]:
                raise ResultsError(f"{path}: --plot: signal '{name}' was not recorded")
        units = {text(f["signals"][n].attrs.get("unit", "")) for n in names}
        if len(units) > 1:
            raise ResultsError(f"--plot {','.join(names)}: one plot, one unit (these are in "
                               f"{', '.join(sorted(units))})")
        unit = units.pop()
        scale = DEG if unit == "rad" else 1.0
        specs.append({"title": ", ".join(names), "unit": "deg" if unit == "rad" else unit,
                      "scale": scale, "signals": list(names)})
    return specs


def replay_payload(f, path, runs, plots, force_scale, search_dirs, read=None):
    """The page's data; the files it reads besides the results (height
    maps) are appended to `read`."""
    read = [] if read is None else read
    experiment = resolved_experiment(f, path)
    require_hexapod(f, path, experiment)
    total = len(f["runs"])
    for run in runs:
        if not 0 <= run < total:
            raise ResultsError(f"{path}: no run {run} (the file holds runs 0 to {total - 1})")
    specs = plot_specs(f, path, plots)
    wanted = BODY_SIGNALS + LEG_SIGNALS + FORCE_SIGNALS + sorted(
        {s for p in specs for s in p["signals"]})
    return {
        "format": "aquasim-replay", "version": 1,
        # The name as the program wrote it (an attribute, no YAML reading).
        "source": {"file": os.path.basename(path),
                   "name": text(f["experiment"].attrs.get("name", experiment.get("name", ""))),
                   "git_revision": text(f.attrs.get("git_revision", "")),
                   "created_utc": text(f.attrs.get("created_utc", ""))},
        "force_scale": force_scale, "plots": specs,
        "runs": [run_payload(f, path, experiment, r, wanted, search_dirs, read) for r in runs],
    }
