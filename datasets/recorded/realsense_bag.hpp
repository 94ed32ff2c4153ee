#pragma once
// A RealSense recording (.bag: ROS 1 bag v2.0 as the RealSense Viewer and rs-record write it)
// read as a SequenceSource without ground truth (issue 18; layout and sources in
// datasets/recorded/README.md). The depth stream's frames are deprojected with the stream's
// intrinsics to organized clouds in the camera optical frame, NaN where there is no depth.
#include <memory>
#include <optional>
#include <string>

#include "datasets/sequence/sequence.hpp"

namespace bathbench {

/// What a bag held besides the depth frames, for the import command to report.
struct RealsenseBagSummary {
  std::string depth_topic;          ///< /device_D/sensor_S/Depth_K/image/data
  std::string depth_encoding;       ///< "mono16" (Z16) or "16UC1"
  double depth_units_m = 0.0;       ///< metres per raw unit (option "Depth Units")
  std::string distortion_model;     ///< camera_info's, e.g. "Brown Conrady"
  bool distortion_ignored = false;  ///< non-zero coefficients, not applied
  struct Stream {
    std::string topic, encoding;
    int width = 0, height = 0, frames = 0;
  };
  std::optional<Stream> color;  ///< the first Color stream, when the bag has one
};

/// Opens `path` and checks it now: a readable bag, one Depth stream of sensor_msgs/Image with
/// its sensor_msgs/CameraInfo and the sensor's "Depth Units" option (std_msgs/Float32, > 0),
/// strictly increasing record times. Frames are read when asked for; a frame of another size,
/// encoding or byte count than the stream's throws then. Every error is a std::runtime_error
/// starting with `path`. `T_chair_camera` is the camera's pose in the chair frame (FORMAT.md),
/// which a bag does not hold; the scene protocol needs it to find the person.
std::unique_ptr<SequenceSource> open_realsense_bag(
    const std::string& path, RealsenseBagSummary* summary = nullptr,
    const Eigen::Isometry3d& T_chair_camera = Eigen::Isometry3d::Identity());

}  // namespace bathbench
