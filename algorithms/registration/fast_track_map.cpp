#include "algorithms/registration/fast_track_map.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

namespace bathbench {
namespace {

constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
constexpr std::int64_t kOffset = std::int64_t{1} << 20;  // 21 bits per axis after the offset

struct Coords {
  std::int64_t x, y, z;  // offset cell coordinates, non-negative inside the supported range
};

// Truncation of a positive number is its floor: shift by the offset first (cheaper than floor).
std::int64_t cell_coordinate(double v, double inv_cell) {
  const double shifted = v * inv_cell + static_cast<double>(kOffset);
  return shifted > 0.0 ? static_cast<std::int64_t>(shifted) : -1;
}

Coords coords_of(const Eigen::Vector3d& p, double inv_cell) {
  return {cell_coordinate(p.x(), inv_cell), cell_coordinate(p.y(), inv_cell),
          cell_coordinate(p.z(), inv_cell)};
}

bool in_range(const Coords& c) {
  const std::int64_t limit = std::int64_t{1} << 21;
  return c.x >= 0 && c.y >= 0 && c.z >= 0 && c.x < limit && c.y < limit && c.z < limit;
}

std::uint64_t pack(const Coords& c, int shift) {
  return (static_cast<std::uint64_t>(c.x >> shift) << 42) |
         (static_cast<std::uint64_t>(c.y >> shift) << 21) |
         static_cast<std::uint64_t>(c.z >> shift);
}

std::uint64_t slot_of(std::uint64_t key, std::uint64_t mask) {
  return (key * 0x9E3779B97F4A7C15ull >> 17) & mask;
}

std::uint64_t capacity_for(std::size_t n) {
  std::uint64_t c = 64;
  while (c < 2 * n) c <<= 1;
  return c;
}

// An open-addressing table from key to a dense id, ids in first-insertion order. It doubles
// whenever it is half full, so a sparse cloud (one point per cell) never fills it; ids survive
// the rehash, so the result does not depend on the initial size.
class KeyTable {
 public:
  explicit KeyTable(std::size_t expected)
      : keys_(capacity_for(expected), kEmpty), ids_(keys_.size(), -1), mask_(keys_.size() - 1) {}
  /// The id of `key`, inserting it with id `next` when new.
  std::int32_t find_or_insert(std::uint64_t key, std::int32_t next) {
    std::uint64_t s = slot_of(key, mask_);
    while (keys_[s] != kEmpty && keys_[s] != key) s = (s + 1) & mask_;
    if (keys_[s] == kEmpty) {
      if (2 * (size_ + 1) > keys_.size()) {
        grow();
        return find_or_insert(key, next);
      }
      keys_[s] = key;
      ids_[s] = next;
      ++size_;
    }
    return ids_[s];
  }
  /// The id of `key`, or -1.
  std::int32_t find(std::uint64_t key) const {
    std::uint64_t s = slot_of(key, mask_);
    while (keys_[s] != kEmpty) {
      if (keys_[s] == key) return ids_[s];
      s = (s + 1) & mask_;
    }
    return -1;
  }

 private:
  void grow() {
    std::vector<std::uint64_t> keys(2 * keys_.size(), kEmpty);
    std::vector<std::int32_t> ids(keys.size(), -1);
    const std::uint64_t mask = keys.size() - 1;
    for (std::size_t i = 0; i < keys_.size(); ++i) {
      if (keys_[i] == kEmpty) continue;
      std::uint64_t s = slot_of(keys_[i], mask);
      while (keys[s] != kEmpty) s = (s + 1) & mask;
      keys[s] = keys_[i];
      ids[s] = ids_[i];
    }
    keys_.swap(keys);
    ids_.swap(ids);
    mask_ = mask;
  }

