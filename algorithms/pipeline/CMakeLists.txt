# algorithms/pipeline: the paper's scene-to-path pipeline (Sections 2.1, 3.1, 3.2, 3.3) and its
# ground-truth metrics. Eigen only in the headers; sources are listed only when they exist so that
# the tree configures at every moment.
set(BATHBENCH_PIPELINE_SOURCES)
foreach(src point_grid preprocess back_segmentation regions polynomial_fit bathing_path
            dynamic_path path_check path_error segmentation_metrics scene_pipeline
            pipeline_settings)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${src}.cpp)
    list(APPEND BATHBENCH_PIPELINE_SOURCES ${src}.cpp)
  endif()
endforeach()
add_library(bathbench_pipeline STATIC ${BATHBENCH_PIPELINE_SOURCES})
target_include_directories(bathbench_pipeline PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bathbench_pipeline PUBLIC Eigen3::Eigen PRIVATE bathbench_warnings)
# The Backend interface and SettingsTable (dynamic path, settings by name).
if(TARGET bathbench_registration)
  target_link_libraries(bathbench_pipeline PUBLIC bathbench_registration)
endif()

# Per-frame stage timings on a synthetic frame (needs the generator, built later in the tree:
# target_link_libraries accepts a target defined afterwards).
if(BATHBENCH_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench_pipeline.cpp
   AND EXISTS ${PROJECT_SOURCE_DIR}/datasets/sequence/synthetic_sequence.hpp)
  find_package(benchmark REQUIRED)
  add_executable(bench_pipeline bench_pipeline.cpp)
  target_link_libraries(bench_pipeline PRIVATE bathbench_pipeline bathbench_sequence
                                               benchmark::benchmark bathbench_warnings)
  target_compile_definitions(bench_pipeline PRIVATE BATHBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
