#include "datasets/synthetic/skinned_body.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

#include "datasets/synthetic/spine_motion.hpp"

namespace bathbench {
namespace {

constexpr double kDeg = M_PI / 180.0;

Eigen::Matrix3d posture_rotation(const BoneDrive& d, const Posture& p) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  if (!d.spine_share.isZero()) r = r * spine_rotation(p, d.spine_share);
  if (!d.counter_share.isZero()) r = r * spine_rotation(p, -d.counter_share);
  if (d.recline_share != 0.0)
    r = r *
        Eigen::AngleAxisd(d.recline_share * p.trunk_recline_deg * kDeg, Eigen::Vector3d::UnitX())
            .toRotationMatrix();
  if (d.arm_flexion != 0.0)
    r = r * Eigen::AngleAxisd(d.arm_flexion * p.arm_swing_deg * kDeg, Eigen::Vector3d::UnitX())
                .toRotationMatrix();
  if (d.girdle_share != 0.0)
    r = r * Eigen::AngleAxisd(d.girdle_share * p.arm_swing_deg * kDeg, Eigen::Vector3d::UnitY())
                .toRotationMatrix();
  return r;
}

}  // namespace

SkinInfluence top_influences(const std::vector<double>& weights) {
  std::vector<int> order(weights.size());
  std::iota(order.begin(), order.end(), 0);
  // Stable order: larger weight first, ties by bone index (deterministic).
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return weights[a] > weights[b]; });
  SkinInfluence s;
  double total = 0.0;
  const int n = std::min<int>(4, static_cast<int>(order.size()));
  for (int k = 0; k < n; ++k) total += std::max(0.0, weights[order[k]]);
  if (total <= 0.0) throw std::invalid_argument("skin weights: a vertex has no influence");
  for (int k = 0; k < n; ++k) {
    s.bone[k] = order[k];
    s.weight[k] = static_cast<float>(std::max(0.0, weights[order[k]]) / total);
  }
  return s;
}

SkinnedBody::SkinnedBody(std::vector<Bone> bones, Mesh bind, std::vector<int32_t> triangle_label,
                         std::vector<SkinInfluence> skin,
                         std::vector<Eigen::Vector3f> breathing_offset)
    : bones_(std::move(bones)),
      bind_(std::move(bind)),
      label_(std::move(triangle_label)),
      skin_(std::move(skin)),
      breathing_(std::move(breathing_offset)) {
  if (label_.size() != bind_.triangles.size())
    throw std::invalid_argument("SkinnedBody: one label per triangle needed");
  if (skin_.size() != bind_.vertices.size())
    throw std::invalid_argument("SkinnedBody: one skin influence per vertex needed");
  if (!breathing_.empty() && breathing_.size() != bind_.vertices.size())
    throw std::invalid_argument("SkinnedBody: one breathing offset per vertex needed");
  for (std::size_t i = 0; i < bones_.size(); ++i)
    if (bones_[i].parent >= static_cast<int>(i) || (i > 0 && bones_[i].parent < 0))
      throw std::invalid_argument("SkinnedBody: bone '" + bones_[i].name + "' has a bad parent");
  rest_ = pose(Posture{});
}

std::vector<Eigen::Isometry3d> SkinnedBody::bone_transforms(const Posture& posture) const {
  std::vector<Eigen::Isometry3d> g(bones_.size());
  for (std::size_t i = 0; i < bones_.size(); ++i) {
    const Bone& b = bones_[i];
    const Eigen::Matrix3d r = posture_rotation(b.drive, posture) * b.rest_rotation;
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
    local.linear() = r;
    local.translation() = b.joint - r * b.joint;  // rotate about the joint
    if (b.parent < 0) {
      local.translation() += posture.sway_m;
      g[i] = local;
    } else {
      g[i] = g[b.parent] * local;
    }
  }
  return g;
}

BodySurface SkinnedBody::pose(const Posture& posture) const {
  const std::pair<const char*, double> fields[] = {{"flexion_deg", posture.flexion_deg},
                                                   {"lateral_bend_deg", posture.lateral_bend_deg},
                                                   {"axial_twist_deg", posture.axial_twist_deg},
                                                   {"trunk_recline_deg", posture.trunk_recline_deg},
                                                   {"arm_swing_deg", posture.arm_swing_deg},
                                                   {"breathing", posture.breathing},
                                                   {"sway_m", posture.sway_m.sum()}};
  for (const auto& [name, value] : fields)
    if (!std::isfinite(value))
      throw std::invalid_argument(std::string("posture: ") + name + " is not finite");
  const std::vector<Eigen::Isometry3d> g = bone_transforms(posture);
  // v' = v + sum_i w_i ((R_i - I) v + t_i): exactly v when every bone is at identity.
  std::vector<Eigen::Matrix3f> dr(g.size());
  std::vector<Eigen::Vector3f> t(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) {
    dr[i] = (g[i].linear() - Eigen::Matrix3d::Identity()).cast<float>();
    t[i] = g[i].translation().cast<float>();
  }
  BodySurface out;
  out.triangle_label = label_;
  out.mesh.triangles = bind_.triangles;
  out.mesh.vertices.resize(bind_.vertices.size());
  const float breath = static_cast<float>(posture.breathing);
  const bool breathe = breath != 0.0f && !breathing_.empty();
  for (std::size_t v = 0; v < bind_.vertices.size(); ++v) {
    Eigen::Vector3f p = bind_.vertices[v];
    if (breathe) p += breath * breathing_[v];
    Eigen::Vector3f delta = Eigen::Vector3f::Zero();
    const SkinInfluence& s = skin_[v];
    for (int k = 0; k < 4; ++k) {
      if (s.weight[k] == 0.0f) continue;
      delta += s.weight[k] * (dr[s.bone[k]] * p + t[s.bone[k]]);
    }
    out.mesh.vertices[v] = p + delta;
  }
  return out;
}

}  // namespace bathbench
