#include "algorithms/pipeline/bathing_path.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "algorithms/pipeline/point_grid.hpp"
#include "algorithms/pipeline/polynomial_fit.hpp"

namespace bathbench {

namespace {

// One cutting plane's stroke: z = f(s) over s in [from, to] (s = x for L_x, y for L_y).
struct Stroke {
  bool transverse = true;
  double plane = 0.0;  // y_m (L_x) or x_m (L_y)
  Polynomial f;
  double lo = 0.0, hi = 0.0;  // usable range of s
  double from = 0.0, to = 0.0;
};

// Points between F1 and F2 (|coord - plane| <= zeta/2), projected onto F: (s, z) pairs.
bool fit_slab(const std::vector<Eigen::Vector3f>& pts, bool transverse, double plane, double s_min,
              double s_max, int degree, const PathSettings& ps, Stroke& out) {
  std::vector<double> s, z;
  for (const auto& p : pts) {
    const double c = transverse ? p.y() : p.x();
    const double v = transverse ? p.x() : p.y();
    if (std::abs(c - plane) > 0.5 * ps.zeta_m || v < s_min || v > s_max) continue;
    s.push_back(v);
    z.push_back(p.z());
  }
  if (static_cast<int>(s.size()) < std::max(ps.min_slice_points, degree + 1)) return false;
  out.transverse = transverse;
  out.plane = plane;
  out.f = fit_polynomial(s, z, degree);  // Eqs. (15)-(16)
  const auto [lo, hi] = std::minmax_element(s.begin(), s.end());
  out.lo = *lo;
  out.hi = *hi;
  return true;
}

Eigen::Vector3d stroke_point(const Stroke& st, double s) {
  return st.transverse ? Eigen::Vector3d(s, st.plane, st.f(s))
                       : Eigen::Vector3d(st.plane, s, st.f(s));
}

// Evenly spaced planes from `hi` down to `lo`, at most `spacing` apart.
std::vector<double> planes_between(double lo, double hi, double spacing) {
  if (hi < lo) return {};
  if (hi - lo < 1e-9) return {0.5 * (lo + hi)};
  const int n = static_cast<int>(std::ceil((hi - lo) / spacing)) + 1;
  std::vector<double> out(n);
  for (int i = 0; i < n; ++i) out[i] = hi - (hi - lo) * i / (n - 1);
  return out;
}

Eigen::Vector3d skin_normal(const PointGrid& grid, const std::vector<Eigen::Vector3f>& pts,
                            const Eigen::Vector3d& p, const Eigen::Vector3d& viewpoint,
                            double radius, std::vector<int>& scratch) {
  grid.radius(p.cast<float>(), static_cast<float>(radius), scratch);
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  if (scratch.size() >= 5) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int i : scratch) mean += pts[i].cast<double>();
    mean /= static_cast<double>(scratch.size());
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    for (int i : scratch) {
      const Eigen::Vector3d d = pts[i].cast<double>() - mean;
      C += d * d.transpose();
    }
    n = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(C).eigenvectors().col(0);
  }
  if (n.dot(viewpoint - p) < 0.0) n = -n;
  return n.normalized();
}

}  // namespace

PathPattern parse_path_pattern(const std::string& name) {
  if (name == "right-left") return PathPattern::kRightLeft;
  if (name == "up-down") return PathPattern::kUpDown;
  if (name == "bow") return PathPattern::kBow;
  throw std::invalid_argument("path: unknown pattern '" + name + "' (right-left, up-down, bow)");
}

std::string path_pattern_name(PathPattern pattern) {
  switch (pattern) {
    case PathPattern::kRightLeft:
      return "right-left";
    case PathPattern::kUpDown:
      return "up-down";
    case PathPattern::kBow:
      return "bow";
  }
  return "bow";
}

