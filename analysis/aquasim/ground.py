"""The ground under a hexapod run, as the model defines it (docs/model.md
"Hexapod, the ground"; src/models/hexapod/*_ground.h): the height (up, [m];
the surface's world z is minus it) of the flat plane, a slope, a step or
strip, or a height map read from its file, bilinear between its samples and
clamped to its edge. The replay samples it on a grid to draw it.
"""
import math
import os

import numpy as np

from .files import ResultsError


# The ground types this reader draws: every `model.ground.type` of the
# program (checked against its schema by tests/cli/test_habits.py).
KNOWN_TYPES = ("flat", "slope", "step", "height_map")


class Ground:
    """A ground description (the experiment's `model.ground` mapping, with
    the height map's grid loaded) and its height at world (x, y)."""

    def __init__(self, spec, grid=None):
        self.spec = dict(spec or {"type": "flat"})
        self.kind = self.spec.get("type", "flat")
        self.grid = grid
        if self.kind not in KNOWN_TYPES:
            raise ResultsError(f"ground of type '{self.kind}' is not known to this script")

    def height(self, x, y):
        x = np.asarray(x, dtype=float)
        y = np.asarray(y, dtype=float)
        s = self.spec
        if self.kind == "flat":
            return np.zeros(np.broadcast(x, y).shape)
        if self.kind == "slope":
            d = math.radians(s.get("direction_deg", 0.0))
            along = x * math.cos(d) + y * math.sin(d) - s.get("start", 0.0)
            return math.tan(math.radians(s.get("angle_deg", 5.0))) * np.maximum(0.0, along)
        if self.kind == "step":
            d = math.radians(s.get("direction_deg", 0.0))
            u = x * math.cos(d) + y * math.sin(d) - s.get("distance", 0.5)
            width = s.get("width", 0.0)
            on = (u >= 0.0) & ((width <= 0.0) | (u < width))
            return np.where(on, s.get("height", 0.05), 0.0)
        return self._map_height(x, y)

    def _map_height(self, x, y):
        g = self.grid
        rows, columns = g.shape
        spacing = self.spec.get("spacing", 0.1)
        u = np.clip((x - self.spec.get("origin_x", 0.0)) / spacing, 0.0, columns - 1)
        v = np.clip((y - self.spec.get("origin_y", 0.0)) / spacing, 0.0, rows - 1)
        j = np.minimum(u.astype(int), max(columns - 2, 0))
        i = np.minimum(v.astype(int), max(rows - 2, 0))
        fu = u - j if columns > 1 else np.zeros_like(u)
        fv = v - i if rows > 1 else np.zeros_like(v)
        at = lambda r, c: g[np.minimum(r, rows - 1), np.minimum(c, columns - 1)]  # noqa: E731
        return ((1 - fv) * ((1 - fu) * at(i, j) + fu * at(i, j + 1)) +
                fv * ((1 - fu) * at(i + 1, j) + fu * at(i + 1, j + 1)))

    def sampled(self, extent, spacing=0.05):
        """The ground on a grid covering extent (x_min, x_max, y_min,
        y_max): (x0, y0, dx, dy, heights[rows, columns]); a height map on
        its own samples (so that bilinear between them is the model's)."""
        x_min, x_max, y_min, y_max = extent
        x0, y0 = x_min, y_min
        if self.kind == "height_map":
            spacing = self.spec.get("spacing", 0.1)
            ox, oy = self.spec.get("origin_x", 0.0), self.spec.get("origin_y", 0.0)
            x0 = ox + math.floor((x_min - ox) / spacing) * spacing
            y0 = oy + math.floor((y_min - oy) / spacing) * spacing
        nx = int(math.ceil((x_max - x0) / spacing)) + 1
        ny = int(math.ceil((y_max - y0) / spacing)) + 1
        xs = x0 + spacing * np.arange(nx)
        ys = y0 + spacing * np.arange(ny)
        heights = self.height(xs[np.newaxis, :], ys[:, np.newaxis])
        return x0, y0, spacing, spacing, heights


def read_height_map(path, dataset="height"):
    """The grid of a height-map file (CSV rows, '#' comments; or an HDF5
    2-D dataset), rows along y."""
    if path.endswith((".h5", ".hdf5")):
        import h5py
        with h5py.File(path, "r") as f:
            if dataset not in f:
                raise ResultsError(f"{path}: no dataset '{dataset}'")
            return np.asarray(f[dataset][:], dtype=float)
    rows = []
    with open(path) as f:
        for line in f:
            if not line.strip() or line.startswith("#"):
                continue
            rows.append([float(v) for v in line.split(",")])
    if not rows or any(len(r) != len(rows[0]) for r in rows):
        raise ResultsError(f"{path}: not a grid of heights")
    return np.asarray(rows)


def find_model_file(name, search_dirs):
    """The first of search_dirs/name that exists (name itself if absolute)."""
    if os.path.isabs(name):
        return name if os.path.exists(name) else None
    for d in search_dirs:
        candidate = os.path.join(d, name)
        if os.path.exists(candidate):
            return candidate
    return None
