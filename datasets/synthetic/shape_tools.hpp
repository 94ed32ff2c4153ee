#pragma once
// Small geometry tools of the procedural body: smooth 1-D profiles and closed tubes.
#include <Eigen/Core>
#include <utility>
#include <vector>

#include "datasets/io/point_table.hpp"

namespace bathbench {

/// A C1 monotone cubic (Fritsch-Carlson) through knots (x ascending); constant outside.
class Profile {
 public:
  explicit Profile(std::vector<std::pair<double, double>> knots);
  double operator()(double x) const;

 private:
  std::vector<double> x_, y_, m_;
};

double smoothstep(double edge0, double edge1, double x);

/// A closed tube along p0 -> p1 with elliptical rings (radius r.x along u, r.y along u x axis),
/// radii interpolated r0 -> r1, closed by half-ellipsoid caps of axial length cap0 / cap1.
/// With p0 == p1 it is an ellipsoid around `axis`.
struct TubeSpec {
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero(), p1 = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();  ///< used when p0 == p1
  Eigen::Vector3d u_hint = Eigen::Vector3d::UnitX();
  Eigen::Vector2d r0 = Eigen::Vector2d::Ones(), r1 = Eigen::Vector2d::Ones();
  double cap0 = 0.0, cap1 = 0.0;  ///< [m]
  double edge_m = 0.01;           ///< target edge length [m]
};

/// Appends the tube (outward-facing triangles) to `mesh`; returns each new vertex's axial
/// coordinate: distance along the axis from p0 (negative in the first cap).
std::vector<double> add_tube(Mesh& mesh, const TubeSpec& spec);

}  // namespace bathbench
