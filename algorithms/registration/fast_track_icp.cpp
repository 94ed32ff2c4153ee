#include "algorithms/registration/fast_track_icp.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace bathbench {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// The step q -> R(w) (q - c) + c + t as an isometry.
Eigen::Isometry3d step_about(const Eigen::Vector3d& c, const Vector6d& x) {
  const Eigen::Vector3d w = x.head<3>();
  const double angle = w.norm();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  if (angle > 0.0) R = Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = c + x.tail<3>() - R * c;
  return T;
}

// The deviation of T from `start`, in the step's parameters about c.
Vector6d deviation(const Eigen::Isometry3d& T, const Eigen::Isometry3d& start,
                   const Eigen::Vector3d& c) {
  const Eigen::Isometry3d delta = T * start.inverse();
  const Eigen::AngleAxisd aa(delta.linear());
  Vector6d x;
  x.head<3>() = aa.axis() * aa.angle();
  x.tail<3>() = delta * c - c;
  return x;
}

Eigen::Vector3d centroid_of(const Points& points) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& p : points) sum += p.cast<double>();
  return sum / static_cast<double>(std::max<std::size_t>(points.size(), 1));
}

// One level; returns true when the epsilons stopped it.
bool run_level(const Points& source, const Eigen::Vector3d& source_centroid,
               const VoxelPlaneMap& map, int level, const Eigen::Isometry3d& start,
               const PlaneIcpSettings& s, Eigen::Isometry3d& T, PlaneIcpResult& result) {
  const double cell = map.cell_m(level);
  const double kernel = std::max(s.kernel_fraction * cell, s.min_kernel_m);
  const double k2 = kernel * kernel;
  const double max_residual = 0.5 * cell;
  for (int it = 0; it < s.max_iterations; ++it) {
    ++result.iterations;
    Matrix6d H = Matrix6d::Zero();
    Vector6d g = Vector6d::Zero();
    double weight_sum = 0.0;
    int pairs = 0;
    const Eigen::Vector3d c = T * source_centroid;
    for (const auto& pf : source) {
      const Eigen::Vector3d q = T * pf.cast<double>();
      const PlaneCell* cell_plane = map.find(q, level);
      if (cell_plane == nullptr) continue;
      const double r = cell_plane->normal.dot(q - cell_plane->mean);
      if (std::abs(r) > max_residual) continue;
      const double d = k2 + r * r;
      const double w = k2 * k2 / (d * d);  // Geman-McClure IRLS weight
      Vector6d J;
      J.head<3>() = (q - c).cross(cell_plane->normal);
      J.tail<3>() = cell_plane->normal;
      H.selfadjointView<Eigen::Upper>().rankUpdate(J, w);
      g.noalias() += (w * r) * J;
      weight_sum += w;
      ++pairs;
    }
    if (pairs < 6) return false;
    if (s.prior_weight > 0.0) {
      const double lambda = s.prior_weight * weight_sum;
      const Vector6d dev = deviation(T, start, c);
      Vector6d scale;
      scale << Eigen::Vector3d::Constant(lambda * s.prior_length_m * s.prior_length_m),
          Eigen::Vector3d::Constant(lambda);
      H.diagonal() += scale;
      g += scale.cwiseProduct(dev);
    }
    const Matrix6d Hf = H.selfadjointView<Eigen::Upper>();
    const Vector6d x = Hf.ldlt().solve(-g);
    if (!x.allFinite()) return false;
    T = step_about(c, x) * T;
    result.last_step_rad = x.head<3>().norm();
    result.last_step_m = x.tail<3>().norm();
    if (x.head<3>().norm() < s.rotation_epsilon_rad &&
        x.tail<3>().norm() < s.translation_epsilon_m) {
      return true;
    }
  }
  return false;
}

}  // namespace

PlaneIcpResult plane_icp(const Points& source, const VoxelPlaneMap& map, int coarsest, int finest,
                         const Eigen::Isometry3d& start, const PlaneIcpSettings& settings) {
  PlaneIcpResult result;
  result.T_target_source = start;
  const Eigen::Vector3d centroid = centroid_of(source);
  for (int level = coarsest; level >= finest; --level) {
    Eigen::Isometry3d T = result.T_target_source;
    result.converged = run_level(source, centroid, map, level, start, settings, T, result);
    result.T_target_source = T;
  }
  return result;
}

PlaneFit evaluate_fit(const Points& source, const VoxelPlaneMap& map, int level,
                      const Eigen::Isometry3d& T, double inlier_m) {
  PlaneFit fit;
  double sum = 0.0;
  for (const auto& pf : source) {
    const Eigen::Vector3d q = T * pf.cast<double>();
    const PlaneCell* cell = map.find(q, level);
    if (cell == nullptr) continue;
    const double r = cell->normal.dot(q - cell->mean);
    if (std::abs(r) > inlier_m) continue;
    sum += r * r;
    ++fit.inliers;
  }
  if (!source.empty()) fit.overlap = static_cast<double>(fit.inliers) / source.size();
  if (fit.inliers > 0) fit.rmse_m = std::sqrt(sum / fit.inliers);
  return fit;
}

}  // namespace bathbench
