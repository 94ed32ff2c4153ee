bathbench_test(test_render_scene SOURCES test_render_scene.cpp LIBS bathbench_render)
if(TARGET bathbench_report AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_render_report.cpp)
  bathbench_test(test_render_report SOURCES test_render_report.cpp LIBS bathbench_report)
endif()
