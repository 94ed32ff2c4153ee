#include "algorithms/pipeline/point_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bathbench {

namespace {
int cell_index(float v, float cell) {
  return static_cast<int>(std::floor(v / cell));
}
}  // namespace

PointGrid::PointGrid(const std::vector<Eigen::Vector3f>& points, float cell_m)
    : points_(points), cell_(cell_m) {
  if (!(cell_m > 0.0f)) throw std::invalid_argument("PointGrid: cell_m must be > 0");
  cells_.reserve(points.size() / 4 + 1);
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    const Eigen::Vector3f& p = points[i];
    cells_[key(cell_index(p.x(), cell_), cell_index(p.y(), cell_), cell_index(p.z(), cell_))]
        .push_back(i);
  }
}

int64_t PointGrid::key(int ix, int iy, int iz) const {
  // 21 bits per axis: +-1e6 cells, far more than a scene needs.
  const int64_t m = (1 << 21) - 1;
  return ((static_cast<int64_t>(ix) & m) << 42) | ((static_cast<int64_t>(iy) & m) << 21) |
         (static_cast<int64_t>(iz) & m);
}

void PointGrid::radius(const Eigen::Vector3f& q, float radius_m, std::vector<int>& out) const {
  out.clear();
  const float r2 = radius_m * radius_m;
  const int x0 = cell_index(q.x() - radius_m, cell_), x1 = cell_index(q.x() + radius_m, cell_);
  const int y0 = cell_index(q.y() - radius_m, cell_), y1 = cell_index(q.y() + radius_m, cell_);
  const int z0 = cell_index(q.z() - radius_m, cell_), z1 = cell_index(q.z() + radius_m, cell_);
  for (int ix = x0; ix <= x1; ++ix)
    for (int iy = y0; iy <= y1; ++iy)
      for (int iz = z0; iz <= z1; ++iz) {
        const auto it = cells_.find(key(ix, iy, iz));
        if (it == cells_.end()) continue;
        for (int i : it->second)
          if ((points_[i] - q).squaredNorm() <= r2) out.push_back(i);
      }
}

bool PointGrid::any_within(const Eigen::Vector3f& q, float radius_m) const {
  const float r2 = radius_m * radius_m;
  const int x0 = cell_index(q.x() - radius_m, cell_), x1 = cell_index(q.x() + radius_m, cell_);
  const int y0 = cell_index(q.y() - radius_m, cell_), y1 = cell_index(q.y() + radius_m, cell_);
  const int z0 = cell_index(q.z() - radius_m, cell_), z1 = cell_index(q.z() + radius_m, cell_);
  for (int ix = x0; ix <= x1; ++ix)
    for (int iy = y0; iy <= y1; ++iy)
      for (int iz = z0; iz <= z1; ++iz) {
        const auto it = cells_.find(key(ix, iy, iz));
        if (it == cells_.end()) continue;
        for (int i : it->second)
          if ((points_[i] - q).squaredNorm() <= r2) return true;
      }
  return false;
}

void PointGrid::knn_distances(const Eigen::Vector3f& q, int k, float max_radius_m, int skip,
                              std::vector<float>& out) const {
  out.clear();
  std::vector<int> near;
  radius(q, max_radius_m, near);
  for (int i : near)
    if (i != skip) out.push_back((points_[i] - q).norm());
  const std::size_t n = std::min<std::size_t>(out.size(), static_cast<std::size_t>(k));
  std::partial_sort(out.begin(), out.begin() + n, out.end());
  out.resize(n);
}

}  // namespace bathbench
