// Ground-truth correspondences under known motion, and per-frame determinism.
#include <gtest/gtest.h>

#include "sequence_test_support.hpp"

namespace bathbench {
namespace {

// Every ground-truth point of the first frame, moved to the last frame through (face, u, v),
// checked against `expected` (camera frame to camera frame).
void check_correspondences(const SyntheticSequence& seq, const Eigen::Isometry3d& expected,
                           double tolerance_m) {
  const int last = seq.info().frame_count - 1;
  const PointTable c0 = seq.frame(0);
  const Mesh m0 = seq.mesh(0);
  const Mesh m1 = seq.mesh(last);
  ASSERT_EQ(m0.triangles.size(), m1.triangles.size());
  int checked = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < c0.size(); ++i) {
    if (c0.face[i] < 0 || c0.face[i] >= seq.body_triangle_count()) continue;
    const Eigen::Vector3d p0 = test::surface_point(m0, c0.face[i], c0.u[i], c0.v[i]);
    const Eigen::Vector3d p1 = test::surface_point(m1, c0.face[i], c0.u[i], c0.v[i]);
    worst = std::max(worst, (p1 - expected * p0).norm());
    ++checked;
  }
  EXPECT_GT(checked, 1500);  // the 212 x 120 test camera sees about 1900 body pixels
  EXPECT_LT(worst, tolerance_m);
}

TEST(Motion, RigidScenarioMovesEveryGroundTruthPointByThatMotion) {
  const auto seq = test::ellipsoid_sequence(test::source_path("tests/sequence/data/rigid.json"));
  const Scenario& s = seq->scenario();
  const Eigen::Isometry3d M = rigid_motion_at(s, s.duration_s);  // chair frame
  EXPECT_NEAR(Eigen::AngleAxisd(M.linear()).angle(), 8.0 * M_PI / 180.0, 1e-12);
  EXPECT_TRUE(M.translation().isApprox(Eigen::Vector3d(0.020, -0.010, 0.015)));
  const Eigen::Isometry3d& T = seq->info().T_chair_camera;
  check_correspondences(*seq, T.inverse() * M * T, 2e-6);
  // Halfway the motion is half done (cosine easing).
  EXPECT_NEAR(Eigen::AngleAxisd(rigid_motion_at(s, s.duration_s / 2).linear()).angle(),
              4.0 * M_PI / 180.0, 1e-12);
}

TEST(Motion, ZeroMotionMapsPointsToThemselves) {
  const auto seq = test::ellipsoid_sequence(test::source_path("tests/sequence/data/still.json"));
  check_correspondences(*seq, Eigen::Isometry3d::Identity(), 1e-9);
  // The measured clouds still differ: the noise is drawn per frame.
  EXPECT_FALSE(test::same_cloud(seq->frame(0), seq->frame(1)));
}

TEST(Motion, FrameIsTheSameWhetherOrNotOthersWereGenerated) {
  const std::string path = test::source_path("tests/sequence/data/rigid.json");
  const auto a = test::ellipsoid_sequence(path);
  const auto b = test::ellipsoid_sequence(path);
  const PointTable direct = a->frame(3);
  for (int i = 0; i < 4; ++i) (void)b->frame(i);
  (void)b->background();
  EXPECT_TRUE(test::same_cloud(direct, b->frame(3)));
  EXPECT_TRUE(test::same_cloud(a->frame(2), b->frame(2)));
  // Another seed gives other noise.
  const auto c = test::ellipsoid_sequence(path, {"seed=12"});
  EXPECT_FALSE(test::same_cloud(direct, c->frame(3)));
  EXPECT_THROW((void)a->frame(a->info().frame_count), std::out_of_range);
  EXPECT_THROW((void)a->frame(-1), std::out_of_range);
}

}  // namespace
}  // namespace bathbench
