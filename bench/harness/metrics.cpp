#include "bench/harness/metrics.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

#include "bench/harness/error_split.hpp"

namespace bathbench::harness {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A static kd-tree over float points: median splits on the widest axis, exact nearest
// neighbour with branch-and-bound (distances in double).
class KdTree {
 public:
  explicit KdTree(const Points& points) : points_(points), index_(points.size()) {
    std::iota(index_.begin(), index_.end(), 0);
    if (!points_.empty()) root_ = build(0, static_cast<int>(index_.size()));
  }

  /// Index into the points of the nearest one (-1 for an empty tree).
  int nearest(const Eigen::Vector3d& query) const {
    double best = std::numeric_limits<double>::infinity();
    int best_index = -1;
    if (root_ >= 0) search(root_, query, best, best_index);
    return best_index;
  }

 private:
  struct Node {
    int begin, end;      // leaf: the points index_[begin, end)
    int axis = -1;       // -1 for a leaf
    double split = 0.0;  // coordinate of the median point
    int left = -1, right = -1;
  };
  static constexpr int kLeafSize = 8;

  int build(int begin, int end) {
    Node node{begin, end};
    if (end - begin > kLeafSize) {
      Eigen::Vector3f lo = points_[index_[begin]], hi = lo;
      for (int i = begin; i < end; ++i) {
        lo = lo.cwiseMin(points_[index_[i]]);
        hi = hi.cwiseMax(points_[index_[i]]);
      }
      int axis = 0;
      (hi - lo).maxCoeff(&axis);
      const int mid = (begin + end) / 2;
      std::nth_element(index_.begin() + begin, index_.begin() + mid, index_.begin() + end,
                       [&](int a, int b) { return points_[a][axis] < points_[b][axis]; });
      node.axis = axis;
      node.split = points_[index_[mid]][axis];
      node.left = build(begin, mid);
      node.right = build(mid, end);
    }
    nodes_.push_back(node);
    return static_cast<int>(nodes_.size()) - 1;
  }

  void search(int id, const Eigen::Vector3d& q, double& best, int& best_index) const {
    const Node& node = nodes_[id];
    if (node.axis < 0) {
      for (int i = node.begin; i < node.end; ++i) {
        const double d = (points_[index_[i]].cast<double>() - q).squaredNorm();
        if (d < best) {
          best = d;
          best_index = index_[i];
        }
      }
      return;
    }
    // Left holds coordinates <= split, right >= split: visit the near side first.
    const double delta = q[node.axis] - node.split;
    const int near = delta < 0.0 ? node.left : node.right;
    const int far = delta < 0.0 ? node.right : node.left;
    search(near, q, best, best_index);
    if (delta * delta < best) search(far, q, best, best_index);
  }

  const Points& points_;
  std::vector<int> index_;
  std::vector<Node> nodes_;
  int root_ = -1;
};

double rms(double sum_squares, std::size_t n) {
  return std::sqrt(sum_squares / double(n));
}

}  // namespace

Eigen::Vector3d surface_point(const Mesh& mesh, int face, float u, float v) {
  if (face < 0 || face >= static_cast<int>(mesh.triangles.size())) {
    throw std::invalid_argument("face " + std::to_string(face) +
                                " is not a triangle of the mesh (" +
                                std::to_string(mesh.triangles.size()) + " triangles)");
  }
  const Eigen::Vector3i& t = mesh.triangles[face];
  const int n = static_cast<int>(mesh.vertices.size());
  if (t.minCoeff() < 0 || t.maxCoeff() >= n) {
    throw std::invalid_argument("triangle " + std::to_string(face) + " names a missing vertex");
  }
  const double a = 1.0 - double(u) - double(v);
  return a * mesh.vertices[t[0]].cast<double>() + double(u) * mesh.vertices[t[1]].cast<double>() +
         double(v) * mesh.vertices[t[2]].cast<double>();
}

