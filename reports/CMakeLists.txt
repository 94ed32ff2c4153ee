# reports/: report writers (tables, images, HTML) and committed reference outputs.
foreach(part results render)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
