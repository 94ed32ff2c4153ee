# datasets/: the sequence model, cloud files, the synthetic generator. Eigen only (+ JSON for
# scenario files, libpng for TUM depth images), never PCL.
foreach(part io patch synthetic recorded sequence)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
