#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# SIGINT during `ompl_manip plan` (docs/cli.md): the run stops with status "interrupted", prints the graph
# statistics, writes the graph asked for but no path, and exits with 1. The time it takes is measured by
# benchmarks/soak/interrupt_latency.sh, not here.
# usage: interrupt.sh CLI PROBLEM.yaml WORKDIR [plan options...]
set -u
cli="$1"; problem="$2"; work="$3"; shift 3
mkdir -p "$work" && cd "$work" || exit 1
rm -f interrupted.path.json interrupted.dot out.txt err.txt
"$cli" plan "$problem" --time 600 --out interrupted.path.json --graph interrupted.dot "$@" >out.txt 2>err.txt &
pid=$!
# Interrupt once the run has started planning (the "planning ..." line comes after every check).
for _ in $(seq 1 600); do
  grep -q "^planning " err.txt 2>/dev/null && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.1
done
sleep 0.5
kill -INT "$pid"
wait "$pid"
code=$?
cat out.txt err.txt
echo "--- exit code $code"
fail=0
[ "$code" = 1 ] || { echo "FAIL: exit code $code, expected 1"; fail=1; }
grep -q "^status: interrupted$" out.txt || { echo "FAIL: no 'status: interrupted'"; fail=1; }
grep -Eq "^graph: nodes [0-9]+, components [0-9]+, manipulation paths [0-9]+$" out.txt ||
  { echo "FAIL: no graph statistics"; fail=1; }
grep -q "^interrupted: no path written$" out.txt || { echo "FAIL: no 'interrupted: no path written'"; fail=1; }
[ ! -e interrupted.path.json ] || { echo "FAIL: a path was written"; fail=1; }
[ -s interrupted.dot ] || { echo "FAIL: the graph asked for was not written"; fail=1; }
[ "$fail" = 0 ] && echo "PASS"
exit "$fail"
