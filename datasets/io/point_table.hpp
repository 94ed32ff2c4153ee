#pragma once
// A point cloud as it is stored in a PCD or PLY file: organized (width x height) or not, with
// the ground-truth fields of DESIGN.md when the file has them.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

namespace bathbench {

/// Labels of DESIGN.md (recorded-sequence format).
enum Label : int32_t { kLabelNone = 0, kLabelSeat = 1, kLabelBack = 2, kLabelBody = 3 };

struct PointTable {
  uint32_t width = 0;   ///< points per row (all points when height == 1)
  uint32_t height = 1;  ///< rows; > 1 for an organized cloud
  Eigen::Vector3f sensor_origin = Eigen::Vector3f::Zero();  ///< PCD VIEWPOINT translation [m]
  Eigen::Quaternionf sensor_orientation = Eigen::Quaternionf::Identity();
  std::vector<Eigen::Vector3f> xyz;  ///< [m], NaN where a pixel has no depth
  // Ground truth: all four empty, or all the size of xyz.
  std::vector<int32_t> label;  ///< Label
  std::vector<int32_t> face;   ///< triangle index in the frame's mesh, -1 when none
  std::vector<float> u, v;     ///< barycentric: p = (1-u-v) A + u B + v C

  std::size_t size() const { return xyz.size(); }
  bool has_ground_truth() const { return !label.empty(); }
  bool organized() const { return height > 1; }
};

/// Triangle mesh (ground-truth body surface, camera frame, metres).
struct Mesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;
};

}  // namespace bathbench
