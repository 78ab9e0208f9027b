"""Shared helpers of the end-to-end tests: where the program and sources
are (from CTest's environment), running aquasim, temporary directories."""
import os
import subprocess
import tempfile

import h5py

AQUASIM = os.environ["AQUASIM"]
SOURCE_DIR = os.environ["AQUASIM_SOURCE_DIR"]
PYTHON = os.environ.get("AQUASIM_PYTHON", "/usr/bin/python3")
EXPERIMENTS = os.path.join(SOURCE_DIR, "experiments")


def aquasim(*args, cwd=None):
    """Runs aquasim; returns the CompletedProcess (text output)."""
    return subprocess.run([AQUASIM, *args], capture_output=True, text=True,
                          cwd=cwd, timeout=600)


def experiment(*parts):
    return os.path.join(EXPERIMENTS, *parts)


def temp_dir(test_case):
    directory = tempfile.TemporaryDirectory(prefix="aquasim-test-")
    test_case.addCleanup(directory.cleanup)
    return directory.name


def datasets(path):
    """Every dataset's bytes and every attribute, but the ones that record
    when, how long and by which command line the file was made."""
    content = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset) and not name.startswith("timing"):
                value = obj[()]
                if obj.dtype.names:  # a table: numbers by their bytes, text by value
                    content[name] = [value[field].tobytes() if value[field].dtype.kind != "O"
                                     else list(value[field]) for field in obj.dtype.names]
                elif obj.shape == ():
                    content[name] = bytes(value)
                else:
                    content[name] = value.tobytes()
                for key, value in obj.attrs.items():
                    content[f"{name}@{key}"] = str(value)
        f.visititems(visit)
        for key, value in f.attrs.items():
            if key not in ("created_utc", "command_line", "content_checksum"):
                content[f"/@{key}"] = str(value)
    return content
