bathbench_test(test_registration_backends SOURCES test_backends.cpp
               LIBS bathbench_registration bathbench_patch)
# Issue 12 item 5: every registered backend keeps one contract (known motion, same bytes,
# settings round trip) without this file naming it.
bathbench_test(test_registration_contract SOURCES test_backend_contract.cpp
               LIBS bathbench_registration bathbench_patch)
# Issue 16: every registered backend through every class of bad input, each case in a child.
bathbench_test(test_registration_bad_inputs SOURCES test_bad_inputs.cpp
               LIBS bathbench_registration bathbench_patch)
# The issue's repro commands through the built binary.
bathbench_test(test_registration_cli SOURCES test_cli_repros.cpp LIBS bathbench_io)
add_dependencies(test_registration_cli bathbench)
# Issue 15 item 3: each Open3D/PCL wrapper gives the plain library recipe's answer.
if(TARGET bathbench_plain_recipes)
  find_package(OpenMP REQUIRED)
  bathbench_test(test_registration_wrapper_cost SOURCES test_wrapper_cost.cpp
                 LIBS bathbench_registration bathbench_plain_recipes bathbench_pcl
                      OpenMP::OpenMP_CXX)
  set_source_files_properties(test_wrapper_cost.cpp PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)
endif()
# Issue 18 item 3: the exec backend, with examples/python_open3d as the worked method. Debian's
# python3-open3d installs into /usr/bin/python3's path, which may not be the first python3 in PATH.
set(BATHBENCH_PYTHON_OPEN3D "")
foreach(python /usr/bin/python3 python3)
  if(NOT BATHBENCH_PYTHON_OPEN3D)
    execute_process(COMMAND ${python} -c "import open3d" RESULT_VARIABLE python_rc
                    OUTPUT_QUIET ERROR_QUIET)
    if(python_rc EQUAL 0)
      set(BATHBENCH_PYTHON_OPEN3D ${python})
    endif()
  endif()
endforeach()
bathbench_test(test_registration_exec SOURCES test_exec.cpp LIBS bathbench_registration bathbench_patch)
target_compile_definitions(test_registration_exec PRIVATE
                           BATHBENCH_PYTHON_OPEN3D="${BATHBENCH_PYTHON_OPEN3D}")
# Issue 19: the non-rigid backend recovers a known bend of the patch, refuses bad input.
bathbench_test(test_registration_nonrigid SOURCES test_nonrigid.cpp
               LIBS bathbench_registration bathbench_patch)
# Issue 15 item 2: fast_track v2's hard inputs (a hang is caught by the timeout: each case takes
# well under a second) and its keyframe model.
if(TARGET bathbench_sequence)
  add_executable(test_registration_fast_track test_fast_track.cpp)
  target_link_libraries(test_registration_fast_track PRIVATE bathbench_registration bathbench_patch
                        bathbench_sequence GTest::gtest GTest::gtest_main bathbench_warnings)
  target_compile_definitions(test_registration_fast_track PRIVATE
                             BATHBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_registration_fast_track DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS test_registration_fast_track TIMEOUT 60)
endif()
