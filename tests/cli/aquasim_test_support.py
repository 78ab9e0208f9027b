"""Shared helpers of the end-to-end tests: where the program and sources
are (from CTest's environment), running aquasim, temporary directories."""
import os
import subprocess
import tempfile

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
