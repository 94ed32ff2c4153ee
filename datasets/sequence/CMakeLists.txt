# bathbench_sequence: scenarios, the bath scene, the D455 model and rasterizer, the synthetic
# sequence, and the bathbench.sequence/1 folder reader and writer. Eigen + JSON, never PCL.
add_library(bathbench_sequence STATIC
  scenario.cpp
  session.cpp
  camera_model.cpp
  rasterizer.cpp
  bath_scene.cpp
  occluder.cpp
  depth_sensor.cpp
  synthetic_sequence.cpp
  sequence_folder.cpp
  landmarks.cpp
  skin_markers.cpp)
target_include_directories(bathbench_sequence PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bathbench_sequence
  PUBLIC Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json bathbench_warnings)
foreach(lib bathbench_body bathbench_io)
  if(TARGET ${lib})
    target_link_libraries(bathbench_sequence PUBLIC ${lib})
  endif()
endforeach()

if(BATHBENCH_BUILD_BENCHMARKS AND TARGET bathbench_body AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench_generate.cpp)
  find_package(benchmark REQUIRED)
  add_executable(bench_generate bench_generate.cpp)
  target_link_libraries(bench_generate PRIVATE bathbench_sequence benchmark::benchmark bathbench_warnings)
  target_compile_definitions(bench_generate PRIVATE BATHBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
