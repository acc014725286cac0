# SPDX-License-Identifier: BSD-3-Clause
# Soak benchmark (README.md here): built with the benchmarks, never run by the tests or CI.
add_executable(soak ${CMAKE_CURRENT_SOURCE_DIR}/soak.cpp)
target_link_libraries(soak PRIVATE ompl_manip CLI11::CLI11)
target_compile_options(soak PRIVATE -Wall -Wextra $<$<BOOL:${OMPL_MANIP_WERROR}>:-Werror>)
target_compile_definitions(soak PRIVATE OMPL_MANIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
