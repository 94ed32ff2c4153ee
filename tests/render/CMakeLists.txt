bathbench_test(test_render_scene SOURCES test_render_scene.cpp LIBS bathbench_render)
if(TARGET bathbench_report)
  bathbench_test(test_render_report SOURCES test_render_report.cpp LIBS bathbench_report)
endif()
