# Registration backends: one file each, listed in registry.cpp. PCL stays inside the .cpp files
# (pcl_stages.hpp is internal to this folder).
add_library(bathbench_registration STATIC
  settings.cpp backend.cpp guards.cpp registry.cpp pcl_stages.cpp iss_keypoints.cpp point_to_point_icp.cpp coarse_fine.cpp
  paper.cpp three_dsc_icp.cpp standard_cf.cpp icp.cpp)
target_include_directories(bathbench_registration PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bathbench_registration PUBLIC Eigen3::Eigen PRIVATE bathbench_pcl bathbench_warnings)
# GCC 12 reports -Warray-bounds false positives inside Eigen's SSE loads inlined from PCL.
set_source_files_properties(pcl_stages.cpp PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)

# Variants (issue 8): fast_track, its helpers and regional are Eigen only; PCL and Open3D stay in
# their backend files (Open3D linked PRIVATE, its headers only in o3d_*.cpp; o3d_common.hpp
# forward-declares what it needs).
# Open3D is found in the top-level CMakeLists.txt, so its imported target is visible everywhere.
find_package(OpenMP REQUIRED)
target_sources(bathbench_registration PRIVATE
  fast_track_map.cpp fast_track_icp.cpp fast_track_model.cpp fast_track.cpp regional.cpp
  pcl_p2plane.cpp pcl_gicp.cpp pcl_ndt.cpp
  o3d_common.cpp o3d_ransac_icp.cpp o3d_fgr_icp.cpp o3d_p2plane.cpp)
# Issue 19: the non-rigid backend (Eigen only: its sparse LDLT), its graph and its fit.
target_sources(bathbench_registration PRIVATE
  deformation_graph.cpp embedded_deformation.cpp nonrigid_reference.cpp nonrigid_graph.cpp)
# exec (issue 18 item 3): a user's command per registration, the clouds exchanged as PCD files.
target_sources(bathbench_registration PRIVATE exec_process.cpp exec_answer.cpp exec.cpp)
target_link_libraries(bathbench_registration PRIVATE bathbench_io nlohmann_json::nlohmann_json)
target_link_libraries(bathbench_registration PRIVATE Open3D::Open3D OpenMP::OpenMP_CXX)
set_source_files_properties(pcl_p2plane.cpp pcl_gicp.cpp pcl_ndt.cpp
                            PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)

# The libraries' own calls written the plain way (issue 15 item 3): the reference of the
# wrapper-cost benchmark and test, not part of bathbench_registration; with the synthetic frame
# pair they are compared on.
if(TARGET bathbench_sequence)
  add_library(bathbench_plain_recipes STATIC plain_recipes.cpp)
  target_include_directories(bathbench_plain_recipes PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(bathbench_plain_recipes PUBLIC Eigen3::Eigen
                        PRIVATE bathbench_sequence bathbench_pcl Open3D::Open3D bathbench_warnings)
  set_source_files_properties(plain_recipes.cpp PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)
endif()
