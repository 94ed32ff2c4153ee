#include "algorithms/pipeline/preprocess.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "algorithms/pipeline/point_grid.hpp"

namespace bathbench {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

bool finite(const Eigen::Vector3f& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}

// Eq. (1) in the chair frame.
std::vector<int> pass_through(const PointTable& frame, const Eigen::Isometry3d& T_chair_camera,
                              const PreprocessSettings& s, int& n_valid) {
  const Eigen::Matrix3f R = T_chair_camera.linear().cast<float>();
  const Eigen::Vector3f t = T_chair_camera.translation().cast<float>();
  std::vector<int> kept;
  kept.reserve(frame.size() / 2);
  n_valid = 0;
  for (int i = 0; i < static_cast<int>(frame.size()); ++i) {
    const Eigen::Vector3f& p = frame.xyz[i];
    if (!finite(p)) continue;
    ++n_valid;
    const Eigen::Vector3f c = R * p + t;
    if (c.x() > s.x_min_m && c.x() < s.x_max_m && c.z() > s.z_min_m && c.z() < s.z_max_m &&
        c.y() > s.y_min_m && c.y() < s.y_max_m)
      kept.push_back(i);
  }
  return kept;
}

// d_i for every kept point; +inf when too few neighbours were found.
std::vector<float> mean_knn_organized(const PointTable& frame, const std::vector<int>& kept,
                                      const PreprocessSettings& s) {
  const int W = static_cast<int>(frame.width), H = static_cast<int>(frame.height);
  std::vector<char> in(frame.size(), 0);
  for (int i : kept) in[i] = 1;
  const int w = std::max(1, s.outlier_window_px);
  std::vector<float> d(kept.size());
  std::vector<float> d2;
  d2.reserve((2 * w + 1) * (2 * w + 1));
  for (std::size_t n = 0; n < kept.size(); ++n) {
    const int i = kept[n], r = i / W, c = i % W;
    const Eigen::Vector3f& p = frame.xyz[i];
    d2.clear();
    for (int rr = std::max(0, r - w); rr <= std::min(H - 1, r + w); ++rr)
      for (int cc = std::max(0, c - w); cc <= std::min(W - 1, c + w); ++cc) {
        const int j = rr * W + cc;
        if (j != i && in[j]) d2.push_back((frame.xyz[j] - p).squaredNorm());
      }
    if (static_cast<int>(d2.size()) < s.outlier_min_neighbors) {
      d[n] = std::numeric_limits<float>::infinity();
      continue;
    }
    const std::size_t k = std::min<std::size_t>(d2.size(), static_cast<std::size_t>(s.outlier_k));
    std::nth_element(d2.begin(), d2.begin() + (k - 1), d2.end());
    double sum = 0.0;
    for (std::size_t m = 0; m < k; ++m) sum += std::sqrt(d2[m]);
    d[n] = static_cast<float>(sum / k);
  }
  return d;
}

std::vector<float> mean_knn_unorganized(const PointTable& frame, const std::vector<int>& kept,
                                        const PreprocessSettings& s) {
  std::vector<Eigen::Vector3f> pts(kept.size());
  for (std::size_t n = 0; n < kept.size(); ++n) pts[n] = frame.xyz[kept[n]];
  const float radius = static_cast<float>(s.outlier_radius_m);
  const PointGrid grid(pts, radius);
  std::vector<float> d(kept.size()), nn;
  for (std::size_t n = 0; n < pts.size(); ++n) {
    grid.knn_distances(pts[n], s.outlier_k, radius, static_cast<int>(n), nn);
    if (static_cast<int>(nn.size()) < s.outlier_min_neighbors) {
      d[n] = std::numeric_limits<float>::infinity();
      continue;
    }
    double sum = 0.0;
    for (float v : nn) sum += v;
    d[n] = static_cast<float>(sum / nn.size());
  }
  return d;
}

// Eq. (2): mu and sigma over the finite d_i.
std::vector<int> statistical_filter(const PointTable& frame, const std::vector<int>& kept,
                                    const PreprocessSettings& s) {
  if (kept.empty()) return kept;
  const std::vector<float> d =
      frame.organized() ? mean_knn_organized(frame, kept, s) : mean_knn_unorganized(frame, kept, s);
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (float v : d)
    if (std::isfinite(v)) {
      sum += v;
      sum2 += static_cast<double>(v) * v;
      ++n;
    }
  if (n == 0) return {};
  const double mu = sum / n;
  const double sigma = std::sqrt(std::max(0.0, sum2 / n - mu * mu));
  const double hi = mu + s.outlier_alpha * sigma;
  const double lo = s.outlier_two_sided ? mu - s.outlier_alpha * sigma : -1.0;
  std::vector<int> out;
  out.reserve(kept.size());
  for (std::size_t m = 0; m < kept.size(); ++m)
    if (std::isfinite(d[m]) && d[m] <= hi && d[m] >= lo) out.push_back(kept[m]);
  return out;
}

std::vector<int> remove_background(const PointTable& frame, const std::vector<int>& kept,
                                   const PointTable& bg, const PreprocessSettings& s) {
  const float tol = static_cast<float>(s.background_tolerance_m);
  std::vector<int> out;
  out.reserve(kept.size());
  if (frame.organized() && bg.organized() && bg.width == frame.width && bg.height == frame.height) {
    // Same camera, same pixel: the point is background unless it is clearly nearer.
    for (int i : kept) {
      const Eigen::Vector3f& b = bg.xyz[i];
      if (finite(b) && frame.xyz[i].z() >= b.z() - tol) continue;
      out.push_back(i);
    }
    return out;
  }
  std::vector<Eigen::Vector3f> bpts;
  bpts.reserve(bg.size());
  for (const auto& b : bg.xyz)
    if (finite(b)) bpts.push_back(b);
  const PointGrid grid(bpts, std::max(tol, 0.005f));
  for (int i : kept)
    if (!grid.any_within(frame.xyz[i], tol)) out.push_back(i);
  return out;
}

}  // namespace

PreprocessResult preprocess(const PointTable& frame, const PointTable* background,
                            const Eigen::Isometry3d& T_chair_camera,
                            const PreprocessSettings& settings) {
  if (frame.organized() && static_cast<std::size_t>(frame.width) * frame.height != frame.size())
    throw std::invalid_argument("preprocess: organized frame with width*height != points");
  if (settings.outlier_k < 1) throw std::invalid_argument("preprocess: outlier_k must be >= 1");
  PreprocessResult r;
  const auto t0 = Clock::now();
  std::vector<int> kept = pass_through(frame, T_chair_camera, settings, r.n_valid);
  r.n_pass = static_cast<int>(kept.size());
  r.pass_s = seconds_since(t0);

  const bool seat = settings.seat_removal && background != nullptr && background->size() > 0;
  auto remove_seat = [&] {
    const auto t = Clock::now();
    if (seat) kept = remove_background(frame, kept, *background, settings);
    r.seat_s = seconds_since(t);
  };
  if (settings.seat_removal_first) remove_seat();
  const auto t1 = Clock::now();
  if (settings.outlier_removal) kept = statistical_filter(frame, kept, settings);
  r.n_inliers = static_cast<int>(kept.size());
  r.outlier_s = seconds_since(t1);
  if (!settings.seat_removal_first) remove_seat();
  r.n_body = static_cast<int>(kept.size());

  r.indices = std::move(kept);
  r.total_s = seconds_since(t0);
  return r;
}

}  // namespace bathbench
