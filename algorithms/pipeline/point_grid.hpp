#pragma once
// A uniform hash grid over a fixed set of points for radius and k-nearest queries, so the
// pipeline stages need no PCL in their headers (and no kd-tree build per frame).
#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace bathbench {

class PointGrid {
 public:
  /// `points` must outlive the grid; `cell_m` [m] should be about the usual query radius.
  PointGrid(const std::vector<Eigen::Vector3f>& points, float cell_m);

  /// Indices of the points within `radius_m` of `query` (any order).
  void radius(const Eigen::Vector3f& query, float radius_m, std::vector<int>& out) const;
  /// True when some point lies within `radius_m` of `query`.
  bool any_within(const Eigen::Vector3f& query, float radius_m) const;
  /// Distances [m] to the k nearest points (ascending), searching at most `max_radius_m` away;
  /// `skip` (an index, or -1) is left out, so a point is not its own neighbour.
  void knn_distances(const Eigen::Vector3f& query, int k, float max_radius_m, int skip,
                     std::vector<float>& out) const;

 private:
  int64_t key(int ix, int iy, int iz) const;
  const std::vector<Eigen::Vector3f>& points_;
  float cell_;
  std::unordered_map<int64_t, std::vector<int>> cells_;
};

}  // namespace bathbench
