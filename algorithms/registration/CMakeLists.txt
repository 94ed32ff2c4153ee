# Registration backends: one file each, listed in registry.cpp. PCL stays inside the .cpp files
# (pcl_stages.hpp is internal to this folder).
add_library(bathbench_registration STATIC
  settings.cpp registry.cpp pcl_stages.cpp iss_keypoints.cpp point_to_point_icp.cpp coarse_fine.cpp
  paper.cpp three_dsc_icp.cpp standard_cf.cpp icp.cpp)
target_include_directories(bathbench_registration PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bathbench_registration PUBLIC Eigen3::Eigen PRIVATE bathbench_pcl bathbench_warnings)
# GCC 12 reports -Warray-bounds false positives inside Eigen's SSE loads inlined from PCL.
set_source_files_properties(pcl_stages.cpp PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)
