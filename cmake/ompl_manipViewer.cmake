# The HTML replay's viewer (viewer/: three.js from npm) bundled with esbuild into one minified script, then
# embedded into the io module as a generated C++ source (ViewerAssets.h). Included by the top CMakeLists.txt
# after the module libraries are defined.
if(NOT TARGET ompl_manip_io)
  return()
endif()

find_program(OMPL_MANIP_NODE NAMES node nodejs)
find_program(OMPL_MANIP_NPM NAMES npm)
if(NOT OMPL_MANIP_NODE OR NOT OMPL_MANIP_NPM)
  message(FATAL_ERROR
    "ompl_manip: the HTML replay (ompl_manip_io) bundles three.js at build time and needs node and npm "
    "(found node='${OMPL_MANIP_NODE}', npm='${OMPL_MANIP_NPM}'). Run scripts/install_deps.sh (it installs nodejs, "
    "npm and chromium) and configure again.")
endif()

set(OMPL_MANIP_VIEWER_SOURCE_DIR ${CMAKE_CURRENT_LIST_DIR}/../viewer)
get_filename_component(OMPL_MANIP_VIEWER_SOURCE_DIR "${OMPL_MANIP_VIEWER_SOURCE_DIR}" ABSOLUTE)
set(OMPL_MANIP_VIEWER_BINARY_DIR ${CMAKE_BINARY_DIR}/viewer)
# node_modules of the viewer (three, esbuild, playwright-core), installed by `npm ci` into the build dir.
set(OMPL_MANIP_VIEWER_NODE_MODULES ${OMPL_MANIP_VIEWER_BINARY_DIR}/node_modules)
set(_stamp ${OMPL_MANIP_VIEWER_NODE_MODULES}/.ompl_manip_npm_ci.stamp)
file(MAKE_DIRECTORY ${OMPL_MANIP_VIEWER_BINARY_DIR})

# npm ci only when node_modules is missing (the stamp lives inside it) or package(-lock).json changed.
# --ignore-scripts: nothing is run from the packages (esbuild's JS entry finds its platform binary by itself).
add_custom_command(
  OUTPUT ${_stamp}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${OMPL_MANIP_VIEWER_SOURCE_DIR}/package.json
          ${OMPL_MANIP_VIEWER_SOURCE_DIR}/package-lock.json ${OMPL_MANIP_VIEWER_BINARY_DIR}/
  COMMAND ${OMPL_MANIP_NPM} ci --prefix ${OMPL_MANIP_VIEWER_BINARY_DIR} --no-audit --no-fund --ignore-scripts
          --loglevel=error
  COMMAND ${CMAKE_COMMAND} -E touch ${_stamp}
  DEPENDS ${OMPL_MANIP_VIEWER_SOURCE_DIR}/package.json ${OMPL_MANIP_VIEWER_SOURCE_DIR}/package-lock.json
  WORKING_DIRECTORY ${OMPL_MANIP_VIEWER_BINARY_DIR}
  COMMENT "npm ci: viewer dependencies (three, esbuild, playwright-core) into ${OMPL_MANIP_VIEWER_NODE_MODULES}"
  VERBATIM)

file(GLOB _viewer_js CONFIGURE_DEPENDS ${OMPL_MANIP_VIEWER_SOURCE_DIR}/src/*.js)
set(_bundle ${OMPL_MANIP_VIEWER_BINARY_DIR}/viewer.min.js)
add_custom_command(
  OUTPUT ${_bundle}
  COMMAND ${OMPL_MANIP_NODE} ${OMPL_MANIP_VIEWER_SOURCE_DIR}/tools/build.mjs ${OMPL_MANIP_VIEWER_NODE_MODULES} ${_bundle}
  DEPENDS ${_stamp} ${_viewer_js} ${OMPL_MANIP_VIEWER_SOURCE_DIR}/tools/build.mjs
  COMMENT "esbuild: viewer bundle ${_bundle}"
  VERBATIM)

set(_assets_cpp ${OMPL_MANIP_VIEWER_BINARY_DIR}/ViewerAssets.cpp)
add_custom_command(
  OUTPUT ${_assets_cpp}
  COMMAND ${OMPL_MANIP_NODE} ${OMPL_MANIP_VIEWER_SOURCE_DIR}/tools/embed.mjs ${_bundle}
          ${OMPL_MANIP_VIEWER_SOURCE_DIR}/src/replay.html ${_assets_cpp}
  DEPENDS ${_bundle} ${OMPL_MANIP_VIEWER_SOURCE_DIR}/src/replay.html ${OMPL_MANIP_VIEWER_SOURCE_DIR}/tools/embed.mjs
  COMMENT "embedding the viewer into ${_assets_cpp}"
  VERBATIM)
# ompl_manip_io is the only target holding these rules (a second target would run `npm ci` concurrently):
# whatever links it finds the npm install done, e.g. tests/viewer/ runs playwright-core from it.
target_sources(ompl_manip_io PRIVATE ${_assets_cpp})
