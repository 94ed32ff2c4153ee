#include "algorithms/pipeline/path_check.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "algorithms/pipeline/point_grid.hpp"

namespace bathbench {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("path check: " + what);
}

// Distance from p to the plane fitted (PCA) to `near`; NaN when fewer than min_points of them lie
// in the cylinder of radius r and half-length `reach` around the point's normal.
double plane_distance(const PathPoint& p, const Points& points, const std::vector<int>& near,
                      const PathCheckSettings& s) {
  const Eigen::Vector3d n = p.normal.normalized();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  int count = 0;
  for (int i : near) {
    const Eigen::Vector3d d = points[i].cast<double>() - p.position;
    const double along = d.dot(n);
    if (std::abs(along) > s.reach_m || (d - along * n).squaredNorm() > s.radius_m * s.radius_m)
      continue;
    sum += d;
    outer += d * d.transpose();
    ++count;
  }
  if (count < s.min_points) return std::numeric_limits<double>::quiet_NaN();
  // Relative to p: the centroid c and covariance of the offsets d; the plane passes through c.
  const Eigen::Vector3d c = sum / count;
  const Eigen::Matrix3d covariance = outer / count - c * c.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(covariance);
  return std::abs(c.dot(eig.eigenvectors().col(0)));  // |(p - c) . n_plane|
}

}  // namespace

void validate_path_check(const PathCheckSettings& s) {
  require(s.normal_tolerance_m > 0.0, "dynamic.check.normal_tolerance_m must be > 0");
  require(s.noise_margin_m >= 0.0 && s.noise_margin_m < s.normal_tolerance_m,
          "dynamic.check.noise_margin_m must be >= 0 and below normal_tolerance_m");
  require(s.radius_m > 0.0, "dynamic.check.radius_m must be > 0");
  require(s.reach_m > 0.0, "dynamic.check.reach_m must be > 0");
  require(s.min_points >= 3, "dynamic.check.min_points must be >= 3 (a plane needs three points)");
  require(s.max_no_skin_share >= 0.0 && s.max_no_skin_share <= 1.0,
          "dynamic.check.max_no_skin_share must be in [0, 1]");
}

PathCheckResult check_path(const std::vector<PathPoint>& path, const Cloud& back,
                           const PathCheckSettings& s) {
  validate_path_check(s);
  PathCheckResult r;
  r.distance_m.assign(path.size(), std::numeric_limits<double>::quiet_NaN());
  if (path.empty()) return r;
  // The cylinder's bounding sphere; one grid cell about its size.
  const double search_m = std::hypot(s.radius_m, s.reach_m);
  if (!back.points.empty()) {
    const PointGrid grid(back.points, static_cast<float>(search_m));
    std::vector<int> near;
    for (std::size_t k = 0; k < path.size(); ++k) {
      grid.radius(path[k].position.cast<float>(), static_cast<float>(search_m), near);
      r.distance_m[k] = plane_distance(path[k], back.points, near, s);
    }
  }
  for (const double d : r.distance_m) {
    if (std::isnan(d)) {
      ++r.n_no_skin;
      continue;
    }
    r.max_m = std::max(r.max_m, d);
    r.n_over += d > s.threshold_m() ? 1 : 0;
  }
  r.no_skin_share = static_cast<double>(r.n_no_skin) / static_cast<double>(path.size());
  r.flagged = r.n_over > 0 || r.no_skin_share > s.max_no_skin_share;
  return r;
}

}  // namespace bathbench
