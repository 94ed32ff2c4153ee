bathbench_test(test_variants_backends SOURCES test_variants.cpp
               LIBS bathbench_registration bathbench_patch)
