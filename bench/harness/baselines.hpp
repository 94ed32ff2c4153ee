#pragma once
// The two baselines every table carries beside the backends (issue 13): `identity`, no
// registration at all (the pair's T stays the identity, the track's transform and the scene's
// path never move), and `rigid_oracle`, the best rigid transform the ground truth allows (Kabsch
// on the ground-truth correspondences of the back's skin points, metrics.hpp). They need ground
// truth, so they live in the harness and not in the backend registry; a suite names them in
// "baselines" (default: both) and the protocols hand the oracle its transform before each call.
#include <memory>
#include <string>
#include <vector>

#include "algorithms/registration/backend.hpp"

namespace bathbench::harness {

/// "identity", "rigid_oracle" (the order of the tables).
const std::vector<std::string>& baseline_names();
bool is_baseline(const std::string& name);

/// A Backend whose align() returns the identity (identity) or the transform last given to
/// set_truth() (rigid_oracle), converged, without looking at the clouds.
class BaselineBackend : public Backend {
 public:
  /// Throws std::invalid_argument for a name that is not a baseline.
  explicit BaselineBackend(const std::string& name);
  std::string name() const override { return name_; }
  std::string label() const override;
  std::string description() const override;
  SettingsTable& settings() override { return settings_; }
  bool needs_truth() const { return name_ == "rigid_oracle"; }
  /// The oracle's next answer, T_target_source; `available` false: no ground truth (align()
  /// then reports status "no ground truth").
  void set_truth(const Eigen::Isometry3d& T_target_source, bool available = true);

 private:
  std::string name_;
  SettingsTable settings_;  // none
  Eigen::Isometry3d truth_ = Eigen::Isometry3d::Identity();
  bool available_ = false;

  RegistrationResult align_impl(const Cloud& source, const Cloud& target,
                                const Eigen::Isometry3d& T_guess) override;
  bool keeps_guess_by_design() const override { return true; }
};

}  // namespace bathbench::harness
