#pragma once
// The interface every registration backend implements (one backend per file, STYLE.md §1).
#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "algorithms/cloud.hpp"
#include "algorithms/registration/settings.hpp"

namespace bathbench {

/// Wall time of each stage [s]. Stages a backend does not have stay 0; `total_s` is the whole
/// align() call, so the named stages add up to at most the total (the rest is bookkeeping).
struct StageTimes {
  double downsample_s = 0.0;
  double normals_s = 0.0;
  double keypoints_s = 0.0;
  double features_s = 0.0;
  double coarse_s = 0.0;
  double fine_s = 0.0;
  double total_s = 0.0;
};

struct RegistrationResult {
  Eigen::Isometry3d T_target_source = Eigen::Isometry3d::Identity();
  bool converged = false;
  std::string status;      ///< "ok", or what went wrong
  double fitness_m = 0.0;  ///< [m] RMSE of the fine stage's inlier correspondences
  int iterations = 0;      ///< fine-stage iterations
  int n_source = 0;        ///< points the fine stage used
  int n_target = 0;
  int n_keypoints_source = 0;  ///< 0 when the backend has no keypoint stage
  int n_keypoints_target = 0;
  StageTimes stages;
};

class Backend {
 public:
  virtual ~Backend() = default;
  virtual std::string name() const = 0;         ///< registry key, e.g. "paper"
  virtual std::string label() const = 0;        ///< for tables, e.g. "This paper's algorithm"
  virtual std::string description() const = 0;  ///< one paragraph for `list`
  virtual SettingsTable& settings() = 0;
  /// Registers `source` onto `target` starting from `T_guess` (= T_target_source guess).
  /// Bad input (too few points) throws std::invalid_argument; non-convergence is a status.
  virtual RegistrationResult align(const Cloud& source, const Cloud& target,
                                   const Eigen::Isometry3d& T_guess) = 0;
};

}  // namespace bathbench
