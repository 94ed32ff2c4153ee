# bathbench_harness: suites, the run matrix, protocols, metrics, results.json and the tables.
# No PCL here: backends are reached through algorithms/registration/registry.hpp; the scene
# protocol runs algorithms/pipeline.
string(TOUPPER "${CMAKE_BUILD_TYPE}" BATHBENCH_HARNESS_BUILD_TYPE)
set(BATHBENCH_HARNESS_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${BATHBENCH_HARNESS_BUILD_TYPE}}")
string(STRIP "${BATHBENCH_HARNESS_FLAGS}" BATHBENCH_HARNESS_FLAGS)
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} rev-parse HEAD
                OUTPUT_VARIABLE BATHBENCH_HARNESS_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE git_result)
if(NOT git_result EQUAL 0)
  set(BATHBENCH_HARNESS_GIT_REVISION "unknown")
endif()
configure_file(build_info.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/bench/harness/build_info.hpp)

add_library(bathbench_harness STATIC
  metrics.cpp error_split.cpp baselines.cpp suite.cpp run_matrix.cpp protocols.cpp progress.cpp meta.cpp runner.cpp
  sequences.cpp tables.cpp table_format.cpp session_table.cpp outputs.cpp report_step.cpp merge.cpp scene_protocol.cpp path_error_fields.cpp
  scene_figures.cpp track_figures.cpp session_protocol.cpp session_figures.cpp perturbation_protocol.cpp perturbation_table.cpp fronts_table.cpp error_histogram.cpp flag_score.cpp
  out_dir.cpp problems.cpp landmark_error.cpp)
target_include_directories(bathbench_harness PUBLIC ${PROJECT_SOURCE_DIR}
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(bathbench_harness
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE bathbench_results bathbench_warnings)
foreach(lib bathbench_io bathbench_sequence bathbench_registration bathbench_pipeline
            bathbench_report)
  if(TARGET ${lib})
    target_link_libraries(bathbench_harness PUBLIC ${lib})
  endif()
endforeach()
# The gate's calibration workload, timed at the start of every run (meta.calibration).
target_link_libraries(bathbench_harness PUBLIC bathbench_gate)
find_package(OpenMP)
if(OpenMP_CXX_FOUND)
  target_link_libraries(bathbench_harness PRIVATE OpenMP::OpenMP_CXX)
endif()
