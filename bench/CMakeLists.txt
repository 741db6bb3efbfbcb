# Google Benchmark microbenchmarks, one executable over every bench/*.cpp.
find_package(benchmark REQUIRED)
file(GLOB MAPFBENCH_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(MAPFBENCH_BENCH_SOURCES)
  add_executable(mapfbench_bench ${MAPFBENCH_BENCH_SOURCES})
  target_link_libraries(mapfbench_bench PRIVATE mapfbench_all_components mapfbench_harness benchmark::benchmark
                                                benchmark::benchmark_main mapfbench_options)
  target_include_directories(mapfbench_bench PRIVATE ${CMAKE_SOURCE_DIR})
  set_target_properties(mapfbench_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
