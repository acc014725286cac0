#!/usr/bin/env bash
# Installs missing Debian packages, configures and builds ompl_manip in ./build (Release).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release ${OMPL_MANIP_CMAKE_ARGS:-} >/dev/null
cmake --build build -j"$(nproc)"
