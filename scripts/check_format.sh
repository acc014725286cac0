#!/usr/bin/env bash
# Fails (exit 1, listing each place) when a C++ source of the project differs from .clang-format.
# Usage: scripts/check_format.sh [--fix]   (--fix rewrites the files in place instead)
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(find ompl_manip apps demos benchmarks tests -type f \( -name '*.cpp' -o -name '*.h' \) \
                       -not -path '*/node_modules/*' | sort)
if [[ ${1:-} == --fix ]]; then
  clang-format -i "${files[@]}"
  exit 0
fi
clang-format --dry-run -Werror "${files[@]}"
echo "[check_format] ${#files[@]} files match .clang-format"
