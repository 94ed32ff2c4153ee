#pragma once
// A depth image from a recording (a ROS 1 or ROS 2 sensor_msgs Image) deprojected to an
// organized cloud in the camera's optical frame (x right, y down, z forward), NaN where the
// pixel has no depth. Shared by the RealSense .bag and the ROS 2 bag readers.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "datasets/io/point_table.hpp"
#include "datasets/sequence/sequence.hpp"

namespace bathbench {

struct DepthImageView {
  const std::uint8_t* data = nullptr;
  std::size_t bytes = 0;
  std::uint32_t width = 0, height = 0, step = 0;  ///< step: bytes per row
  bool big_endian = false;
  /// "16UC1" / "mono16": raw units times `units_m` (0 = no depth); "32FC1": metres (0 or
  /// non-finite = no depth).
  std::string encoding;
};

/// Checks the image against the camera (size, encoding, step, byte count) and deprojects it with
/// the pinhole model, pixel (u, v) at (u, v) as in datasets/FORMAT.md. Every error is a
/// std::runtime_error starting with `where` (the file and frame).
PointTable deproject_depth(const DepthImageView& image, const CameraIntrinsics& camera,
                           double units_m, const std::string& where);

/// A recording's SequenceInfo from its frames' record times [s] (any origin): frame_times_s
/// relative to the first, frame_count, fps = (frames - 1) / span (30 for one frame), no meshes,
/// no background, no posture. Throws std::runtime_error starting with `where` when there are no
/// frames or a time does not increase.
void set_recorded_frames(SequenceInfo& info, const std::vector<double>& record_times_s,
                         const std::string& where);

}  // namespace bathbench
