#!/usr/bin/env bash
# Runs the planner benchmark on each problem, builds the databases and the markdown/PNG report.
#   benchmarks/run_benchmarks.sh [RUNS] [TIME_LIMIT] [PROBLEM.yaml ...]
# Output in benchmarks/results/: <name>.log, <name>.db, results.md, images/*.png
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-20}; limit=${2:-60}; shift $(( $# > 2 ? 2 : $# )) || true
problems=("$@")
if ((${#problems[@]} == 0)); then
  problems=(problems/cage/cage.yaml problems/mobm/mobm.yaml problems/robr/robr.yaml)
  [[ -d ../shared/data/robots ]] && problems+=(problems/ur5/ur5.yaml)
fi
bash scripts/build.sh >/dev/null
out=benchmarks/results; mkdir -p "$out/images"
dbs=()
for p in "${problems[@]}"; do
  [[ -f "$p" ]] || { echo "skipping missing $p"; continue; }
  name=$(basename "$p" .yaml)
  ./build/benchmarks/manipulation_benchmark "$p" --runs "$runs" --time "$limit" --out "$out/$name.log"
  rm -f "$out/$name.db"
  ompl_benchmark_statistics "$out/$name.log" -d "$out/$name.db" >/dev/null
  dbs+=("$out/$name.db")
done
python3 benchmarks/scripts/report.py "${dbs[@]}" --out-md "$out/results.md" --out-dir "$out/images"
lscpu | grep 'Model name' || true
