# libFuzzer targets (BATHBENCH_FUZZ=ON, clang; scripts/fuzz.sh builds and runs them). Each is
# one file over one reader; the sanitizers come from the top-level options.
function(bathbench_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} bathbench_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

bathbench_fuzzer(fuzz_pcd LIBS bathbench_io)
bathbench_fuzzer(fuzz_ply LIBS bathbench_io)
bathbench_fuzzer(fuzz_scenario LIBS bathbench_sequence)
bathbench_fuzzer(fuzz_sequence LIBS bathbench_sequence bathbench_io)
if(TARGET bathbench_ros2_bag)
  bathbench_fuzzer(fuzz_ros2_image LIBS bathbench_ros2_bag)
endif()
# The suite reader alone: bathbench_harness would bring every backend (PCL, Open3D) with it.
bathbench_fuzzer(fuzz_suite
  SOURCES ${PROJECT_SOURCE_DIR}/bench/harness/suite.cpp
          ${PROJECT_SOURCE_DIR}/algorithms/pipeline/pipeline_settings.cpp
          # the path pattern's and region's names (path.pattern, path.region)
          ${PROJECT_SOURCE_DIR}/algorithms/pipeline/bathing_path.cpp
          ${PROJECT_SOURCE_DIR}/algorithms/pipeline/polynomial_fit.cpp
          ${PROJECT_SOURCE_DIR}/algorithms/pipeline/point_grid.cpp
          ${PROJECT_SOURCE_DIR}/algorithms/pipeline/regions.cpp
          ${PROJECT_SOURCE_DIR}/algorithms/registration/settings.cpp
          # is_baseline() for the suite's "baselines"; the baseline backend's base (Eigen only)
          ${PROJECT_SOURCE_DIR}/bench/harness/baselines.cpp
          ${PROJECT_SOURCE_DIR}/algorithms/registration/backend.cpp
          ${PROJECT_SOURCE_DIR}/algorithms/registration/guards.cpp
  LIBS bathbench_io Eigen3::Eigen nlohmann_json::nlohmann_json)
