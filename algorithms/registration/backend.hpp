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
  /// An external command's file exchange (the exec backend writing the clouds and the guess,
  /// reading the answer): bathbench's overhead, outside the command's own time.
  double exchange_s = 0.0;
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
  /// [s] CPU time of child processes (the exec backend's command, from wait4), which the
  /// process's own CPU clock does not count; 0 for backends that run in-process.
  double child_cpu_s = 0.0;
};

class Backend {
 public:
  virtual ~Backend() = default;
  virtual std::string name() const = 0;         ///< registry key, e.g. "paper"
  virtual std::string label() const = 0;        ///< for tables, e.g. "This paper's algorithm"
  virtual std::string description() const = 0;  ///< one paragraph for `list`
  virtual SettingsTable& settings() = 0;
  /// Registers `source` onto `target` starting from `T_guess` (= T_target_source guess). The
  /// guards of guards.hpp run around every backend's align_impl(): non-finite points are
  /// dropped; bad input (a non-rigid guess, too few points, coincident or collinear points, an
  /// extent or a position no back has) throws std::invalid_argument; a non-finite or non-rigid
  /// T, non-convergence or an unchanged guess where the clouds lie apart is a status, not "ok".
  RegistrationResult align(const Cloud& source, const Cloud& target,
                           const Eigen::Isometry3d& T_guess);

 protected:
  /// The backend's own registration; it sees only clouds that passed the input guard.
  virtual RegistrationResult align_impl(const Cloud& source, const Cloud& target,
                                        const Eigen::Isometry3d& T_guess) = 0;
  /// true for what returns its answer without registering (the harness's identity and
  /// rigid_oracle baselines): the output guard then does not flag an unchanged guess.
  virtual bool keeps_guess_by_design() const { return false; }
};

}  // namespace bathbench
