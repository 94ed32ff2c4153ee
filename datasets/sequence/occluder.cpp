#include "datasets/sequence/occluder.hpp"

#include <algorithm>
#include <cmath>

namespace bathbench {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kSides = 24;  // facets around a cylinder: under 1 mm of sag at 40 mm radius

// A closed cylinder from a to b: kSides side quads and two fans.
void add_cylinder(SceneMesh& s, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius) {
  const Eigen::Vector3d axis = (b - a).normalized();
  const Eigen::Vector3d any =
      std::abs(axis.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e1 = axis.cross(any).normalized(), e2 = axis.cross(e1);
  const int base = static_cast<int>(s.mesh.vertices.size());
  s.mesh.vertices.push_back(a.cast<float>());
  s.mesh.vertices.push_back(b.cast<float>());
  for (int k = 0; k < kSides; ++k) {
    const double phi = 2.0 * kPi * k / kSides;
    const Eigen::Vector3d r = radius * (std::cos(phi) * e1 + std::sin(phi) * e2);
    s.mesh.vertices.push_back((a + r).cast<float>());
    s.mesh.vertices.push_back((b + r).cast<float>());
  }
  const auto A = [&](int k) { return base + 2 + 2 * (k % kSides); };
  for (int k = 0; k < kSides; ++k) {
    s.mesh.triangles.emplace_back(A(k), A(k + 1), A(k) + 1);
    s.mesh.triangles.emplace_back(A(k + 1), A(k + 1) + 1, A(k) + 1);
    s.mesh.triangles.emplace_back(base, A(k + 1), A(k));
    s.mesh.triangles.emplace_back(base + 1, A(k) + 1, A(k + 1) + 1);
  }
  s.triangle_label.resize(s.mesh.triangles.size(), kLabelOccluder);
}

}  // namespace

BackExtent back_extent(const BodySurface& body) {
  BackExtent e;
  e.lo = Eigen::Vector2d::Constant(1e9);
  e.hi = Eigen::Vector2d::Constant(-1e9);
  for (std::size_t t = 0; t < body.mesh.triangles.size(); ++t) {
    if (body.triangle_label[t] != kLabelBack) continue;
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector2d p =
          body.mesh.vertices[body.mesh.triangles[t][c]].head<2>().cast<double>();
      e.lo = e.lo.cwiseMin(p);
      e.hi = e.hi.cwiseMax(p);
    }
  }
  if (e.lo.x() > e.hi.x()) e.lo = e.hi = Eigen::Vector2d::Zero();  // no back: the origin
  return e;
}

Eigen::Vector2d brush_xy(const OccluderSettings& s, const BackExtent& e, double t_s) {
  const double r = s.brush_diameter_m / 2.0;
  const Eigen::Vector2d lo = (e.lo.array() + r).min((e.lo + e.hi).array() / 2.0);
  const Eigen::Vector2d hi = (e.hi.array() - r).max((e.lo + e.hi).array() / 2.0);
  const double phase = 2.0 * kPi * t_s / s.period_s;
  const double down = 0.5 - 0.5 * std::cos(phase);  // 0 at the shoulders, 1 at the lumbar
  const double side = std::sin(s.strokes * phase);  // -1 left .. 1 right
  return {0.5 * (lo.x() + hi.x()) + 0.5 * (hi.x() - lo.x()) * side,
          hi.y() - (hi.y() - lo.y()) * down};
}

SceneMesh make_occluder(const OccluderSettings& s, const BackExtent& e, const BodySurface& body,
                        double t_s) {
  const Eigen::Vector2d c = brush_xy(s, e, t_s);
  const double r = s.brush_diameter_m / 2.0;
  // The highest skin under the brush; with none under it (the back turned away), the highest back.
  double skin = -1e9, any = -1e9;
  for (std::size_t t = 0; t < body.mesh.triangles.size(); ++t) {
    if (body.triangle_label[t] != kLabelBack) continue;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d p = body.mesh.vertices[body.mesh.triangles[t][k]].cast<double>();
      any = std::max(any, p.z());
      if ((p.head<2>() - c).norm() <= r) skin = std::max(skin, p.z());
    }
  }
  if (skin < -1e8) skin = any > -1e8 ? any : 0.0;
  const Eigen::Vector3d face(c.x(), c.y(), skin + s.gap_m);
  const Eigen::Vector3d top = face + Eigen::Vector3d(0, 0, s.brush_thickness_m);
  const Eigen::Vector3d wrist = top + Eigen::Vector3d(0, 0, s.wrist_length_m);
  SceneMesh out;
  add_cylinder(out, face, top, r);
  add_cylinder(out, top, wrist, s.arm_diameter_m / 2.0);
  add_cylinder(out, wrist, s.base_m, s.arm_diameter_m / 2.0);
  return out;
}

}  // namespace bathbench
