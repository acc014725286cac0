# Finds ompl_manip's dependencies and wraps those that export only variables into imported targets.
# Included by the build (every dependency required) and by the installed ompl_manipConfig.cmake, so both see the
# same targets. The package config sets OMPL_MANIP_FIND_DEPENDENCY: there each dependency is looked for with
# find_dependency (a missing one ends this file with ompl_manip_FOUND false and ompl_manip_NOT_FOUND_MESSAGE
# naming it: an error only under find_package(ompl_manip REQUIRED)), and the private dependencies, linked into
# shared libraries, only when the installed libraries are static (OMPL_MANIP_STATIC_LIBS).
include(CMakeFindDependencyMacro)
macro(_ompl_manip_find_package)
  if(OMPL_MANIP_FIND_DEPENDENCY)
    find_dependency(${ARGN})  # returns from this file if not found
  else()
    find_package(${ARGN} REQUIRED)
  endif()
endmacro()

# public: in the interface of the libraries
_ompl_manip_find_package(Eigen3 3.3 NO_MODULE)
_ompl_manip_find_package(Boost 1.71 COMPONENTS filesystem system thread)
_ompl_manip_find_package(ompl 1.5)
_ompl_manip_find_package(fcl 0.6)
if(NOT OMPL_MANIP_FIND_DEPENDENCY OR OMPL_MANIP_STATIC_LIBS)
  # private: linked into the libraries
  _ompl_manip_find_package(urdfdom)
  _ompl_manip_find_package(assimp)
  _ompl_manip_find_package(yaml-cpp)
  _ompl_manip_find_package(nlohmann_json 3)
  _ompl_manip_find_package(tinyxml2)
  set(_ompl_manip_private_deps TRUE)
endif()
if(NOT OMPL_MANIP_FIND_DEPENDENCY)
  find_package(CLI11 QUIET)  # the command-line tool and the benchmark programs
endif()

# omplConfig.cmake (1.5) defines variables, not targets.
if(NOT TARGET ompl_manip_deps::ompl)
  add_library(ompl_manip_deps::ompl INTERFACE IMPORTED)
  set_target_properties(ompl_manip_deps::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
endif()
if(NOT TARGET ompl_manip_deps::fcl)
  add_library(ompl_manip_deps::fcl INTERFACE IMPORTED)
  if(TARGET fcl)
    set_target_properties(ompl_manip_deps::fcl PROPERTIES INTERFACE_LINK_LIBRARIES fcl)
  else()
    set_target_properties(ompl_manip_deps::fcl PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES "${FCL_INCLUDE_DIRS}" INTERFACE_LINK_LIBRARIES "${FCL_LIBRARIES}")
  endif()
endif()
if(NOT _ompl_manip_private_deps)
  return()
endif()
if(NOT TARGET ompl_manip_deps::urdfdom)
  add_library(ompl_manip_deps::urdfdom INTERFACE IMPORTED)
  set_target_properties(ompl_manip_deps::urdfdom PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${urdfdom_INCLUDE_DIRS}" INTERFACE_LINK_LIBRARIES "${urdfdom_LIBRARIES}")
endif()
if(NOT TARGET ompl_manip_deps::assimp)
  add_library(ompl_manip_deps::assimp INTERFACE IMPORTED)
  if(TARGET assimp::assimp)
    set_target_properties(ompl_manip_deps::assimp PROPERTIES INTERFACE_LINK_LIBRARIES assimp::assimp)
  else()
    set_target_properties(ompl_manip_deps::assimp PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES "${ASSIMP_INCLUDE_DIRS}" INTERFACE_LINK_LIBRARIES "${ASSIMP_LIBRARIES}")
  endif()
endif()
if(NOT TARGET ompl_manip_deps::qhull)
  # Debian's libqhull-dev ships the reentrant C library (libqhull_r); no CMake config on bookworm.
  find_path(QHULL_R_INCLUDE_DIR libqhull_r/libqhull_r.h)
  find_library(QHULL_R_LIBRARY NAMES qhull_r)
  if(NOT QHULL_R_INCLUDE_DIR OR NOT QHULL_R_LIBRARY)
    set(_msg "the reentrant qhull library (libqhull_r/libqhull_r.h, libqhull_r; Debian: libqhull-dev) was not found")
    if(NOT OMPL_MANIP_FIND_DEPENDENCY)
      message(FATAL_ERROR "ompl_manip: ${_msg}")
    endif()
    set(ompl_manip_NOT_FOUND_MESSAGE "ompl_manip could not be found because ${_msg}")
    set(ompl_manip_FOUND FALSE)
    return()
  endif()
  add_library(ompl_manip_deps::qhull INTERFACE IMPORTED)
  set_target_properties(ompl_manip_deps::qhull PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${QHULL_R_INCLUDE_DIR}" INTERFACE_LINK_LIBRARIES "${QHULL_R_LIBRARY}")
endif()
