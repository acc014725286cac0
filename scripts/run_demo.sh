#!/usr/bin/env bash
# The main job of the README: installs what is missing, builds, plans the default demo problem (Cage) with a
# fixed seed and writes what a person can look at (HTML replay, graph picture, path JSON) into ./out.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
mkdir -p out
./build/cage_demo --out-dir out "$@"
