# The regression gate: compare rules on hand-made results files, and the CLI's exit codes.
if(TARGET bathbench_gate)
  bathbench_test(test_gate_compare SOURCES test_compare.cpp LIBS bathbench_gate)
endif()
