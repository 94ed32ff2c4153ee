#include "datasets/patch/back_patch.hpp"

#include <cmath>
#include <random>

namespace bathbench {
namespace {

double bump(double x, double y, double cx, double cy, double sigma, double height) {
  const double d2 = (x - cx) * (x - cx) + (y - cy) * (y - cy);
  return height * std::exp(-d2 / (2.0 * sigma * sigma));
}

}  // namespace

Eigen::Vector3d back_patch_point(const BackPatchSettings& s, double x, double y) {
  // Depth grows toward the flanks (the trunk curves away), a kyphotic bow along y, a spine
  // groove at x = 0 and the two scapulae standing out toward the sensor.
  double z = s.distance_m + 1.1 * x * x + 0.25 * y * y - 0.04 * y * y * y;
  z += 0.006 * std::exp(-x * x / (2.0 * 0.015 * 0.015));
  z -= bump(x, y, -0.08, -0.12, 0.045, 0.012);
  z -= bump(x, y, 0.09, -0.10, 0.05, 0.010);
  z -= bump(x, y, 0.0, 0.17, 0.06, 0.008);
  return {x, y, z};
}

std::vector<Eigen::Vector3f> sample_back_patch(const BackPatchSettings& s, std::uint64_t seed,
                                               const Eigen::Isometry3d& T) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(-0.5 * s.width_m, 0.5 * s.width_m);
  std::uniform_real_distribution<double> uy(-0.5 * s.height_m, 0.5 * s.height_m);
  std::normal_distribution<double> noise(0.0, s.noise_m);
  std::vector<Eigen::Vector3f> out;
  out.reserve(static_cast<std::size_t>(s.points));
  for (int i = 0; i < s.points; ++i) {
    const double x = ux(rng);
    const double y = uy(rng);
    Eigen::Vector3d p = back_patch_point(s, x, y);
    const double nx = noise(rng), ny = noise(rng), nz = noise(rng);
    p += Eigen::Vector3d(nx, ny, nz);
    out.push_back((T * p).cast<float>());
  }
  return out;
}

}  // namespace bathbench
