add_library(bathbench_patch STATIC back_patch.cpp)
target_include_directories(bathbench_patch PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bathbench_patch PUBLIC Eigen3::Eigen PRIVATE bathbench_warnings)
