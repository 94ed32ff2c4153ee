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

# Variants (issue 8): the new backends and fast_track's per-frame time (CPU time).
if(TARGET bathbench_sequence)
  add_executable(bench_variants bench_variants.cpp)
  target_link_libraries(bench_variants PRIVATE bathbench_registration bathbench_patch
                                               bathbench_sequence benchmark::benchmark
                                               bathbench_warnings)
  target_compile_definitions(bench_variants PRIVATE BATHBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The wrapper cost (issue 15 item 3): each Open3D/PCL backend against the plain library calls.
if(TARGET bathbench_plain_recipes)
  find_package(OpenMP REQUIRED)
  add_executable(bench_wrapper_cost bench_wrapper_cost.cpp)
  target_link_libraries(bench_wrapper_cost PRIVATE bathbench_registration bathbench_plain_recipes bathbench_results
                                                   benchmark::benchmark
                                                   OpenMP::OpenMP_CXX bathbench_warnings)
  target_compile_definitions(bench_wrapper_cost PRIVATE
                             BATHBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# Issue 19: where nonrigid_graph's time goes (its stages on the back patch).
add_executable(bench_nonrigid bench_nonrigid.cpp)
target_link_libraries(bench_nonrigid PRIVATE bathbench_registration bathbench_patch
                                             benchmark::benchmark bathbench_warnings)
if(TARGET bathbench_sequence)  # its track steps on full-resolution synthetic frames
  target_link_libraries(bench_nonrigid PRIVATE bathbench_sequence)
  target_compile_definitions(bench_nonrigid PRIVATE BATHBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
# fast_track per stage (issue 15 item 2) on full-resolution synthetic tilt frames.
if(TARGET bathbench_sequence)
  add_executable(bench_fast_track bench_fast_track.cpp)
  target_link_libraries(bench_fast_track PRIVATE bathbench_registration bathbench_sequence
                                                 benchmark::benchmark bathbench_warnings)
  target_compile_definitions(bench_fast_track PRIVATE BATHBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
