// Section 2.1 preprocessing on frames with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "algorithms/pipeline/preprocess.hpp"

namespace bathbench {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// An organized W x H frame of a plane z = depth with 2 mm pixel pitch, centred on the axis.
PointTable plane_frame(int W, int H, float depth, float pitch = 0.002f) {
  PointTable t;
  t.width = W;
  t.height = H;
  for (int r = 0; r < H; ++r)
    for (int c = 0; c < W; ++c) t.xyz.emplace_back((c - W / 2) * pitch, (r - H / 2) * pitch, depth);
  return t;
}

PreprocessSettings only_pass_through() {
  PreprocessSettings s;
  s.outlier_removal = false;
  s.seat_removal = false;
  return s;
}

TEST(Preprocess, PassThroughKeepsExactlyTheBoxInTheChairFrame) {
  PointTable f = plane_frame(50, 40, 1.0f);
  f.xyz[7] = Eigen::Vector3f(kNaN, kNaN, kNaN);
  // Chair frame: x_c = x_cam + 0.01, z_c = 1.2 - z_cam (a camera looking back along -Z).
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  T.translation() = Eigen::Vector3d(0.01, 0.0, 1.2);
  PreprocessSettings s = only_pass_through();
  s.x_min_m = -0.02;
  s.x_max_m = 0.03;
  s.z_min_m = 0.1;
  s.z_max_m = 0.3;  // z_c = 0.2 for every pixel: inside
  const PreprocessResult r = preprocess(f, nullptr, T, s);
  EXPECT_EQ(r.n_valid, 50 * 40 - 1);
  int expected = 0;
  for (int i = 0; i < static_cast<int>(f.size()); ++i) {
    if (!std::isfinite(f.xyz[i].x())) continue;
    const double xc = f.xyz[i].x() + 0.01;
    if (xc > -0.02 && xc < 0.03) ++expected;
  }
  EXPECT_EQ(r.n_pass, expected);
  for (int i : r.indices) {
    const double xc = f.xyz[i].x() + 0.01;
    EXPECT_GT(xc, -0.02);
    EXPECT_LT(xc, 0.03);
  }
  s.z_max_m = 0.15;  // now every pixel is outside in z
  EXPECT_EQ(preprocess(f, nullptr, T, s).n_pass, 0);
}

TEST(Preprocess, StatisticalFilterRemovesPlantedOutliers) {
  for (bool organized : {true, false}) {
    PointTable f = plane_frame(60, 60, 1.0f);
    std::mt19937_64 rng(7);
    std::normal_distribution<float> noise(0.0f, 0.0005f);
    for (auto& p : f.xyz) p.z() += noise(rng);
    const std::vector<int> planted = {61 * 10, 61 * 20 + 5, 1830, 2500, 3000};
    for (int i : planted) f.xyz[i].z() -= 0.15f;  // flying pixels 15 cm off the surface
    if (!organized) f.height = 1, f.width = static_cast<uint32_t>(f.xyz.size());
    PreprocessSettings s;
    s.seat_removal = false;
    s.z_max_m = 2.0;  // the plane is 1 m in front of the (identity) chair frame
    const PreprocessResult r = preprocess(f, nullptr, Eigen::Isometry3d::Identity(), s);
    std::vector<char> kept(f.size(), 0);
    for (int i : r.indices) kept[i] = 1;
    for (int i : planted) EXPECT_FALSE(kept[i]) << "planted outlier " << i << " kept";
    EXPECT_GE(r.n_inliers, 0.85 * (f.size() - planted.size())) << "organized=" << organized;
  }
}

TEST(Preprocess, SeatRemovalDeletesWhatTheEmptyChairCaptureHas) {
  PointTable bg = plane_frame(40, 30, 1.5f);
  for (int r = 0; r < 30; ++r) bg.xyz[r * 40 + 39] = Eigen::Vector3f(kNaN, kNaN, kNaN);
  PointTable f = bg;
  std::vector<int> body;
  for (int r = 5; r < 25; ++r)
    for (int c = 10; c < 39; ++c) {
      f.xyz[r * 40 + c] *= 1.0f / 1.5f;  // same ray, 1.0 m deep: in front of the background
      body.push_back(r * 40 + c);
    }
  f.xyz[3 * 40 + 39] = Eigen::Vector3f(0.0f, 0.0f, 2.0f);  // no background there: kept
  body.push_back(3 * 40 + 39);
  std::sort(body.begin(), body.end());
  PreprocessSettings s;
  s.outlier_removal = false;
  s.x_min_m = s.z_min_m = -10;
  s.x_max_m = s.z_max_m = 10;
  const PreprocessResult r = preprocess(f, &bg, Eigen::Isometry3d::Identity(), s);
  EXPECT_EQ(r.indices, body);

  // Unorganized fallback: the same by distance to the background points.
  PointTable fu = f, bgu = bg;
  fu.height = bgu.height = 1;
  fu.width = bgu.width = static_cast<uint32_t>(f.size());
  EXPECT_EQ(preprocess(fu, &bgu, Eigen::Isometry3d::Identity(), s).indices, body);
}

}  // namespace
}  // namespace bathbench
