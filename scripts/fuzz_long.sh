#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Long fuzzing runs (not part of CI): every target of fuzz/ for 10 minutes (or SECONDS), as scripts/ci_fuzz.sh.
# Usage: scripts/fuzz_long.sh [SECONDS] [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-600}"
shift || true
exec bash scripts/ci_fuzz.sh "$seconds" "$@"
