#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# CI stage (.ci/run): builds the libFuzzer targets of fuzz/ with clang in build-fuzz (only util .. path and the
# targets) and runs each for SECONDS (default 60) from a seed corpus made of tests/resources. A crash, a leak, a
# sanitizer report or an input slower than 10 s fails the stage and leaves the input in build-fuzz/artifacts/.
# Usage: scripts/ci_fuzz.sh [SECONDS] [TARGET...]   (scripts/fuzz_long.sh: 10 minutes each)
set -euo pipefail
cd "$(dirname "$0")/.."
root="$(pwd)"
seconds="${1:-60}"
shift || true
targets=("$@")
((${#targets[@]})) || targets=(fuzz_problem fuzz_urdf fuzz_mesh fuzz_path)
dir=build-fuzz

# static libraries: clang puts the sanitizer runtimes into executables only, and the shared libraries are linked
# with --no-undefined (CMakeLists.txt)
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ -DOMPL_MANIP_SANITIZE=fuzzer \
  -DBUILD_SHARED_LIBS=OFF -DOMPL_MANIP_BUILD_FUZZ=ON -DOMPL_MANIP_BUILD_TESTS=OFF -DOMPL_MANIP_BUILD_BENCHMARKS=OFF \
  -DOMPL_MANIP_BUILD_DEMOS=OFF >/dev/null
cmake --build "$dir" -j"$(nproc)" --target "${targets[@]}"

# Seed corpora: the test resources of each reader, and fuzz/corpus/TARGET (inputs that once failed).
res=tests/resources
seed() {  # seed TARGET: fills $dir/corpus/TARGET (rewritten each run: libFuzzer adds what it finds)
  local t="$1" c="$dir/corpus/$1"
  rm -rf "$c" && mkdir -p "$c"
  case "$t" in
    fuzz_problem) cp "$res"/problems/*.yaml "$res"/bad/*.yaml "$c"/ ;;
    fuzz_urdf)
      cp "$res"/urdf/*.urdf "$c"/
      for s in "$res"/urdf/*.srdf; do
        { cat "${s%.srdf}.urdf"; printf '\n--- srdf ---\n'; cat "$s"; } >"$c/$(basename "$s").pair"
      done ;;
    fuzz_mesh)  # first byte: 0 .stl, 1 .obj, 2 .dae
      for m in "$res"/meshes/* "$res"/bad/*.stl "$res"/urdf/*.stl; do
        case "$m" in *.stl) b='\x00' ;; *.obj) b='\x01' ;; *.dae) b='\x02' ;; *) continue ;; esac
        { printf "$b"; cat "$m"; } >"$c/$(basename "$m")"
      done ;;
    fuzz_path) cp "$res"/paths/*.json "$res"/bad/*.json "$c"/ ;;
  esac
  if [[ -d fuzz/corpus/$t ]]; then cp fuzz/corpus/"$t"/* "$c"/ 2>/dev/null || true; fi
}

mkdir -p "$dir/artifacts"
failed=()
for t in "${targets[@]}"; do
  seed "$t"
  echo "[ci_fuzz] $t for ${seconds} s ($(ls "$dir/corpus/$t" | wc -l) seeds)"
  if ! ASAN_OPTIONS="detect_leaks=1" LSAN_OPTIONS="suppressions=$root/.ci/lsan.supp:print_suppressions=0" \
       UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
       "$dir/fuzz/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
         -artifact_prefix="$dir/artifacts/$t-" "$dir/corpus/$t" >"$dir/$t.log" 2>&1; then
    failed+=("$t")
    tail -n 60 "$dir/$t.log"
  fi
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb|^#[0-9]+.*DONE" "$dir/$t.log" | tr '\n' ' '; echo
done
if ((${#failed[@]})); then
  echo "[ci_fuzz] FAILED: ${failed[*]} (inputs in $dir/artifacts/, logs in $dir/*.log)"
  exit 1
fi
echo "[ci_fuzz] clean: ${targets[*]}"
