# Tests of datasets/io (PCD, PLY, LZF, atomic files) and datasets/recorded.
bathbench_test(test_io_cloud SOURCES test_cloud_io.cpp test_lzf.cpp LIBS bathbench_io)
# Its own executable: it replaces the global operator new to measure the readers' allocations.
bathbench_test(test_io_bounds SOURCES test_read_bounds.cpp LIBS bathbench_io)

# PCL interop: the top-level find_package(PCL) does not list `io`, so it is asked for here.
find_package(PCL REQUIRED COMPONENTS io)
bathbench_test(test_io_pcl_interop SOURCES test_pcl_interop.cpp
               LIBS bathbench_io bathbench_pcl ${PCL_IO_LIBRARIES})

bathbench_test(test_io_recorded SOURCES test_recorded.cpp LIBS bathbench_recorded PNG::PNG)

# Open3D interop, when Open3D is installed (libopen3d-dev).
find_package(Open3D QUIET)
if(Open3D_FOUND)
  bathbench_test(test_io_open3d_interop SOURCES test_open3d_interop.cpp
                 LIBS bathbench_io Open3D::Open3D)
endif()

# RealSense .bag import (issue 18): bags written with the same ROS 1 libraries, then the command
# line (import, run) on one.
if(TARGET bathbench_realsense_bag AND TARGET bathbench)
  bathbench_test(test_io_realsense_bag SOURCES test_realsense_bag.cpp
                 LIBS bathbench_realsense_bag bathbench_ros1 bathbench_sequence
                      nlohmann_json::nlohmann_json)
  add_dependencies(test_io_realsense_bag bathbench)
endif()

# ROS 2 bag import (issue 18): rosbag2 sqlite3 storage written by the test with its own CDR encoder.
if(TARGET bathbench_ros2_bag AND TARGET bathbench)
  find_package(SQLite3 REQUIRED)
  bathbench_test(test_io_ros2_bag SOURCES test_ros2_bag.cpp
                 LIBS bathbench_ros2_bag bathbench_sequence SQLite::SQLite3)
  add_dependencies(test_io_ros2_bag bathbench)
endif()

# landmarks.json (issue 18): the reader's checks and the folder reader and writer around it.
bathbench_test(test_io_landmarks SOURCES test_landmarks.cpp LIBS bathbench_sequence)
