#!/usr/bin/env bash
# The main job of the README: installs what is missing, builds, plans the default demo problem with a fixed seed,
# re-checks the path with the independent validator and writes what a person can look at into ./out:
#   out/demo.html        self-contained 3-D replay (open it in a browser; nothing is fetched)
#   out/demo_graph.png   the manipulation graph (nodes by component, edges by kind)
#   out/demo.path.json   the manipulation path (docs/path-format.md)
# Usage: scripts/run_demo.sh [PROBLEM.yaml] [extra `ompl_manip plan` options]
# The default problem is tests/resources/problems/regrasp.yaml (a 4-DOF arm must put a bar down and regrasp
# it). The paper's Cage/MobM/RoBr problems are in problems/ (demos/*_demo); see the README for their status.
set -euo pipefail
cd "$(dirname "$0")/.."
problem=${1:-tests/resources/problems/regrasp.yaml}
shift $(( $# > 0 ? 1 : 0 ))
bash scripts/build.sh
mkdir -p out
./build/ompl_manip plan "$problem" --seed 1 --out out/demo.path.json --html out/demo.html \
  --graph out/demo_graph.png "$@"
./build/ompl_manip validate "$problem" out/demo.path.json
echo "open this file in a browser to watch the solution: $(pwd)/out/demo.html"
