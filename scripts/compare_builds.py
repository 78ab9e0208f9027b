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
differing datasets are named). Build the old program from a worktree:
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
                found[name] = [value[field].tobytes() if value[field].dtype.kind != "O"
                               else list(value[field]) for field in obj.dtype.names]
            elif obj.shape == ():
                found[name] = bytes(value)
            else:
                found[name] = value.tobytes()
        f.visititems(visit)
        for key, value in f.attrs.items():
            if key not in IGNORED_ROOT:
                found[f"/@{key}"] = str(value)
    return found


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
            changed = sorted(k for k in a.keys() | b.keys() if a.get(k) != b.get(k))
            if changed:
                differing += 1
                shown = changed if args.all_names else changed[:10]
                more = len(changed) - len(shown)
                print(f"DIFFERENT {name} ({len(changed)}): {', '.join(shown)}"
                      + (f" and {more} more" if more else ""))
            else:
                print(f"identical {name} ({len(a)} datasets and attributes)")
            os.remove(old)
            os.remove(new)
    print(f"{len(experiments) - differing} of {len(experiments)} experiments identical")
    return 1 if differing else 0


if __name__ == "__main__":
    sys.exit(main())
