// Section 3.1 on a body drawn here with known landmarks: a torso whose outline has the hips,
// waist and shoulders at known places, a neck and head above it, and two arms hanging beside it
// (one of them swung behind the back, toward the camera).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "algorithms/pipeline/back_segmentation.hpp"
#include "algorithms/pipeline/regions.hpp"

namespace bathbench {
namespace {

constexpr double kX0 = 0.02;  // the body's centre line, off the chair's centre on purpose

// Half-width of the drawn body at height y (chair frame, y = 0 on the seat).
double half_width(double y) {
  if (y < 0.15) return 0.17;                             // hips
  if (y < 0.28) return 0.17 - 0.04 * (y - 0.15) / 0.13;  // to the waist (0.13)
  if (y < 0.50) return 0.13 + 0.06 * (y - 0.28) / 0.22;  // to the shoulders (0.19)
  if (y < 0.56) return 0.19 - 0.13 * (y - 0.50) / 0.06;  // trapezius slope
  if (y < 0.64) return 0.05;                             // neck
  if (y < 0.85) return 0.08;                             // head
  return -1.0;
}

enum Part { kTorso, kHead, kArm };

// The paper's region alone: the hull between y_hip and the shoulder line.
SegmentationSettings paper_region() {
  SegmentationSettings s;
  s.back_start_above_hip_m = 0.0;
  s.lateral_share = 1.0;
  s.min_facing = 0.0;
  return s;
}

struct Body {
  std::vector<Eigen::Vector3f> points;
  std::vector<Part> part;
};

Body draw_body(bool swing_arm_behind) {
  Body b;
  const double step = 0.003;
  for (double y = 0.0; y < 0.85; y += step)
    for (double dx = -0.2; dx <= 0.2; dx += step) {
      const double w = half_width(y);
      if (std::abs(dx) > w) continue;
      const double z = 0.20 - 1.5 * dx * dx;  // the back bulges toward the camera (+Z)
      b.points.emplace_back(kX0 + dx, y, z);
      b.part.push_back(y < 0.56 ? kTorso : kHead);
    }
  // Arms: 50 mm wide strips 30 mm outside the torso, from the shoulders down to the hips.
  for (int side : {-1, 1})
    for (double y = 0.12; y < 0.48; y += step)
      for (double a = 0.0; a <= 0.05; a += step) {
        double dx = side * (half_width(y) + 0.03 + a);
        double z = 0.12 - 20.0 * (a - 0.025) * (a - 0.025);
        if (swing_arm_behind && side > 0 && y < 0.35) {
          dx = side * (half_width(y) - 0.02 - a);  // over the back's edge, 60 mm nearer
          z = 0.20 - 1.5 * dx * dx + 0.06;
        }
        b.points.emplace_back(kX0 + dx, y, z);
        b.part.push_back(kArm);
      }
  return b;
}

TEST(BackSegmentation, FindsTheDrawnLandmarks) {
  const Body body = draw_body(false);
  const BackSegmentation seg = segment_back(body.points, paper_region());
  ASSERT_TRUE(seg.ok) << seg.status;
  const BackLandmarks& L = seg.landmarks;
  EXPECT_NEAR(L.y_hip, 0.0, 0.005);
  EXPECT_NEAR(L.hip_left.x(), kX0 - 0.17, 0.004);
  EXPECT_NEAR(L.hip_right.x(), kX0 + 0.17, 0.004);
  EXPECT_NEAR(L.y_waist, 0.28, 0.011);  // one slice
  EXPECT_NEAR(L.waist_width_m, 0.26, 0.01);
  // Shoulder line: highest slice with width >= 0.9 * 0.38 m, on the trapezius slope at 0.509 m.
  EXPECT_NEAR(L.y_shoulder, 0.509, 0.011);
  // The shoulder points are the torso's extremes on that line: on the drawn outline.
  EXPECT_NEAR(L.shoulder_left.y(), L.y_shoulder, 0.006);
  EXPECT_NEAR(L.shoulder_left.x(), kX0 - half_width(L.shoulder_left.y()), 0.004);
  EXPECT_NEAR(L.shoulder_right.x(), kX0 + half_width(L.shoulder_right.y()), 0.004);
  // Neck: width below 0.55 * waist width, i.e. half-width < 0.072 m, from y = 0.554 m.
  EXPECT_NEAR(L.y_neck, 0.554, 0.015);
  EXPECT_NEAR(L.x_centre, kX0, 0.003);  // Eq. (14) on a symmetric body
}

TEST(BackSegmentation, ArmsAndHeadAreNotBack) {
  for (bool behind : {false, true}) {
    const Body body = draw_body(behind);
    const BackSegmentation seg = segment_back(body.points, paper_region());
    ASSERT_TRUE(seg.ok) << seg.status;
    int arm_in_back = 0, head_in_back = 0, torso = 0, torso_in_back = 0;
    for (std::size_t i = 0; i < body.points.size(); ++i) {
      if (body.part[i] == kArm && seg.back[i]) ++arm_in_back;
      if (body.part[i] == kHead && seg.back[i]) ++head_in_back;
      if (body.part[i] == kTorso && body.points[i].y() <= seg.landmarks.y_shoulder) {
        ++torso;
        torso_in_back += seg.back[i];
      }
    }
    EXPECT_EQ(arm_in_back, 0) << "arm behind the back: " << behind;
    EXPECT_EQ(head_in_back, 0);
    // The hull (hips to shoulders) holds this outline whole.
    EXPECT_GT(torso_in_back, 0.97 * torso);
  }
}

TEST(BackSegmentation, RegionsSplitAtTheSpineAndWaistLines) {
  const Body body = draw_body(false);
  const BackSegmentation seg = segment_back(body.points, paper_region());
  ASSERT_TRUE(seg.ok);
  int count[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < body.points.size(); ++i) {
    if (!seg.back[i]) {
      EXPECT_EQ(seg.quadrant[i], -1);
      continue;
    }
    const int q = seg.quadrant[i];
    ++count[q];
    EXPECT_EQ((q & 1) != 0, body.points[i].x() >= seg.landmarks.x_centre);
    EXPECT_EQ((q & 2) != 0, body.points[i].y() < seg.landmarks.y_waist);
  }
  for (int q = 0; q < 4; ++q) EXPECT_GT(count[q], 1000) << "quadrant " << q;
  EXPECT_NEAR(static_cast<double>(count[0]) / count[1], 1.0, 0.05);  // left/right symmetric
  EXPECT_TRUE(region_contains(Region::kUpperLeft, 0));
  EXPECT_FALSE(region_contains(Region::kLower, 0));
  EXPECT_EQ(parse_region("lower-right"), Region::kLowerRight);
  EXPECT_THROW(parse_region("middle"), std::invalid_argument);
}

TEST(BackSegmentation, BathbenchTrimsButtocksAndFlanks) {
  const Body body = draw_body(false);
  const BackSegmentation seg = segment_back(body.points, SegmentationSettings{});
  ASSERT_TRUE(seg.ok) << seg.status;
  for (std::size_t i = 0; i < body.points.size(); ++i) {
    if (!seg.back[i]) continue;
    const double y = body.points[i].y();
    EXPECT_GE(y, seg.landmarks.y_hip + 0.10);
    // 0.85 of the torso's half-width in the point's 10 mm slice (its widest row): the
    // outline's widest point within 10 mm below y bounds it; the 3 mm grid is not symmetric
    // about kX0, which moves the slice centre by up to 1.5 mm (+2 mm).
    double widest = 0.0;
    for (double dy = 0.0; dy <= 0.01; dy += 0.001) widest = std::max(widest, half_width(y - dy));
    EXPECT_LE(std::abs(body.points[i].x() - kX0), 0.85 * widest + 0.002);
  }
}

TEST(BackSegmentation, TooFewPointsIsAStatusNotACrash) {
  const BackSegmentation seg = segment_back({Eigen::Vector3f(0, 0, 0)}, SegmentationSettings{});
  EXPECT_FALSE(seg.ok);
  EXPECT_FALSE(seg.status.empty());
}

}  // namespace
}  // namespace bathbench
