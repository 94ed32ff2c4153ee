#include "bench/harness/metrics.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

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

  double nearest_squared(const Eigen::Vector3d& query) const {
    double best = std::numeric_limits<double>::infinity();
    if (root_ >= 0) search(root_, query, best);
    return best;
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

  void search(int id, const Eigen::Vector3d& q, double& best) const {
    const Node& node = nodes_[id];
    if (node.axis < 0) {
      for (int i = node.begin; i < node.end; ++i) {
        best = std::min(best, (points_[index_[i]].cast<double>() - q).squaredNorm());
      }
      return;
    }
    // Left holds coordinates <= split, right >= split: visit the near side first.
    const double delta = q[node.axis] - node.split;
    const int near = delta < 0.0 ? node.left : node.right;
    const int far = delta < 0.0 ? node.right : node.left;
    search(near, q, best);
    if (delta * delta < best) search(far, q, best);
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
  if (query.empty() || reference.empty()) return kNaN;
  const KdTree tree(reference);
  double sum = 0.0;
  for (const auto& q : query) sum += tree.nearest_squared(q.cast<double>());
  return rms(sum, query.size());
}

PairMetrics evaluate_pair(const Correspondences& truth, const Eigen::Isometry3d& T_target_source,
                          const Eigen::Isometry3d& T_chair_camera, const Points& source_back,
                          const Points& target_back) {
  PairMetrics m;
  m.n_points = static_cast<int>(truth.size());
  Points aligned;
  aligned.reserve(source_back.size());
  for (const auto& p : source_back) {
    aligned.push_back((T_target_source * p.cast<double>()).cast<float>());
  }
  m.nn_rmse_mm = 1000.0 * nn_rmse_m(aligned, target_back);
  if (truth.size() < 3) {
    m.rmse_mm = m.rmse_x_mm = m.rmse_y_mm = m.rmse_z_mm = kNaN;
    m.floor_rmse_mm = m.rot_err_deg = m.trans_err_mm = kNaN;
    return m;
  }
  const Eigen::Matrix3d R_chair_camera = T_chair_camera.linear();
  Eigen::Vector3d axis_sum = Eigen::Vector3d::Zero();
  const Eigen::Isometry3d T_best = best_rigid_transform(truth.source, truth.target);
  double floor_sum = 0.0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const Eigen::Vector3d error_chair =
        R_chair_camera * (T_target_source * truth.source[k] - truth.target[k]);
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
  const Eigen::Matrix3d R_delta = T_target_source.linear() * T_best.linear().transpose();
  m.rot_err_deg = Eigen::AngleAxisd(R_delta).angle() * 180.0 / M_PI;
  m.trans_err_mm = 1000.0 * (T_target_source * centroid - T_best * centroid).norm();
  return m;
}

}  // namespace bathbench::harness
