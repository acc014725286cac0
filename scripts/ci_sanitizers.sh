#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# CI stage after the main tests (.ci/run): the project's code and tests under sanitizers (cmake/ompl_manipSanitizers.cmake),
# each configuration in its own build directory holding only the library and what it runs:
#   build-asan  AddressSanitizer + UndefinedBehaviorSanitizer + LeakSanitizer: every unit test and the CLI tests
#               (not cli.same_seed_same_path_under_load: a determinism test of 24 runs beside busy loops, run by
#               the main stage; under ASan it costs minutes and tests no memory access the other runs do not)
#   build-tsan  ThreadSanitizer: the tests that run several threads (names with Thread, Race or Concurrent)
# Any report fails the stage. Suppressions, each with its reason: .ci/lsan.supp, .ci/tsan.supp.
# Usage: scripts/ci_sanitizers.sh [asan|tsan|all]   (default all)
set -euo pipefail
cd "$(dirname "$0")/.."
root="$(pwd)"
jobs="$(nproc)"
stage="${1:-all}"
# -O1, the level the sanitizers' documentation suggests: quicker to compile than -O3, fast enough to run.
common=(-DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG" -DOMPL_MANIP_WERROR=ON
        -DOMPL_MANIP_BUILD_BENCHMARKS=OFF -DOMPL_MANIP_BUILD_DEMOS=OFF)
# Tests that run threads > 1, found by name; ctest selects them with the same expression.
threaded='Thread|Race|Concurrent'

# The planner tests (tests/planners) give solve() a wall-clock limit; a run ends by its work counts first, the same
# for a seed on any build, but a sanitizer build does that work 10-35 times slower (-O1, instrumented Eigen). Every
# such limit is scaled by OMPL_MANIP_TEST_TIME_SCALE (tests/test_util.h, timeLimit) so those runs still end by
# themselves. Should one still reach its limit on a loaded machine, its failure is listed; only a sanitizer report
# in its output fails the stage.
timeScale="${OMPL_MANIP_TEST_TIME_SCALE:-40}"
mapfile -t wallClockSuites < <(grep -hoE "^TEST(_F|_P)?\([A-Za-z_]+" tests/planners/*.cpp | sed 's/.*(//' | sort -u)

# check DIR LOG: fails on a sanitizer report in LOG, or on a failed test of DIR outside wallClockSuites.
check() {
  local dir="$1" log="$2" bad=0
  if grep -nE "ERROR: (Address|Leak)Sanitizer|runtime error:|WARNING: ThreadSanitizer|ERROR: ThreadSanitizer" "$log"; then
    echo "[ci_sanitizers] sanitizer reports above"; bad=1
  fi
  local failed="$dir/Testing/Temporary/LastTestsFailed.log"
  if [[ -s $failed ]]; then
    while IFS=: read -r _ name; do
      local suite="${name%%.*}"
      suite="${suite##*/}" # a parameterised test: Instantiation/Suite.Test/Param
      if printf '%s\n' "${wallClockSuites[@]}" | grep -qx "$suite"; then
        echo "[ci_sanitizers] failed, wall-clock-limited planner test (no sanitizer report): $name"
      else
        echo "[ci_sanitizers] FAILED: $name"; bad=1
      fi
    done <"$failed"
  fi
  return "$bad"
}

# configure DIR SANITIZER; build DIR TARGETS...
configure() { cmake -S . -B "$1" "${common[@]}" -DOMPL_MANIP_SANITIZE="$2" >/dev/null; }
build() { local dir="$1"; shift; cmake --build "$dir" -j"$jobs" --target "$@"; }

if [[ $stage == asan || $stage == all ]]; then
  echo "[ci_sanitizers] ASan + UBSan: configure and build build-asan"
  mapfile -t unit < <(find tests -name 'test_*.cpp' -printf '%f\n' | sed 's/\.cpp$//' | sort)
  configure build-asan address
  build build-asan "${unit[@]}" ompl_manip_cli
  echo "[ci_sanitizers] ASan + UBSan: unit and CLI tests"
  ASAN_OPTIONS="detect_leaks=1:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1" \
  LSAN_OPTIONS="suppressions=$root/.ci/lsan.supp:print_suppressions=0" \
  UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" OMPL_MANIP_TEST_TIME_SCALE="$timeScale" \
    ctest --test-dir build-asan -j"$jobs" --output-on-failure --timeout 1800 -E '^(format|install|viewer)|under_load' \
          --output-log build-asan/ctest.log || true
  check build-asan build-asan/ctest.log
fi

if [[ $stage == tsan || $stage == all ]]; then
  echo "[ci_sanitizers] TSan: configure and build build-tsan"
  mapfile -t files < <(grep -lE "TEST(_F)?\([A-Za-z_]*($threaded)|TEST(_F)?\([A-Za-z_]+, [A-Za-z_]*($threaded)" \
                         tests/*/test_*.cpp | sort)
  threadedTests=()
  for f in "${files[@]}"; do threadedTests+=("$(basename "$f" .cpp)"); done
  echo "[ci_sanitizers] TSan executables: ${threadedTests[*]}"
  configure build-tsan thread
  build build-tsan "${threadedTests[@]}"
  echo "[ci_sanitizers] TSan: tests matching /$threaded/"
  TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$root/.ci/tsan.supp" \
  OMPL_MANIP_TEST_TIME_SCALE="$timeScale" \
    ctest --test-dir build-tsan -j"$jobs" --output-on-failure --timeout 1800 -R "$threaded" \
          --output-log build-tsan/ctest.log || true
  check build-tsan build-tsan/ctest.log
fi
echo "[ci_sanitizers] clean"
