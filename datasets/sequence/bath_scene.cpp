#include "datasets/sequence/bath_scene.hpp"

#include <cmath>

namespace bathbench {
namespace {

void add_quad(SceneMesh& s, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
              const Eigen::Vector3f& c, const Eigen::Vector3f& d, int32_t label) {
  const int base = static_cast<int>(s.mesh.vertices.size());
  s.mesh.vertices.insert(s.mesh.vertices.end(), {a, b, c, d});
  s.mesh.triangles.emplace_back(base, base + 1, base + 2);
  s.mesh.triangles.emplace_back(base, base + 2, base + 3);
  s.triangle_label.insert(s.triangle_label.end(), {label, label});
}

// A plane tiled into squares of about `tile` so no triangle is much larger than the view.
void add_grid(SceneMesh& s, const Eigen::Vector3f& origin, const Eigen::Vector3f& du,
              const Eigen::Vector3f& dv, double tile, int32_t label) {
  const int nu = std::max(1, static_cast<int>(std::ceil(du.norm() / tile)));
  const int nv = std::max(1, static_cast<int>(std::ceil(dv.norm() / tile)));
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      const Eigen::Vector3f p = origin + du * (float(i) / nu) + dv * (float(j) / nv);
      const Eigen::Vector3f a = du / float(nu), b = dv / float(nv);
      add_quad(s, p, p + a, p + a + b, p + b, label);
    }
  }
}

void add_box(SceneMesh& s, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, int32_t label) {
  const auto P = [&](int x, int y, int z) {
    return Eigen::Vector3f(x ? hi.x() : lo.x(), y ? hi.y() : lo.y(), z ? hi.z() : lo.z());
  };
  add_quad(s, P(0, 1, 0), P(0, 1, 1), P(1, 1, 1), P(1, 1, 0), label);  // top
  add_quad(s, P(0, 0, 0), P(1, 0, 0), P(1, 0, 1), P(0, 0, 1), label);  // bottom
  add_quad(s, P(0, 0, 1), P(1, 0, 1), P(1, 1, 1), P(0, 1, 1), label);  // +Z (toward camera)
  add_quad(s, P(0, 0, 0), P(0, 1, 0), P(1, 1, 0), P(1, 0, 0), label);  // -Z
  add_quad(s, P(1, 0, 0), P(1, 1, 0), P(1, 1, 1), P(1, 0, 1), label);  // +X
  add_quad(s, P(0, 0, 0), P(0, 0, 1), P(0, 1, 1), P(0, 1, 0), label);  // -X
}

}  // namespace

SceneMesh make_bath_scene(const BathSceneSettings& c) {
  SceneMesh s;
  const float hw = float(c.seat_width_m / 2), hd = float(c.seat_depth_m / 2);
  const float floor_y = -float(c.seat_height_m);
  // The seat: its top surface is the chair frame's Y = 0 plane.
  add_box(s, {-hw, -float(c.seat_thickness_m), -hd}, {hw, 0.0f, hd}, kLabelSeat);
  const float lw = float(c.leg_width_m), inset = 0.02f;
  for (int sx : {-1, 1}) {
    for (int sz : {-1, 1}) {
      const float x = sx * (hw - inset - lw / 2), z = sz * (hd - inset - lw / 2);
      add_box(s, {x - lw / 2, floor_y, z - lw / 2},
              {x + lw / 2, -float(c.seat_thickness_m), z + lw / 2}, kLabelSeat);
    }
  }
  const float rw = float(c.room_half_width_m), fz = float(c.front_wall_z_m);
  const float bz = float(c.room_back_z_m), sxw = float(c.side_wall_x_m);
  const float top = floor_y + float(c.wall_height_m);
  constexpr double kTile = 0.5;
  add_grid(s, {-rw, floor_y, fz}, {2 * rw, 0, 0}, {0, 0, bz - fz}, kTile, kLabelNone);  // floor
  add_grid(s, {-rw, floor_y, fz}, {2 * rw, 0, 0}, {0, top - floor_y, 0}, kTile, kLabelNone);
  add_grid(s, {sxw, floor_y, fz}, {0, 0, bz - fz}, {0, top - floor_y, 0}, kTile, kLabelNone);
  return s;
}

}  // namespace bathbench
