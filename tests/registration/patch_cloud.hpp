#pragma once
// The back-like patch (datasets/patch) as a backend's input cloud, sensor at the origin.
#include <cstdint>

#include "algorithms/cloud.hpp"
#include "datasets/patch/back_patch.hpp"

namespace bathbench::test {

inline Cloud patch_cloud(std::uint64_t seed, const Eigen::Isometry3d& T) {
  Cloud cloud;
  cloud.points = sample_back_patch(BackPatchSettings{}, seed, T);
  cloud.sensor_origin = Eigen::Vector3f::Zero();
  return cloud;
}

}  // namespace bathbench::test
