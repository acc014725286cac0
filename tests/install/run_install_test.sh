#!/usr/bin/env bash
# Installs the built tree into a temporary prefix, then configures, builds and runs a tiny outside project that
# uses find_package(ompl_manip) and ompl_manip::ompl_manip.
set -euo pipefail
build_dir=$1; src_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
test -f "$work/prefix/lib/cmake/ompl_manip/ompl_manipConfig.cmake"
test -f "$work/prefix/include/ompl_manip/planners/ManipulationPlanner.h"
cmake -S "$src_dir/tests/install/outside_project" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" -j2 >/dev/null
"$work/build/app"
(cd "$work" && "$work/build/plan_example" "$src_dir/tests/resources/problems/pick_place.yaml")
