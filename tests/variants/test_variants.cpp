// The variant backends of issue 8 on the back-like patch with a known 8°/30 mm motion (the set-up
// of tests/registration/test_backends.cpp): global methods from the identity, local methods from
// a guess 2°/5 mm off, fast_track within 0.5 mm of the truth, same input → same bytes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "algorithms/registration/regional.hpp"
#include "algorithms/registration/registry.hpp"
#include "datasets/patch/back_patch.hpp"

namespace bathbench {
namespace {

Eigen::Isometry3d known_motion(double rotation_deg, double translation_m) {
  const Eigen::Vector3d centre = back_patch_centre(BackPatchSettings{});
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, 1.0, 0.2).normalized();
  const Eigen::Vector3d shift = Eigen::Vector3d(1.0, -0.5, 0.3).normalized() * translation_m;
  return Eigen::Translation3d(centre + shift) *
         Eigen::AngleAxisd(rotation_deg * M_PI / 180.0, axis) * Eigen::Translation3d(-centre);
}

// The truth perturbed by 2° about x through the centre and 5 mm along x.
Eigen::Isometry3d near_guess(const Eigen::Isometry3d& truth) {
  const Eigen::Vector3d centre = back_patch_centre(BackPatchSettings{});
  return truth * Eigen::Translation3d(centre + Eigen::Vector3d(0.005, 0.0, 0.0)) *
         Eigen::AngleAxisd(2.0 * M_PI / 180.0, Eigen::Vector3d::UnitX()) *
         Eigen::Translation3d(-centre);
}

Cloud patch_cloud(std::uint64_t seed, const Eigen::Isometry3d& T) {
  Cloud cloud;
  cloud.points = sample_back_patch(BackPatchSettings{}, seed, T);
  return cloud;
}

struct Error {
  double rotation_deg;
  double centre_mm;  ///< where the patch's centre lands, estimate vs truth
  double rmse_mm;    ///< over the noiseless patch surface (a 21 x 21 grid), estimate vs truth
};

Error error_of(const Eigen::Isometry3d& estimate, const Eigen::Isometry3d& truth) {
  const BackPatchSettings s;
  const Eigen::Isometry3d delta = truth.inverse() * estimate;
  const Eigen::Vector3d centre = back_patch_centre(s);
  double sum = 0.0;
  int n = 0;
  for (int i = 0; i <= 20; ++i) {
    for (int j = 0; j <= 20; ++j) {
      const Eigen::Vector3d p =
          back_patch_point(s, (i / 20.0 - 0.5) * s.width_m, (j / 20.0 - 0.5) * s.height_m);
      sum += (estimate * p - truth * p).squaredNorm();
      ++n;
    }
  }
  return {Eigen::AngleAxisd(delta.linear()).angle() * 180.0 / M_PI,
          (estimate * centre - truth * centre).norm() * 1e3, std::sqrt(sum / n) * 1e3};
}

struct Case {
  std::string backend;
  bool from_identity;  ///< global methods start at the identity, local ones at near_guess
  double max_rotation_deg;
  double max_rmse_mm;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.backend;
}

class Variant : public ::testing::TestWithParam<Case> {};

TEST_P(Variant, RecoversTheKnownMotion) {
  const Case& c = GetParam();
  const Eigen::Isometry3d truth = known_motion(8.0, 0.030);
  const Cloud source = patch_cloud(11, Eigen::Isometry3d::Identity());
  const Cloud target = patch_cloud(22, truth);
  const Eigen::Isometry3d guess =
      c.from_identity ? Eigen::Isometry3d::Identity() : near_guess(truth);
  auto backend = make_backend(c.backend);
  const auto result = backend->align(source, target, guess);
  ASSERT_TRUE(result.converged) << result.status;
  EXPECT_EQ(result.status, "ok");
  const Error e = error_of(result.T_target_source, truth);
  std::printf(
      "[ %s ] from %s: rotation %.4f deg, centre %.3f mm, rmse %.3f mm, %d iterations, "
      "fitness %.3f mm, %.4f s\n",
      c.backend.c_str(), c.from_identity ? "identity" : "2deg/5mm", e.rotation_deg, e.centre_mm,
      e.rmse_mm, result.iterations, result.fitness_m * 1e3, result.stages.total_s);
  EXPECT_LT(e.rotation_deg, c.max_rotation_deg);
  EXPECT_LT(e.rmse_mm, c.max_rmse_mm);
  const auto& st = result.stages;
  EXPECT_LE(
      st.downsample_s + st.normals_s + st.keypoints_s + st.features_s + st.coarse_s + st.fine_s,
      st.total_s + 1e-9);

  // Forward and inverse agree.
  const Eigen::Isometry3d inverse_guess =
      c.from_identity ? Eigen::Isometry3d::Identity() : guess.inverse();
  const auto inverse = make_backend(c.backend)->align(target, source, inverse_guess);
  ASSERT_TRUE(inverse.converged) << inverse.status;
  const Error round =
      error_of(inverse.T_target_source * result.T_target_source, Eigen::Isometry3d::Identity());
  EXPECT_LT(round.rotation_deg, 2.0 * c.max_rotation_deg);
  EXPECT_LT(round.rmse_mm, 2.0 * c.max_rmse_mm);
}

TEST_P(Variant, SameInputSameBytes) {
  const Case& c = GetParam();
  const Eigen::Isometry3d truth = known_motion(8.0, 0.030);
  const Cloud source = patch_cloud(5, Eigen::Isometry3d::Identity());
  const Cloud target = patch_cloud(6, truth);
  const Eigen::Isometry3d guess =
      c.from_identity ? Eigen::Isometry3d::Identity() : near_guess(truth);
  const auto a = make_backend(c.backend)->align(source, target, guess);
  const auto b = make_backend(c.backend)->align(source, target, guess);
  EXPECT_EQ(0, std::memcmp(a.T_target_source.matrix().data(), b.T_target_source.matrix().data(),
                           sizeof(double) * 16));
}

TEST_P(Variant, BadInputThrows) {
  const Case& c = GetParam();
  const Cloud patch = patch_cloud(1, Eigen::Isometry3d::Identity());
  auto backend = make_backend(c.backend);
  EXPECT_THROW(backend->align(Cloud{}, patch, Eigen::Isometry3d::Identity()),
               std::invalid_argument);
  Cloud nan_cloud;
  nan_cloud.points.assign(1000, Eigen::Vector3f::Constant(std::nanf("")));
  EXPECT_THROW(backend->align(patch, nan_cloud, Eigen::Isometry3d::Identity()),
               std::invalid_argument);
  EXPECT_THROW(backend->settings().set_assignment("no_such_key=1"), std::invalid_argument);
  for (const auto& s : backend->settings().all()) EXPECT_FALSE(s.doc.empty()) << s.name;
}

INSTANTIATE_TEST_SUITE_P(
    Backends, Variant,
    ::testing::Values(Case{"fast_track", true, 0.1, 0.5}, Case{"fast_track", false, 0.1, 0.5},
                      Case{"regional", false, 0.1, 0.5}, Case{"pcl_p2plane", false, 0.2, 1.0},
                      Case{"pcl_gicp", false, 0.5, 3.0}, Case{"pcl_ndt", false, 0.5, 3.0},
                      Case{"o3d_p2plane", false, 0.2, 1.0}, Case{"o3d_ransac_icp", true, 0.2, 1.0},
                      Case{"o3d_fgr_icp", true, 0.2, 1.0}),
    [](const ::testing::TestParamInfo<Case>& param_info) {
      return param_info.param.backend + (param_info.param.from_identity ? "_identity" : "_near");
    });

TEST(FastTrack, SkipsTheCoarseStageFromAGoodWarmStartOnly) {
  const Eigen::Isometry3d truth = known_motion(0.5, 0.002);  // one frame of motion
  const Cloud source = patch_cloud(51, Eigen::Isometry3d::Identity());
  const Cloud target = patch_cloud(52, truth);
  auto backend = make_backend("fast_track");
  const auto warm = backend->align(source, target, near_guess(known_motion(0.5, 0.0)));
  ASSERT_TRUE(warm.converged) << warm.status;
  EXPECT_EQ(warm.stages.coarse_s, 0.0);
  EXPECT_LT(error_of(warm.T_target_source, truth).rmse_mm, 0.5);
  const auto cold = backend->align(source, target, Eigen::Isometry3d::Identity());
  ASSERT_TRUE(cold.converged) << cold.status;
  EXPECT_GT(cold.stages.coarse_s, 0.0);
  EXPECT_LT(error_of(cold.T_target_source, truth).rmse_mm, 0.5);
  backend->settings().set("track_skip_coarse", "false");
  const auto forced = backend->align(source, target, near_guess(known_motion(0.5, 0.0)));
  EXPECT_GT(forced.stages.coarse_s, 0.0);
}

// A bend: each point turns about the x axis through the patch's centre by an angle growing with
// its height (±bend_deg at the top and bottom edges), then the rigid motion.
Eigen::Vector3d bent(const Eigen::Vector3d& p, double bend_deg, const Eigen::Isometry3d& rigid) {
  const BackPatchSettings s;
  const Eigen::Vector3d centre = back_patch_centre(s);
  const double angle = bend_deg * M_PI / 180.0 * (p.y() - centre.y()) / (0.5 * s.height_m);
  return rigid * (centre + Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()) * (p - centre));
}

