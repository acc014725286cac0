#!/usr/bin/env bash
# Runs the planner benchmark on each problem, builds the databases and the markdown/PNG report.
#   benchmarks/run_benchmarks.sh [RUNS] [TIME_LIMIT] [PROBLEM.yaml ...]
# CONFIGS="Manip-RRTConnect Finite-K16" restricts the planner configurations (names as the program prints them);
# JOBS=2 runs two problems at once (each planner run is single-threaded, except Manip-2threads: leave JOBS at 1
# when it is among the configurations).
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
only=(); [[ -n "${CONFIGS:-}" ]] && only=(--only ${CONFIGS})
run_one() {
  local p=$1 name; name=$(basename "$p" .yaml)
  ./build/benchmarks/manipulation_benchmark "$p" --runs "$runs" --time "$limit" --out "$out/$name.log" "${only[@]}" \
    2>&1 | sed "s/^/[$name] /"
  rm -f "$out/$name.db"
  ompl_benchmark_statistics "$out/$name.log" -d "$out/$name.db" >/dev/null
}
dbs=(); pids=()
for p in "${problems[@]}"; do
  [[ -f "$p" ]] || { echo "skipping missing $p"; continue; }
  run_one "$p" & pids+=($!)
  dbs+=("$out/$(basename "$p" .yaml).db")
  if (( ${#pids[@]} >= ${JOBS:-1} )); then wait "${pids[0]}"; pids=("${pids[@]:1}"); fi
done
for pid in "${pids[@]}"; do wait "$pid"; done
# Debian's python3 (it has python3-matplotlib from scripts/install_deps.sh) even when another python3 comes first
py=/usr/bin/python3; [[ -x $py ]] || py=python3
"$py" benchmarks/scripts/report.py "${dbs[@]}" --out-md "$out/results.md" --out-dir "$out/images"
lscpu | grep 'Model name' || true
