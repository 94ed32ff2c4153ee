# GoogleTest suites, one folder per area; each folder registers its own executables.
find_package(GTest REQUIRED)
include(GoogleTest)

# bathbench_test(NAME SOURCES... LIBS ...): a test executable discovered by ctest.
function(bathbench_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main bathbench_warnings)
  target_compile_definitions(${name} PRIVATE
    BATHBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BATHBENCH_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # Labelled by executable, so that a run can pick whole executables (scripts/sanitize.sh).
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name})
endfunction()

foreach(area io synthetic sequence registration variants pipeline harness render gate cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
