#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Two `ompl_manip plan` runs with one seed that find the same path write byte-identical path files: wall-clock
# times are written only with --timing (docs/path-format.md, "timing"), and then the files hold them.
# A run that the time limit ends is not reproducible (docs/architecture.md, "Determinism"): two runs that found
# different segments are compared on everything else.
# usage: same_seed_same_bytes.sh CLI PROBLEM.yaml WORKDIR [plan options...]
set -u
cli="$1"; problem="$2"; work="$3"; shift 3
mkdir -p "$work" && cd "$work" || exit 1
rm -f a.path.json b.path.json t.path.json
for f in a b; do
  "$cli" plan "$problem" --quiet --out "$f.path.json" "$@" || { echo "FAIL: run $f exit code $?"; exit 1; }
done
grep -q '"timing"' a.path.json && { echo "FAIL: timing written without --timing"; exit 1; }
if ! cmp a.path.json b.path.json; then
  python3 - a.path.json b.path.json <<'PY' || exit 1
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
if a["segments"] == b["segments"]:
    print("FAIL: the same segments, yet the files differ"); sys.exit(1)
for k in a:
    if k not in ("segments", "summary", "info") and a[k] != b[k]:
        print("FAIL: the files differ in", k); sys.exit(1)
if set(a["info"]) != set(b["info"]) or "time" in a["info"]:
    print("FAIL: info keys differ or hold a time:", a["info"], b["info"]); sys.exit(1)
print("the planner found two different paths with one seed: files compared without their segments")
PY
fi
"$cli" plan "$problem" --quiet --out t.path.json --timing "$@" || { echo "FAIL: --timing run exit code $?"; exit 1; }
python3 -c 'import json, sys; t = json.load(open(sys.argv[1])).get("timing", {}); sys.exit(0 if sorted(t) == ["cgcp", "total", "transfer", "transit"] and t["total"] > 0 else 1)' t.path.json ||
  { echo "FAIL: no timing (cgcp, total, transfer, transit) with --timing"; exit 1; }
"$cli" validate "$problem" t.path.json >/dev/null || { echo "FAIL: the file with timing does not read back"; exit 1; }
echo "PASS"
