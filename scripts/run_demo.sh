#!/usr/bin/env bash
# The main job of the README: installs what is missing, builds, plans the default demo problem with a fixed seed,
# re-checks the path with the independent validator and writes what a person can look at into ./out:
#   out/demo.html        self-contained 3-D replay (open it in a browser; nothing is fetched)
#   out/demo_graph.png   the manipulation graph (nodes by component, edges by kind)
#   out/demo.path.json   the manipulation path (docs/path-format.md)
# Usage: scripts/run_demo.sh [PROBLEM.yaml] [extra `ompl_manip plan` options]
# Without extra options the run is `--optimize --time 30`: the planner keeps improving its first solution (fewer
# regrasps, then shorter) for 30 s and writes the best one it found.
# The default problem is the paper's Cage (problems/cage/cage.yaml: a 6-DOF arm slides a bar out of a low cage with
# many pushes and regrasps, carries it to its goal and returns home). Other problems: problems/{mobm,robr,ur5}/*.yaml,
# problems/suite/*/*.yaml, tests/resources/problems/*.yaml (small, fast).
set -euo pipefail
cd "$(dirname "$0")/.."
problem=${1:-problems/cage/cage.yaml}
shift $(( $# > 0 ? 1 : 0 ))
bash scripts/build.sh
mkdir -p out
options=("$@")
((${#options[@]})) || options=(--optimize --time 30)
./build/ompl_manip plan "$problem" --seed 1 --out out/demo.path.json --html out/demo.html \
  --graph out/demo_graph.png "${options[@]}"
./build/ompl_manip validate "$problem" out/demo.path.json
echo "open this file in a browser to watch the solution: $(pwd)/out/demo.html"
