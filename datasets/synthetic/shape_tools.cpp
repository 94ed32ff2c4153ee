#include "datasets/synthetic/shape_tools.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bathbench {

Profile::Profile(std::vector<std::pair<double, double>> knots) {
  if (knots.size() < 2) throw std::invalid_argument("Profile: at least two knots needed");
  for (const auto& k : knots) {
    if (!x_.empty() && !(k.first > x_.back()))
      throw std::invalid_argument("Profile: knots must be strictly ascending");
    x_.push_back(k.first);
    y_.push_back(k.second);
  }
  const std::size_t n = x_.size();
  std::vector<double> d(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) d[i] = (y_[i + 1] - y_[i]) / (x_[i + 1] - x_[i]);
  m_.assign(n, 0.0);
  m_[0] = d[0];
  m_[n - 1] = d[n - 2];
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (d[i - 1] * d[i] <= 0.0) continue;  // local extremum: flat tangent keeps it monotone
    const double w1 = 2 * (x_[i + 1] - x_[i]) + (x_[i] - x_[i - 1]);
    const double w2 = (x_[i + 1] - x_[i]) + 2 * (x_[i] - x_[i - 1]);
    m_[i] = (w1 + w2) / (w1 / d[i - 1] + w2 / d[i]);  // Fritsch-Butland harmonic mean
  }
  // Zero end slopes keep the constant extension C1.
  m_[0] = 0.0;
  m_[n - 1] = 0.0;
}

double Profile::operator()(double x) const {
  if (x <= x_.front()) return y_.front();
  if (x >= x_.back()) return y_.back();
  const std::size_t i =
      static_cast<std::size_t>(std::upper_bound(x_.begin(), x_.end(), x) - x_.begin()) - 1;
  const double h = x_[i + 1] - x_[i];
  const double t = (x - x_[i]) / h;
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * y_[i] + (t3 - 2 * t2 + t) * h * m_[i] +
         (-2 * t3 + 3 * t2) * y_[i + 1] + (t3 - t2) * h * m_[i + 1];
}

double smoothstep(double edge0, double edge1, double x) {
  const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

std::vector<double> add_tube(Mesh& mesh, const TubeSpec& s) {
  Eigen::Vector3d d = s.p1 - s.p0;
  const double len = d.norm();
  d = len > 1e-12 ? Eigen::Vector3d(d / len) : s.axis.normalized();
  Eigen::Vector3d u = s.u_hint - s.u_hint.dot(d) * d;
  if (u.norm() < 1e-9) throw std::invalid_argument("add_tube: u_hint parallel to the axis");
  u.normalize();
  const Eigen::Vector3d v = d.cross(u);
  const double rmax = std::max({s.r0.x(), s.r0.y(), s.r1.x(), s.r1.y()});
  const int segments = std::max(8, static_cast<int>(std::ceil(2 * M_PI * rmax / s.edge_m)));
  const int n0 =
      std::max(3, static_cast<int>(std::ceil(0.5 * M_PI * std::max(s.cap0, rmax) / s.edge_m)));
  const int n1 =
      std::max(3, static_cast<int>(std::ceil(0.5 * M_PI * std::max(s.cap1, rmax) / s.edge_m)));
  const int nb = len > 1e-12 ? std::max(1, static_cast<int>(std::ceil(len / s.edge_m))) : 0;

  struct Ring {
    double axial;
    Eigen::Vector2d r;
  };
  std::vector<Ring> rings;
  for (int i = 1; i <= n0; ++i) {
    const double a = 0.5 * M_PI * i / n0;
    rings.push_back({-s.cap0 * std::cos(a), s.r0 * std::sin(a)});
  }
  for (int j = 1; j < nb; ++j) {
    const double f = static_cast<double>(j) / nb;
    rings.push_back({f * len, (1 - f) * s.r0 + f * s.r1});
  }
  for (int i = (nb > 0 ? n1 : n1 - 1); i >= 1; --i) {
    const double a = 0.5 * M_PI * i / n1;
    rings.push_back({len + s.cap1 * std::cos(a), s.r1 * std::sin(a)});
  }

  const int base = static_cast<int>(mesh.vertices.size());
  std::vector<double> axial;
  auto add = [&](const Eigen::Vector3d& p, double ax) {
    mesh.vertices.push_back(p.cast<float>());
    axial.push_back(ax);
  };
  add(s.p0 - s.cap0 * d, -s.cap0);  // first pole
  for (const Ring& r : rings) {
    const Eigen::Vector3d c = s.p0 + std::clamp(r.axial, 0.0, len) * d;
    const Eigen::Vector3d c_cap = s.p0 + r.axial * d;
    for (int k = 0; k < segments; ++k) {
      const double th = 2 * M_PI * k / segments;
      const Eigen::Vector3d centre = (r.axial < 0 || r.axial > len) ? c_cap : c;
      add(centre + r.r.x() * std::cos(th) * u + r.r.y() * std::sin(th) * v, r.axial);
    }
  }
  add(s.p0 + (len + s.cap1) * d, len + s.cap1);  // last pole
  const int pole0 = base, pole1 = base + 1 + static_cast<int>(rings.size()) * segments;
  auto at = [&](int ring, int k) { return base + 1 + ring * segments + (k % segments); };
  for (int k = 0; k < segments; ++k) mesh.triangles.emplace_back(pole0, at(0, k + 1), at(0, k));
  for (int r = 0; r + 1 < static_cast<int>(rings.size()); ++r)
    for (int k = 0; k < segments; ++k) {
      mesh.triangles.emplace_back(at(r, k), at(r, k + 1), at(r + 1, k + 1));
      mesh.triangles.emplace_back(at(r, k), at(r + 1, k + 1), at(r + 1, k));
    }
  const int last = static_cast<int>(rings.size()) - 1;
  for (int k = 0; k < segments; ++k)
    mesh.triangles.emplace_back(at(last, k), at(last, k + 1), pole1);
  return axial;
}

}  // namespace bathbench
