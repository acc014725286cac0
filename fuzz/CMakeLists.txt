# SPDX-License-Identifier: BSD-3-Clause
# libFuzzer targets of the readers (fuzz/README.md): built with clang and -DOMPL_MANIP_SANITIZE=fuzzer, which
# compiles the library with coverage instrumentation, AddressSanitizer and UndefinedBehaviorSanitizer.
# scripts/ci_fuzz.sh configures build-fuzz and builds only these targets (they need util .. path).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang" OR NOT OMPL_MANIP_SANITIZE STREQUAL "fuzzer")
  message(FATAL_ERROR "OMPL_MANIP_BUILD_FUZZ needs clang++ and -DOMPL_MANIP_SANITIZE=fuzzer (scripts/ci_fuzz.sh)")
endif()
set(OMPL_MANIP_FUZZ_TARGETS fuzz_problem fuzz_urdf fuzz_mesh fuzz_path)
foreach(name ${OMPL_MANIP_FUZZ_TARGETS})
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  target_link_libraries(${name} PRIVATE ompl_manip_path)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE OMPL_MANIP_TEST_RESOURCES="${PROJECT_SOURCE_DIR}/tests/resources")
endforeach()
add_custom_target(fuzz_targets DEPENDS ${OMPL_MANIP_FUZZ_TARGETS})
