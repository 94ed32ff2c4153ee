#pragma once
// Measurements shared by the body tests: rigid-fit residuals, RMS motion, label extents.
#include <Eigen/Dense>
#include <cstdint>
#include <set>
#include <vector>

#include "datasets/synthetic/body.hpp"

namespace bathbench::test {

/// Vertices used by at least one triangle of `label`.
inline std::vector<int> vertices_with_label(const BodySurface& s, int32_t label) {
  std::set<int> ids;
  for (std::size_t t = 0; t < s.mesh.triangles.size(); ++t)
    if (s.triangle_label[t] == label)
      for (int k = 0; k < 3; ++k) ids.insert(s.mesh.triangles[t][k]);
  return {ids.begin(), ids.end()};
}

inline double rms_motion(const Mesh& a, const Mesh& b, const std::vector<int>& ids) {
  double sum = 0.0;
  for (int i : ids) sum += (a.vertices[i] - b.vertices[i]).cast<double>().squaredNorm();
  return std::sqrt(sum / ids.size());
}

/// RMS residual of the best rigid transform mapping a[ids] onto b[ids] (Kabsch).
inline double kabsch_residual(const Mesh& a, const Mesh& b, const std::vector<int>& ids) {
  Eigen::Vector3d ca = Eigen::Vector3d::Zero(), cb = Eigen::Vector3d::Zero();
  for (int i : ids) {
    ca += a.vertices[i].cast<double>();
    cb += b.vertices[i].cast<double>();
  }
  ca /= ids.size();
  cb /= ids.size();
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (int i : ids)
    h += (a.vertices[i].cast<double>() - ca) * (b.vertices[i].cast<double>() - cb).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
  const Eigen::Matrix3d r = svd.matrixV() * d * svd.matrixU().transpose();
  double sum = 0.0;
  for (int i : ids)
    sum +=
        (r * (a.vertices[i].cast<double>() - ca) + cb - b.vertices[i].cast<double>()).squaredNorm();
  return std::sqrt(sum / ids.size());
}

struct Extent {
  Eigen::Vector3d min, max;
  Eigen::Vector3d size() const { return max - min; }
};

inline Extent extent(const Mesh& m, const std::vector<int>& ids) {
  Extent e{Eigen::Vector3d::Constant(1e9), Eigen::Vector3d::Constant(-1e9)};
  for (int i : ids) {
    e.min = e.min.cwiseMin(m.vertices[i].cast<double>());
    e.max = e.max.cwiseMax(m.vertices[i].cast<double>());
  }
  return e;
}

inline double triangle_area(const Mesh& m, int t) {
  const Eigen::Vector3i& f = m.triangles[t];
  return 0.5 * (m.vertices[f[1]] - m.vertices[f[0]])
                   .cast<double>()
                   .cross((m.vertices[f[2]] - m.vertices[f[0]]).cast<double>())
                   .norm();
}

}  // namespace bathbench::test
