#!/usr/bin/env python3
"""Proves that a change did not move any result: runs every shipped
experiment (experiments/thesis, experiments/studies, bench/*.yaml) with two
aquasim programs and compares every dataset bit for bit, every dataset
attribute and the root attributes, leaving out only what records when,
how long and by which program and command line a file was made (created_utc,
command_line, program_version, git_revision, /timing) and the content
checksums (new in the second program, or covering those root attributes).

    scripts/compare_builds.py OLD_AQUASIM NEW_AQUASIM [EXPERIMENT...] [-j N] [--all-names]

Exit code 0 when every experiment gives the same datasets, 1 otherwise (the
differing datasets and table columns are named, numeric ones with their
largest difference relative to the old values' largest magnitude). What only
the new program writes (a dataset, attribute or table column) is listed as
added, not as a difference. Build the old program from a worktree:
    git worktree add /tmp/base origin/main && cmake -S /tmp/base -B /tmp/base/build \\
      && cmake --build /tmp/base/build --target aquasim
"""
import argparse
import glob
import os
import subprocess
import sys
import tempfile

try:
    import h5py
    import numpy as np
except ImportError:
    # A python3 without h5py (a pyenv or venv one): run again under the one
    # scripts/find-python.sh picks ($AQUASIM_PYTHON, then Debian's).
    finder = os.path.join(os.path.dirname(os.path.abspath(__file__)), "find-python.sh")
    found = subprocess.run([finder], stdout=subprocess.PIPE, text=True).stdout.strip()
    if not found or os.path.realpath(found) == os.path.realpath(sys.executable):
        sys.exit("compare_builds.py: no Python with h5py (see scripts/find-python.sh)")
    os.execv(found, [found] + sys.argv)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
IGNORED_ROOT = {"created_utc", "command_line", "program_version", "git_revision",
                "content_checksum"}


def content(path):
    """Every dataset's bytes (tables: numbers by bytes, text by value) and
    attributes, but the ones named above."""
    found = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if name.startswith("timing"):
                return
            for key, value in obj.attrs.items():
                if key != "content_checksum":
                    found[f"{name}@{key}"] = str(value)
            if not isinstance(obj, h5py.Dataset):
                return
            value = obj[()]
            if obj.dtype.names:
                # A column at a time, so a column a version adds is an addition
                # and the others still compare.
                for field in obj.dtype.names:
                    column = value[field]
                    found[f"{name}.{field}"] = column if column.dtype.kind != "O" else list(column)
            elif obj.shape == ():
                found[name] = bytes(value)
            else:
                found[name] = value
        f.visititems(visit)
        for key, value in f.attrs.items():
            if key not in IGNORED_ROOT:
                found[f"/@{key}"] = str(value)
    return found


def same(a, b):
    """Bit for bit (arrays: dtype, shape and bytes)."""
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return (isinstance(a, np.ndarray) and isinstance(b, np.ndarray) and a.dtype == b.dtype
                and a.shape == b.shape and a.tobytes() == b.tobytes())
    return a == b


def how_far(a, b):
    """' (max |diff| / max |old| = R)' for numeric arrays of one shape, else ''."""
    if not (isinstance(a, np.ndarray) and isinstance(b, np.ndarray) and a.shape == b.shape
            and a.dtype.kind in "fiu" and b.dtype.kind in "fiu"):
        return ""
    x, y = a.astype(float), b.astype(float)
    both = np.isfinite(x) & np.isfinite(y)
    if not np.array_equal(np.isfinite(x), np.isfinite(y)):
        return " (finite in one, not the other)"
    scale = np.max(np.abs(x[both])) if both.any() else 0.0
    diff = np.max(np.abs(x[both] - y[both])) if both.any() else 0.0
    return f" ({diff / scale if scale > 0 else diff:.2g})"


def run(program, experiment, out, jobs):
    result = subprocess.run([program, "run", experiment, "-o", out, "-q", "-j", str(jobs),
                             "--allow-large"], capture_output=True, text=True)
    if result.returncode not in (0, 1):
        raise RuntimeError(f"{program} {experiment}: exit {result.returncode}: {result.stderr}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("experiments", nargs="*")
    parser.add_argument("-j", "--jobs", type=int, default=2)
    parser.add_argument("--all-names", action="store_true",
                        help="name every differing dataset (default: the first 10)")
    args = parser.parse_args()
    experiments = args.experiments or sorted(
        glob.glob(os.path.join(ROOT, "experiments", "thesis", "*.yaml")) +
        glob.glob(os.path.join(ROOT, "experiments", "studies", "*.yaml")) +
        glob.glob(os.path.join(ROOT, "bench", "*.yaml")))
    differing = 0
    with tempfile.TemporaryDirectory(prefix="aquasim-compare-") as directory:
        for experiment in experiments:
            name = os.path.relpath(experiment, ROOT)
            old = os.path.join(directory, "old.h5")
            new = os.path.join(directory, "new.h5")
            run(args.old, experiment, old, args.jobs)
            run(args.new, experiment, new, args.jobs)
            a, b = content(old), content(new)
            changed = sorted(k for k in a if k not in b or not same(a[k], b[k]))
            added = sorted(b.keys() - a.keys())
            if added:
                print(f"added     {name}: {', '.join(added)}")
            if changed:
                differing += 1
                shown = changed if args.all_names else changed[:10]
                more = len(changed) - len(shown)
                print(f"DIFFERENT {name} ({len(changed)}): "
                      + ", ".join(k + how_far(a[k], b.get(k)) for k in shown)
                      + (f" and {more} more" if more else ""))
            else:
                print(f"identical {name} ({len(a)} datasets and attributes)")
            os.remove(old)
            os.remove(new)
    print(f"{len(experiments) - differing} of {len(experiments)} experiments identical")
    return 1 if differing else 0


if __name__ == "__main__":
    sys.exit(main())
