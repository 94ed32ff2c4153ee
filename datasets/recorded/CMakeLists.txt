# bathbench_recorded: readers of recorded data without ground truth (plain PCD/PLY folders,
# TUM RGB-D depth PNGs).
add_library(bathbench_recorded
  plain_folder.cpp
  png16.cpp
  recorded.cpp
  tum_depth.cpp)
target_include_directories(bathbench_recorded PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bathbench_recorded PUBLIC bathbench_io
                      PRIVATE PNG::PNG nlohmann_json::nlohmann_json bathbench_warnings)

# bathbench_depth_image: a recorded depth image deprojected (both bag readers); the CDR reader.
add_library(bathbench_depth_image depth_image.cpp cdr.cpp)
target_include_directories(bathbench_depth_image PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bathbench_depth_image PUBLIC bathbench_io PRIVATE bathbench_warnings)

# bathbench_ros2_bag: ROS 2 bags (rosbag2's sqlite3 storage) through Debian's libsqlite3 and
# bathbench's own CDR reader; Debian 12 ships no rosbag2.
if(BATHBENCH_ROS2BAG)
  find_package(SQLite3)
  if(NOT SQLite3_FOUND)
    message(FATAL_ERROR
      "BATHBENCH_ROS2BAG: sqlite3 not found. Install libsqlite3-dev (scripts/setup.sh does), or "
      "configure with -DBATHBENCH_ROS2BAG=OFF to build without ROS 2 bag import.")
  endif()
  add_library(bathbench_ros2_bag ros2_bag.cpp)
  target_include_directories(bathbench_ros2_bag PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(bathbench_ros2_bag PUBLIC bathbench_io
                        PRIVATE bathbench_depth_image SQLite::SQLite3 bathbench_warnings)
endif()

# bathbench_realsense_bag: RealSense .bag files (ROS 1 bag v2.0) through Debian's rosbag_storage
# and message headers. Their CMake configs are not used: rosbag_storage's pulls in ROS 2's
# pluginlib and ament, which run Python at configure time, and their pkg-config files name a
# pluginlib.pc Debian does not ship. So the headers and libraries are found one by one.
if(BATHBENCH_ROSBAG)
  set(ros1_missing "")
  add_library(bathbench_ros1 INTERFACE)
  # rosbag/bag.h includes ROS 2's pluginlib (Debian builds rosbag_storage against it), which
  # keeps its headers one folder deeper (include/pluginlib/pluginlib/...).
  foreach(header rosbag/bag.h sensor_msgs/Image.h std_msgs/Float32.h ros/serialization.h
                 pluginlib/class_loader.hpp class_loader/class_loader.hpp rcutils/types.h
                 rcpputils/filesystem_helper.hpp ament_index_cpp/get_package_prefix.hpp)
    string(MAKE_C_IDENTIFIER "ROS1_INC_${header}" var)
    string(REGEX REPLACE "/.*" "" subdir "${header}")
    find_path(${var} ${header} PATH_SUFFIXES ${subdir})
    if(${var})
      target_include_directories(bathbench_ros1 SYSTEM INTERFACE ${${var}})
    else()
      list(APPEND ros1_missing ${header})
    endif()
  endforeach()
  foreach(lib rosbag_storage roscpp_serialization rostime cpp_common console_bridge class_loader
              boost_filesystem)
    string(MAKE_C_IDENTIFIER "ROS1_LIB_${lib}" var)
    find_library(${var} ${lib})
    if(${var})
      target_link_libraries(bathbench_ros1 INTERFACE ${${var}})
    else()
      list(APPEND ros1_missing lib${lib})
    endif()
  endforeach()
  if(ros1_missing)
    message(FATAL_ERROR
      "BATHBENCH_ROSBAG: not found: ${ros1_missing}. Install librosbag-storage-dev "
      "libsensor-msgs-dev libstd-msgs-dev libroscpp-core-dev (scripts/setup.sh does), or "
      "configure with -DBATHBENCH_ROSBAG=OFF to build without RealSense .bag import.")
  endif()
  add_library(bathbench_realsense_bag realsense_bag.cpp)
  target_include_directories(bathbench_realsense_bag PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(bathbench_realsense_bag PUBLIC bathbench_io
                        PRIVATE bathbench_depth_image bathbench_ros1 bathbench_warnings)
endif()
