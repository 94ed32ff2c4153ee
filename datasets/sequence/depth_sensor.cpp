#include "datasets/sequence/depth_sensor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "datasets/synthetic/portable_random.hpp"

namespace bathbench {
namespace {

constexpr double kTwoPi = 6.283185307179586476925;
constexpr double kRadToDeg = 360.0 / kTwoPi;

double quantize(double z, double step) {
  return step > 0.0 ? std::round(z / step) * step : z;
}

// Stream numbers under a frame's seed for the d455 model's draws (the per-pixel stream of the
// ideal model stays as it was).
constexpr uint64_t kErrorFieldStream = 1, kGrazingStream = 2;

// A unit-variance Gaussian random field over the image whose autocorrelation at lag r is
// exp(-r^2 / L^2) (1/e at L = length_px): white noise smoothed by a separable Gaussian kernel
// of sigma L / 2 (two such kernels convolve to sigma L / sqrt 2). Drawn with a margin, so the
// border pixels have the same statistics. L = 0 gives white noise.
std::vector<float> correlated_field(int w, int h, double length_px, uint64_t seed) {
  std::mt19937_64 rng(seed);
  const double s = 0.5 * length_px;
  const int r = s > 0.0 ? static_cast<int>(std::ceil(3.0 * s)) : 0;
  std::vector<double> kernel(static_cast<std::size_t>(2 * r + 1), 1.0);
  double norm2 = 0.0;
  for (int i = -r; i <= r; ++i) {
    const double g = r > 0 ? std::exp(-0.5 * i * i / (s * s)) : 1.0;
    kernel[static_cast<std::size_t>(i + r)] = g;
    norm2 += g * g;
  }
  for (double& g : kernel) g /= std::sqrt(norm2);  // unit variance per axis
  const int W = w + 2 * r, H = h + 2 * r;
  std::vector<double> white(static_cast<std::size_t>(W) * H);
  for (double& v : white) v = standard_normal(rng);
  std::vector<double> rows(static_cast<std::size_t>(w) * H, 0.0);  // smoothed along x
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x < w; ++x) {
      double acc = 0.0;
      for (int i = 0; i <= 2 * r; ++i) acc += kernel[i] * white[std::size_t(y) * W + x + i];
      rows[std::size_t(y) * w + x] = acc;
    }
  }
  std::vector<float> field(static_cast<std::size_t>(w) * h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      double acc = 0.0;
      for (int i = 0; i <= 2 * r; ++i) acc += kernel[i] * rows[std::size_t(y + i) * w + x];
      field[std::size_t(y) * w + x] = static_cast<float>(acc);
    }
  }
  return field;
}

// The standard normal quantile by bisection on erfc (exact enough, and the same everywhere).
double normal_quantile(double p) {
  double lo = -10.0, hi = 10.0;
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

double grazing_hole_probability(double incidence_deg, const D455NoiseSettings& d) {
  return std::clamp(
      (incidence_deg - d.grazing_start_deg) / (d.grazing_full_deg - d.grazing_start_deg), 0.0, 1.0);
}

double d455_depth_bias_m(double z_m, const CameraIntrinsics& camera,
                         const DepthNoiseSettings& noise) {
  const double fb = camera.fx * noise.baseline_m;
  return fb / (fb / z_m + noise.d455.bias_d_px) - z_m;
}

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
                                 uint64_t seed, uint64_t patch_seed) {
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
  // The d455 model's fields: the disparity error (per frame) and the hole patches (per sequence).
  const bool d455 = noise.enabled && noise.model == NoiseModel::kD455;
  const D455NoiseSettings& m = noise.d455;
  std::vector<float> error_field, patch_field;
  double patch_threshold = 0.0;
  std::mt19937_64 rng_grazing(stream_seed(seed, kGrazingStream));
  if (d455) {
    if (img.cos_incidence.size() != n) {
      throw std::invalid_argument(
          "simulate_depth_sensor: the d455 model needs the image's cos_incidence (rasterize "
          "fills it)");
    }
    error_field =
        correlated_field(w, h, m.correlation_length_px, stream_seed(seed, kErrorFieldStream));
    if (m.patch_share > 0.0) {
      patch_field = correlated_field(w, h, m.patch_size_px, patch_seed);
      patch_threshold = normal_quantile(1.0 - m.patch_share);
    }
  }
  const double fb = k.fx * noise.baseline_m;  // [px m] disparity d = f B / z
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      if (img.face[i] < 0) continue;
      // Five draws for every covered pixel, used or not, so streams never shift.
      const double r_drop = uniform01(rng);
      const double r_noise = standard_normal(rng);
      const double r_fly = uniform01(rng);
      const double r_mix = uniform01(rng);
      const double z_true = img.depth[i];
      double z = z_true;
      bool flying = false;
      // d455: one more draw per covered pixel (the grazing hole), used or not.
      const double r_graze = d455 ? uniform01(rng_grazing) : 1.0;
      if (noise.enabled) {
        if (r_drop < noise.dropout_share) continue;
        if (d455) {
          if (!patch_field.empty() && patch_field[i] > patch_threshold) continue;
          const double theta = std::acos(std::min(1.0f, img.cos_incidence[i])) * kRadToDeg;
          if (r_graze < grazing_hole_probability(theta, m)) continue;
        }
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
        } else if (d455) {
          z = fb / (fb / z_true + m.bias_d_px + noise.sigma_d_px * error_field[i]);
        } else {
          z = z_true + depth_sigma_m(z_true, k, noise) * r_noise;
        }
        if (d455) {  // the camera reports disparity in subpixel steps, then depth in units
          const double d = quantize(fb / z, m.disparity_step_px);
          if (!(d > 0.0)) continue;
          z = fb / d;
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
