bathbench_test(test_registration_backends SOURCES test_backends.cpp
               LIBS bathbench_registration bathbench_patch)
