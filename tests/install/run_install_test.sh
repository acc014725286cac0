#!/usr/bin/env bash
# The installed package seen from outside the source tree. Usage: run_install_test.sh STEP BUILD_DIR SOURCE_DIR
# WORK_DIR, where STEP is
#   prefix        install BUILD_DIR into WORK_DIR/prefix (the fixture of the other steps) and check its files
#   find_package  build tests/install/outside_project with find_package(ompl_manip) and run its programs
#   pkg_config    build tests/install/pkg_config/main.cpp with `pkg-config --cflags --libs ompl_manip` and run it
#   benchmark     run outside_project's benchmark_example (ompl::tools::Benchmark, default Request) on
#                 pick_place.yaml, turn its log into a database with ompl_benchmark_statistics, check it
#   missing_dependency  find_package(ompl_manip QUIET) with FCL not findable: not found, no error
set -euo pipefail
step=$1; build_dir=$2; src_dir=$3; work=$4
prefix=$work/prefix
case $step in
  prefix)
    rm -rf "$work"
    mkdir -p "$work"
    cmake --install "$build_dir" --prefix "$prefix" >/dev/null
    for f in lib/cmake/ompl_manip/ompl_manipConfig.cmake lib/cmake/ompl_manip/ompl_manipConfigVersion.cmake \
             lib/pkgconfig/ompl_manip.pc include/ompl_manip/planners/ManipulationPlanner.h \
             include/ompl_manip/tools/BenchmarkLog.h bin/ompl_manip; do
      test -f "$prefix/$f" || { echo "missing in the installed tree: $f"; exit 1; }
    done
    if grep -q "^BUILD_SHARED_LIBS:BOOL=ON" "$build_dir/CMakeCache.txt"; then
      ls "$prefix"/lib/libompl_manip_planners.so.* >/dev/null
    else
      test -f "$prefix/lib/libompl_manip_planners.a"
    fi
    # the installed command-line tool finds the installed libraries by itself (RUNPATH $ORIGIN/../lib)
    env -u LD_LIBRARY_PATH "$prefix/bin/ompl_manip" --version
    ;;
  find_package)
    cmake -S "$src_dir/tests/install/outside_project" -B "$work/outside" -DCMAKE_PREFIX_PATH="$prefix" \
      -DCMAKE_BUILD_TYPE=Release >/dev/null
    cmake --build "$work/outside" -j2 >/dev/null
    "$work/outside/app"
    (cd "$work/outside" && ./plan_example "$src_dir/tests/resources/problems/pick_place.yaml")
    ;;
  benchmark)
    # Debian's python3 (ompl_benchmark_statistics is Debian's) even when another python3 comes first on PATH
    py=/usr/bin/python3; [[ -x $py ]] || py=python3
    mkdir -p "$work/benchmark"
    cd "$work/benchmark"  # the Request's saveConsoleOutput writes a .console file here
    rm -f outside.log outside.db
    "$work/outside/benchmark_example" "$src_dir/tests/resources/problems/pick_place.yaml" outside.log >/dev/null
    head -1 outside.log
    ompl_benchmark_statistics outside.log -d outside.db >/dev/null
    omplv=$(sed -n 's/^OMPL \([0-9.]*\)$/\1/p' <("$prefix/bin/ompl_manip" --version))
    "$py" "$src_dir/tests/install/check_benchmark_db.py" outside.db "$omplv" 100 Manip-LazyPRM Manip-RRTConnect
    ;;
  pkg_config)
    export PKG_CONFIG_PATH="$prefix/lib/pkgconfig"
    libdir=$(pkg-config --variable=libdir ompl_manip)
    echo "pkg-config: ompl_manip $(pkg-config --modversion ompl_manip)"
    # shellcheck disable=SC2046  # the flags are meant to be split
    c++ -O1 -o "$work/pkg_config_app" "$src_dir/tests/install/pkg_config/main.cpp" \
      $(pkg-config --cflags --libs ompl_manip) -Wl,-rpath,"$libdir"
    "$work/pkg_config_app" "$src_dir/tests/resources/problems/pick_place.yaml"
    ;;
  missing_dependency)
    rm -rf "$work/missing_dependency"
    cmake -S "$src_dir/tests/install/missing_dependency" -B "$work/missing_dependency" \
      -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_DISABLE_FIND_PACKAGE_fcl=ON 2>&1
    ;;
  *)
    echo "unknown step '$step'"; exit 2 ;;
esac
