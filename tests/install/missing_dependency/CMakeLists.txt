# A project looking for ompl_manip where one of its dependencies cannot be found (the test disables FCL with
# -DCMAKE_DISABLE_FIND_PACKAGE_fcl=ON): find_package(ompl_manip QUIET) must report not-found, without an error.
cmake_minimum_required(VERSION 3.16)
project(ompl_manip_missing_dependency LANGUAGES CXX)
find_package(ompl_manip QUIET)
if(ompl_manip_FOUND)
  message(FATAL_ERROR "ompl_manip reported found although its dependency fcl is missing")
endif()
message(STATUS "ompl_manip_FOUND=${ompl_manip_FOUND}: ${ompl_manip_NOT_FOUND_MESSAGE}")
