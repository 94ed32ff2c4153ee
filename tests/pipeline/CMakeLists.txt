# Pipeline tests: each stage on data made here with known answers, and (when the generator is
# built) the whole pipeline on a synthetic posture sequence.
foreach(what preprocess polynomial segmentation path path_check dynamic metrics settings)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_${what}.cpp)
    bathbench_test(test_pipeline_${what} SOURCES test_${what}.cpp LIBS bathbench_pipeline)
  endif()
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_scene.cpp AND TARGET bathbench_sequence
   AND TARGET bathbench_registration)
  bathbench_test(test_pipeline_scene SOURCES test_scene.cpp
                 LIBS bathbench_pipeline bathbench_sequence bathbench_registration)
endif()
