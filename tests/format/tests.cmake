# SPDX-License-Identifier: BSD-3-Clause
# Every C++ source of the project matches .clang-format (scripts/check_format.sh --fix rewrites them).
find_program(OMPL_MANIP_CLANG_FORMAT clang-format)
if(NOT OMPL_MANIP_CLANG_FORMAT)
  message(STATUS "clang-format not found: the format test is not added (scripts/install_deps.sh installs it)")
  return()
endif()
add_test(NAME format.clang_format COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_format.sh)
set_tests_properties(format.clang_format PROPERTIES TIMEOUT 120)
