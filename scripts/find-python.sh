#!/usr/bin/env bash
# Prints the path of a Python 3 that has h5py, numpy and matplotlib (the
# analysis scripts' needs). Order: $AQUASIM_PYTHON if set (and it must work),
# then Debian's /usr/bin/python3, then python3 on PATH. A pyenv or venv python3
# on PATH usually lacks Debian's python3-h5py, hence Debian's first.
set -u
check='import h5py, numpy, matplotlib'
if [ -n "${AQUASIM_PYTHON:-}" ]; then
  if "$AQUASIM_PYTHON" -c "$check" 2>/dev/null; then echo "$AQUASIM_PYTHON"; exit 0; fi
  echo "find-python: AQUASIM_PYTHON=$AQUASIM_PYTHON cannot import h5py, numpy and matplotlib" >&2
  exit 1
fi
for candidate in /usr/bin/python3 "$(command -v python3 2>/dev/null)"; do
  if [ -n "$candidate" ] && [ -x "$candidate" ] && "$candidate" -c "$check" 2>/dev/null; then
    echo "$candidate"; exit 0
  fi
done
echo "find-python: no Python 3 with h5py, numpy and matplotlib; run scripts/bootstrap.sh" \
     "(installs python3-h5py python3-numpy python3-matplotlib) or set AQUASIM_PYTHON" >&2
exit 1
