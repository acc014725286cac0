# Finds ompl_manip's dependencies and wraps those that export only variables into imported targets.
# Included by the build and by the installed ompl_manipConfig.cmake, so both see the same targets.
include(CMakeFindDependencyMacro)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.71 REQUIRED COMPONENTS filesystem system thread)
find_package(ompl 1.5 REQUIRED)
find_package(fcl 0.6 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(CLI11 QUIET)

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
  find_path(QHULL_R_INCLUDE_DIR libqhull_r/libqhull_r.h REQUIRED)
  find_library(QHULL_R_LIBRARY NAMES qhull_r REQUIRED)
  add_library(ompl_manip_deps::qhull INTERFACE IMPORTED)
  set_target_properties(ompl_manip_deps::qhull PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${QHULL_R_INCLUDE_DIR}" INTERFACE_LINK_LIBRARIES "${QHULL_R_LIBRARY}")
endif()
