#pragma once
// Point-to-point ICP (Eq. 9): nearest neighbours, pairs within a distance cut-off, the closed-form
// rigid fit (Kabsch/Umeyama without scale), repeated. On a smooth back the plain iteration creeps
// tangentially by a small fraction of the remaining offset per step, so a fixed-point Anderson
// acceleration (AA-ICP, Pavlov et al., 2018) extrapolates over the last steps; a step that raises
// Eq. 9's error is undone. The error minimised is Eq. 9's throughout.
#include <Eigen/Geometry>

#include "algorithms/registration/pcl_stages.hpp"

namespace bathbench {

struct PointToPointIcpSettings {
  double max_correspondence_m = 0.02;  ///< [m] pairs farther apart are left out of Eq. 9
  int max_iterations = 100;
  double translation_epsilon_m = 1e-6;  ///< [m] stop when a step moves less than this...
  double rotation_epsilon_rad = 1e-6;   ///< [rad] ...and turns less than this
  int anderson_window = 5;              ///< past steps the acceleration uses; 0 = plain ICP
};

struct PointToPointIcpResult {
  Eigen::Isometry3d T_target_source = Eigen::Isometry3d::Identity();
  bool converged = false;  ///< stopped by the epsilons (not by the iteration cap)
  int iterations = 0;
  int pairs = 0;        ///< correspondences in the last iteration
  double rmse_m = 0.0;  ///< [m] sqrt of Eq. 9 over those pairs
};

PointToPointIcpResult point_to_point_icp(const stages::PointCloud::Ptr& source,
                                         const stages::PointCloud::Ptr& target,
                                         const Eigen::Isometry3d& T_guess,
                                         const PointToPointIcpSettings& settings);

}  // namespace bathbench
