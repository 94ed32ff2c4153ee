# Tests of datasets/sequence: scenarios, camera and noise, ground truth, the folder format.
set(_sequence_libs bathbench_sequence bathbench_io nlohmann_json::nlohmann_json)
set(_sequence_extra)
if(NOT TARGET bathbench_body)
  set(_sequence_extra stub_body.cpp ${PROJECT_SOURCE_DIR}/datasets/synthetic/aging.cpp)  # until datasets/synthetic builds bathbench_body
else()
  list(APPEND _sequence_libs bathbench_body)
endif()
bathbench_test(test_sequence_scenario SOURCES test_scenario.cpp ${_sequence_extra} LIBS ${_sequence_libs})
bathbench_test(test_sequence_session SOURCES test_session.cpp ${_sequence_extra} LIBS ${_sequence_libs})
bathbench_test(test_sequence_render SOURCES test_render.cpp ${_sequence_extra} LIBS ${_sequence_libs})
bathbench_test(test_sequence_motion SOURCES test_motion.cpp ${_sequence_extra} LIBS ${_sequence_libs})
bathbench_test(test_sequence_folder SOURCES test_folder.cpp ${_sequence_extra} LIBS ${_sequence_libs})

# A frame opens in PCL's own reader (pcl_io, which the top level does not ask for).
find_package(PCL 1.12 QUIET COMPONENTS io)
if(PCL_IO_FOUND)
  bathbench_test(test_sequence_pcl SOURCES test_pcl_open.cpp ${_sequence_extra}
                 LIBS ${_sequence_libs} bathbench_pcl ${PCL_IO_LIBRARIES})
endif()

# With the real procedural body (datasets/synthetic).
if(TARGET bathbench_body)
  bathbench_test(test_sequence_body_motion SOURCES test_body_motion.cpp LIBS ${_sequence_libs})
  bathbench_test(test_sequence_noise_model SOURCES test_noise_model.cpp LIBS ${_sequence_libs})
  bathbench_test(test_sequence_occluder SOURCES test_occluder.cpp LIBS ${_sequence_libs})
endif()
