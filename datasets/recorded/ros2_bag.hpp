#pragma once
// A ROS 2 bag (rosbag2's sqlite3 storage: a folder with metadata.yaml and NAME_K.db3 files, or
// one .db3 file) read as a SequenceSource without ground truth (issue 18; datasets/recorded/
// README.md). The depth stream is a sensor_msgs/msg/Image topic (16UC1 or mono16 in the depth
// units, millimetres by ROS's REP 118 unless told; or 32FC1 in metres) with its
// sensor_msgs/msg/CameraInfo beside it (same namespace, `camera_info`), as the realsense2_camera
// driver publishes them. Messages are CDR, read by bathbench itself (Debian ships no rosbag2).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "datasets/sequence/sequence.hpp"

namespace bathbench {

struct Ros2BagOptions {
  std::string depth_topic;     ///< empty: the one Image topic with "depth" in its name
  double depth_units_m = 0.0;  ///< metres per raw unit of 16-bit depth; 0: 0.001 (REP 118)
  Eigen::Isometry3d T_chair_camera = Eigen::Isometry3d::Identity();
};

struct Ros2BagSummary {
  std::string depth_topic, info_topic, encoding;
  double depth_units_m = 0.0;
  int storage_files = 0;
  bool distortion_ignored = false;
  std::string distortion_model;
};

/// Opens `path` and checks it now: readable sqlite3 storage (not compressed, not MCAP), the
/// depth topic and its camera_info, strictly increasing receive times, the first frame. Every
/// error is a std::runtime_error starting with the file it is about.
std::unique_ptr<SequenceSource> open_ros2_bag(const std::string& path,
                                              const Ros2BagOptions& options = {},
                                              Ros2BagSummary* summary = nullptr);

/// One sensor_msgs/msg/Image message (CDR) checked against `camera` and deprojected, as every
/// frame of a bag is; errors are std::runtime_error starting with `where`.
PointTable decode_ros2_depth_image(const std::uint8_t* data, std::size_t size,
                                   const CameraIntrinsics& camera, double units_m,
                                   const std::string& where);

}  // namespace bathbench
