#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Runs a command and checks its exit code and its output (stdout + stderr together, line by line).
# usage: run_cli.sh EXPECTED_EXIT_CODE [REGEX...] -- COMMAND [ARGS...]
#   each REGEX (grep -E) must match some line; a REGEX starting with '!' must match no line.
set -u
expected="$1"; shift
regexes=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do regexes+=("$1"); shift; done
[ "${1:-}" = "--" ] && shift
out="$("$@" 2>&1)"
code=$?
printf '%s\n' "$out"
echo "--- exit code $code (expected $expected)"
fail=0
if [ "$code" != "$expected" ]; then echo "FAIL: exit code $code, expected $expected"; fail=1; fi
for r in "${regexes[@]}"; do
  if [ "${r:0:1}" = "!" ]; then
    if printf '%s\n' "$out" | grep -Eq -- "${r:1}"; then echo "FAIL: output matches /${r:1}/"; fail=1; fi
  elif ! printf '%s\n' "$out" | grep -Eq -- "$r"; then
    echo "FAIL: output does not match /$r/"; fail=1
  fi
done
# A crash: killed by a signal (exit code >= 128) or the C++ runtime's own last words.
if [ "$code" -ge 128 ] || printf '%s\n' "$out" | grep -Eq 'terminate called|Segmentation fault|core dumped'; then
  echo "FAIL: crash"; fail=1
fi
[ "$fail" = 0 ] && echo "PASS"
exit "$fail"
