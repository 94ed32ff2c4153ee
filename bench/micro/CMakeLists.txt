# Google Benchmark micro-benchmarks: built by default (BATHBENCH_BUILD_BENCHMARKS), never run by
# ctest. Each prints JSON with --benchmark_format=json.
if(NOT BATHBENCH_BUILD_BENCHMARKS)
  return()
endif()
find_package(benchmark REQUIRED)
add_executable(bench_stages bench_stages.cpp)
target_link_libraries(bench_stages PRIVATE bathbench_registration bathbench_patch bathbench_pcl
                                           benchmark::benchmark bathbench_warnings)
set_source_files_properties(bench_stages.cpp PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)
