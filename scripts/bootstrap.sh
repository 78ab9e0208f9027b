#!/usr/bin/env bash
# Installs the Debian packages aquasim needs to build, test and draw figures,
# then the replay viewer's npm packages (viewer/node_modules, `npm ci` from
# viewer/package-lock.json: three.js, uPlot, esbuild, playwright-core).
# Does nothing when all of them are present. Needs root (or sudo) only when
# a Debian package is missing. Usage: scripts/bootstrap.sh [--check]
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev libsundials-dev libyaml-cpp-dev libcli11-dev libhdf5-dev zlib1g-dev
  libnlopt-cxx-dev libdeflate-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-h5py python3-numpy python3-matplotlib python3-jsonschema python3-yaml
  python3-pandas python3-xarray
  nodejs chromium ffmpeg help2man
)
# npm: Debian's package, unless the installed nodejs brings its own.
if ! command -v npm >/dev/null 2>&1; then packages+=(npm); fi

# AQUASIM_SKIP_BOOTSTRAP=1: nothing checked or installed, for a machine
# without root or apt whose dependencies are there otherwise (modules, a
# prefix of your own); CMake then names any it does not find.
if [ -n "${AQUASIM_SKIP_BOOTSTRAP:-}" ] && [ "${AQUASIM_SKIP_BOOTSTRAP}" != 0 ]; then
  echo "bootstrap: skipped (AQUASIM_SKIP_BOOTSTRAP): the dependencies must be present;" \
       "CMake names any it does not find" >&2
  exit 0
fi
if ! command -v dpkg-query >/dev/null 2>&1; then
  echo "bootstrap: not a Debian system (no dpkg-query): install the dependencies yourself" \
       "(README, \"Building without root or apt\") and build with AQUASIM_SKIP_BOOTSTRAP=1" >&2
  exit 1
fi

# Extra packages for optional targets (make fuzz: clang and its runtime).
if [ -n "${AQUASIM_EXTRA_PACKAGES:-}" ]; then
  read -r -a extra <<< "$AQUASIM_EXTRA_PACKAGES"
  packages+=("${extra[@]}")
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

# The viewer's npm packages are current when npm's record of the installed
# tree (node_modules/.package-lock.json) is newer than the lockfile.
viewer="$(cd "$(dirname "$0")/../viewer" && pwd)"
viewer_current() {
  [ -f "$viewer/node_modules/.package-lock.json" ] &&
    [ "$viewer/node_modules/.package-lock.json" -nt "$viewer/package-lock.json" ]
}

install_viewer_packages() {
  if viewer_current; then return 0; fi
  echo "bootstrap: installing the viewer's npm packages (npm ci in viewer/)"
  (cd "$viewer" && npm ci --no-audit --no-fund --loglevel=error)
}

if [ ${#missing[@]} -eq 0 ]; then
  if [ "${1:-}" = "--check" ]; then
    viewer_current || { echo "bootstrap: viewer/node_modules missing or older than its lockfile" >&2; exit 1; }
    echo "bootstrap: all ${#packages[@]} Debian packages and the viewer's npm packages present"
    exit 0
  fi
  install_viewer_packages
  echo "bootstrap: all ${#packages[@]} Debian packages present"
  exit 0
fi

if [ "${1:-}" = "--check" ]; then
  echo "bootstrap: missing Debian packages: ${missing[*]}" >&2
  exit 1
fi

echo "bootstrap: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then sudo_cmd=(sudo); else
    echo "bootstrap: not root and no sudo; install as root: apt-get install ${missing[*]}" >&2
    exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
install_viewer_packages
echo "bootstrap: done"