Correspondences ground_truth_correspondences(const PointTable& source_frame,
                                             const Mesh& source_mesh, const Mesh& target_mesh) {
  if (source_mesh.triangles != target_mesh.triangles) {
    throw std::invalid_argument(
        "ground truth: the two frames' meshes do not have the same triangles");
  }
  Correspondences out;
  if (!source_frame.has_ground_truth()) return out;
  for (std::size_t k = 0; k < source_frame.size(); ++k) {
    if (source_frame.label[k] != kLabelBack || source_frame.face[k] < 0) continue;
    const int face = source_frame.face[k];
    out.source.push_back(surface_point(source_mesh, face, source_frame.u[k], source_frame.v[k]));
    out.target.push_back(surface_point(target_mesh, face, source_frame.u[k], source_frame.v[k]));
    const Eigen::Vector3i& t = target_mesh.triangles[face];
    const Eigen::Vector3d a = target_mesh.vertices[t[0]].cast<double>();
    const Eigen::Vector3d n = (target_mesh.vertices[t[1]].cast<double>() - a)
                                  .cross(target_mesh.vertices[t[2]].cast<double>() - a);
    // A degenerate face has no normal: its whole error then counts as tangential.
    out.normal.push_back(n.norm() > 0.0 ? Eigen::Vector3d(n.normalized())
                                        : Eigen::Vector3d::Zero());
  }
  return out;
}

Eigen::Isometry3d best_rigid_transform(const Vectors& from, const Vectors& to) {
  if (from.size() != to.size() || from.size() < 3) {
    throw std::invalid_argument("best_rigid_transform needs at least 3 pairs of equal count (got " +
                                std::to_string(from.size()) + " and " + std::to_string(to.size()) +
                                ")");
  }
  const double n = double(from.size());
  Eigen::Vector3d mean_from = Eigen::Vector3d::Zero(), mean_to = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < from.size(); ++k) {
    mean_from += from[k];
    mean_to += to[k];
  }
  mean_from /= n;
  mean_to /= n;
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();  // cross-covariance sum (a - ā)(b - b̄)^T
  for (std::size_t k = 0; k < from.size(); ++k) {
    H += (from[k] - mean_from) * (to[k] - mean_to).transpose();
  }
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = svd.matrixV() * D * svd.matrixU().transpose();
  T.translation() = mean_to - T.linear() * mean_from;
  return T;
}

double nn_rmse_m(const Points& query, const Points& reference) {
  return nn_residual_m(query, reference).rmse_m;
}

NnResidual nn_residual_m(const Points& query, const Points& reference) {
  if (query.empty() || reference.empty()) return {kNaN, kNaN, kNaN, kNaN};
  const KdTree tree(reference);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double total = 0.0;  // summed on its own, as nn_rmse_m always did (the same bits)
  for (const auto& q : query) {
    const Eigen::Vector3d d =
        reference[tree.nearest(q.cast<double>())].cast<double>() - q.cast<double>();
    sum += d.cwiseAbs2();
    total += d.squaredNorm();
  }
  return {rms(total, query.size()), rms(sum.x(), query.size()), rms(sum.y(), query.size()),
          rms(sum.z(), query.size())};
}

Points voxel_centroids(const Points& points, double voxel_m) {
  if (!(voxel_m > 0.0)) throw std::invalid_argument("voxel_centroids: voxel_m must be > 0");
  std::map<std::array<long long, 3>, std::pair<Eigen::Vector3d, int>> cubes;
  for (const auto& p : points) {
    if (!p.allFinite()) continue;
    const std::array<long long, 3> key = {
        static_cast<long long>(std::floor(double(p.x()) / voxel_m)),
        static_cast<long long>(std::floor(double(p.y()) / voxel_m)),
        static_cast<long long>(std::floor(double(p.z()) / voxel_m))};
    auto& cube = cubes[key];
    if (cube.second == 0) cube.first.setZero();
    cube.first += p.cast<double>();
    ++cube.second;
  }
  Points out;
  out.reserve(cubes.size());
  for (const auto& [key, cube] : cubes) {
    out.push_back((cube.first / double(cube.second)).cast<float>());
  }
  return out;
}

NnResidual aligned_nn_residual_m(const Points& source, const Eigen::Isometry3d& T_target_source,
                                 const Points& target) {
  Points aligned;
  aligned.reserve(source.size());
  for (const auto& p : source)
    aligned.push_back((T_target_source * p.cast<double>()).cast<float>());
  return nn_residual_m(aligned, target);
}

MovedSource unmoved_source(const Correspondences& truth, const Points& source_back) {
  return {truth.source, source_back, voxel_centroids(source_back, kPaperVoxelM)};
}

