// Path error (normal / tangential split, tolerance share) and segmentation scores, checked
// against hand-computed cases.
#include <gtest/gtest.h>

#include "algorithms/pipeline/path_error.hpp"
#include "algorithms/pipeline/segmentation_metrics.hpp"

namespace bathbench {
namespace {

// A 0.4 m square in the plane z = 1 (normal along Z), two triangles.
Mesh square(const Eigen::Vector3f& shift = Eigen::Vector3f::Zero()) {
  Mesh m;
  m.vertices = {{-0.2f, -0.2f, 1.0f}, {0.2f, -0.2f, 1.0f}, {0.2f, 0.2f, 1.0f}, {-0.2f, 0.2f, 1.0f}};
  for (auto& v : m.vertices) v += shift;
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

TEST(PathError, AnchorsAreClosestSurfacePoints) {
  const Mesh m = square();
  const std::vector<Eigen::Vector3d> q = {{0.05, 0.1, 1.003}, {-0.1, -0.15, 0.99}, {0.0, 0.0, 1.2}};
  const std::vector<SurfaceAnchor> a = anchor_on_mesh(m, q, 0.05);
  ASSERT_EQ(a.size(), 3u);
  EXPECT_NEAR((surface_point(m, a[0]) - Eigen::Vector3d(0.05, 0.1, 1.0)).norm(), 0.0, 1e-6);
  EXPECT_NEAR(a[0].distance_m, 0.003, 1e-6);
  EXPECT_NEAR((surface_point(m, a[1]) - Eigen::Vector3d(-0.1, -0.15, 1.0)).norm(), 0.0, 1e-6);
  EXPECT_EQ(a[2].face, -1);  // 200 mm away: not anchored
}

TEST(PathError, SplitsAlongTheSkinNormal) {
  const Mesh m0 = square();
  const std::vector<Eigen::Vector3d> p0 = {{0.0, 0.0, 1.0}, {0.1, 0.1, 1.0}, {0.0, 0.0, 1.5}};
  const std::vector<SurfaceAnchor> a = anchor_on_mesh(m0, p0, 0.05);
  // The body moved 20 mm sideways and 5 mm along the normal; the path stayed where it was.
  const Mesh m1 = square(Eigen::Vector3f(0.02f, 0.0f, 0.005f));
  PathErrorSettings s;
  const PathError e = path_error(p0, a, m1, s);
  EXPECT_EQ(e.n_points, 2);
  EXPECT_EQ(e.n_unanchored, 1);
  EXPECT_NEAR(e.normal_max_m, 0.005, 1e-6);
  EXPECT_NEAR(e.tangential_max_m, 0.02, 1e-6);
  EXPECT_NEAR(e.rmse_m, std::sqrt(0.02 * 0.02 + 0.005 * 0.005), 1e-6);
  EXPECT_DOUBLE_EQ(e.within_share, 1.0);
  // 15 mm along the normal is outside the 12 mm bristles.
  const PathError far = path_error(p0, a, square(Eigen::Vector3f(0.0f, 0.0f, 0.015f)), s);
  EXPECT_EQ(far.n_within, 0);
  const PathError pooled = pool_path_errors({e, far});
  EXPECT_EQ(pooled.n_points, 4);
  EXPECT_DOUBLE_EQ(pooled.within_share, 0.5);
  EXPECT_NEAR(pooled.normal_max_m, 0.015, 1e-6);
}

TEST(SegmentationScore, CountsAgainstTheBackLabel) {
  const std::vector<int32_t> labels = {0, 2, 2, 2, 3, 1, 2, 0};
  const SegmentationScore s = score_segmentation(labels, {1, 2, 4, 7});
  EXPECT_EQ(s.true_positive, 2);
  EXPECT_EQ(s.false_positive, 2);
  EXPECT_EQ(s.false_negative, 2);
  EXPECT_DOUBLE_EQ(s.precision, 0.5);
  EXPECT_DOUBLE_EQ(s.recall, 0.5);
  EXPECT_DOUBLE_EQ(s.iou, 2.0 / 6.0);
  EXPECT_THROW(score_segmentation(labels, {8}), std::invalid_argument);
  const SegmentationScore p = pool_segmentation({s, score_segmentation(labels, {1, 2, 3, 6})});
  EXPECT_DOUBLE_EQ(p.recall, 6.0 / 8.0);
}

}  // namespace
}  // namespace bathbench
