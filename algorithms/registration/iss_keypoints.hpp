#pragma once
// ISS keypoints as the paper writes them (Section 2.2, Eqs. 4–6): a covariance weighted by the
// inverse distance to each neighbour (PCL's ISSKeypoint3D weights by neighbourhood density
// instead), kept where the eigenvalue ratios fall below δ1 and δ2, then thinned by non-maximum
// suppression of the smallest eigenvalue. Single-threaded, so the order never changes.
#include <vector>

#include "algorithms/registration/pcl_stages.hpp"

namespace bathbench {

struct IssSettings {
  double salient_radius_m = 0.05;   ///< [m] r of Eqs. 4–5
  double non_max_radius_m = 0.015;  ///< [m] radius of the non-maximum suppression
  double delta1 = 0.975;            ///< δ1 of Eq. 6: λ2/λ1 <= δ1
  double delta2 = 0.975;            ///< δ2 of Eq. 6: λ3/λ2 <= δ2
  int min_neighbors = 5;            ///< fewer neighbours in r: not a keypoint
};

/// Indices into `cloud` of its keypoints, ascending.
std::vector<int> iss_keypoints(const stages::PointCloud::Ptr& cloud, const IssSettings& settings);

}  // namespace bathbench
