#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# How long `ompl_manip plan` takes to stop after SIGINT (docs/cli.md, "Interrupt"): N runs (default 20) of a
# problem that never ends by itself (tests/resources/problems/infeasible.yaml with limits it never reaches), each
# interrupted 1 to 3 s after it started planning; prints the time from the signal to the exit of the process
# (which includes printing the statistics) for each run, then min / median / max in ms.
# Usage: benchmarks/soak/interrupt_latency.sh [BUILD_DIR] [N] [PROBLEM.yaml]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:-$here/../../build}"
n="${2:-20}"
problem="${3:-$here/../../tests/resources/problems/infeasible.yaml}"
cli="$build/ompl_manip"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
ms=()
for i in $(seq 1 "$n"); do
  "$cli" plan "$problem" --time 600 --quiet --out "$work/p.json" --param max_ntry=1000000000 \
    --param max_nodes=1000000000 >"$work/out.txt" 2>&1 &
  pid=$!
  sleep "$(awk -v i="$i" 'BEGIN { srand(i); printf "%.2f", 1 + 2 * rand() }')"
  t0=$(date +%s%N)
  kill -INT "$pid"
  code=0
  wait "$pid" || code=$?
  t1=$(date +%s%N)
  grep -q "^status: interrupted" "$work/out.txt" || { echo "run $i: no 'status: interrupted' (exit $code)"; cat "$work/out.txt"; exit 1; }
  ms+=("$(( (t1 - t0) / 1000000 ))")
  echo "run $i: exit $code, stopped $(( (t1 - t0) / 1000000 )) ms after SIGINT"
done
printf '%s\n' "${ms[@]}" | sort -n | awk '{ a[NR] = $1 } END { printf "SIGINT to exit over %d runs: min %d ms, median %d ms, max %d ms\n", NR, a[1], a[int((NR + 1) / 2)], a[NR] }'
