#pragma once
// A posture sequence (DESIGN.md, recorded-sequence format bathbench.sequence/1), read lazily:
// the harness asks for the frames it needs, whether they come from a folder or from the
// synthetic generator in memory.
#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "datasets/io/point_table.hpp"
#include "datasets/sequence/landmarks.hpp"

namespace bathbench {

struct CameraIntrinsics {
  int width = 848;
  int height = 480;
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;  ///< [px]
  std::string model = "d455";
};

struct SequenceInfo {
  std::string name;
  std::string posture;  ///< "tilt", "twist", ... or "" for unknown recorded data
  double fps = 30.0;
  CameraIntrinsics camera;
  Eigen::Isometry3d T_chair_camera = Eigen::Isometry3d::Identity();
  int frame_count = 0;
  std::vector<double> frame_times_s;  ///< one per frame
  bool has_meshes = false;
  bool has_background = false;
  /// Synthetic data: subject, motion, noise, seed, version, as text (empty for recorded data).
  std::map<std::string, std::string> generator;
};

class SequenceSource {
 public:
  virtual ~SequenceSource() = default;
  virtual const SequenceInfo& info() const = 0;
  virtual PointTable frame(int index) const = 0;  ///< throws std::out_of_range / runtime_error
  virtual Mesh mesh(int index) const = 0;         ///< throws when the sequence has no meshes
  virtual std::optional<PointTable> background() const = 0;
  /// The share [0, 1] of the back hidden by something in front of it in frame `index`, where the
  /// source knows it (a synthetic sequence: SyntheticSequence); nullopt elsewhere.
  virtual std::optional<double> occluded_back_share(int /*index*/) const { return std::nullopt; }
  /// Named points per frame (a folder's landmarks.json, issue 18), or null when there are none.
  virtual const Landmarks* landmarks() const { return nullptr; }
};

}  // namespace bathbench
