bathbench_test(test_render_scene SOURCES test_render_scene.cpp LIBS bathbench_render)
if(TARGET bathbench_report AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_render_report.cpp)
  bathbench_test(test_render_report SOURCES test_render_report.cpp LIBS bathbench_report)
  bathbench_test(test_render_report_charts SOURCES test_report_charts.cpp LIBS bathbench_report)
endif()

# The 3D viewer in headless Chromium (issue 18). Not discovered test by test: one ctest whose
# gtest skip (no Chromium, no three.js) counts as skipped, not passed. CI: apt-get install
# chromium; (cd reports/viewer && npm ci); ctest -R viewer_screenshot.
if(TARGET bathbench_report AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_viewer_screenshot.cpp)
  find_program(BATHBENCH_CHROMIUM_EXE NAMES chromium chromium-browser)
  if(NOT BATHBENCH_CHROMIUM_EXE)
    set(BATHBENCH_CHROMIUM_EXE "")
  endif()
  add_executable(test_viewer_screenshot test_viewer_screenshot.cpp)
  target_link_libraries(test_viewer_screenshot PRIVATE bathbench_report bathbench_io GTest::gtest
                        GTest::gtest_main bathbench_warnings)
  target_compile_definitions(test_viewer_screenshot PRIVATE
    BATHBENCH_CHROMIUM="${BATHBENCH_CHROMIUM_EXE}")
  add_test(NAME viewer_screenshot COMMAND test_viewer_screenshot)
  set_tests_properties(viewer_screenshot PROPERTIES
    SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]" TIMEOUT 180 LABELS test_viewer_screenshot)
endif()
