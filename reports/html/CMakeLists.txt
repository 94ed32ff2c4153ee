# reports/html/: the paper's figures (through bathbench_render) and the self-contained
# report.html. Included either from reports/render/CMakeLists.txt or by reports/CMakeLists.txt;
# whichever comes second returns here.
if(TARGET bathbench_report)
  return()
endif()
add_library(bathbench_report
  ${CMAKE_CURRENT_LIST_DIR}/demo.cpp
  ${CMAKE_CURRENT_LIST_DIR}/figures.cpp
  ${CMAKE_CURRENT_LIST_DIR}/markdown.cpp
  ${CMAKE_CURRENT_LIST_DIR}/report_html.cpp
  ${CMAKE_CURRENT_LIST_DIR}/run_report.cpp
  ${CMAKE_CURRENT_LIST_DIR}/svg_chart.cpp
  ${CMAKE_CURRENT_LIST_DIR}/line_chart.cpp
  ${CMAKE_CURRENT_LIST_DIR}/session_charts.cpp
  ${CMAKE_CURRENT_LIST_DIR}/distribution_charts.cpp
  ${CMAKE_CURRENT_LIST_DIR}/perturbation_charts.cpp
  ${CMAKE_CURRENT_LIST_DIR}/record_fields.cpp
  ${CMAKE_CURRENT_LIST_DIR}/fronts.cpp
  ${CMAKE_CURRENT_LIST_DIR}/fronts_charts.cpp
  ${CMAKE_CURRENT_LIST_DIR}/viewer.cpp)
target_include_directories(bathbench_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bathbench_report
  PUBLIC bathbench_render nlohmann_json::nlohmann_json Eigen3::Eigen
  PRIVATE bathbench_io bathbench_results bathbench_warnings)
# The viewer's default three.js: reports/viewer/node_modules/three after `npm ci` there.
target_compile_definitions(bathbench_report PRIVATE BATHBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(report_demo ${CMAKE_CURRENT_LIST_DIR}/demo_main.cpp)
target_link_libraries(report_demo PRIVATE bathbench_report bathbench_warnings)

# bench_render: the cost of one figure (it must not dominate a run).
if(BATHBENCH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_render ${CMAKE_CURRENT_LIST_DIR}/bench_render.cpp)
  target_link_libraries(bench_render PRIVATE bathbench_report benchmark::benchmark bathbench_warnings)
endif()
