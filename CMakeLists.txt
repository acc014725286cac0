cmake_minimum_required(VERSION 3.16)
project(ompl_manip VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(OMPL_MANIP_BUILD_TESTS "Build the tests" ON)
option(OMPL_MANIP_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(OMPL_MANIP_BUILD_DEMOS "Build the demos" ON)
option(OMPL_MANIP_WERROR "Treat warnings in our code as errors" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ompl_manipSanitizers)     # OMPL_MANIP_SANITIZE=address|thread (scripts/ci_sanitizers.sh)
include(GNUInstallDirs)
include(ompl_manipDependencies)   # finds every dependency and defines imported targets (shared with the package config)

# Where the read-only robot models live (../shared/data next to the checkout); tests skip when absent.
set(OMPL_MANIP_SHARED_DATA "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" CACHE PATH "Directory holding robots/ (ur5, kuka_iiwa_pybullet, ...)")
get_filename_component(OMPL_MANIP_SHARED_DATA "${OMPL_MANIP_SHARED_DATA}" ABSOLUTE)

# The library is built one static library per module, dependencies one way (docs/architecture.md):
#   util -> model -> kinematics -> collision -> problem -> path -> spaces -> planners -> io -> tools
# and ompl_manip::ompl_manip is the umbrella target users link.
set(OMPL_MANIP_MODULES util model kinematics collision problem path spaces planners io tools)
set(OMPL_MANIP_MODULE_TARGETS)
foreach(mod ${OMPL_MANIP_MODULES})
  file(GLOB mod_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ompl_manip/${mod}/*.cpp)
  if(NOT mod_sources)
    continue()
  endif()
  set(tgt ompl_manip_${mod})
  add_library(${tgt} STATIC ${mod_sources})
  add_library(ompl_manip::${mod} ALIAS ${tgt})
  target_include_directories(${tgt} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${tgt}
    PUBLIC ${OMPL_MANIP_MODULE_TARGETS} ompl_manip_deps::ompl Eigen3::Eigen ompl_manip_deps::fcl
           Boost::filesystem Boost::system Boost::thread
    PRIVATE ompl_manip_deps::urdfdom ompl_manip_deps::assimp ompl_manip_deps::qhull yaml-cpp
            nlohmann_json::nlohmann_json tinyxml2::tinyxml2)
  target_compile_options(${tgt} PRIVATE -Wall -Wextra $<$<BOOL:${OMPL_MANIP_WERROR}>:-Werror>)
  target_compile_definitions(${tgt} PRIVATE OMPL_MANIP_DEFAULT_SHARED_DATA="${OMPL_MANIP_SHARED_DATA}")
  set_target_properties(${tgt} PROPERTIES EXPORT_NAME ${mod})
  list(APPEND OMPL_MANIP_MODULE_TARGETS ${tgt})
endforeach()
# The HTML replay's bundled viewer (three.js from npm) is generated into the io module here.
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/ompl_manipViewer.cmake OPTIONAL)

add_library(ompl_manip INTERFACE)
add_library(ompl_manip::ompl_manip ALIAS ompl_manip)
target_link_libraries(ompl_manip INTERFACE ${OMPL_MANIP_MODULE_TARGETS})

# The command-line tool: ompl_manip plan|validate|...
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/apps/ompl_manip.cpp)
  file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/*.cpp)
  add_executable(ompl_manip_cli ${cli_sources})
  set_target_properties(ompl_manip_cli PROPERTIES OUTPUT_NAME ompl_manip)
  target_link_libraries(ompl_manip_cli PRIVATE ompl_manip CLI11::CLI11 nlohmann_json::nlohmann_json)
  target_compile_options(ompl_manip_cli PRIVATE -Wall -Wextra $<$<BOOL:${OMPL_MANIP_WERROR}>:-Werror>)
  install(TARGETS ompl_manip_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

if(OMPL_MANIP_BUILD_DEMOS)
  file(GLOB OMPL_MANIP_DEMOS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/demos/*.cpp)
  foreach(src ${OMPL_MANIP_DEMOS})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE ompl_manip)
    target_compile_options(${name} PRIVATE -Wall -Wextra)
    target_compile_definitions(${name} PRIVATE
      OMPL_MANIP_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}" OMPL_MANIP_SHARED_DATA="${OMPL_MANIP_SHARED_DATA}")
  endforeach()
endif()

if(OMPL_MANIP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OMPL_MANIP_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
  add_subdirectory(benchmarks/soak)
endif()
option(OMPL_MANIP_BUILD_FUZZ "Build the libFuzzer targets (clang, OMPL_MANIP_SANITIZE=fuzzer; scripts/ci_fuzz.sh)" OFF)
if(OMPL_MANIP_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

# ---- install + package config: find_package(ompl_manip) -> ompl_manip::ompl_manip
include(CMakePackageConfigHelpers)
install(TARGETS ompl_manip ${OMPL_MANIP_MODULE_TARGETS} EXPORT ompl_manipTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ompl_manip/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ompl_manip FILES_MATCHING PATTERN "*.h")
install(EXPORT ompl_manipTargets NAMESPACE ompl_manip:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_manip)
configure_package_config_file(cmake/ompl_manipConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/ompl_manipConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_manip)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ompl_manipConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ompl_manipConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/ompl_manipConfigVersion.cmake
  cmake/ompl_manipDependencies.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_manip)
