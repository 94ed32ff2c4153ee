# bathbench_io: PCD and PLY files and atomic writes, Eigen only.
add_library(bathbench_io
  atomic_file.cpp
  cloud_io.cpp
  field_codec.cpp
  lzf.cpp
  pcd.cpp
  ply.cpp)
target_include_directories(bathbench_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bathbench_io PUBLIC Eigen3::Eigen PRIVATE bathbench_warnings)
set_target_properties(bathbench_io PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The recorded-data readers live in datasets/recorded; until datasets/CMakeLists.txt lists that
# folder it is added from here (its CMakeLists guards against a second inclusion).
if(EXISTS ${PROJECT_SOURCE_DIR}/datasets/recorded/CMakeLists.txt AND NOT TARGET bathbench_recorded)
  add_subdirectory(${PROJECT_SOURCE_DIR}/datasets/recorded ${CMAKE_CURRENT_BINARY_DIR}/recorded)
endif()
