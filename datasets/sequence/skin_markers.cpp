#include "datasets/sequence/skin_markers.hpp"

#include <Eigen/LU>
#include <cmath>
#include <limits>

#include "datasets/sequence/occluder.hpp"

namespace bathbench {
namespace {

// Where the markers go, as fractions of the back's extent (X: 0 the person's left, 1 the right;
// Y: 0 the bottom of the back, 1 its top at the shoulders). The person faces -Z like the camera,
// so their right is the camera's right, +X.
struct Spot {
  const char* name;
  double fx, fy;
};
constexpr Spot kSpots[] = {
    {"spine_upper", 0.5, 0.85},  {"spine_middle", 0.5, 0.55},  {"spine_lower", 0.5, 0.2},
    {"scapula_left", 0.25, 0.7}, {"scapula_right", 0.75, 0.7},
};

}  // namespace

std::vector<SkinMarker> place_skin_markers(const BodySurface& start) {
  const BackExtent e = back_extent(start);
  std::vector<SkinMarker> out;
  for (const Spot& spot : kSpots) {
    const Eigen::Vector2d q(e.lo.x() + spot.fx * (e.hi.x() - e.lo.x()),
                            e.lo.y() + spot.fy * (e.hi.y() - e.lo.y()));
    SkinMarker best{spot.name};
    double best_z = -std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < start.mesh.triangles.size(); ++t) {
      if (start.triangle_label[t] != kLabelBack) continue;
      const Eigen::Vector3i& tri = start.mesh.triangles[t];
      const Eigen::Vector3d a = start.mesh.vertices[tri[0]].cast<double>();
      const Eigen::Vector3d b = start.mesh.vertices[tri[1]].cast<double>();
      const Eigen::Vector3d c = start.mesh.vertices[tri[2]].cast<double>();
      // Barycentric coordinates of q in the triangle's X-Y projection.
      Eigen::Matrix2d M;
      M << (b - a).head<2>(), (c - a).head<2>();
      if (std::abs(M.determinant()) < 1e-12) continue;  // seen edge-on along Z
      const Eigen::Vector2d uv = M.inverse() * (q - a.head<2>());
      if (uv.minCoeff() < 0.0 || uv.sum() > 1.0) continue;
      const double z = ((1.0 - uv.sum()) * a + uv.x() * b + uv.y() * c).z();
      if (z > best_z) {  // the skin nearest the camera
        best_z = z;
        best.face = static_cast<int>(t);
        best.u = uv.x();
        best.v = uv.y();
      }
    }
    if (best.face >= 0) out.push_back(best);
  }
  return out;
}

LandmarkFrame marker_points(const std::vector<SkinMarker>& markers, const Mesh& mesh) {
  LandmarkFrame out;
  for (const SkinMarker& m : markers) {
    const Eigen::Vector3i& tri = mesh.triangles.at(static_cast<std::size_t>(m.face));
    out[m.name] = (1.0 - m.u - m.v) * mesh.vertices.at(tri[0]).cast<double>() +
                  m.u * mesh.vertices.at(tri[1]).cast<double>() +
                  m.v * mesh.vertices.at(tri[2]).cast<double>();
  }
  return out;
}

}  // namespace bathbench
