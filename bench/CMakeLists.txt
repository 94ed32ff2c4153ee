# bench/: the harness, the bathbench command line and the micro-benchmarks.
foreach(part harness gate cli micro)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
