#include "algorithms/registration/iss_keypoints.hpp"

#include <pcl/kdtree/kdtree_flann.h>

#include <Eigen/Eigenvalues>
#include <cmath>

namespace bathbench {

std::vector<int> iss_keypoints(const stages::PointCloud::Ptr& cloud, const IssSettings& settings) {
  const std::size_t n = cloud->size();
  pcl::KdTreeFLANN<pcl::PointXYZ> tree(/*sorted=*/true);
  tree.setInputCloud(cloud);

  // λ3 per point, or -1 where the point fails Eq. 6.
  std::vector<double> saliency(n, -1.0);
  pcl::Indices neighbours;
  std::vector<float> squared;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d p = (*cloud)[i].getVector3fMap().cast<double>();
    tree.radiusSearch((*cloud)[i], settings.salient_radius_m, neighbours, squared);
    if (static_cast<int>(neighbours.size()) < settings.min_neighbors + 1) continue;
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    double weight_sum = 0.0;
    for (std::size_t k = 0; k < neighbours.size(); ++k) {
      if (squared[k] <= 0.0f) continue;                                   // the point itself
      const double w = 1.0 / std::sqrt(static_cast<double>(squared[k]));  // Eq. 4
      const Eigen::Vector3d d = p - (*cloud)[neighbours[k]].getVector3fMap().cast<double>();
      covariance += w * d * d.transpose();  // Eq. 5
      weight_sum += w;
    }
    if (weight_sum <= 0.0) continue;
    covariance /= weight_sum;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance, Eigen::EigenvaluesOnly);
    const Eigen::Vector3d ascending = solver.eigenvalues();
    const double l1 = ascending(2), l2 = ascending(1), l3 = ascending(0);
    if (l1 <= 0.0 || l2 <= 0.0) continue;
    if (l2 / l1 <= settings.delta1 && l3 / l2 <= settings.delta2) saliency[i] = l3;  // Eq. 6
  }

  // Non-maximum suppression on λ3; ties go to the lower index, so the result is unique.
  std::vector<int> keypoints;
  for (std::size_t i = 0; i < n; ++i) {
    if (saliency[i] < 0.0) continue;
    tree.radiusSearch((*cloud)[i], settings.non_max_radius_m, neighbours, squared);
    bool is_max = true;
    for (const auto j : neighbours) {
      const auto jj = static_cast<std::size_t>(j);
      if (jj == i) continue;
      if (saliency[jj] > saliency[i] || (saliency[jj] == saliency[i] && jj < i)) {
        is_max = false;
        break;
      }
    }
    if (is_max) keypoints.push_back(static_cast<int>(i));
  }
  return keypoints;
}

}  // namespace bathbench
