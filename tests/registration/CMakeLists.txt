bathbench_test(test_registration_backends SOURCES test_backends.cpp
               LIBS bathbench_registration bathbench_patch)
# Issue 16: every registered backend through every class of bad input, each case in a child.
bathbench_test(test_registration_bad_inputs SOURCES test_bad_inputs.cpp
               LIBS bathbench_registration bathbench_patch)
# The issue's repro commands through the built binary.
bathbench_test(test_registration_cli SOURCES test_cli_repros.cpp LIBS bathbench_io)
add_dependencies(test_registration_cli bathbench)
