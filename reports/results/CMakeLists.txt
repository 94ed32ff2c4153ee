# reports/results/: what bench/ and reports/ share about results (issue 12); the standard library
# only, so that the gate (JSON only) can use it too.
add_library(bathbench_results STATIC statistics.cpp)
target_include_directories(bathbench_results PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bathbench_results PRIVATE bathbench_warnings)
