#pragma once
// fast_track's target structure: a voxel hash whose cells hold the first and second moments of
// the target points inside them, and from those a local plane (mean, normal). Coarser levels
// merge the finest cells' moments (cells of 2^k edges nest), so one pass over the target builds
// every level; a query is one hash probe, with no kd-tree to build.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "algorithms/cloud.hpp"

namespace bathbench {

struct PlaneCell {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();     ///< [m]
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< unit, toward the sensor
};

struct VoxelPlaneMapSettings {
  double cell_m = 0.010;   ///< [m] edge of the finest cells
  int levels = 3;          ///< level k has cells of cell_m * 2^k
  int min_points = 6;      ///< a cell with fewer points has no plane
  double planarity = 0.3;  ///< a cell's plane needs lambda_min <= planarity * lambda_mid
  /// Finest level: the plane passes through the cell's own points' mean (true) or through the
  /// mean of its 3 x 3 x 3 block (false), which lies off a curved surface by the block's sag.
  bool cell_mean = false;
};

class VoxelPlaneMap {
 public:
  VoxelPlaneMap(const Points& points, const Eigen::Vector3f& viewpoint,
                const VoxelPlaneMapSettings& settings);
  /// The plane of the cell holding q at `level`, or nullptr when that cell has none.
  const PlaneCell* find(const Eigen::Vector3d& q, int level) const;
  int levels() const { return static_cast<int>(levels_.size()); }
  double cell_m(int level) const;
  int planes(int level) const { return static_cast<int>(levels_[level].cells.size()); }
  Eigen::Vector3d centroid() const { return centroid_; }
  Eigen::Matrix3d covariance() const { return covariance_; }  ///< [m²] of all target points

 private:
  struct Level {
    std::vector<std::uint64_t> keys;  // open addressing, kEmpty where free
    std::vector<std::int32_t> index;  // into cells, -1 where the cell has no plane
    std::vector<PlaneCell> cells;
    std::uint64_t mask = 0;
    int shift = 0;
  };
  const Level* level_ptr(int level) const { return &levels_[level]; }
  std::vector<Level> levels_;
  double inv_cell_ = 0.0;
  double cell_m_ = 0.0;
  Eigen::Vector3d centroid_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance_ = Eigen::Matrix3d::Zero();
};

/// Voxel-grid centroids of `points` (one per occupied cell of edge voxel_m), in the order the
/// cells are first met, so the output does not depend on anything but the input order. Throws
/// std::invalid_argument when no point lies within the grid's range (2^20 cells from the origin).
Points voxel_centroids(const Points& points, double voxel_m);

}  // namespace bathbench
