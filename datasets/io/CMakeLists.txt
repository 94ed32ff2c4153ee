# bathbench_io: PCD and PLY files and atomic writes, Eigen only.
add_library(bathbench_io
  atomic_file.cpp
  untrusted_input.cpp
  cloud_io.cpp
  field_codec.cpp
  lzf.cpp
  pcd.cpp
  ply.cpp)
target_include_directories(bathbench_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bathbench_io PUBLIC Eigen3::Eigen PRIVATE bathbench_warnings)
set_target_properties(bathbench_io PROPERTIES POSITION_INDEPENDENT_CODE ON)


if(BATHBENCH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_cloud_io bench_cloud_io.cpp)
  target_link_libraries(bench_cloud_io PRIVATE bathbench_io benchmark::benchmark bathbench_warnings)
endif()
