#include "datasets/sequence/depth_sensor.hpp"

#include <cmath>
#include <limits>
#include <random>

namespace bathbench {
namespace {

constexpr double kTwoPi = 6.283185307179586476925;

// Portable draws (std:: distributions differ between standard libraries).
double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);  // [0, 1)
}
double normal(std::mt19937_64& rng) {      // Box-Muller, two draws per value
  const double u1 = 1.0 - uniform01(rng);  // (0, 1]
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

double quantize(double z, double step) {
  return step > 0.0 ? std::round(z / step) * step : z;
}

}  // namespace

uint64_t stream_seed(uint64_t seed, uint64_t stream) {
  uint64_t z = seed * 0x9E3779B97F4A7C15ull + stream + 0x632BE59BD9B4E019ull;
  for (int i = 0; i < 2; ++i) {
    z += 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
  }
  return z;
}

double depth_sigma_m(double z_m, const CameraIntrinsics& camera, const DepthNoiseSettings& noise) {
  return z_m * z_m * noise.sigma_d_px / (camera.fx * noise.baseline_m);
}

PointTable simulate_depth_sensor(const RasterImage& img, const std::vector<int32_t>& triangle_label,
                                 const CameraIntrinsics& k, const DepthNoiseSettings& noise,
                                 uint64_t seed) {
  const int w = img.width, h = img.height;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  PointTable out;
  out.width = static_cast<uint32_t>(w);
  out.height = static_cast<uint32_t>(h);
  out.xyz.assign(n, Eigen::Vector3f(nan, nan, nan));
  out.label.assign(n, kLabelNone);
  out.face.assign(n, -1);
  out.u.assign(n, 0.0f);
  out.v.assign(n, 0.0f);
  std::mt19937_64 rng(seed);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      if (img.face[i] < 0) continue;
      // Five draws for every covered pixel, used or not, so streams never shift.
      const double r_drop = uniform01(rng);
      const double r_noise = normal(rng);
      const double r_fly = uniform01(rng);
      const double r_mix = uniform01(rng);
      const double z_true = img.depth[i];
      double z = z_true;
      bool flying = false;
      if (noise.enabled) {
        if (r_drop < noise.dropout_share) continue;
        // Depth edge: the largest jump to a covered 4-neighbour; stereo matching mixes the
        // two depths there (flying pixels).
        double z_other = z_true, jump = 0.0;
        const int nx[4] = {x - 1, x + 1, x, x};
        const int ny[4] = {y, y, y - 1, y + 1};
        for (int q = 0; q < 4; ++q) {
          if (nx[q] < 0 || ny[q] < 0 || nx[q] >= w || ny[q] >= h) continue;
          const std::size_t j = static_cast<std::size_t>(ny[q]) * w + nx[q];
          if (img.face[j] < 0) continue;
          const double d = std::abs(img.depth[j] - z_true);
          if (d > jump) {
            jump = d;
            z_other = img.depth[j];
          }
        }
        if (jump > noise.edge_threshold_m && r_fly < noise.flying_share) {
          flying = true;
          z = z_true + r_mix * (z_other - z_true);
        } else {
          z = z_true + depth_sigma_m(z_true, k, noise) * r_noise;
        }
        z = quantize(z, noise.quantization_m);
      }
      if (!(z >= noise.min_depth_m && z <= noise.max_depth_m)) continue;
      const double px = (x - k.cx) / k.fx, py = (y - k.cy) / k.fy;  // the pixel's ray at z = 1
      out.xyz[i] = Eigen::Vector3f(float(px * z), float(py * z), float(z));
      if (flying) continue;
      out.label[i] = triangle_label[static_cast<std::size_t>(img.face[i])];
      out.face[i] = img.face[i];
      out.u[i] = img.u[i];
      out.v[i] = img.v[i];
    }
  }
  return out;
}

}  // namespace bathbench
