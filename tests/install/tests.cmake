# The installed package seen from outside the tree (run_install_test.sh): install.prefix installs the build into
# <build>/install-test/prefix once (the fixture of the others), then outside projects use it through
# find_package(ompl_manip) (its programs, and ompl::tools::Benchmark with the default Request read back through
# ompl_benchmark_statistics), pkg-config, and find_package(ompl_manip QUIET) with a dependency missing.
set(_install_script ${CMAKE_CURRENT_LIST_DIR}/run_install_test.sh)
set(_install_work ${PROJECT_BINARY_DIR}/install-test)
string(REPLACE "." "\\." _version_regex "${PROJECT_VERSION}")

add_test(NAME install.prefix
  COMMAND bash ${_install_script} prefix ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${_install_work})
set_tests_properties(install.prefix PROPERTIES FIXTURES_SETUP ompl_manip_installed TIMEOUT 300 RUN_SERIAL TRUE
  PASS_REGULAR_EXPRESSION "ompl_manip ${_version_regex}\nOMPL 1\\.5\\.[0-9]+(\ngit commit [0-9a-f]+(-modified)?)?\n")

add_test(NAME install.find_package_outside_project
  COMMAND bash ${_install_script} find_package ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${_install_work})
set_tests_properties(install.find_package_outside_project PROPERTIES FIXTURES_REQUIRED ompl_manip_installed
  FIXTURES_SETUP ompl_manip_outside_project TIMEOUT 600 RUN_SERIAL TRUE PASS_REGULAR_EXPRESSION "error as expected: .*has no link 'nope'.*validated")

# ompl::tools::Benchmark with OMPL's default Request (100 runs per planner, simplify = true) of two planner
# configurations on pick_place.yaml: a few seconds of planning in all; the timeout only catches a hang
add_test(NAME install.benchmark_default_request
  COMMAND bash ${_install_script} benchmark ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${_install_work})
set_tests_properties(install.benchmark_default_request PROPERTIES
  FIXTURES_REQUIRED "ompl_manip_installed;ompl_manip_outside_project" TIMEOUT 900
  PASS_REGULAR_EXPRESSION "OMPL version 1\\.5\\.[0-9]+\n.*status enum: Unknown status\\|Invalid start.*\\|Aborted\n.*benchmark database checked")

add_test(NAME install.pkg_config
  COMMAND bash ${_install_script} pkg_config ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${_install_work})
set_tests_properties(install.pkg_config PROPERTIES FIXTURES_REQUIRED ompl_manip_installed TIMEOUT 300
  PASS_REGULAR_EXPRESSION
  "pkg-config: ompl_manip ${_version_regex}\nompl_manip ${_version_regex}\nOMPL 1\\.5\\.[0-9]+\nproblem pick_place: 1 grasp class\\(es\\), 1 placement region\\(s\\)\nerror as expected: .*pick_place\\.yaml\\.missing")

add_test(NAME install.find_package_missing_dependency
  COMMAND bash ${_install_script} missing_dependency ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${_install_work})
set_tests_properties(install.find_package_missing_dependency PROPERTIES FIXTURES_REQUIRED ompl_manip_installed
  TIMEOUT 120 PASS_REGULAR_EXPRESSION "ompl_manip_FOUND=(0|FALSE|False): ompl_manip could not be found because dependency fcl could not be found"
  FAIL_REGULAR_EXPRESSION "CMake Error")
