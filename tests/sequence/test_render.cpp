// The camera model, rasterizer and depth noise: exact geometry, the noise formula, ground truth.
#include <gtest/gtest.h>

#include <cmath>

#include "datasets/sequence/camera_model.hpp"
#include "datasets/sequence/depth_sensor.hpp"
#include "datasets/sequence/rasterizer.hpp"
#include "sequence_test_support.hpp"

namespace bathbench {
namespace {

CameraIntrinsics d455() {
  return intrinsics_from_fov(CameraSettings{});
}

// A square facing the camera at depth z, half-size `half` [m].
Mesh wall(double z, double half) {
  Mesh m;
  const float h = float(half), zf = float(z);
  m.vertices = {{-h, -h, zf}, {h, -h, zf}, {h, h, zf}, {-h, h, zf}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

TEST(CameraModel, D455IntrinsicsAndPlacement) {
  const CameraIntrinsics k = d455();
  EXPECT_EQ(k.width, 848);
  EXPECT_EQ(k.height, 480);
  EXPECT_NEAR(k.fx, 424.0 / std::tan(43.5 * M_PI / 180.0), 1e-9);
  EXPECT_NEAR(k.fy, 240.0 / std::tan(29.0 * M_PI / 180.0), 1e-9);
  EXPECT_DOUBLE_EQ(k.cx, 423.5);
  CameraSettings c;
  c.pitch_down_deg = 0.0;
  const Eigen::Isometry3d T = chair_camera_pose(c, 0.15);
  // The camera stands 858.7 mm behind the back and 476 mm above the seat, looking along -Z.
  EXPECT_TRUE(T.translation().isApprox(Eigen::Vector3d(0.0, 0.476, 0.15 + 0.8587)));
  EXPECT_TRUE((T.linear() * Eigen::Vector3d::UnitZ()).isApprox(-Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE((T.linear() * Eigen::Vector3d::UnitY()).isApprox(-Eigen::Vector3d::UnitY()));
  EXPECT_TRUE((T.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-12);
  // Pitched down: the optical axis points below the horizon.
  const Eigen::Isometry3d T10 = chair_camera_pose(CameraSettings{}, 0.15);
  EXPECT_NEAR((T10.linear() * Eigen::Vector3d::UnitZ()).y(), -std::sin(10.0 * M_PI / 180.0), 1e-12);
}

TEST(Rasterizer, CoversTheViewWithExactPerspectiveCorrectBarycentrics) {
  // A slanted quad: depth varies across it, so affine interpolation would be visibly wrong.
  Mesh m;
  m.vertices = {{-3.0f, -2.0f, 0.6f}, {3.0f, -2.0f, 2.5f}, {3.0f, 2.0f, 2.5f}, {-3.0f, 2.0f, 0.6f}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  const CameraIntrinsics k = d455();
  const RasterImage img = rasterize(m, k);
  double worst_off_ray = 0.0;
  for (int y = 0; y < k.height; ++y) {
    for (int x = 0; x < k.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * k.width + x;
      ASSERT_GE(img.face[i], 0) << x << "," << y;
      const Eigen::Vector3d p = test::surface_point(m, img.face[i], img.u[i], img.v[i]);
      const Eigen::Vector3d ray((x - k.cx) / k.fx, (y - k.cy) / k.fy, 1.0);
      worst_off_ray = std::max(worst_off_ray, (p - ray * double(img.depth[i])).norm());
    }
  }
  EXPECT_LT(worst_off_ray, 2e-6);  // float storage of u, v, z over metres
}

TEST(Rasterizer, NearerTriangleWinsAndNearPlaneClips) {
  Mesh m = wall(2.0, 5.0);
  const Mesh front = wall(1.0, 0.1);
  for (const auto& t : front.triangles) m.triangles.push_back(t + Eigen::Vector3i::Constant(4));
  m.vertices.insert(m.vertices.end(), front.vertices.begin(), front.vertices.end());
  // A triangle crossing the camera plane: only its part in front may show.
  m.vertices.push_back({-0.05f, 0.3f, -1.0f});
  m.vertices.push_back({0.05f, 0.3f, -1.0f});
  m.vertices.push_back({0.0f, 0.3f, 1.5f});
  m.triangles.push_back({8, 9, 10});
  const CameraIntrinsics k = d455();
  const RasterImage img = rasterize(m, k);
  const std::size_t centre = static_cast<std::size_t>(240) * k.width + 424;
  EXPECT_GE(img.face[centre], 2);
  EXPECT_LE(img.face[centre], 3);
  EXPECT_NEAR(img.depth[centre], 1.0, 1e-6);
  const std::size_t corner = 5;
  EXPECT_LE(img.face[corner], 1);
  int clipped = 0;
  for (std::size_t i = 0; i < img.face.size(); ++i) clipped += img.face[i] == 4;
  EXPECT_GT(clipped, 0);
}

// Section 4 / issue 3: sigma_z = z^2 sigma_d / (f B); a flat patch at 0.86 m within 20%.
TEST(DepthSensor, FlatPatchNoiseMatchesTheStereoFormula) {
  const CameraIntrinsics k = d455();
  const double z0 = 0.86;
  const Mesh m = wall(z0, 3.0);
  const RasterImage img = rasterize(m, k);
  const DepthNoiseSettings noise;
  const PointTable cloud = simulate_depth_sensor(img, {kLabelNone, kLabelNone}, k, noise, 42);
  double sum = 0.0, sum2 = 0.0;
  int n = 0, missing = 0;
  for (int y = 140; y < 340; ++y) {
    for (int x = 324; x < 524; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * k.width + x;
      if (!std::isfinite(cloud.xyz[i].z())) {
        ++missing;
        continue;
      }
      const double dz = cloud.xyz[i].z() - z0;
      sum += dz;
      sum2 += dz * dz;
      ++n;
      // Depth steps of 1 mm.
      EXPECT_NEAR(cloud.xyz[i].z() * 1000.0, std::round(cloud.xyz[i].z() * 1000.0), 1e-3);
    }
  }
  const double mean = sum / n;
  const double sigma = std::sqrt(sum2 / n - mean * mean);
  const double formula = depth_sigma_m(z0, k, noise);
  EXPECT_NEAR(formula, z0 * z0 * 0.08 / (k.fx * 0.095), 1e-15);
  std::printf("flat patch at %.2f m: measured sigma %.3f mm, formula %.3f mm (%d px, %d dropped)\n",
              z0, sigma * 1e3, formula * 1e3, n, missing);
  EXPECT_NEAR(sigma / formula, 1.0, 0.2);
  EXPECT_NEAR(mean, 0.0, 0.1e-3);
  // Dropouts: about noise.dropout_share of the patch.
  EXPECT_NEAR(double(missing) / (n + missing), noise.dropout_share, 0.002);
}

TEST(DepthSensor, NoDepthNearerThanTheMinimumAndFlyingPixelsAtEdges) {
  const CameraIntrinsics k = d455();
  Mesh m = wall(3.0, 10.0);
  const Mesh near = wall(0.3, 0.05);  // nearer than 0.4 m: no depth
  const Mesh mid = wall(1.0, 0.3);    // an edge at 1 m against 3 m
  for (const Mesh* extra : {&near, &mid}) {
    const int base = static_cast<int>(m.vertices.size());
    m.vertices.insert(m.vertices.end(), extra->vertices.begin(), extra->vertices.end());
    for (const auto& t : extra->triangles)
      m.triangles.push_back(t + Eigen::Vector3i::Constant(base));
  }
  const RasterImage img = rasterize(m, k);
  const std::vector<int32_t> labels = {0, 0, kLabelBody, kLabelBody, kLabelSeat, kLabelSeat};
  const PointTable c = simulate_depth_sensor(img, labels, k, DepthNoiseSettings{}, 3);
  int flying = 0, near_depth = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!std::isfinite(c.xyz[i].z())) continue;
    near_depth += c.xyz[i].z() < 0.4f;
    if (c.face[i] < 0) {
      ++flying;
      EXPECT_EQ(c.label[i], kLabelNone);
      EXPECT_GE(c.xyz[i].z(), 0.4f);  // mixed between two surfaces (0.3, 1 or 3 m)
      EXPECT_LE(c.xyz[i].z(), 3.0f);
    } else {
      EXPECT_EQ(c.label[i], labels[static_cast<std::size_t>(c.face[i])]);
    }
  }
  EXPECT_EQ(near_depth, 0);
  // The 1 m square's outline has about 4 * 2 * 0.6 m * f / 1 m = 2 * 2100 edge pixels.
  EXPECT_GT(flying, 300);
  EXPECT_LT(flying, 2000);
}

// Ground truth is exact: the noiseless point at (face, u, v) on the frame's mesh lies on the
// measured point's ray, within the noise model along it.
TEST(SyntheticSequence, GroundTruthLiesWithinTheNoiseModel) {
  const auto seq = test::ellipsoid_sequence(test::source_path("tests/sequence/data/still.json"),
                                            {"camera.width=424", "camera.height=240"});
  const CameraIntrinsics& k = seq->info().camera;
  const DepthNoiseSettings& noise = seq->scenario().noise;
  for (int frame : {0, seq->info().frame_count - 1}) {
    const PointTable c = seq->frame(frame);
    const Mesh m = seq->mesh(frame);
    ASSERT_TRUE(c.has_ground_truth());
    int checked = 0, beyond4 = 0, back = 0;
    double worst_off_ray = 0.0;
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (!std::isfinite(c.xyz[i].z()) || c.face[i] < 0) continue;
      const Eigen::Vector3d gt = test::surface_point(m, c.face[i], c.u[i], c.v[i]);
      const Eigen::Vector3d p = c.xyz[i].cast<double>();
      const double sigma = depth_sigma_m(gt.z(), k, noise);
      const double dz = std::abs(p.z() - gt.z());
      EXPECT_LT(dz, 6.0 * sigma + 0.5e-3) << "pixel " << i;
      beyond4 += dz > 4.0 * sigma + 0.5e-3;
      worst_off_ray = std::max(worst_off_ray, (p - gt * (p.z() / gt.z())).norm());
      EXPECT_EQ(c.label[i], seq->triangle_labels()[static_cast<std::size_t>(c.face[i])]);
      back += c.label[i] == kLabelBack;
      ++checked;
    }
    EXPECT_LT(worst_off_ray, 2e-6);
    EXPECT_LE(beyond4, checked / 1000 + 1);  // P(|n| > 4 sigma) = 6e-5
    EXPECT_GT(back, 2000);
    EXPECT_GT(checked, 40000);
  }
}

TEST(SyntheticSequence, SceneHasChairRoomAndAnEmptyChairBackground) {
  const auto seq = test::ellipsoid_sequence(test::source_path("tests/sequence/data/still.json"));
  const PointTable c = seq->frame(0);
  std::map<int, int> labels;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (std::isfinite(c.xyz[i].z())) ++labels[c.label[i]];
  }
  EXPECT_GT(labels[kLabelNone], 500);
  EXPECT_GT(labels[kLabelSeat], 20);
  EXPECT_GT(labels[kLabelBack], 500);
  const std::optional<PointTable> bg = seq->background();
  ASSERT_TRUE(bg.has_value());
  int body = 0, seat = 0;
  for (std::size_t i = 0; i < bg->size(); ++i) {
    body += bg->label[i] == kLabelBack || bg->label[i] == kLabelBody;
    seat += bg->label[i] == kLabelSeat;
    if (bg->face[i] >= 0) {
      EXPECT_GE(bg->face[i], seq->body_triangle_count());
    }
  }
  EXPECT_EQ(body, 0);
  EXPECT_GT(seat, labels[kLabelSeat]);  // the body no longer hides the seat
}

}  // namespace
}  // namespace bathbench
