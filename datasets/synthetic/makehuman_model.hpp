#pragma once
// The MakeHuman hm08 files (base.obj, default.mhskel, default_weights.mhw, targets/*.target)
// read into the chair frame's axes: metres, Y up, facing -Z (rotated 180 deg about Y from the
// file's +Z), standing, the shape target applied at weight 1. Notes on the files:
// ../shared/data/makehuman-hm08/README.md.
#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

namespace bathbench {

struct MakeHumanBone {
  std::string name;
  int parent = -1;  ///< index into bones (parents come first), -1 for the root
  Eigen::Vector3d head = Eigen::Vector3d::Zero(), tail = Eigen::Vector3d::Zero();  ///< [m]
};

struct MakeHumanModel {
  std::vector<Eigen::Vector3d> vertices;   ///< the `body` group's vertices [m]
  std::vector<Eigen::Vector3i> triangles;  ///< the `body` group, quads split in two
  std::vector<MakeHumanBone> bones;
  /// Per vertex: (bone index, weight), normalised to sum 1.
  std::vector<std::vector<std::pair<int, double>>> weights;
  double stature_m = 0.0;  ///< top of the head to the soles, standing
  int bone(const std::string& name) const;  ///< index; throws std::invalid_argument
};

/// Reads the folder with `target` (a file name in targets/ without ".target"); scales to
/// `stature_m` about the origin when it is > 0. Throws std::runtime_error naming the file.
MakeHumanModel read_makehuman(const std::string& folder, const std::string& target,
                              double stature_m);

}  // namespace bathbench
