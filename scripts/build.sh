#!/usr/bin/env bash
# Configures and builds manipopt into ${MANIPOPT_BUILD_DIR:-build}; extra CMake arguments may be
# passed through MANIPOPT_CMAKE_ARGS (e.g. "-DMANIPOPT_SANITIZE=ON"), and the targets to build
# as arguments (default: everything).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MANIPOPT_BUILD_DIR:-$root/build}"
# shellcheck disable=SC2086
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release ${MANIPOPT_CMAKE_ARGS:-} >/dev/null
targets=()
for target in "$@"; do targets+=(--target "$target"); done
cmake --build "$build" -j2 "${targets[@]}"
