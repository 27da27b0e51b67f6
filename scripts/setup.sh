#!/usr/bin/env bash
# Idempotent set-up for a fresh Debian machine: installs (as root, via apt-get) whichever of the
# build tools and libraries manipopt needs are missing, and the viewer's three.js (npm ci in
# viewer/, pinned by its lockfile), quietly. Run by run.sh; test.sh passes --tests, which adds
# what only the tests need (Chromium and libjs-three, for the viewer's browser tests).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

# clang and its sanitizer/libFuzzer runtime (only recommended by clang, so named here) are for
# CI's fuzzing stage, clang-format for its source check; everything else builds with GCC.
# libompl-dev: RRT-Connect (OMPL, the field's standard sampling-based planners) for
# `initialization: planner`. libassimp-dev: reading collision meshes (STL, OBJ, COLLADA, PLY),
# as MoveIt and Tesseract do; libqhull-dev: their convex hulls (Qhull, as geometric_shapes).
# libtinyxml2-dev: package.xml (and MoveIt's SRDF), with the XML library urdfdom itself uses.
# The Python package: pybind11 and NumPy for the bindings, pytest for their tests, matplotlib
# and distributed (Dask) for the examples (docs/python.md).
packages=(
  build-essential cmake clang clang-format libclang-rt-14-dev
  libceres-dev libeigen3-dev liburdfdom-dev libfcl-dev libccd-dev liboctomap-dev
  libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev libompl-dev
  libassimp-dev libqhull-dev libtinyxml2-dev
  python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest python3-matplotlib
  python3-distributed
)
# The viewer's browser tests: Chromium, and Debian's three.js (libjs-three), the fallback the
# page is also tested on.
if [ "${1:-}" = "--tests" ]; then packages+=(chromium libjs-three); fi
# Node.js and npm fetch three.js; a machine that has them from elsewhere (e.g. NodeSource, whose
# nodejs package conflicts with Debian's npm) keeps its own.
if ! command -v npm >/dev/null 2>&1; then packages+=(nodejs npm); fi

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# three.js for viewer.html, exactly as viewer/package-lock.json pins it.
three="$root/viewer/node_modules/three/package.json"
if [ ! -f "$three" ] || [ "$root/viewer/package-lock.json" -nt "$three" ]; then
  echo "setup: npm ci (viewer/: three.js)" >&2
  (cd "$root/viewer" && npm ci --no-audit --no-fund --loglevel=error >/dev/null)
  touch "$three"
fi
