# SPDX-License-Identifier: BSD-3-Clause
# Sanitizer builds of the project's own code (CI: scripts/ci_sanitizers.sh, in build-asan/ and build-tsan/).
#   -DOMPL_MANIP_SANITIZE=address  AddressSanitizer + UndefinedBehaviorSanitizer (LeakSanitizer included)
#   -DOMPL_MANIP_SANITIZE=thread   ThreadSanitizer
#   -DOMPL_MANIP_SANITIZE=fuzzer   libFuzzer coverage + ASan + UBSan, clang only (fuzz/, scripts/ci_fuzz.sh)
# Dependencies (libompl, FCL, assimp, urdfdom, ...) are Debian's uninstrumented builds.
set(OMPL_MANIP_SANITIZE "" CACHE STRING
  "Sanitizer build: '' (none), 'address' (ASan + UBSan), 'thread' (TSan) or 'fuzzer' (libFuzzer + ASan + UBSan)")
set_property(CACHE OMPL_MANIP_SANITIZE PROPERTY STRINGS "" address thread fuzzer)
if(OMPL_MANIP_SANITIZE STREQUAL "")
  return()
endif()

if(OMPL_MANIP_SANITIZE STREQUAL "address" OR OMPL_MANIP_SANITIZE STREQUAL "fuzzer")
  set(_flags -fsanitize=address,undefined -fno-sanitize-recover=undefined)
  if(OMPL_MANIP_SANITIZE STREQUAL "fuzzer")
    list(APPEND _flags -fsanitize=fuzzer-no-link)
  endif()
  # Eigen calls malloc directly when glibc's is known to align to 16 bytes, except when __SANITIZE_ADDRESS__ is
  # defined: then it over-allocates and keeps the offset (handmade_aligned_malloc/free). Debian's libompl is
  # built without ASan. Its ProjectionMatrix::ComputeRandom calls Eigen::JacobiSVD::allocate, a weak symbol that
  # our executables define too, so the dynamic linker binds the call to our instrumented copy (allocation with
  # the offset), while libompl's inlined destructor frees with plain free: ASan's "bad-free". Verified with a
  # 10-line program (docs/architecture.md, "Reliability"). With this definition our copies allocate as libompl's.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
elseif(OMPL_MANIP_SANITIZE STREQUAL "thread")
  set(_flags -fsanitize=thread)
else()
  message(FATAL_ERROR "OMPL_MANIP_SANITIZE must be '', 'address', 'thread' or 'fuzzer', got '${OMPL_MANIP_SANITIZE}'")
endif()
# Line tables for symbolized reports; frame pointers for complete stacks.
add_compile_options(${_flags} -fno-omit-frame-pointer -g1)
add_link_options(${_flags})
message(STATUS "ompl_manip: sanitizer build (${OMPL_MANIP_SANITIZE}): ${_flags}")
