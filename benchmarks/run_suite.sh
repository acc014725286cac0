#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Runs `ompl_manip plan` on every problem of problems/suite (each folder NAME with NAME/NAME.yaml) for seeds 1..N
# with a time limit, re-checks every path with `ompl_manip validate`, and writes a markdown table per problem
# (solved / validated, median time, regrasps, path length, how the unsolved runs ended) and a CSV of every run.
#
#   benchmarks/run_suite.sh [--seeds N] [--time S] [--build DIR] [--out DIR] [--problem NAME]... [--param k=v]...
#
# Defaults: 10 seeds, 60 s, build/, benchmarks/results/suite. One run at a time (the planner's default, one
# thread); extra planner parameters are passed to every run (--param threads=2 races two planners).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "${here}/.." && pwd)"
seeds=10
limit=60
build="${root}/build"
out="${root}/benchmarks/results/suite"
problems=()
params=()

usage() {
  sed -n '2,12p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
  exit "${1:-0}"
}

while [[ $# -gt 0 ]]; do
  case "$1" in
    --seeds) seeds="$2"; shift 2 ;;
    --time) limit="$2"; shift 2 ;;
    --build) build="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --problem) problems+=("$2"); shift 2 ;;
    --param) params+=(--param "$2"); shift 2 ;;
    -h|--help) usage 0 ;;
    *) echo "run_suite.sh: unknown argument '$1'" >&2; usage 2 ;;
  esac
done
[[ "${seeds}" =~ ^[1-9][0-9]*$ ]] || { echo "run_suite.sh: --seeds expects a positive integer, got '${seeds}'" >&2; exit 2; }
[[ "${limit}" =~ ^[0-9]+([.][0-9]+)?$ ]] || { echo "run_suite.sh: --time expects seconds, got '${limit}'" >&2; exit 2; }
cli="${build}/ompl_manip"
[[ -x "${cli}" ]] || { echo "run_suite.sh: ${cli} not found: build the ompl_manip_cli target first" >&2; exit 2; }
if [[ ${#problems[@]} -eq 0 ]]; then
  for d in "${root}"/problems/suite/*/; do
    name="$(basename "${d}")"
    [[ -f "${d}/${name}.yaml" ]] && problems+=("${name}")
  done
fi

mkdir -p "${out}"
csv="${out}/runs.csv"
echo "problem,seed,exit,status,validated,time_s,regrasps,length" > "${csv}"

# field FILE PREFIX: the rest of the first line of FILE starting with PREFIX ("" when none).
field() { sed -n "s/^$2//p" "$1" | head -n 1; }

for name in "${problems[@]}"; do
  file="${root}/problems/suite/${name}/${name}.yaml"
  [[ -f "${file}" ]] || { echo "run_suite.sh: no problem ${file}" >&2; exit 2; }
  mkdir -p "${out}/${name}"
  for seed in $(seq 1 "${seeds}"); do
    log="${out}/${name}/seed${seed}.log"
    path="${out}/${name}/seed${seed}.path.json"
    rm -f "${path}"
    set +e
    "${cli}" plan "${file}" --seed "${seed}" --time "${limit}" --quiet --out "${path}" "${params[@]}" > "${log}" 2>&1
    code=$?
    set -e
    status="$(field "${log}" 'status: ')"
    [[ -n "${status}" ]] || status="exit ${code}: $(grep -m1 '^error: ' "${log}" | cut -c1-80 || true)"
    total="$(field "${log}" 'time: total ' | awk '{print $1}')"
    regrasps="" length="" validated="no"
    if [[ ${code} -eq 0 ]]; then
      regrasps="$(sed -n 's/^segments: .*regrasps \([0-9]*\)$/\1/p' "${log}" | head -n 1)"
      length="$(field "${log}" 'path length: ' | awk '{print $1}')"
      if "${cli}" validate "${file}" "${path}" > "${out}/${name}/seed${seed}.validate.log" 2>&1; then
        validated="yes"
      fi
    fi
    echo "${name},${seed},${code},\"${status//\"/\'}\",${validated},${total},${regrasps},${length}" >> "${csv}"
    printf '%-24s seed %-3s exit %s  %-28s %6s s  validated %s\n' "${name}" "${seed}" "${code}" "${status}" \
      "${total:--}" "${validated}" >&2
  done
done

# The table: one row per problem, from the CSV.
table="${out}/suite.md"
{
  echo "| problem | solved | validated | median time (solved) | regrasps median (min-max) | path length median | how the unsolved runs ended |"
  echo "| --- | --- | --- | --- | --- | --- | --- |"
  for name in "${problems[@]}"; do
    awk -F, -v name="${name}" '
      function median(a, n,   i, j, t) {
        for (i = 2; i <= n; ++i) for (j = i; j > 1 && a[j - 1] > a[j]; --j) { t = a[j]; a[j] = a[j - 1]; a[j - 1] = t }
        return n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2
      }
      NR > 1 && $1 == name {
        ++runs
        # the status is quoted and may hold commas: the fields after it are counted from the end
        status = $4; for (k = 5; k <= NF - 4; ++k) status = status "," $k; gsub(/"/, "", status)
        if ($3 == 0) {
          ++solved; t[solved] = $(NF - 2); r[solved] = $(NF - 1); l[solved] = $NF
          if ($(NF - 3) == "yes") ++valid
          if (solved == 1 || $(NF - 1) + 0 < rmin) rmin = $(NF - 1) + 0
          if (solved == 1 || $(NF - 1) + 0 > rmax) rmax = $(NF - 1) + 0
        } else ended[status]++
      }
      END {
        line = "| " name " | " solved + 0 "/" runs " | " valid + 0 "/" solved + 0 " | "
        if (solved > 0) {
          for (i = 1; i <= solved; ++i) { tt[i] = t[i]; rr[i] = r[i]; ll[i] = l[i] }
          line = line sprintf("%.2f s", median(tt, solved)) " | " median(rr, solved) " (" rmin "-" rmax ") | " sprintf("%.2f", median(ll, solved)) " | "
        } else line = line "- | - | - | "
        sep = ""; how = ""
        for (s in ended) { how = how sep ended[s] " x " s; sep = "; " }
        print line (how == "" ? "" : how) " |"
      }' "${csv}"
  done
} > "${table}"
cat "${table}"
echo "table: ${table}; every run: ${csv}; logs and paths: ${out}/NAME/" >&2
