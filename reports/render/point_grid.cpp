#include "reports/render/point_grid.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace bathbench::render {

PointGrid::PointGrid(const std::vector<Eigen::Vector3f>& points, float cell_m)
    : points_(points), cell_(std::max(cell_m, 1e-6f)) {
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!points[k].allFinite()) continue;
    const Eigen::Vector3i c = cell_of(points[k]);
    cells_[key(c.x(), c.y(), c.z())].push_back(static_cast<int>(k));
  }
}

std::int64_t PointGrid::key(int x, int y, int z) const {
  // 21 bits per axis: a cloud of a few metres at millimetre cells fits.
  const auto u = [](int v) { return static_cast<std::int64_t>(v + (1 << 20)) & 0x1FFFFF; };
  return (u(x) << 42) | (u(y) << 21) | u(z);
}

Eigen::Vector3i PointGrid::cell_of(const Eigen::Vector3f& p) const {
  return (p / cell_).array().floor().cast<int>();
}

std::vector<int> PointGrid::within(const Eigen::Vector3f& q, float radius_m) const {
  std::vector<int> out;
  const Eigen::Vector3i c = cell_of(q);
  const float r2 = radius_m * radius_m;
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dz = -1; dz <= 1; ++dz) {
        const auto it = cells_.find(key(c.x() + dx, c.y() + dy, c.z() + dz));
        if (it == cells_.end()) continue;
        for (int k : it->second) {
          if ((points_[k] - q).squaredNorm() <= r2) out.push_back(k);
        }
      }
    }
  }
  return out;
}

float PointGrid::nearest_distance(const Eigen::Vector3f& q, float max_m) const {
  float best2 = max_m * max_m;
  if (cells_.empty() || !q.allFinite()) return max_m;
  const Eigen::Vector3i c = cell_of(q);
  // Rings of cells at Chebyshev distance r; a point in ring r is at least (r - 1) cells away, so
  // once that exceeds the best distance found no farther ring can hold a nearer point.
  const int max_r = static_cast<int>(std::ceil(max_m / cell_)) + 1;
  for (int r = 0; r <= max_r; ++r) {
    const float reach = static_cast<float>(r - 1) * cell_;
    if (r > 0 && reach > 0.0f && reach * reach > best2) break;
    for (int dx = -r; dx <= r; ++dx) {
      for (int dy = -r; dy <= r; ++dy) {
        for (int dz = -r; dz <= r; ++dz) {
          if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) != r) continue;
          const auto it = cells_.find(key(c.x() + dx, c.y() + dy, c.z() + dz));
          if (it == cells_.end()) continue;
          for (int k : it->second) best2 = std::min(best2, (points_[k] - q).squaredNorm());
        }
      }
    }
  }
  return std::sqrt(best2);
}

float median_spacing(const std::vector<Eigen::Vector3f>& points) {
  constexpr int kNeighbour = 6;
  if (points.size() <= static_cast<std::size_t>(kNeighbour)) return 0.0f;
  // A cell of three spacings of a surface filling the bounding box's two largest sides; grown
  // until most picked points find their 6th neighbour inside it.
  Eigen::Vector3f lo = points.front(), hi = points.front();
  for (const auto& p : points) {
    if (!p.allFinite()) continue;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  Eigen::Vector3f ext = (hi - lo).cwiseMax(1e-4f);
  std::sort(ext.data(), ext.data() + 3);
  float cell = 3.0f * std::sqrt(ext[1] * ext[2] / static_cast<float>(points.size()));
  const std::size_t step = std::max<std::size_t>(1, points.size() / 2000);
  for (int attempt = 0; attempt < 4; ++attempt, cell *= 2.0f) {
    const PointGrid grid(points, cell);
    std::vector<float> r6;
    std::size_t picked = 0;
    for (std::size_t k = 0; k < points.size(); k += step) {
      if (!points[k].allFinite()) continue;
      ++picked;
      std::vector<float> d;
      for (int j : grid.within(points[k], cell)) {
        if (static_cast<std::size_t>(j) != k) d.push_back((points[j] - points[k]).norm());
      }
      if (d.size() < static_cast<std::size_t>(kNeighbour)) continue;
      std::nth_element(d.begin(), d.begin() + (kNeighbour - 1), d.end());
      r6.push_back(d[kNeighbour - 1]);
    }
    if (r6.size() * 2 < picked) continue;
    std::nth_element(r6.begin(), r6.begin() + static_cast<std::ptrdiff_t>(r6.size() / 2), r6.end());
    return r6[r6.size() / 2] * std::sqrt(3.14159265f / static_cast<float>(kNeighbour));
  }
  return 0.0f;
}

std::vector<Eigen::Vector3f> estimate_normals(const std::vector<Eigen::Vector3f>& points,
                                              float radius_m) {
  std::vector<Eigen::Vector3f> normals(points.size(), Eigen::Vector3f::Zero());
  const PointGrid grid(points, radius_m);
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!points[k].allFinite()) continue;
    const std::vector<int> nb = grid.within(points[k], radius_m);
    if (nb.size() < 3) continue;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int j : nb) mean += points[j].cast<double>();
    mean /= static_cast<double>(nb.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (int j : nb) {
      const Eigen::Vector3d d = points[j].cast<double>() - mean;
      cov += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    normals[k] = eig.eigenvectors().col(0).cast<float>().normalized();
  }
  return normals;
}

std::vector<float> nearest_distances(const std::vector<Eigen::Vector3f>& query,
                                     const std::vector<Eigen::Vector3f>& reference, float max_m) {
  // Cells of a third of the cap: at most five rings per query.
  const PointGrid grid(reference, std::max(max_m / 3.0f, 1e-4f));
  std::vector<float> out;
  out.reserve(query.size());
  for (const auto& q : query) out.push_back(grid.nearest_distance(q, max_m));
  return out;
}

}  // namespace bathbench::render
