// Section 3.2 on a back surface with a known shape: z = g(x, y), polynomial in x of degree <= 5,
// so each transverse slice's fit must reproduce it; the three presets and their time stamps.
#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/pipeline/bathing_path.hpp"

namespace bathbench {
namespace {

double g(double x, double y) {
  return 0.20 - 1.2 * x * x + 4.0 * x * x * x * x - 0.1 * (y - 0.3) * (y - 0.3);
}
Eigen::Vector3d g_normal(double x, double y) {
  const double gx = -2.4 * x + 16.0 * x * x * x, gy = -0.2 * (y - 0.3);
  return Eigen::Vector3d(-gx, -gy, 1.0).normalized();
}

struct Back {
  std::vector<Eigen::Vector3f> points;
  std::vector<int8_t> quadrant;
};

// A rectangle x in [-0.15, 0.15], y in [0.05, 0.50] sampled every 4 mm; spine x = 0, waist 0.25.
Back make_back() {
  Back b;
  for (double y = 0.05; y <= 0.50 + 1e-9; y += 0.004)
    for (double x = -0.15; x <= 0.15 + 1e-9; x += 0.004) {
      b.points.emplace_back(x, y, g(x, y));
      b.quadrant.push_back(static_cast<int8_t>((x >= 0 ? 1 : 0) | (y < 0.25 ? 2 : 0)));
    }
  return b;
}

const Eigen::Vector3d kViewpoint(0.0, 0.5, 1.0);

TEST(BathingPath, PointsLieOnTheSurfaceWithItsNormals) {
  const Back b = make_back();
  for (PathPattern pattern : {PathPattern::kRightLeft, PathPattern::kUpDown, PathPattern::kBow}) {
    PathSettings s;
    s.pattern = pattern;
    const BathingPath path = plan_bathing_path(b.points, b.quadrant, kViewpoint, s);
    ASSERT_TRUE(path.ok) << path.status;
    ASSERT_GT(path.points.size(), 100u);
    for (const PathPoint& p : path.points) {
      const double x = p.position.x(), y = p.position.y();
      // Inside the region by the edge margin (30 mm), within the slab's half width (5 mm).
      EXPECT_GE(x, -0.15 + 0.03 - 0.006);
      EXPECT_LE(x, 0.15 - 0.03 + 0.006);
      EXPECT_GE(y, 0.05 + 0.03 - 0.006);
      EXPECT_LE(y, 0.50 - 0.03 + 0.006);
      // The slab projects points up to zeta/2 = 5 mm off F onto F, so the fit may be off by
      // zeta/2 * |dg/d(plane axis)|: 0.05 across rows (y), 0.27 across columns (x).
      const double bound = 0.005 * (p.transverse ? 0.05 : 0.27) + 1e-4;
      EXPECT_NEAR(p.position.z(), g(x, y), bound) << path_pattern_name(pattern);
      EXPECT_GT(p.normal.dot(g_normal(x, y)), std::cos(2.0 * M_PI / 180.0));
    }
  }
}

TEST(BathingPath, PresetsRunAsFigureSevenDrawsThem) {
  const Back b = make_back();
  PathSettings s;
  s.pattern = PathPattern::kRightLeft;
  const BathingPath rl = plan_bathing_path(b.points, b.quadrant, kViewpoint, s);
  ASSERT_TRUE(rl.ok);
  // Transverse strokes from +X to -X, rows from the top down, at most 60 mm apart.
  for (std::size_t i = 1; i < rl.points.size(); ++i) {
    const PathPoint &a = rl.points[i - 1], &c = rl.points[i];
    EXPECT_TRUE(c.transverse);
    if (a.segment == c.segment) {
      EXPECT_LT(c.position.x(), a.position.x());
      EXPECT_DOUBLE_EQ(c.position.y(), a.position.y());
    } else {
      EXPECT_LT(c.position.y(), a.position.y());
      EXPECT_LE(a.position.y() - c.position.y(), 0.06 + 1e-9);
    }
  }
  s.pattern = PathPattern::kUpDown;
  const BathingPath ud = plan_bathing_path(b.points, b.quadrant, kViewpoint, s);
  for (std::size_t i = 1; i < ud.points.size(); ++i)
    if (ud.points[i].segment == ud.points[i - 1].segment) {
      EXPECT_LT(ud.points[i].position.y(), ud.points[i - 1].position.y());
    }

  // The bow path is continuous on the skin: no step longer than the point step (10 mm) + slack.
  s.pattern = PathPattern::kBow;
  const BathingPath bow = plan_bathing_path(b.points, b.quadrant, kViewpoint, s);
  int connectors = 0;
  for (std::size_t i = 1; i < bow.points.size(); ++i) {
    EXPECT_LT((bow.points[i].position - bow.points[i - 1].position).norm(), 0.012);
    connectors += bow.points[i].transverse ? 0 : 1;
  }
  EXPECT_GT(connectors, 0);
}

TEST(BathingPath, TimeFollowsTheBrushSpeed) {
  const Back b = make_back();
  PathSettings s;
  s.brush_speed_m_s = 0.08;
  const BathingPath p = plan_bathing_path(b.points, b.quadrant, kViewpoint, s);
  ASSERT_TRUE(p.ok);
  EXPECT_DOUBLE_EQ(p.points.front().t, 0.0);
  double length = 0.0;
  for (std::size_t i = 1; i < p.points.size(); ++i) {
    length += (p.points[i].position - p.points[i - 1].position).norm();
    EXPECT_NEAR(p.points[i].t, length / 0.08, 1e-9);
  }
  EXPECT_NEAR(p.duration_s, length / 0.08, 1e-9);
}

TEST(BathingPath, ARegionKeepsItsPathInside) {
  const Back b = make_back();
  PathSettings s;
  s.region = Region::kUpperLeft;
  const BathingPath p = plan_bathing_path(b.points, b.quadrant, kViewpoint, s);
  ASSERT_TRUE(p.ok);
  for (const PathPoint& q : p.points) {
    EXPECT_LT(q.position.x(), 0.0);
    EXPECT_GE(q.position.y(), 0.25);
  }
  s.zeta_m = 0.0;
  EXPECT_THROW(plan_bathing_path(b.points, b.quadrant, kViewpoint, s), std::invalid_argument);
}

}  // namespace
}  // namespace bathbench
