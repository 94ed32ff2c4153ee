#pragma once
// The checks every backend's align() runs through (backend.hpp), written once: the input guard
// rejects clouds no registration can answer, the output guard flags results that would
// otherwise pass for "ok". Thresholds are stated in algorithms/registration/README.md.
#include <Eigen/Geometry>
#include <string>

#include "algorithms/cloud.hpp"

namespace bathbench {

struct RegistrationResult;

/// What the input guard measured of one cloud (finite points only).
struct CloudShape {
  std::size_t finite = 0;                              ///< finite points
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< [m]
  Eigen::Vector3d spread_m = Eigen::Vector3d::Zero();  ///< [m] std. dev. along the principal
                                                       ///< axes, ascending
  double extent_m = 0.0;  ///< [m] sqrt(12) x the largest spread: a uniform segment's length
};

/// Measures `cloud` and throws std::invalid_argument naming `role` ("source", "target") when it
/// has fewer than 30 finite points, its points coincide or lie on a line, its extent is outside
/// 5 cm .. 5 m (a human back is ~0.5 m: units?), or its centroid is more than 1 km from the
/// origin (float coordinates there resolve 0.06 mm or worse: units? frame?).
CloudShape check_input(const Cloud& cloud, const std::string& role);
/// Throws std::invalid_argument unless `T_guess` is finite and rigid.
void check_guess(const Eigen::Isometry3d& T_guess);
/// `cloud` without its non-finite points.
Cloud finite_only(const Cloud& cloud);
/// Flags `result` (converged = false, status not "ok") when its T or fitness is non-finite, its
/// T is not rigid (the guess is kept instead), it did not converge, or it returned the guess
/// unchanged although the guess leaves the source centroid more than 5 cm from the target's
/// (unless `flag_unchanged` is false: a baseline that keeps the guess by design).
void check_output(RegistrationResult& result, const Eigen::Isometry3d& T_guess,
                  const CloudShape& source, const CloudShape& target, bool flag_unchanged = true);

}  // namespace bathbench