BathingPath plan_bathing_path(const std::vector<Eigen::Vector3f>& back,
                              const std::vector<int8_t>& quadrant, const Eigen::Vector3d& viewpoint,
                              const PathSettings& ps) {
  if (quadrant.size() != back.size())
    throw std::invalid_argument("plan_bathing_path: quadrant and points differ in size");
  if (!(ps.zeta_m > 0.0) || !(ps.stroke_spacing_m > 0.0) || !(ps.point_step_m > 0.0) ||
      !(ps.brush_speed_m_s > 0.0))
    throw std::invalid_argument("plan_bathing_path: zeta, spacing, step and speed must be > 0");
  BathingPath out;
  std::vector<Eigen::Vector3f> pts;
  for (std::size_t i = 0; i < back.size(); ++i)
    if (quadrant[i] >= 0 && region_contains(ps.region, quadrant[i])) pts.push_back(back[i]);
  if (static_cast<int>(pts.size()) < ps.min_slice_points) {
    out.status = "region '" + region_name(ps.region) + "' has too few points";
    return out;
  }
  Eigen::Vector3f lo = pts[0], hi = pts[0];
  for (const auto& p : pts) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double m = ps.edge_margin_m;

  // The cutting planes and their fits, in the order the brush visits them.
  std::vector<Stroke> strokes;
  const bool transverse = ps.pattern != PathPattern::kUpDown;
  const std::vector<double> planes =
      transverse ? planes_between(lo.y() + m, hi.y() - m, ps.stroke_spacing_m)   // top down
                 : planes_between(lo.x() + m, hi.x() - m, ps.stroke_spacing_m);  // right to left
  for (double plane : planes) {
    Stroke st;
    if (!fit_slab(pts, transverse, plane, -1e9, 1e9, ps.degree, ps, st)) continue;
    st.lo += m;
    st.hi -= m;
    if (st.hi <= st.lo) continue;
    // Right-left strokes run from +X to -X; up-down strokes from the top down.
    st.from = st.hi;
    st.to = st.lo;
    strokes.push_back(st);
  }
  if (strokes.empty()) {
    out.status = "no cutting plane held enough points";
    return out;
  }
  if (ps.pattern == PathPattern::kBow) {
    // Alternate the direction; trim both rows at a junction to the inner end so that the
    // longitudinal connector is one vertical line x = x_j.
    for (std::size_t i = 1; i < strokes.size(); i += 2) std::swap(strokes[i].from, strokes[i].to);
    for (std::size_t i = 0; i + 1 < strokes.size(); ++i) {
      const bool at_left = strokes[i].to < strokes[i].from;
      const double xj = at_left ? std::max(strokes[i].to, strokes[i + 1].from)
                                : std::min(strokes[i].to, strokes[i + 1].from);
      strokes[i].to = xj;
      strokes[i + 1].from = xj;
    }
  }

  // Sample the strokes (and, for the bow, the L_y connectors between them) in time order.
  std::vector<std::pair<Stroke, bool>> pieces;  // (stroke, is connector)
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    pieces.emplace_back(strokes[i], false);
    if (ps.pattern != PathPattern::kBow || i + 1 == strokes.size()) continue;
    Stroke c;
    const double xj = strokes[i].to, y0 = strokes[i].plane, y1 = strokes[i + 1].plane;
    const double reach = std::abs(y0 - y1);
    // A short connector: a quadratic over its own neighbourhood is enough and does not wiggle.
    if (fit_slab(pts, false, xj, std::min(y0, y1) - reach, std::max(y0, y1) + reach,
                 std::min(ps.degree, 2), ps, c)) {
      c.from = y0;
      c.to = y1;
      pieces.emplace_back(c, true);
    }
  }
  const PointGrid grid(pts, static_cast<float>(ps.normal_radius_m));
  std::vector<int> scratch;
  double length = 0.0;
  Eigen::Vector3d prev = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const Stroke& st = pieces[k].first;
    const double span = std::abs(st.to - st.from);
    const int n = std::max(2, static_cast<int>(std::ceil(span / ps.point_step_m)) + 1);
    for (int j = 0; j < n; ++j) {
      if (pieces[k].second && (j == 0 || j == n - 1)) continue;  // shared with the rows
      const double s = st.from + (st.to - st.from) * j / (n - 1);
      PathPoint pp;
      pp.position = stroke_point(st, s);
      if (!out.points.empty()) length += (pp.position - prev).norm();  // Eq. (17): t from s
      prev = pp.position;
      pp.t = length / ps.brush_speed_m_s;
      pp.segment = static_cast<int>(k);
      pp.transverse = st.transverse;
      pp.normal = skin_normal(grid, pts, pp.position, viewpoint, ps.normal_radius_m, scratch);
      out.points.push_back(pp);
    }
  }
  out.n_segments = static_cast<int>(pieces.size());
  out.duration_s = out.points.empty() ? 0.0 : out.points.back().t;
  out.ok = !out.points.empty();
  out.status = out.ok ? "ok" : "empty path";
  return out;
}

}  // namespace bathbench
