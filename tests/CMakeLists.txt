find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per test file: tests/<module>/test_<name>.cpp -> test_<name>
file(GLOB_RECURSE OMPL_MANIP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/test_*.cpp)
foreach(src ${OMPL_MANIP_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  # tinyxml2: test_graph_export reads the GraphML it checks (the libraries link it privately)
  target_link_libraries(${name} PRIVATE ompl_manip GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json
                                        tinyxml2::tinyxml2)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_compile_definitions(${name} PRIVATE
    OMPL_MANIP_TEST_RESOURCES="${CMAKE_CURRENT_SOURCE_DIR}/resources"
    OMPL_MANIP_SHARED_DATA="${OMPL_MANIP_SHARED_DATA}"
    OMPL_MANIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    OMPL_MANIP_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 600 ENVIRONMENT "OMPL_MANIP_SHARED_DATA=${OMPL_MANIP_SHARED_DATA}")
endforeach()

# Script-driven tests (install + outside find_package project, CLI, browser replay) live next to their scripts.
file(GLOB OMPL_MANIP_SCRIPT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/tests.cmake)
foreach(f ${OMPL_MANIP_SCRIPT_TESTS})
  include(${f})
endforeach()
