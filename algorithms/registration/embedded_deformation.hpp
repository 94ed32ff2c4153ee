#pragma once
// Fits a DeformationGraph so that the graph-moved source lies on the target's surface:
// Gauss-Newton on E = sum_i rho(n_i . (x'_i - c_i)) + lambda * sum_edges |e_jk|^2, the data term
// point-to-plane against the planes of a VoxelPlaneMap (c_i, n_i: the plane of the cell holding
// x'_i, re-found every iteration) with Geman-McClure weights, the regulariser Sumner et al.'s
// E_reg, e_jk = R_j (g_k - g_j) + g_j + t_j - (g_k + t_k), which keeps neighbouring nodes
// moving as one rigid piece (as-rigid-as-possible). Each step is one sparse LDLT solve.
#include <memory>
#include <vector>

#include "algorithms/registration/deformation_graph.hpp"
#include "algorithms/registration/fast_track_map.hpp"

namespace bathbench {

struct EmbeddedDeformationSettings {
  int iterations = 5;         ///< Gauss-Newton steps, each with re-found correspondences
  int coarse_iterations = 2;  ///< the first of them on the map's coarsest level
  /// lambda per unit of data weight: E_reg is scaled by (data points / edges) so that the
  /// balance does not depend on how densely the source is sampled.
  double smoothness = 10.0;
  double kernel_m = 0.005;       ///< [m] Geman-McClure scale of the data term
  double gate_m = 0.015;         ///< [m] a point farther than this from its plane has no partner
  double damping = 1e-6;         ///< Levenberg damping, per unit of the mean diagonal
  double step_epsilon_m = 2e-5;  ///< [m] stop when no node moves more than this in a step
};

struct EmbeddedDeformationFit {
  int iterations = 0;
  int inliers = 0;      ///< points with a partner within gate_m in the last step
  double rmse_m = 0.0;  ///< [m] point-to-plane RMSE of those partners
};

/// The fit for one graph and skinning, called again for new targets (the reference back of a
/// session registered onto each frame): the block pattern, H's layout and the LDLT's symbolic
/// analysis are made once, on the first fit. A fit gives the same bits as
/// fit_embedded_deformation() with the same graph, points, skins, map and settings.
class EmbeddedDeformationSolver {
 public:
  EmbeddedDeformationSolver(const DeformationGraph& graph,
                            const std::vector<DeformationGraph::Skin>& skins);
  ~EmbeddedDeformationSolver();
  EmbeddedDeformationSolver(const EmbeddedDeformationSolver&) = delete;
  EmbeddedDeformationSolver& operator=(const EmbeddedDeformationSolver&) = delete;
  /// As fit_embedded_deformation(); throws std::invalid_argument when `graph` (its node and edge
  /// counts) or the number of points differ from the construction's.
  EmbeddedDeformationFit fit(DeformationGraph& graph, const std::vector<Eigen::Vector3d>& points,
                             const std::vector<DeformationGraph::Skin>& skins,
                             const VoxelPlaneMap& map, const EmbeddedDeformationSettings& settings);

 private:
  struct Cache;
  int nodes_ = 0;
  std::unique_ptr<Cache> cache_;
};

/// `points` are already in the graph's frame (moved by the rigid estimate); `skins` their
/// graph skinning. The graph's node transforms are updated in place.
EmbeddedDeformationFit fit_embedded_deformation(DeformationGraph& graph,
                                                const std::vector<Eigen::Vector3d>& points,
                                                const std::vector<DeformationGraph::Skin>& skins,
                                                const VoxelPlaneMap& map,
                                                const EmbeddedDeformationSettings& settings);

}  // namespace bathbench
