#include "algorithms/registration/guards.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "algorithms/registration/backend.hpp"

namespace bathbench {
namespace {

constexpr std::size_t kMinPoints = 30;    // the backends' own floor (no stage answers below it)
constexpr double kMinExtentM = 0.05;      // a back is ~0.5 m; 5 cm is a palm, not a back...
constexpr double kMaxExtentM = 5.0;       // ...and 5 m a room: millimetres or a whole scene?
constexpr double kMaxOriginM = 1000.0;    // float spacing at 1 km is 0.06 mm
constexpr double kCoincideM = 1e-6;       // largest spread below this: one point, repeated
constexpr double kLineRatio = 1e-3;       // second spread below this share of the first: a line
constexpr double kRigidTolerance = 1e-4;  // R^T R = I and det R = 1 to float round-off
constexpr double kUnchangedM = 1e-6;      // T equal to the guess to float round-off...
constexpr double kUnchangedRad = 1e-6;
constexpr double kApartM = 0.05;  // ...although the guess leaves the centroids this far apart

std::string mm(double metres) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f mm", metres * 1e3);
  return text;
}

std::string m(double metres) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3g m", metres);
  return text;
}

bool is_rigid(const Eigen::Matrix4d& T) {
  if (!T.allFinite()) return false;
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  const bool last_row = T.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1));
  return last_row &&
         (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <
             kRigidTolerance &&
         std::abs(R.determinant() - 1.0) < kRigidTolerance;
}

void flag(RegistrationResult& result, const std::string& why) {
  result.converged = false;
  result.status = result.status.empty() || result.status == "ok" ? why : result.status + "; " + why;
}

}  // namespace

CloudShape check_input(const Cloud& cloud, const std::string& role) {
  CloudShape shape;
  Eigen::Vector3d ref = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d sum_sq = Eigen::Matrix3d::Zero();
  for (const auto& pf : cloud.points) {
    if (!pf.allFinite()) continue;
    const Eigen::Vector3d p = pf.cast<double>();
    if (shape.finite++ == 0) ref = p;  // sums relative to one point keep round-off small
    const Eigen::Vector3d d = p - ref;
    sum += d;
    sum_sq.noalias() += d * d.transpose();
  }
  const std::string what = role + " cloud";
  if (shape.finite < kMinPoints) {
    throw std::invalid_argument(what + " has " + std::to_string(shape.finite) +
                                " finite points; at least " + std::to_string(kMinPoints) +
                                " are needed");
  }
  const double n = static_cast<double>(shape.finite);
  const Eigen::Vector3d mean = sum / n;
  shape.centroid = ref + mean;
  const Eigen::Matrix3d covariance = sum_sq / n - mean * mean.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(covariance, Eigen::EigenvaluesOnly);
  shape.spread_m = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  shape.extent_m = std::sqrt(12.0) * shape.spread_m(2);
  if (shape.spread_m(2) < kCoincideM) {
    throw std::invalid_argument(what + ": all " + std::to_string(shape.finite) +
                                " finite points coincide (degenerate: no transform is defined)");
  }
  if (shape.spread_m(1) < kLineRatio * shape.spread_m(2)) {
    throw std::invalid_argument(what + ": the points lie on a line (spread " +
                                mm(shape.spread_m(1)) + " across, " + mm(shape.spread_m(2)) +
                                " along; degenerate: the turn about it is undefined)");
  }
  if (shape.extent_m < kMinExtentM || shape.extent_m > kMaxExtentM) {
    throw std::invalid_argument(what + " extends " + m(shape.extent_m) +
                                " along its main axis, outside the " + m(kMinExtentM) + " .. " +
                                m(kMaxExtentM) + " of a human back (units? metres expected)");
  }
  if (shape.centroid.norm() > kMaxOriginM) {
    throw std::invalid_argument(what + "'s centroid is " + m(shape.centroid.norm()) +
                                " from the origin, beyond " + m(kMaxOriginM) +
                                " (units? frame? float coordinates lose precision there)");
  }
  return shape;
}

void check_guess(const Eigen::Isometry3d& T_guess) {
  if (!is_rigid(T_guess.matrix())) {
    throw std::invalid_argument("the initial guess is not a finite rigid transform");
  }
}

Cloud finite_only(const Cloud& cloud) {
  Cloud out;
  out.sensor_origin = cloud.sensor_origin;
  out.points.reserve(cloud.points.size());
  for (const auto& p : cloud.points) {
    if (p.allFinite()) out.points.push_back(p);
  }
  return out;
}

void check_output(RegistrationResult& result, const Eigen::Isometry3d& T_guess,
                  const CloudShape& source, const CloudShape& target, bool flag_unchanged) {
  if (!result.T_target_source.matrix().allFinite()) {
    result.T_target_source = T_guess;
    flag(result, "non-finite transform (the guess is returned)");
    return;
  }
  if (!is_rigid(result.T_target_source.matrix())) {
    result.T_target_source = T_guess;
    flag(result, "non-rigid transform (the guess is returned)");
    return;
  }
  if (!std::isfinite(result.fitness_m)) flag(result, "non-finite fitness");
  if (!result.converged && result.status == "ok") flag(result, "not converged");
  const Eigen::Isometry3d delta = T_guess.inverse() * result.T_target_source;
  const bool unchanged = delta.translation().norm() < kUnchangedM &&
                         Eigen::AngleAxisd(delta.linear()).angle() < kUnchangedRad;
  const double apart_m = (T_guess * source.centroid - target.centroid).norm();
  if (flag_unchanged && unchanged && apart_m > kApartM) {
    flag(result, "the guess came back unchanged although it leaves the centroids " + mm(apart_m) +
                     " apart");
  }
}

}  // namespace bathbench