TEST(Regional, MovesPointsByTheLocalMotionBetterThanTheRigidEstimate) {
  const BackPatchSettings s;
  const Eigen::Isometry3d rigid = known_motion(2.0, 0.005);
  const double bend_deg = 2.0;
  Cloud source = patch_cloud(41, Eigen::Isometry3d::Identity());
  Cloud target = patch_cloud(42, Eigen::Isometry3d::Identity());
  for (auto& p : target.points) p = bent(p.cast<double>(), bend_deg, rigid).cast<float>();
  auto backend = make_backend("regional");
  const LocalMotion* local = local_motion_of(*backend);
  ASSERT_NE(local, nullptr);
  EXPECT_EQ(local_motion_of(*make_backend("fast_track")), nullptr);
  const Eigen::Vector3d probe = back_patch_centre(s);
  EXPECT_LT((local->move(probe) - probe).norm(), 1e-12);  // identity before any align()
  const auto result = backend->align(source, target, rigid);
  ASSERT_TRUE(result.converged) << result.status;
  // The error along the bent surface's normal (what keeps a brush on the skin); the tangential
  // part of a bend is not observable from surface shape alone.
  double rigid_sum = 0.0, local_sum = 0.0;
  int n = 0;
  for (int i = 1; i < 20; ++i) {
    for (int j = 1; j < 20; ++j) {
      const double x = (i / 20.0 - 0.5) * s.width_m, y = (j / 20.0 - 0.5) * s.height_m, h = 1e-4;
      const Eigen::Vector3d p = back_patch_point(s, x, y);
      const Eigen::Vector3d truth = bent(p, bend_deg, rigid);
      const Eigen::Vector3d du = bent(back_patch_point(s, x + h, y), bend_deg, rigid) -
                                 bent(back_patch_point(s, x - h, y), bend_deg, rigid);
      const Eigen::Vector3d dv = bent(back_patch_point(s, x, y + h), bend_deg, rigid) -
                                 bent(back_patch_point(s, x, y - h), bend_deg, rigid);
      const Eigen::Vector3d normal = du.cross(dv).normalized();
      rigid_sum += std::pow(normal.dot(result.T_target_source * p - truth), 2);
      local_sum += std::pow(normal.dot(local->move(p) - truth), 2);
      ++n;
    }
  }
  const double rigid_mm = std::sqrt(rigid_sum / n) * 1e3, local_mm = std::sqrt(local_sum / n) * 1e3;
  std::printf("[ regional ] bent patch, normal error: rigid %.3f mm, local %.3f mm\n", rigid_mm,
              local_mm);
  EXPECT_LT(local_mm, 0.7 * rigid_mm);

  // On a rigid motion the local motion stays with the rigid truth.
  const Eigen::Isometry3d truth = known_motion(8.0, 0.030);
  const auto rigid_result = backend->align(patch_cloud(11, Eigen::Isometry3d::Identity()),
                                           patch_cloud(22, truth), near_guess(truth));
  ASSERT_TRUE(rigid_result.converged) << rigid_result.status;
  double sum = 0.0;
  for (int i = 0; i <= 20; ++i) {
    const Eigen::Vector3d p = back_patch_point(s, (i / 20.0 - 0.5) * s.width_m, 0.1);
    sum += (local->move(p) - truth * p).squaredNorm();
  }
  EXPECT_LT(std::sqrt(sum / 21) * 1e3, 0.7);
}

}  // namespace
}  // namespace bathbench
