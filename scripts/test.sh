#!/usr/bin/env bash
# Set up, build and run every test. MANIPOPT_BUILD_DIR, MANIPOPT_CMAKE_ARGS (see build.sh) and
# MANIPOPT_CTEST_ARGS (e.g. "-LE downstream") select another configuration.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/setup.sh" --tests
bash "$root/scripts/build.sh"
cd "${MANIPOPT_BUILD_DIR:-$root/build}"
# shellcheck disable=SC2086
ctest --output-on-failure -j2 ${MANIPOPT_CTEST_ARGS:-}
