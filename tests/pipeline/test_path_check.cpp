// The path check (issue 15) on a hand-made back: a curved sheet seen from the camera with 1 mm
// noise. A path moved 15 mm along its normal is flagged, one moved 3 mm is not, a path over a
// hole has no skin under it, and bad settings are refused by name.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "algorithms/pipeline/path_check.hpp"

namespace bathbench {
namespace {

constexpr double kDepth = 0.86;   // [m] the paper's camera-to-back distance
constexpr double kRadius = 0.15;  // [m] the back's curvature across it

// The sheet z = depth + x^2 / (2 R), bulging toward the camera at x = 0 (a back seen from behind).
double surface_z(double x) {
  return kDepth + x * x / (2.0 * kRadius);
}

// The unit normal toward the camera (at the origin, -z) at (x, y).
Eigen::Vector3d surface_normal(double x) {
  return Eigen::Vector3d(x / kRadius, 0.0, -1.0).normalized();
}

// 2 mm grid over 0.3 x 0.3 m (about the D455's full-resolution pixel footprint there), seeded
// noise along z; points inside `hole_m` of (0, 0.02), under the stroke's middle, are left out.
Cloud sheet(double hole_m = 0.0) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.001);
  Cloud c;
  for (double x = -0.15; x <= 0.15; x += 0.002)
    for (double y = -0.15; y <= 0.15; y += 0.002) {
      const double dz = noise(rng);
      if (std::hypot(x, y - 0.02) < hole_m) continue;
      c.points.emplace_back(x, y, surface_z(x) + dz);
    }
  return c;
}

// A transverse stroke across the sheet, 10 mm between points, each `offset_m` off the skin along
// its normal (toward the camera).
std::vector<PathPoint> stroke(double offset_m) {
  std::vector<PathPoint> path;
  for (double x = -0.1; x <= 0.1 + 1e-9; x += 0.01) {
    PathPoint p;
    p.normal = surface_normal(x);
    p.position = Eigen::Vector3d(x, 0.02, surface_z(x)) + offset_m * p.normal;
    path.push_back(p);
  }
  return path;
}

TEST(PathCheck, APathFifteenMillimetresOffTheSkinIsFlagged) {
  const PathCheckResult r = check_path(stroke(0.015), sheet(), PathCheckSettings{});
  EXPECT_TRUE(r.flagged);
  EXPECT_EQ(r.n_no_skin, 0);
  EXPECT_EQ(r.n_over, static_cast<int>(r.distance_m.size()));
  for (const double d : r.distance_m) EXPECT_NEAR(d, 0.015, 0.001);  // 1 mm noise, ~80 points
  EXPECT_NEAR(r.max_m, 0.015, 0.001);
}

TEST(PathCheckDefaults, ThresholdIsTheToleranceLessTheNoiseMargin) {
  const PathCheckSettings s;
  EXPECT_DOUBLE_EQ(s.threshold_m(), s.normal_tolerance_m - s.noise_margin_m);
  EXPECT_NEAR(s.threshold_m(), 0.0105, 1e-12);
}

TEST(PathCheck, APathThreeMillimetresOffTheSkinIsNot) {
  const PathCheckResult r = check_path(stroke(0.003), sheet(), PathCheckSettings{});
  EXPECT_FALSE(r.flagged);
  EXPECT_EQ(r.n_over, 0);
  EXPECT_EQ(r.n_no_skin, 0);
  for (const double d : r.distance_m) EXPECT_NEAR(d, 0.003, 0.001);
}

TEST(PathCheck, OneBentPointIsEnough) {
  // The local miss of a bending back: the stroke fits but for one point 13 mm off along the
  // normal (just past the 12 mm bristles); the whole path's RMS distance would not show it.
  std::vector<PathPoint> path = stroke(0.0);
  path[7].position += 0.013 * path[7].normal;
  const PathCheckResult r = check_path(path, sheet(), PathCheckSettings{});
  EXPECT_TRUE(r.flagged);
  EXPECT_EQ(r.n_over, 1);
  EXPECT_GT(r.distance_m[7], PathCheckSettings{}.threshold_m());
  EXPECT_NEAR(r.max_m, 0.013, 0.001);
}

TEST(PathCheck, APointOverAHoleHasNoSkinAndIsNotADistance) {
  // A 24 mm hole (a dropout, a shadow) under the stroke's middle point (x = 0): its 10 mm
  // cylinder is empty, its neighbours' (10 mm away) keep the hole's rim.
  const PathCheckResult r = check_path(stroke(0.0), sheet(0.012), PathCheckSettings{});
  EXPECT_TRUE(std::isnan(r.distance_m[10]));
  EXPECT_EQ(r.n_no_skin, 1);
  EXPECT_NEAR(r.no_skin_share, 1.0 / 21.0, 1e-12);
  EXPECT_FALSE(r.flagged);  // one point hidden is no miss
  // A path that has left the observed skin (beyond the reach on every point) is flagged.
  const PathCheckResult off = check_path(stroke(0.05), sheet(), PathCheckSettings{});
  EXPECT_EQ(off.n_no_skin, 21);
  EXPECT_DOUBLE_EQ(off.no_skin_share, 1.0);
  EXPECT_TRUE(off.flagged);
  // And so is one over an empty back.
  EXPECT_TRUE(check_path(stroke(0.0), Cloud{}, PathCheckSettings{}).flagged);
  EXPECT_FALSE(check_path({}, sheet(), PathCheckSettings{}).flagged);
}

TEST(PathCheck, BadSettingsAreRefusedByName) {
  const auto message = [](void (*edit)(PathCheckSettings&)) {
    PathCheckSettings s;
    edit(s);
    try {
      check_path(stroke(0.0), sheet(), s);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message([](PathCheckSettings& s) { s.radius_m = 0.0; }).find("radius_m"),
            std::string::npos);
  EXPECT_NE(message([](PathCheckSettings& s) { s.reach_m = -1.0; }).find("reach_m"),
            std::string::npos);
  EXPECT_NE(message([](PathCheckSettings& s) { s.min_points = 2; }).find("min_points"),
            std::string::npos);
  EXPECT_NE(message([](PathCheckSettings& s) { s.noise_margin_m = 0.02; }).find("noise_margin_m"),
            std::string::npos);
  EXPECT_NE(
      message([](PathCheckSettings& s) { s.normal_tolerance_m = 0.0; }).find("normal_tolerance_m"),
      std::string::npos);
  EXPECT_NE(
      message([](PathCheckSettings& s) { s.max_no_skin_share = 1.5; }).find("max_no_skin_share"),
      std::string::npos);
}

}  // namespace
}  // namespace bathbench
