#pragma once
// fast_track's fine stage: point-to-plane Gauss-Newton against the planes of a VoxelPlaneMap,
// with a Geman-McClure kernel, each step a rotation about the moving source's centroid (so the
// normal equations stay well conditioned at 0.86 m from the camera), stopped when a step moves
// less than the epsilons. An optional prior pulls toward the start pose (regional refinement).
#include <Eigen/Geometry>

#include "algorithms/cloud.hpp"
#include "algorithms/registration/fast_track_map.hpp"

namespace bathbench {

struct PlaneIcpSettings {
  int max_iterations = 20;              ///< per level
  double kernel_fraction = 0.25;        ///< Geman-McClure scale = this * the level's cell edge
  double min_kernel_m = 0.002;          ///< [m] ... but never below this
  double translation_epsilon_m = 1e-5;  ///< [m] stop when a step moves less than this...
  double rotation_epsilon_rad = 1e-5;   ///< [rad] ...and turns less than this
  double prior_weight = 0.0;            ///< stiffness toward the start pose (0 = none)
  double prior_length_m = 0.2;          ///< [m] lever arm that scales the rotation prior
};

struct PlaneFit {
  int inliers = 0;       ///< source points within inlier_m of their cell's plane
  double overlap = 0.0;  ///< inliers / source points
  double rmse_m = 0.0;   ///< [m] point-to-plane RMSE of the inliers
};

struct PlaneIcpResult {
  Eigen::Isometry3d T_target_source = Eigen::Isometry3d::Identity();
  bool converged = false;      ///< the last level stopped by the epsilons
  int iterations = 0;          ///< summed over the levels
  double last_step_m = 0.0;    ///< [m] translation of the last step (about the centroid)
  double last_step_rad = 0.0;  ///< [rad] rotation of the last step
};

/// Runs the levels from `coarsest` down to `finest` (inclusive), starting at `start`.
PlaneIcpResult plane_icp(const Points& source, const VoxelPlaneMap& map, int coarsest, int finest,
                         const Eigen::Isometry3d& start, const PlaneIcpSettings& settings);

/// How well `source` moved by T lies on the planes of `level`.
PlaneFit evaluate_fit(const Points& source, const VoxelPlaneMap& map, int level,
                      const Eigen::Isometry3d& T, double inlier_m);

}  // namespace bathbench
