#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# `ompl_manip plan` must solve PROBLEM (exit 0) and its output must pass `ompl_manip validate` (exit 0).
# usage: plan_and_validate.sh CLI PROBLEM.yaml WORKDIR [plan options...]
set -u
cli="$1"; problem="$2"; work="$3"; shift 3
mkdir -p "$work" && cd "$work" || exit 1
stem="$(basename "$problem" .yaml)"
rm -f "$stem.path.json"
"$cli" plan "$problem" --quiet "$@"
code=$?
echo "--- plan exit code $code"
[ "$code" = 0 ] || { echo "FAIL: plan exit code $code, expected 0"; exit 1; }
[ -f "$stem.path.json" ] || { echo "FAIL: $work/$stem.path.json not written"; exit 1; }
# Every --html / --graph output asked for must exist and be non-empty.
prev=""
for a in "$@"; do
  if [ "$prev" = "--html" ] || [ "$prev" = "--graph" ]; then
    [ -s "$a" ] || { echo "FAIL: $prev output $a not written"; exit 1; }
  fi
  prev="$a"
done
"$cli" validate "$problem" "$stem.path.json"
code=$?
echo "--- validate exit code $code"
[ "$code" = 0 ] || { echo "FAIL: validate exit code $code, expected 0"; exit 1; }
echo "PASS"
