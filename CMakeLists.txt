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
# Shared module libraries by default (what find_package and pkg-config users link); OFF builds static ones.
option(BUILD_SHARED_LIBS "Build the module libraries as shared libraries (OFF: static)" ON)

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

# The library is built one library per module (shared unless BUILD_SHARED_LIBS is OFF), dependencies one way
# (docs/architecture.md):
#   util -> model -> kinematics -> collision -> problem -> path -> spaces -> planners -> io -> tools
# and ompl_manip::ompl_manip is the umbrella target users link. Installed libraries find each other through
# $ORIGIN and the installed CLI finds them through $ORIGIN/../<libdir>, so an install prefix can be moved.
file(RELATIVE_PATH _libdir_from_bindir ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set(OMPL_MANIP_MODULES util model kinematics collision problem path spaces planners io tools)
set(OMPL_MANIP_MODULE_TARGETS)
foreach(mod ${OMPL_MANIP_MODULES})
  file(GLOB mod_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ompl_manip/${mod}/*.cpp)
  if(NOT mod_sources)
    continue()
  endif()
  set(tgt ompl_manip_${mod})
  add_library(${tgt} ${mod_sources})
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
  # DEFINE_SYMBOL "": no <target>_EXPORTS define (nothing uses it), so shared and static objects are the same.
  set_target_properties(${tgt} PROPERTIES EXPORT_NAME ${mod} VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR} DEFINE_SYMBOL "" INSTALL_RPATH "$ORIGIN")
  if(BUILD_SHARED_LIBS)
    # export only ompl_manip's symbols (cmake/ompl_manipExports.map says why); every symbol resolved at link time
    target_link_options(${tgt} PRIVATE "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/cmake/ompl_manipExports.map"
                        "LINKER:--no-undefined")
    set_property(TARGET ${tgt} APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/ompl_manipExports.map)
  endif()
  list(APPEND OMPL_MANIP_MODULE_TARGETS ${tgt})
endforeach()
target_compile_definitions(ompl_manip_tools PRIVATE OMPL_MANIP_VERSION="${PROJECT_VERSION}")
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
  set_target_properties(ompl_manip_cli PROPERTIES INSTALL_RPATH "$ORIGIN/${_libdir_from_bindir}")
  # `ompl_manip --version` names the commit it was built from: generated/ompl_manip_git_commit.h, refreshed at
  # every build (rewritten only when the commit or its modified state changes).
  set(_git_commit_header ${CMAKE_CURRENT_BINARY_DIR}/generated/ompl_manip_git_commit.h)
  add_custom_target(ompl_manip_git_commit
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DOUTPUT=${_git_commit_header}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/ompl_manipGitCommit.cmake
    BYPRODUCTS ${_git_commit_header} COMMENT "" VERBATIM)
  add_dependencies(ompl_manip_cli ompl_manip_git_commit)
  target_include_directories(ompl_manip_cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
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
# The package config finds the dependencies with find_dependency (a missing one makes find_package(ompl_manip)
# report not-found, an error only when REQUIRED); the private ones only for a static build.
if(BUILD_SHARED_LIBS)
  set(OMPL_MANIP_STATIC_LIBS FALSE)
else()
  set(OMPL_MANIP_STATIC_LIBS TRUE)
endif()
configure_package_config_file(cmake/ompl_manipConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/ompl_manipConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_manip)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ompl_manipConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ompl_manipConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/ompl_manipConfigVersion.cmake
  cmake/ompl_manipDependencies.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_manip)

# ---- pkg-config: `pkg-config --cflags --libs ompl_manip`; the prefix is found relative to the .pc file, so an
# installed tree can move. OMPL and FCL are listed by their include directories and libraries rather than as
# "Requires": Debian's ompl.pc and fcl.pc add -std=c++14 / -std=c++11, which would come after our -std=c++17.
file(RELATIVE_PATH OMPL_MANIP_PC_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" OMPL_MANIP_PC_PREFIX "${OMPL_MANIP_PC_PREFIX}")
file(RELATIVE_PATH OMPL_MANIP_PC_LIBDIR ${CMAKE_INSTALL_PREFIX} ${CMAKE_INSTALL_FULL_LIBDIR})
file(RELATIVE_PATH OMPL_MANIP_PC_INCLUDEDIR ${CMAKE_INSTALL_PREFIX} ${CMAKE_INSTALL_FULL_INCLUDEDIR})
set(OMPL_MANIP_PC_CFLAGS "")
foreach(dir ${OMPL_INCLUDE_DIRS})
  if(NOT dir STREQUAL "/usr/include")
    string(APPEND OMPL_MANIP_PC_CFLAGS " -I${dir}")
  endif()
endforeach()
set(OMPL_MANIP_PC_LIBS "")
set(_pc_modules ${OMPL_MANIP_MODULE_TARGETS})
list(REVERSE _pc_modules)  # each library before the ones it uses
foreach(tgt ${_pc_modules})
  string(APPEND OMPL_MANIP_PC_LIBS " -l${tgt}")
endforeach()
set(_pc_deps ${OMPL_LIBRARIES})
foreach(tgt fcl Boost::filesystem Boost::system Boost::thread)
  if(TARGET ${tgt})
    get_target_property(loc ${tgt} LOCATION)
    list(APPEND _pc_deps ${loc})
  endif()
endforeach()
if(NOT TARGET fcl)
  list(APPEND _pc_deps ${FCL_LIBRARIES})
endif()
set(OMPL_MANIP_PC_REQUIRES "eigen3")
if(NOT BUILD_SHARED_LIBS)
  # a static library's own dependencies are linked by its user
  string(APPEND OMPL_MANIP_PC_REQUIRES " yaml-cpp urdfdom assimp tinyxml2")
  list(APPEND _pc_deps ${QHULL_R_LIBRARY})
endif()
foreach(lib ${_pc_deps})
  if(IS_ABSOLUTE "${lib}")
    string(APPEND OMPL_MANIP_PC_LIBS " ${lib}")
  else()
    string(APPEND OMPL_MANIP_PC_LIBS " -l${lib}")
  endif()
endforeach()
configure_file(cmake/ompl_manip.pc.in ${CMAKE_CURRENT_BINARY_DIR}/ompl_manip.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ompl_manip.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
