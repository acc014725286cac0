#!/usr/bin/env bash
# A seed fixes the run, whatever the load: plans each problem twice with the same seed while two busy loops keep both
# cores busy, with one thread and with threads=2, and requires the same path (the path JSON with its timing fields
# removed) and the same graph size both times. A problem may carry planner parameters: PROBLEM.yaml@name=value,...
# Usage: same_seed_under_load.sh OMPL_MANIP PROBLEM.yaml[@name=value,...]...
set -euo pipefail
cli=$1; shift
work=$(mktemp -d)
hogs=()
cleanup() { for h in "${hogs[@]}"; do kill "$h" 2>/dev/null || true; done; rm -rf "$work"; }
trap cleanup EXIT
for _ in 1 2; do (while :; do :; done) & hogs+=($!); done
status=0
for spec in "$@"; do
  problem=${spec%%@*}
  extra=()
  if [[ "$spec" == *@* ]]; then
    IFS=',' read -ra kvs <<< "${spec#*@}"
    for kv in "${kvs[@]}"; do extra+=(--param "$kv"); done
  fi
  name=$(basename "$problem" .yaml)${extra:+.p}
  for threads in 1 2; do
    for run in 1 2; do
      "$cli" plan "$problem" --seed 3 --time 120 --param threads=$threads "${extra[@]}" --out "$work/$name.$threads.$run.json" \
        --quiet > "$work/$name.$threads.$run.log" 2>&1 || { echo "FAIL $name threads=$threads run $run: not solved"; cat "$work/$name.$threads.$run.log"; status=1; continue; }
      grep -h "^graph:" "$work/$name.$threads.$run.log" > "$work/$name.$threads.$run.graph"
    done
    if python3 - "$work/$name.$threads.1.json" "$work/$name.$threads.2.json" <<'PY'
import json, sys
def strip(f):
    j = json.load(open(f))
    info = j.get("info", {})
    for k in [k for k in info if "time" in k]:
        del info[k]
    return j
sys.exit(0 if strip(sys.argv[1]) == strip(sys.argv[2]) else 1)
PY
    then
      if cmp -s "$work/$name.$threads.1.graph" "$work/$name.$threads.2.graph"; then
        echo "ok   $name threads=$threads: same path and $(cat "$work/$name.$threads.1.graph")"
      else
        echo "FAIL $name threads=$threads: graphs differ: $(cat "$work/$name.$threads.1.graph") / $(cat "$work/$name.$threads.2.graph")"; status=1
      fi
    else
      echo "FAIL $name threads=$threads: the two paths differ"; status=1
    fi
  done
done
exit $status
