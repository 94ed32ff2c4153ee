#pragma once
// Neighbour search on a uniform grid of cubic cells, for what the figures need from a cloud:
// normals for lit discs, the spacing that sizes them, and each aligned point's distance to the
// target (the residual colouring). Eigen only, deterministic (cells keep the input order).
#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace bathbench::render {

class PointGrid {
 public:
  PointGrid(const std::vector<Eigen::Vector3f>& points, float cell_m);

  /// Indices of the points within radius_m of q (radius_m <= cell size), in cell order.
  std::vector<int> within(const Eigen::Vector3f& q, float radius_m) const;
  /// Distance to the nearest point, searching rings of cells outward; `max_m` when none is
  /// nearer than that (a failed alignment must not cost a search of the whole cloud).
  float nearest_distance(const Eigen::Vector3f& q, float max_m) const;

 private:
  std::int64_t key(int x, int y, int z) const;
  Eigen::Vector3i cell_of(const Eigen::Vector3f& p) const;
  const std::vector<Eigen::Vector3f>& points_;
  float cell_;
  std::unordered_map<std::int64_t, std::vector<int>> cells_;
};

/// The spacing of a surface sample, sqrt(area per point): from the median distance r6 to the 6th
/// nearest neighbour (over at most ~2000 evenly picked points), 6 points per pi r6^2. The same
/// for a regular grid and for random samples, where the nearest-neighbour distance is about half
/// the spacing. 0 for fewer than seven points.
float median_spacing(const std::vector<Eigen::Vector3f>& points);

/// Unit normals by PCA over the neighbours within radius_m (the eigenvector of the smallest
/// eigenvalue); (0, 0, 0) where fewer than three neighbours are found. Unoriented: the renderer
/// lights both sides.
std::vector<Eigen::Vector3f> estimate_normals(const std::vector<Eigen::Vector3f>& points,
                                              float radius_m);

/// For every point of `query`, its distance to the nearest point of `reference` [m], capped at
/// max_m.
std::vector<float> nearest_distances(const std::vector<Eigen::Vector3f>& query,
                                     const std::vector<Eigen::Vector3f>& reference, float max_m);

}  // namespace bathbench::render