MovedSource move_source(const MovedSource& source, const PointMotion& motion) {
  MovedSource out;
  out.truth.reserve(source.truth.size());
  for (const auto& p : source.truth) out.truth.push_back(motion(p));
  for (const Points* from : {&source.back, &source.back_voxels}) {
    Points& to = from == &source.back ? out.back : out.back_voxels;
    to.reserve(from->size());
    for (const auto& p : *from) to.push_back(motion(p.cast<double>()).cast<float>());
  }
  return out;
}

PairMetrics evaluate_pair(const Correspondences& truth, const Eigen::Isometry3d& T_target_source,
                          const Eigen::Isometry3d& T_chair_camera, const Points& source_back,
                          const Points& target_back) {
  const MovedSource moved =
      move_source(unmoved_source(truth, source_back),
                  [&](const Eigen::Vector3d& p) { return T_target_source * p; });
  return evaluate_moved(truth, moved, T_target_source, T_chair_camera, target_back);
}

PairMetrics evaluate_moved(const Correspondences& truth, const MovedSource& moved,
                           const Eigen::Isometry3d& T_target_source,
                           const Eigen::Isometry3d& T_chair_camera, const Points& target_back) {
  if (moved.truth.size() != truth.size())
    throw std::invalid_argument("evaluate_moved: the moved points and the truth differ in number");
  PairMetrics m;
  m.n_points = static_cast<int>(truth.size());
  const NnResidual full = nn_residual_m(moved.back, target_back);
  m.nn_rmse_mm = 1000.0 * full.rmse_m;
  m.nn_rmse_x_mm = 1000.0 * full.x_m;
  m.nn_rmse_y_mm = 1000.0 * full.y_m;
  m.nn_rmse_z_mm = 1000.0 * full.z_m;
  const NnResidual voxel =
      nn_residual_m(moved.back_voxels, voxel_centroids(target_back, kPaperVoxelM));
  m.nn_voxel_rmse_mm = 1000.0 * voxel.rmse_m;
  m.nn_voxel_rmse_x_mm = 1000.0 * voxel.x_m;
  m.nn_voxel_rmse_y_mm = 1000.0 * voxel.y_m;
  m.nn_voxel_rmse_z_mm = 1000.0 * voxel.z_m;
  if (truth.size() < 3) {
    m.rmse_mm = m.rmse_x_mm = m.rmse_y_mm = m.rmse_z_mm = kNaN;
    m.rmse_normal_mm = m.rmse_tangential_mm = kNaN;
    m.floor_rmse_mm = m.rot_err_deg = m.trans_err_mm = kNaN;
    return m;
  }
  const Eigen::Matrix3d R_chair_camera = T_chair_camera.linear();
  Eigen::Vector3d axis_sum = Eigen::Vector3d::Zero();
  const Eigen::Isometry3d T_best = best_rigid_transform(truth.source, truth.target);
  double floor_sum = 0.0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  const bool has_normals = truth.normal.size() == truth.size();
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const Eigen::Vector3d error = moved.truth[k] - truth.target[k];
    const Eigen::Vector3d error_chair = R_chair_camera * error;
    axis_sum += error_chair.cwiseAbs2();
    floor_sum += (T_best * truth.source[k] - truth.target[k]).squaredNorm();
    centroid += truth.source[k];
  }
  centroid /= double(truth.size());
  m.rmse_mm = 1000.0 * rms(axis_sum.sum(), truth.size());
  m.rmse_x_mm = 1000.0 * rms(axis_sum.x(), truth.size());
  m.rmse_y_mm = 1000.0 * rms(axis_sum.y(), truth.size());
  m.rmse_z_mm = 1000.0 * rms(axis_sum.z(), truth.size());
  m.floor_rmse_mm = 1000.0 * rms(floor_sum, truth.size());
  if (has_normals) {  // per point, as the error maps draw them (error_split.hpp)
    const ErrorSplit split = split_errors(truth, moved.truth);
    m.rmse_normal_mm = rms_of(split.normal_mm);
    m.rmse_tangential_mm = rms_of(split.tangential_mm);
  } else {
    m.rmse_normal_mm = m.rmse_tangential_mm = kNaN;
  }
  const Eigen::Matrix3d R_delta = T_target_source.linear() * T_best.linear().transpose();
  m.rot_err_deg = Eigen::AngleAxisd(R_delta).angle() * 180.0 / M_PI;
  m.trans_err_mm = 1000.0 * (T_target_source * centroid - T_best * centroid).norm();
  return m;
}

}  // namespace bathbench::harness
