bathbench_test(test_synthetic_body SOURCES test_body.cpp LIBS bathbench_body)
