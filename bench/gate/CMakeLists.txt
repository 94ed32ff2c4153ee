# bathbench_gate: the regression gate behind `bathbench compare` (issue 7). JSON only, no PCL.
add_library(bathbench_gate STATIC results_file.cpp compare.cpp render.cpp calibration.cpp)
target_include_directories(bathbench_gate PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bathbench_gate PUBLIC nlohmann_json::nlohmann_json PRIVATE bathbench_io bathbench_results bathbench_warnings)
