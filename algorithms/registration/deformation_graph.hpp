#pragma once
// An embedded deformation graph (Sumner, Schmid and Pauly 2007): nodes sampled on the reference
// surface, each with a rigid transform (R_j, t_j); a point moves by the blend of its k nearest
// nodes' transforms, x' = sum_j w_j (R_j (x - g_j) + g_j + t_j) (their Eq. (1)), with weights
// w_j = (1 - |x - g_j| / d_max)^2, normalised, d_max the distance to the (k + 1)-th node.
#include <Eigen/Geometry>
#include <array>
#include <vector>

namespace bathbench {

struct DeformationGraphSettings {
  double node_spacing_m = 0.040;  ///< [m] voxel edge of the node sampling
  int node_neighbours = 6;        ///< graph edges from each node to its nearest nodes
  int skin_nodes = 4;             ///< nodes that move a point (at most kMaxSkin)
};

class DeformationGraph {
 public:
  static constexpr int kMaxSkin = 8;
  struct Skin {  ///< the nodes that move one point and their weights (summing to 1)
    std::array<int, kMaxSkin> node{};
    std::array<double, kMaxSkin> weight{};
    int n = 0;
  };
  struct Edge {
    int from, to;
  };

  DeformationGraph() = default;  ///< no nodes: warp() is the identity
  /// Nodes at the voxel centroids of `points` [m]; throws std::invalid_argument for fewer than
  /// skin_nodes + 1 nodes (a patch smaller than the node spacing) or bad settings.
  DeformationGraph(const std::vector<Eigen::Vector3d>& points,
                   const DeformationGraphSettings& settings);

  bool empty() const { return nodes_.empty(); }
  int size() const { return static_cast<int>(nodes_.size()); }
  const std::vector<Eigen::Vector3d>& nodes() const { return nodes_; }
  const std::vector<Edge>& edges() const { return edges_; }  ///< both directions of each pair
  Skin skin(const Eigen::Vector3d& x) const;
  Eigen::Vector3d warp(const Eigen::Vector3d& x, const Skin& skin) const;
  Eigen::Vector3d warp(const Eigen::Vector3d& x) const;  ///< the identity when empty()

  std::vector<Eigen::Matrix3d> rotation;     ///< R_j, on SO(3)
  std::vector<Eigen::Vector3d> translation;  ///< t_j [m]

 private:
  std::vector<Eigen::Vector3d> nodes_;  ///< g_j [m]
  std::vector<Edge> edges_;
  int skin_nodes_ = 4;
};

}  // namespace bathbench
