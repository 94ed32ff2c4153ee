#pragma once
// A mesh driven by a bone hierarchy with linear blend skinning; both body sources build one.
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "datasets/synthetic/body.hpp"

namespace bathbench {

/// What a posture does to one bone (local rotation about its joint, in the parent's frame).
struct BoneDrive {
  Eigen::Vector3d spine_share = Eigen::Vector3d::Zero();    ///< of flexion, bend, twist
  Eigen::Vector3d counter_share = Eigen::Vector3d::Zero();  ///< undone share (neck, head)
  double recline_share = 0.0;  ///< of trunk_recline (pelvis 1; neck counter-rotates with -)
  double arm_flexion = 0.0;    ///< +1 right arm (Rx(+swing)), -1 left arm (Rx(-swing))
  double girdle_share = 0.0;   ///< scapula: Ry(share * swing), protraction of the right side
};

struct Bone {
  std::string name;
  int parent = -1;  ///< index of an earlier bone, -1 for the root (which takes the sway)
  Eigen::Vector3d joint = Eigen::Vector3d::Zero();  ///< rotation centre in the bind pose [m]
  /// Fixed local rotation applied at the zero posture (seats the standing MakeHuman mesh).
  Eigen::Matrix3d rest_rotation = Eigen::Matrix3d::Identity();
  BoneDrive drive;
};

struct SkinInfluence {
  std::array<int, 4> bone{{0, 0, 0, 0}};
  std::array<float, 4> weight{{0, 0, 0, 0}};  ///< sums to 1
};

/// Keeps the four largest of `weights` (one per bone) and normalises them.
SkinInfluence top_influences(const std::vector<double>& weights);

class SkinnedBody : public Body {
 public:
  /// `bind` is the mesh in the bind pose (chair frame); `breathing_offset` per vertex at
  /// breathing = 1 (bind frame, added before skinning), empty for none.
  SkinnedBody(std::vector<Bone> bones, Mesh bind, std::vector<int32_t> triangle_label,
              std::vector<SkinInfluence> skin, std::vector<Eigen::Vector3f> breathing_offset);

  BodySurface pose(const Posture& posture) const override;
  const BodySurface& rest() const override { return rest_; }

  /// Bone transforms (bind pose to posed, chair frame) for a posture.
  std::vector<Eigen::Isometry3d> bone_transforms(const Posture& posture) const;
  const std::vector<Bone>& bones() const { return bones_; }
  const Mesh& bind_mesh() const { return bind_; }
  const std::vector<SkinInfluence>& skin() const { return skin_; }

 private:
  std::vector<Bone> bones_;
  Mesh bind_;
  std::vector<int32_t> label_;
  std::vector<SkinInfluence> skin_;
  std::vector<Eigen::Vector3f> breathing_;
  BodySurface rest_;
};

}  // namespace bathbench
