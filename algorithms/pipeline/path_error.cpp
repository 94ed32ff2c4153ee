#include "algorithms/pipeline/path_error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace bathbench {

namespace {

// Closest point on triangle (a, b, c) to p (Ericson, Real-Time Collision Detection 5.1.5);
// returns the barycentric (u, v) of B and C.
Eigen::Vector2d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                    const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {0, 0};
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {1, 0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return {d1 / (d1 - d3), 0};
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {0, 1};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return {0, d2 / (d2 - d6)};
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {1 - w, w};
  }
  const double denom = 1.0 / (va + vb + vc);
  return {vb * denom, vc * denom};
}

Eigen::Vector3d vertex(const Mesh& mesh, int face, int corner) {
  return mesh.vertices[mesh.triangles[face][corner]].cast<double>();
}

// Triangles binned by the cells their bounding boxes touch.
class TriangleGrid {
 public:
  TriangleGrid(const Mesh& mesh, double cell) : cell_(cell) {
    for (int f = 0; f < static_cast<int>(mesh.triangles.size()); ++f) {
      Eigen::Vector3d lo = vertex(mesh, f, 0), hi = lo;
      for (int k = 1; k < 3; ++k)
        lo = lo.cwiseMin(vertex(mesh, f, k)), hi = hi.cwiseMax(vertex(mesh, f, k));
      const Eigen::Vector3i a = index(lo), b = index(hi);
      for (int x = a.x(); x <= b.x(); ++x)
        for (int y = a.y(); y <= b.y(); ++y)
          for (int z = a.z(); z <= b.z(); ++z) cells_[key(x, y, z)].push_back(f);
    }
  }
  void candidates(const Eigen::Vector3d& p, double r, std::vector<int>& out) const {
    out.clear();
    const Eigen::Vector3i a = index(p.array() - r), b = index(p.array() + r);
    for (int x = a.x(); x <= b.x(); ++x)
      for (int y = a.y(); y <= b.y(); ++y)
        for (int z = a.z(); z <= b.z(); ++z) {
          const auto it = cells_.find(key(x, y, z));
          if (it != cells_.end()) out.insert(out.end(), it->second.begin(), it->second.end());
        }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }

 private:
  Eigen::Vector3i index(const Eigen::Vector3d& p) const {
    return (p / cell_).array().floor().cast<int>();
  }
  static int64_t key(int x, int y, int z) {
    const int64_t m = (1 << 21) - 1;
    return ((static_cast<int64_t>(x) & m) << 42) | ((static_cast<int64_t>(y) & m) << 21) |
           (static_cast<int64_t>(z) & m);
  }
  double cell_;
  std::unordered_map<int64_t, std::vector<int>> cells_;
};

}  // namespace

std::vector<SurfaceAnchor> anchor_on_mesh(const Mesh& mesh,
                                          const std::vector<Eigen::Vector3d>& points,
                                          double max_distance_m) {
  std::vector<SurfaceAnchor> out(points.size());
  if (mesh.triangles.empty() || points.empty()) return out;
  const TriangleGrid grid(mesh, std::max(0.01, max_distance_m));
  std::vector<int> cand;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d& p = points[i];
    grid.candidates(p, max_distance_m, cand);
    double best = std::numeric_limits<double>::infinity();
    for (int f : cand) {
      const Eigen::Vector3d a = vertex(mesh, f, 0), b = vertex(mesh, f, 1), c = vertex(mesh, f, 2);
      const Eigen::Vector2d uv = closest_on_triangle(p, a, b, c);
      const double d = ((1 - uv.x() - uv.y()) * a + uv.x() * b + uv.y() * c - p).norm();
      if (d < best) {
        best = d;
        out[i] = {f, uv.x(), uv.y(), d};
      }
    }
    if (best > max_distance_m) out[i] = SurfaceAnchor{};
  }
  return out;
}

Eigen::Vector3d surface_point(const Mesh& mesh, const SurfaceAnchor& s) {
  if (s.face < 0 || s.face >= static_cast<int>(mesh.triangles.size()))
    throw std::invalid_argument("surface_point: face out of range");
  return (1 - s.u - s.v) * vertex(mesh, s.face, 0) + s.u * vertex(mesh, s.face, 1) +
         s.v * vertex(mesh, s.face, 2);
}

Eigen::Vector3d face_normal(const Mesh& mesh, int face) {
  const Eigen::Vector3d a = vertex(mesh, face, 0);
  return (vertex(mesh, face, 1) - a).cross(vertex(mesh, face, 2) - a).normalized();
}

PathError path_error(const std::vector<Eigen::Vector3d>& positions,
                     const std::vector<SurfaceAnchor>& anchors, const Mesh& mesh_j,
                     const PathErrorSettings& s) {
  if (positions.size() != anchors.size())
    throw std::invalid_argument("path_error: positions and anchors differ in size");
  PathError e;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  e.normal_m.assign(positions.size(), nan);
  e.tangential_m.assign(positions.size(), nan);
  double sum2 = 0, sum2_n = 0, sum2_t = 0;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    if (anchors[i].face < 0) {
      ++e.n_unanchored;
      continue;
    }
    const Eigen::Vector3d truth = surface_point(mesh_j, anchors[i]);
    const Eigen::Vector3d d = positions[i] - truth;
    const double dn = std::abs(d.dot(face_normal(mesh_j, anchors[i].face)));
    const double dt = std::sqrt(std::max(0.0, d.squaredNorm() - dn * dn));
    e.normal_m[i] = dn;
    e.tangential_m[i] = dt;
    ++e.n_points;
    sum2 += d.squaredNorm();
    sum2_n += dn * dn;
    sum2_t += dt * dt;
    e.max_m = std::max(e.max_m, d.norm());
    e.normal_max_m = std::max(e.normal_max_m, dn);
    e.tangential_max_m = std::max(e.tangential_max_m, dt);
    if (dn <= s.normal_tolerance_m && dt <= s.tangential_tolerance_m) ++e.n_within;
  }
  if (e.n_points > 0) {
    e.rmse_m = std::sqrt(sum2 / e.n_points);
    e.normal_rmse_m = std::sqrt(sum2_n / e.n_points);
    e.tangential_rmse_m = std::sqrt(sum2_t / e.n_points);
    e.within_share = static_cast<double>(e.n_within) / e.n_points;
  }
  return e;
}

PathError pool_path_errors(const std::vector<PathError>& errors) {
  PathError p;
  double sum2 = 0, sum2_n = 0, sum2_t = 0;
  for (const PathError& e : errors) {
    p.n_points += e.n_points;
    p.n_unanchored += e.n_unanchored;
    p.n_within += e.n_within;
    sum2 += e.rmse_m * e.rmse_m * e.n_points;
    sum2_n += e.normal_rmse_m * e.normal_rmse_m * e.n_points;
    sum2_t += e.tangential_rmse_m * e.tangential_rmse_m * e.n_points;
    p.max_m = std::max(p.max_m, e.max_m);
    p.normal_max_m = std::max(p.normal_max_m, e.normal_max_m);
    p.tangential_max_m = std::max(p.tangential_max_m, e.tangential_max_m);
  }
  if (p.n_points > 0) {
    p.rmse_m = std::sqrt(sum2 / p.n_points);
    p.normal_rmse_m = std::sqrt(sum2_n / p.n_points);
    p.tangential_rmse_m = std::sqrt(sum2_t / p.n_points);
    p.within_share = static_cast<double>(p.n_within) / p.n_points;
  }
  return p;
}

}  // namespace bathbench
