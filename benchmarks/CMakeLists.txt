# Google Benchmark kernels (benchmarks/kernels/*.cpp) and ompl::tools::Benchmark planner programs
# (benchmarks/planners/*.cpp). Built, never run by the tests.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  file(GLOB kernel_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kernels/*.cpp)
  foreach(src ${kernel_sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE ompl_manip benchmark::benchmark)
    target_compile_definitions(${name} PRIVATE OMPL_MANIP_SHARED_DATA="${OMPL_MANIP_SHARED_DATA}"
      OMPL_MANIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endforeach()
endif()
file(GLOB planner_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/planners/*.cpp)
foreach(src ${planner_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ompl_manip CLI11::CLI11)
  target_compile_definitions(${name} PRIVATE OMPL_MANIP_SHARED_DATA="${OMPL_MANIP_SHARED_DATA}"
    OMPL_MANIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
