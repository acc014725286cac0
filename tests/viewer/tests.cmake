# Browser test of the HTML replay: headless Chromium (Debian's /usr/bin/chromium) driven by playwright-core from
# the viewer's npm install (cmake/ompl_manipViewer.cmake), run with node's built-in test runner.
# Skipped (ctest "Skipped") when chromium or node is absent.
if(NOT TARGET ompl_manip_io OR NOT OMPL_MANIP_NODE)
  return()
endif()
add_executable(make_replay ${CMAKE_CURRENT_LIST_DIR}/make_replay.cpp)
target_link_libraries(make_replay PRIVATE ompl_manip)
target_include_directories(make_replay PRIVATE ${CMAKE_CURRENT_LIST_DIR}/..)
target_compile_options(make_replay PRIVATE -Wall -Wextra)
# playwright-core is installed by the npm ci that building ompl_manip_io runs (cmake/ompl_manipViewer.cmake).

add_test(NAME viewer_replay_browser
  COMMAND ${OMPL_MANIP_NODE} --test --test-reporter=spec ${CMAKE_CURRENT_LIST_DIR}/replay.test.mjs)
set_tests_properties(viewer_replay_browser PROPERTIES
  TIMEOUT 300
  SKIP_REGULAR_EXPRESSION "OMPL_MANIP_VIEWER_SKIP"
  ENVIRONMENT "OMPL_MANIP_MAKE_REPLAY=$<TARGET_FILE:make_replay>;OMPL_MANIP_VIEWER_NODE_MODULES=${OMPL_MANIP_VIEWER_NODE_MODULES};OMPL_MANIP_TEST_PROBLEM=${CMAKE_CURRENT_LIST_DIR}/../resources/problems/pick_place.yaml;OMPL_MANIP_TEST_OUT=${CMAKE_CURRENT_BINARY_DIR}/viewer_test")
