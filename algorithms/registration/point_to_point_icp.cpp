#include "algorithms/registration/point_to_point_icp.hpp"

#include <pcl/kdtree/kdtree_flann.h>

#include <Eigen/Dense>
#include <deque>
#include <limits>
#include <vector>

namespace bathbench {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;

// A pose as (rotation vector, translation), the space the acceleration extrapolates in.
Vector6d to_vector(const Eigen::Isometry3d& T) {
  const Eigen::AngleAxisd aa(T.linear());
  Vector6d x;
  x << aa.angle() * aa.axis(), T.translation();
  return x;
}

Eigen::Isometry3d to_pose(const Vector6d& x) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const double angle = x.head<3>().norm();
  if (angle > 0.0) T.linear() = Eigen::AngleAxisd(angle, x.head<3>() / angle).toRotationMatrix();
  T.translation() = x.tail<3>();
  return T;
}

struct Pairs {
  Eigen::Matrix3Xd source;
  Eigen::Matrix3Xd target;
  double rmse_m = std::numeric_limits<double>::infinity();
};

class Matcher {
 public:
  Matcher(const stages::PointCloud::Ptr& source, const stages::PointCloud::Ptr& target,
          double max_distance_m)
      : source_(source), max_squared_(max_distance_m * max_distance_m) {
    tree_.setInputCloud(target);
    target_ = target;
  }

  Pairs match(const Eigen::Isometry3d& T) const {
    const Eigen::Isometry3f Tf = T.cast<float>();
    std::vector<int> ids_s, ids_t;
    ids_s.reserve(source_->size());
    ids_t.reserve(source_->size());
    pcl::Indices index(1);
    std::vector<float> squared(1);
    double sum = 0.0;
    for (std::size_t i = 0; i < source_->size(); ++i) {
      pcl::PointXYZ p;
      p.getVector3fMap() = Tf * (*source_)[i].getVector3fMap();
      if (tree_.nearestKSearch(p, 1, index, squared) == 1 && squared[0] <= max_squared_) {
        ids_s.push_back(static_cast<int>(i));
        ids_t.push_back(index[0]);
        sum += squared[0];
      }
    }
    Pairs pairs;
    pairs.source.resize(3, static_cast<Eigen::Index>(ids_s.size()));
    pairs.target.resize(3, static_cast<Eigen::Index>(ids_s.size()));
    for (std::size_t k = 0; k < ids_s.size(); ++k) {
      pairs.source.col(static_cast<Eigen::Index>(k)) =
          (*source_)[ids_s[k]].getVector3fMap().cast<double>();
      pairs.target.col(static_cast<Eigen::Index>(k)) =
          (*target_)[ids_t[k]].getVector3fMap().cast<double>();
    }
    if (!ids_s.empty()) pairs.rmse_m = std::sqrt(sum / static_cast<double>(ids_s.size()));
    return pairs;
  }

 private:
  stages::PointCloud::Ptr source_;
  stages::PointCloud::Ptr target_;
  pcl::KdTreeFLANN<pcl::PointXYZ> tree_;
  double max_squared_;
};

// The minimiser of Eq. 9 for fixed pairs.
Eigen::Isometry3d kabsch(const Pairs& pairs) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.matrix() = Eigen::umeyama(pairs.source, pairs.target, /*with_scaling=*/false);
  return T;
}

}  // namespace

PointToPointIcpResult point_to_point_icp(const stages::PointCloud::Ptr& source,
                                         const stages::PointCloud::Ptr& target,
                                         const Eigen::Isometry3d& T_guess,
                                         const PointToPointIcpSettings& s) {
  const Matcher matcher(source, target, s.max_correspondence_m);
  PointToPointIcpResult result;

  Vector6d x = to_vector(T_guess);
  Pairs pairs = matcher.match(T_guess);
  // Anderson history: the plain ICP images g and residuals f = g - x of the last steps.
  std::deque<Vector6d> g_history, f_history;
  Vector6d last_plain = x;  // plain step from the last accepted pose
  double accepted_rmse = pairs.rmse_m;
  bool extrapolated = false;

  for (int iteration = 0; iteration < s.max_iterations; ++iteration) {
    if (pairs.source.cols() < 3) break;
    result.iterations = iteration + 1;
    if (extrapolated && pairs.rmse_m > accepted_rmse) {
      // The extrapolation raised Eq. 9's error: take the plain step instead, start afresh.
      x = last_plain;
      pairs = matcher.match(to_pose(x));
      g_history.clear();
      f_history.clear();
      if (pairs.source.cols() < 3) break;
    }
    accepted_rmse = pairs.rmse_m;
    const Vector6d g = to_vector(kabsch(pairs));
    const Vector6d f = g - x;
    last_plain = g;

    Vector6d next = g;
    extrapolated = false;
    if (s.anderson_window > 0 && !f_history.empty()) {
      const int m = static_cast<int>(f_history.size());
      Eigen::Matrix<double, 6, Eigen::Dynamic> dF(6, m), dG(6, m);
      for (int j = 0; j < m; ++j) {
        const Vector6d& f_next = j + 1 < m ? f_history[static_cast<std::size_t>(j + 1)] : f;
        const Vector6d& g_next = j + 1 < m ? g_history[static_cast<std::size_t>(j + 1)] : g;
        dF.col(j) = f_next - f_history[static_cast<std::size_t>(j)];
        dG.col(j) = g_next - g_history[static_cast<std::size_t>(j)];
      }
      const Eigen::VectorXd gamma = dF.completeOrthogonalDecomposition().solve(f);
      if (gamma.allFinite()) {
        next = g - dG * gamma;
        extrapolated = true;
      }
    }
    g_history.push_back(g);
    f_history.push_back(f);
    if (static_cast<int>(f_history.size()) > s.anderson_window) {
      g_history.pop_front();
      f_history.pop_front();
    }

    const Vector6d step = next - x;
    x = next;
    pairs = matcher.match(to_pose(x));
    if (step.head<3>().norm() < s.rotation_epsilon_rad &&
        step.tail<3>().norm() < s.translation_epsilon_m) {
      result.converged = true;
      break;
    }
  }
  if (extrapolated && pairs.rmse_m > accepted_rmse) {
    x = last_plain;
    pairs = matcher.match(to_pose(x));
  }
  result.T_target_source = to_pose(x);
  result.pairs = static_cast<int>(pairs.source.cols());
  result.rmse_m = pairs.rmse_m;
  return result;
}

}  // namespace bathbench
