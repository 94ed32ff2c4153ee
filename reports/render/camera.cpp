#include "reports/render/camera.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace bathbench::render {

std::string to_string(View view) {
  return view == View::back ? "back" : "side";
}

View view_from_string(const std::string& name) {
  if (name == "back") return View::back;
  if (name == "side") return View::side;
  if (name == "back_and_side") return View::back_and_side;
  throw std::invalid_argument("view: expected back, side or back_and_side, got '" + name + "'");
}

ViewAxes view_axes(View view, DataFrame frame) {
  using V = Eigen::Vector3f;
  if (view == View::back_and_side) {
    throw std::invalid_argument("view_axes: back_and_side is two views, ask for each");
  }
  if (frame == DataFrame::camera) {
    // Optical frame: x right, y down, z forward; the person faces +z, so their right is +x.
    if (view == View::back) return {V(1, 0, 0), V(0, -1, 0), V(0, 0, 1)};
    return {V(0, 0, 1), V(0, -1, 0), V(-1, 0, 0)};
  }
  // Chair frame: X camera's right, Y up, Z toward the camera (the person faces −Z).
  if (view == View::back) return {V(1, 0, 0), V(0, 1, 0), V(0, 0, -1)};
  return {V(0, 0, -1), V(0, 1, 0), V(-1, 0, 0)};
}

Framing frame_points(const std::vector<Eigen::Vector3f>& points, const ViewAxes& axes, float aspect,
                     float margin) {
  Framing f;
  if (points.empty()) return f;
  constexpr float inf = std::numeric_limits<float>::infinity();
  Eigen::Vector3f lo(inf, inf, inf), hi(-inf, -inf, -inf);
  for (const auto& p : points) {
    const Eigen::Vector3f v(p.dot(axes.right), p.dot(axes.up), p.dot(axes.forward));
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Eigen::Vector3f mid = 0.5f * (lo + hi);
  f.centre = mid.x() * axes.right + mid.y() * axes.up + mid.z() * axes.forward;
  // Half extents with a margin; a degenerate extent (one point, a flat line) gets 5 cm.
  const float min_half = 0.025f;
  float half_w = std::max(0.5f * (hi.x() - lo.x()), min_half) * (1.0f + 2.0f * margin);
  float half_h = std::max(0.5f * (hi.y() - lo.y()), min_half) * (1.0f + 2.0f * margin);
  if (half_w / half_h < aspect) {
    half_w = half_h * aspect;
  } else {
    half_h = half_w / aspect;
  }
  const float half_d = std::max(0.5f * (hi.z() - lo.z()), min_half) * 1.5f;
  f.left = -half_w;
  f.right = half_w;
  f.bottom = -half_h;
  f.top = half_h;
  f.near_m = -half_d;
  f.far_m = half_d;
  return f;
}

}  // namespace bathbench::render
