# The regression gate: compare rules on hand-made results files, and the CLI's exit codes.
if(TARGET bathbench_gate)
  bathbench_test(test_gate_compare SOURCES test_compare.cpp LIBS bathbench_gate)
  target_include_directories(test_gate_compare PRIVATE ${PROJECT_SOURCE_DIR})
endif()
if(TARGET bathbench)
  # Runs the built binary: exit codes as CI sees them.
  bathbench_test(test_gate_cli SOURCES test_cli.cpp LIBS nlohmann_json::nlohmann_json)
  target_include_directories(test_gate_cli PRIVATE ${PROJECT_SOURCE_DIR})
  add_dependencies(test_gate_cli bathbench)
endif()
# The gate's own check on real runs (a slowed backend must fail the speed check): it judges
# wall-clock times, so scripts/gate.sh runs it, not ctest.
if(TARGET bathbench_gate AND TARGET bathbench_harness AND TARGET bathbench_registration)
  add_executable(gate_selfcheck gate_selfcheck.cpp)
  target_link_libraries(gate_selfcheck PRIVATE bathbench_harness bathbench_warnings)
  target_include_directories(gate_selfcheck PRIVATE ${PROJECT_SOURCE_DIR})
endif()
