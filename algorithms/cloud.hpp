#pragma once
// The point cloud that registration and the pipeline stages take: plain Eigen, no PCL, so that
// callers never include PCL headers.
#include <Eigen/Core>
#include <vector>

namespace bathbench {

using Points = std::vector<Eigen::Vector3f>;

struct Cloud {
  Points points;                                            ///< [m], finite points only
  Eigen::Vector3f sensor_origin = Eigen::Vector3f::Zero();  ///< [m] where the camera was
};

}  // namespace bathbench
