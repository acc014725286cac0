# Google Benchmark kernels (benchmarks/kernels/*.cpp) and ompl::tools::Benchmark planner programs
# (benchmarks/planners/*.cpp). Built, never run by the tests.

# ompl_manip_add_benchmarks(FOLDER LIBRARY...): one program per FOLDER/*.cpp, named after its file, linked with
# ompl_manip and the LIBRARYs, and told where the problems and meshes it loads are (OMPL_MANIP_SHARED_DATA,
# OMPL_MANIP_SOURCE_DIR). The kernels and the planner programs differ only in their folder and libraries.
function(ompl_manip_add_benchmarks folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  foreach(src ${sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE ompl_manip ${ARGN})
    target_compile_definitions(${name} PRIVATE OMPL_MANIP_SHARED_DATA="${OMPL_MANIP_SHARED_DATA}"
      OMPL_MANIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endforeach()
endfunction()

find_package(benchmark QUIET)
if(benchmark_FOUND)
  ompl_manip_add_benchmarks(kernels benchmark::benchmark)
endif()
ompl_manip_add_benchmarks(planners CLI11::CLI11)
