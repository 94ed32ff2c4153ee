#pragma once
// A back-like surface patch for tests and micro-benchmarks of registration (issue 2): a curved
// 40 x 50 cm sheet with a spine groove and two shoulder-blade bumps, seen from a sensor at the
// origin of the camera frame (x right, y down, z forward), sampled at random with Gaussian noise.
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

namespace bathbench {

struct BackPatchSettings {
  double width_m = 0.40;     ///< [m] along x
  double height_m = 0.50;    ///< [m] along y
  double distance_m = 0.86;  ///< [m] sensor to the patch's centre
  int points = 20000;        ///< samples
  double noise_m = 0.001;    ///< [m] isotropic Gaussian noise σ
};

/// Samples the patch (uniform in x, y) and moves the samples by T (applied after the noise).
std::vector<Eigen::Vector3f> sample_back_patch(
    const BackPatchSettings& settings, std::uint64_t seed,
    const Eigen::Isometry3d& T = Eigen::Isometry3d::Identity());

/// The noiseless surface point at (x, y) [m] in the patch's own frame.
Eigen::Vector3d back_patch_point(const BackPatchSettings& settings, double x, double y);

/// Its centre (x = y = 0).
inline Eigen::Vector3d back_patch_centre(const BackPatchSettings& settings) {
  return back_patch_point(settings, 0.0, 0.0);
}

}  // namespace bathbench
