# reports/render/: off-screen rendering of point clouds and polylines to PNG (OSMesa + libpng).
add_library(bathbench_render
  camera.cpp
  colormap.cpp
  image.cpp
  point_grid.cpp
  renderer.cpp
  scale_bar.cpp
  text.cpp)
target_include_directories(bathbench_render PUBLIC ${PROJECT_SOURCE_DIR})
# OSMesa carries the GL entry points itself; never put libGL before it (garbage images, silently).
target_link_libraries(bathbench_render
  PUBLIC Eigen3::Eigen
  PRIVATE PkgConfig::OSMESA PNG::PNG bathbench_io bathbench_warnings)

# The HTML report lives in reports/html/; include it from here while reports/CMakeLists.txt
# lists only render (its CMakeLists returns early if it was added already).
if(EXISTS ${PROJECT_SOURCE_DIR}/reports/html/CMakeLists.txt)
  include(${PROJECT_SOURCE_DIR}/reports/html/CMakeLists.txt)
endif()
