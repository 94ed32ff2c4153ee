#include "bench/harness/baselines.hpp"

#include <algorithm>
#include <stdexcept>

namespace bathbench::harness {

const std::vector<std::string>& baseline_names() {
  static const std::vector<std::string> names = {"identity", "rigid_oracle"};
  return names;
}

bool is_baseline(const std::string& name) {
  const auto& names = baseline_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

BaselineBackend::BaselineBackend(const std::string& name) : name_(name) {
  if (!is_baseline(name)) {
    throw std::invalid_argument("unknown baseline '" + name + "' (known: identity, rigid_oracle)");
  }
}

std::string BaselineBackend::label() const {
  return name_ == "identity" ? "No registration (identity)" : "Best rigid transform (oracle)";
}

std::string BaselineBackend::description() const {
  return name_ == "identity"
             ? "Baseline: no registration; the transform stays the identity, so a tracked path "
               "never moves."
             : "Baseline: the least-squares rigid transform of the ground-truth correspondences "
               "(Kabsch on the back's skin points), the lowest error any rigid registration "
               "can reach.";
}

RegistrationResult BaselineBackend::align_impl(const Cloud& source, const Cloud& target,
                                               const Eigen::Isometry3d& /*T_guess*/) {
  RegistrationResult result;
  result.n_source = static_cast<int>(source.points.size());
  result.n_target = static_cast<int>(target.points.size());
  if (needs_truth() && !available_) {
    result.status = "no ground truth";
    return result;
  }
  result.T_target_source = needs_truth() ? truth_ : Eigen::Isometry3d::Identity();
  result.converged = true;
  result.status = "ok";
  return result;
}

void BaselineBackend::set_truth(const Eigen::Isometry3d& T_target_source, bool available) {
  truth_ = T_target_source;
  available_ = available;
}

}  // namespace bathbench::harness
