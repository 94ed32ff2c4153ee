# algorithms/: registration backends and the paper's pipeline stages (PCL, Eigen, Open3D).
foreach(part registration pipeline)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
