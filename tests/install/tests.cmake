# The installed package works from an outside project (find_package(ompl_manip) + ompl_manip::ompl_manip).
add_test(NAME install.find_package_outside_project
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/run_install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install.find_package_outside_project PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE
  PASS_REGULAR_EXPRESSION "error as expected: .*has no link 'nope'.*validated")
