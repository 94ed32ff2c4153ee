# bathbench_recorded: readers of recorded data without ground truth (plain PCD/PLY folders,
# TUM RGB-D depth PNGs).
add_library(bathbench_recorded
  plain_folder.cpp
  png16.cpp
  recorded.cpp
  tum_depth.cpp)
target_include_directories(bathbench_recorded PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bathbench_recorded PUBLIC bathbench_io
                      PRIVATE PNG::PNG nlohmann_json::nlohmann_json bathbench_warnings)
