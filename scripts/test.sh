#!/usr/bin/env bash
# The test command of the README: installs what is missing, builds, runs every test under ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
OMPL_MANIP_CMAKE_ARGS="-DOMPL_MANIP_WERROR=ON ${OMPL_MANIP_CMAKE_ARGS:-}" bash scripts/build.sh
ctest --test-dir build -j"$(nproc)" --output-on-failure --timeout 900
