#pragma once
// nonrigid_graph's reference back (issue 19): when a session registers every frame onto frame 0
// (dynamic.chain = false), align() is handed the same source cloud each call. Its voxels, the
// deformation graph on them (in the source's own frame, so the node transforms carry the rigid
// motion as well as the bend: the as-rigid-as-possible term of Sumner et al. does not penalise a
// common rigid motion), the skinning and the solver's pattern are then made once, and each call
// starts from the last accepted node transforms.
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "algorithms/cloud.hpp"
#include "algorithms/registration/deformation_graph.hpp"
#include "algorithms/registration/embedded_deformation.hpp"

namespace bathbench {

/// A cloud's identity for the cache: its point count and a 64-bit hash of its coordinates' and
/// its sensor origin's bits (not its address: a caller may hand a copy, or reuse a buffer).
struct CloudDigest {
  std::size_t size = 0;
  std::uint64_t hash = 0;
  bool operator==(const CloudDigest& o) const { return size == o.size && hash == o.hash; }
  bool operator!=(const CloudDigest& o) const { return !(*this == o); }
};
CloudDigest digest_of(const Cloud& cloud);

class ReferenceGraph {
 public:
  /// The graph on `points` (the reference's voxels, its own frame [m]) with `settings`, the
  /// skinning of every point and the solver; throws as DeformationGraph does.
  ReferenceGraph(std::vector<Eigen::Vector3d> points, const DeformationGraphSettings& settings);

  const std::vector<Eigen::Vector3d>& points() const { return points_; }
  const std::vector<DeformationGraph::Skin>& skins() const { return skins_; }
  DeformationGraph& graph() { return graph_; }
  EmbeddedDeformationSolver& solver() { return *solver_; }

  /// Node transforms that move every point by T (R_j = R, t_j = T g_j - g_j).
  void start_rigid(const Eigen::Isometry3d& T);
  /// The last accepted node transforms followed by D: x -> D (warp(x)). Needs warm().
  void start_warm(const Eigen::Isometry3d& D);
  /// The present node transforms become the last accepted ones; T: their rigid summary.
  void accept(const Eigen::Isometry3d& T);
  void forget() { warm_ = false; }
  bool warm() const { return warm_; }
  const Eigen::Isometry3d& T_accepted() const { return T_accepted_; }

 private:
  std::vector<Eigen::Vector3d> points_;
  DeformationGraph graph_;
  std::vector<DeformationGraph::Skin> skins_;
  std::unique_ptr<EmbeddedDeformationSolver> solver_;
  bool warm_ = false;
  std::vector<Eigen::Matrix3d> rotation_;     // the last accepted R_j
  std::vector<Eigen::Vector3d> translation_;  // the last accepted t_j
  Eigen::Isometry3d T_accepted_ = Eigen::Isometry3d::Identity();
};

}  // namespace bathbench
