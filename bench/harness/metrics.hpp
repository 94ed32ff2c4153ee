#pragma once
// The accuracy metrics of DESIGN.md ("Metrics"), defined here and nowhere else. All inputs are
// in the camera frame and in metres; the results are in millimetres and degrees.
#include <Eigen/Geometry>
#include <functional>
#include <vector>

#include "algorithms/cloud.hpp"
#include "datasets/io/point_table.hpp"

namespace bathbench::harness {

using Vectors = std::vector<Eigen::Vector3d>;

/// Ground-truth correspondences of a pair (source frame i, target frame j): for every source
/// point labelled back skin (2) with face >= 0, s_k is the noiseless surface point at
/// (face, u, v) on mesh i and s*_k the same surface point on mesh j.
struct Correspondences {
  Vectors source;  ///< s_k [m]
  Vectors target;  ///< s*_k [m]
  Vectors normal;  ///< unit normal of the face on mesh j (the true skin normal at s*_k)
  std::size_t size() const { return source.size(); }
};

/// p = (1 - u - v) A + u B + v C on triangle `face`; throws std::invalid_argument when out of
/// range.
Eigen::Vector3d surface_point(const Mesh& mesh, int face, float u, float v);

/// Throws std::invalid_argument when the meshes' triangles differ or a face index is out of range.
Correspondences ground_truth_correspondences(const PointTable& source_frame,
                                             const Mesh& source_mesh, const Mesh& target_mesh);

/// Least-squares rigid transform mapping from[k] onto to[k] (Kabsch, SVD, no scale).
/// Throws std::invalid_argument for fewer than 3 pairs or sizes that differ.
Eigen::Isometry3d best_rigid_transform(const Vectors& from, const Vectors& to);

/// RMSE of nearest-neighbour distances [m] from every `query` point to the `reference` cloud
/// (one direction, exact, kd-tree). NaN when either cloud is empty.
double nn_rmse_m(const Points& query, const Points& reference);

/// The same, also per axis of the points' frame: sqrt(mean d_x^2) ... with d = q - nearest
/// (x^2 + y^2 + z^2 of the three adds up to the total's square). NaN when a cloud is empty.
struct NnResidual {
  double rmse_m, x_m, y_m, z_m;
};
NnResidual nn_residual_m(const Points& query, const Points& reference);
/// nn_residual_m of `source` moved by T_target_source onto `target` (no ground truth needed).
NnResidual aligned_nn_residual_m(const Points& source, const Eigen::Isometry3d& T_target_source,
                                 const Points& target);

/// One point per occupied cube of side `voxel_m` (cubes k * voxel_m <= p < (k + 1) * voxel_m
/// per axis), the centroid of its points, in the order of the cubes' indices (deterministic).
Points voxel_centroids(const Points& points, double voxel_m);

/// The voxel of the paper's pipeline (Section 2.1: 10 mm voxel filtering before registration),
/// where the paper's surface residual can be measured.
constexpr double kPaperVoxelM = 0.01;

struct PairMetrics {
  double rmse_mm = 0.0;    ///< sqrt(mean |T s_k - s*_k|^2)
  double rmse_x_mm = 0.0;  ///< the same per axis of the chair frame C
  double rmse_y_mm = 0.0;
  double rmse_z_mm = 0.0;
  double floor_rmse_mm = 0.0;  ///< rmse_mm of the best rigid transform (no rigid T goes lower)
  double rot_err_deg = 0.0;    ///< angle of R_estimate * R_best^T
  /// |T c - T_best c| at the centroid c of the s_k: the translation error where the data are,
  /// independent of where the camera origin lies (a rotation error about a far-away origin
  /// would otherwise show up as translation).
  double trans_err_mm = 0.0;
  /// Ground-truth error split along the true skin normal at s*_k and across it (the brush's
  /// bristles and its head radius); rmse_normal^2 + rmse_tangential^2 = rmse^2.
  double rmse_normal_mm = 0.0;
  double rmse_tangential_mm = 0.0;
  /// Surface residuals the paper could measure without ground truth, per axis of the CAMERA
  /// frame: nearest neighbour from T * source_back to target_back at full resolution ...
  double nn_rmse_mm = 0.0;  ///< nn_rmse_m(T * source_back, target_back), in mm
  double nn_rmse_x_mm = 0.0, nn_rmse_y_mm = 0.0, nn_rmse_z_mm = 0.0;
  /// ... and between the kPaperVoxelM centroids of both (source voxelled, then moved by T).
  double nn_voxel_rmse_mm = 0.0;
  double nn_voxel_rmse_x_mm = 0.0, nn_voxel_rmse_y_mm = 0.0, nn_voxel_rmse_z_mm = 0.0;
  int n_points = 0;  ///< correspondences used
};

/// Everything DESIGN.md defines for one estimate. Ground-truth fields are NaN when there are
/// fewer than 3 correspondences (recorded data without ground truth); nn_rmse_mm is NaN when a
/// cloud is empty (the nn_* fields).
PairMetrics evaluate_pair(const Correspondences& truth, const Eigen::Isometry3d& T_target_source,
                          const Eigen::Isometry3d& T_chair_camera, const Points& source_back,
                          const Points& target_back);

/// A point's motion from the source frame into the target's (a backend's LocalMotion, issue 19).
using PointMotion = std::function<Eigen::Vector3d(const Eigen::Vector3d&)>;

/// Where an estimate puts the source side of the metrics: the truth's s_k, the source back and
/// its kPaperVoxelM centroids (voxelled before the move, as evaluate_pair does).
struct MovedSource {
  Vectors truth;
  Points back;
  Points back_voxels;
};
/// The source side as it is (the identity), ready to be moved step by step.
MovedSource unmoved_source(const Correspondences& truth, const Points& source_back);
/// Every point of `source` moved by `motion` (a chain step: apply to the last step's output).
MovedSource move_source(const MovedSource& source, const PointMotion& motion);

/// evaluate_pair for a non-rigid estimate: the ground-truth and NN fields measure the moved
/// points; rot_err_deg and trans_err_mm measure T_target_source, the estimate's rigid summary.
/// With every point moved by T_target_source it gives evaluate_pair's figures bit for bit.
PairMetrics evaluate_moved(const Correspondences& truth, const MovedSource& moved,
                           const Eigen::Isometry3d& T_target_source,
                           const Eigen::Isometry3d& T_chair_camera, const Points& target_back);

}  // namespace bathbench::harness