  std::vector<std::uint64_t> keys_;
  std::vector<std::int32_t> ids_;
  std::uint64_t mask_;
  std::size_t size_ = 0;
};

// Sums relative to a reference point, so that double round-off stays far below the noise:
// count, the three coordinates, and the six distinct second moments.
struct Moments {
  double m[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  void add(double x, double y, double z) {
    m[0] += 1.0;
    m[1] += x;
    m[2] += y;
    m[3] += z;
    m[4] += x * x;
    m[5] += x * y;
    m[6] += x * z;
    m[7] += y * y;
    m[8] += y * z;
    m[9] += z * z;
  }
  void merge(const Moments& o) {
    for (int i = 0; i < 10; ++i) m[i] += o.m[i];
  }
  double n() const { return m[0]; }
  Eigen::Vector3d mean() const { return Eigen::Vector3d(m[1], m[2], m[3]) / m[0]; }
  Eigen::Matrix3d covariance() const {
    const Eigen::Vector3d mu = mean();
    Eigen::Matrix3d c;
    c << m[4], m[5], m[6], m[5], m[7], m[8], m[6], m[8], m[9];
    return c / m[0] - mu * mu.transpose();
  }
};

}  // namespace

VoxelPlaneMap::VoxelPlaneMap(const Points& points, const Eigen::Vector3f& viewpoint,
                             const VoxelPlaneMapSettings& settings) {
  if (!(settings.cell_m > 0.0) || settings.levels < 1 || settings.levels > 8 ||
      settings.min_points < 3) {
    throw std::invalid_argument(
        "fast_track: cell_m must be > 0, levels in 1..8 and min_points >= 3");
  }
  if (points.empty()) throw std::invalid_argument("fast_track: the target cloud is empty");
  cell_m_ = settings.cell_m;
  inv_cell_ = 1.0 / settings.cell_m;
  const Eigen::Vector3d ref = points.front().cast<double>();
  const Eigen::Vector3d view = viewpoint.cast<double>();

  // Finest level: one pass over the target.
  KeyTable fine_table(points.size() / 4 + 16);
  std::vector<Moments> fine;
  std::vector<Coords> fine_coords;
  for (const auto& pf : points) {
    const Eigen::Vector3d p = pf.cast<double>();
    const Coords c = coords_of(p, inv_cell_);
    if (!in_range(c)) continue;
    const auto id = fine_table.find_or_insert(pack(c, 0), static_cast<std::int32_t>(fine.size()));
    if (id == static_cast<std::int32_t>(fine.size())) {
      fine.emplace_back();
      fine_coords.push_back(c);
    }
    fine[static_cast<std::size_t>(id)].add(p.x() - ref.x(), p.y() - ref.y(), p.z() - ref.z());
  }
  Moments total;
  for (const auto& m : fine) total.merge(m);
  if (total.n() < 3.0) {
    throw std::invalid_argument(
        "fast_track: fewer than 3 target points lie within the plane map's +-" +
        std::to_string(static_cast<double>(kOffset) * cell_m_) +
        " m of the origin (units? frame?)");
  }
  centroid_ = ref + total.mean();
  covariance_ = total.covariance();

  levels_.resize(static_cast<std::size_t>(settings.levels));
  for (int k = 0; k < settings.levels; ++k) {
    std::vector<Moments> merged;
    std::vector<std::uint64_t> merged_keys;
    if (k == 0) {
      // The finest planes are fitted to the 3 x 3 x 3 block around each cell: smooth normals
      // from ~27x the points, while a query still resolves 10 mm cells.
      merged.resize(fine.size());
      for (std::size_t i = 0; i < fine.size(); ++i) {
        const Coords& c = fine_coords[i];
        for (int dx = -1; dx <= 1; ++dx) {
          for (int dy = -1; dy <= 1; ++dy) {
            for (int dz = -1; dz <= 1; ++dz) {
              const auto id = fine_table.find(pack({c.x + dx, c.y + dy, c.z + dz}, 0));
              if (id >= 0) merged[i].merge(fine[static_cast<std::size_t>(id)]);
            }
          }
        }
        merged_keys.push_back(pack(c, 0));
      }
    } else {
      KeyTable table(fine.size() / 2 + 16);
      for (std::size_t i = 0; i < fine.size(); ++i) {
        const std::uint64_t key = pack(fine_coords[i], k);
        const auto id = table.find_or_insert(key, static_cast<std::int32_t>(merged.size()));
        if (id == static_cast<std::int32_t>(merged.size())) {
          merged.emplace_back();
          merged_keys.push_back(key);
        }
        merged[id].merge(fine[i]);
      }
    }
    Level& level = levels_[k];
    level.shift = k;
    level.keys.assign(capacity_for(merged.size()), kEmpty);
    level.index.assign(level.keys.size(), -1);
    level.mask = level.keys.size() - 1;
    for (std::size_t i = 0; i < merged.size(); ++i) {
      const Moments& mo = merged[i];
      if (mo.n() < settings.min_points) continue;
      const Eigen::Vector3d mean = mo.mean();
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
      eig.computeDirect(mo.covariance());
      const Eigen::Vector3d lambda = eig.eigenvalues();  // ascending
      if (!(lambda(0) <= settings.planarity * lambda(1))) continue;
      PlaneCell cell;
      cell.mean = ref + (k == 0 && settings.cell_mean ? fine[i].mean() : mean);
      cell.normal = eig.eigenvectors().col(0).normalized();
      if (cell.normal.dot(view - cell.mean) < 0.0) cell.normal = -cell.normal;
      std::uint64_t s = slot_of(merged_keys[i], level.mask);
      while (level.keys[s] != kEmpty) s = (s + 1) & level.mask;
      level.keys[s] = merged_keys[i];
      level.index[s] = static_cast<std::int32_t>(level.cells.size());
      level.cells.push_back(cell);
    }
  }
}

double VoxelPlaneMap::cell_m(int level) const {
  return cell_m_ * static_cast<double>(1 << level);
}

const PlaneCell* VoxelPlaneMap::find(const Eigen::Vector3d& q, int level) const {
  const Level& l = levels_[static_cast<std::size_t>(level)];
  const Coords c = coords_of(q, inv_cell_);
  if (!in_range(c)) return nullptr;
  const std::uint64_t key = pack(c, l.shift);
  std::uint64_t s = slot_of(key, l.mask);
  while (l.keys[s] != kEmpty) {
    if (l.keys[s] == key) return &l.cells[static_cast<std::size_t>(l.index[s])];
    s = (s + 1) & l.mask;
  }
  return nullptr;
}

Points voxel_centroids(const Points& points, double voxel_m) {
  if (!(voxel_m > 0.0)) return points;
  if (points.empty()) return {};
  const double inv = 1.0 / voxel_m;
  const Eigen::Vector3d ref = points.front().cast<double>();
  KeyTable table(points.size() / 4 + 16);
  std::vector<Eigen::Vector3d> sums;
  std::vector<int> counts;
  for (const auto& pf : points) {
    const Eigen::Vector3d p = pf.cast<double>();
    const Coords c = coords_of(p, inv);
    if (!in_range(c)) continue;
    const auto id = table.find_or_insert(pack(c, 0), static_cast<std::int32_t>(sums.size()));
    if (id == static_cast<std::int32_t>(sums.size())) {
      sums.emplace_back(Eigen::Vector3d::Zero());
      counts.push_back(0);
    }
    sums[id] += p - ref;
    counts[id] += 1;
  }
  if (sums.empty()) {
    throw std::invalid_argument("fast_track: no point lies within the voxel grid's +-" +
                                std::to_string(static_cast<double>(kOffset) * voxel_m) +
                                " m of the origin (units? frame?)");
  }
  Points out;
  out.reserve(sums.size());
  for (std::size_t i = 0; i < sums.size(); ++i) {
    out.push_back((ref + sums[i] / counts[i]).cast<float>());
  }
  return out;
}

}  // namespace bathbench
