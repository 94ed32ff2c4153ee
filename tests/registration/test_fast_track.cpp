// fast_track v2 (issue 15 item 2): its inputs that once hung or crashed it give a result or a
// clear error (ctest's TIMEOUT catches a hang; no speed threshold here), and its keyframe model:
// a fresh pair sees no earlier call, a track registers onto the keyframe and does not drift.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "algorithms/registration/registry.hpp"
#include "datasets/patch/back_patch.hpp"
#include "datasets/sequence/synthetic_sequence.hpp"

namespace bathbench {
namespace {

Cloud patch_cloud(std::uint64_t seed, const Eigen::Isometry3d& T = Eigen::Isometry3d::Identity()) {
  Cloud c;
  c.points = sample_back_patch(BackPatchSettings{}, seed, T);
  return c;
}

// A slow sway about a tilted axis through the patch's centre: frame k is motion(k).
Eigen::Isometry3d motion(int k) {
  const Eigen::Vector3d centre = back_patch_centre(BackPatchSettings{});
  const double deg = 0.4 * k, mm = 1.0 * k;
  return Eigen::Translation3d(centre + Eigen::Vector3d(mm, -0.5 * mm, 0.3 * mm) * 1e-3) *
         Eigen::AngleAxisd(deg * M_PI / 180.0, Eigen::Vector3d(0.3, 1.0, 0.2).normalized()) *
         Eigen::Translation3d(-centre);
}

// Where the patch's centre lands, estimate against truth [mm].
double centre_error_mm(const Eigen::Isometry3d& estimate, const Eigen::Isometry3d& truth) {
  const Eigen::Vector3d c = back_patch_centre(BackPatchSettings{});
  return (estimate * c - truth * c).norm() * 1e3;
}

bool finite_rigid(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d R = T.linear();
  return T.matrix().allFinite() &&
         (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-6 &&
         std::abs(R.determinant() - 1.0) < 1e-6;
}

std::unique_ptr<Backend> fast_track(bool model = true) {
  auto b = make_backend("fast_track");
  b->settings().set("model", model ? "true" : "false");
  return b;
}

// The back points of frames of a synthetic posture (ground-truth label).
std::vector<Cloud> synthetic_backs(const std::vector<std::string>& overrides, int frames) {
  const auto seq = make_synthetic_sequence(
      std::string(BATHBENCH_SOURCE_DIR) + "/scenarios/postures/tilt.json", overrides);
  std::vector<Cloud> out;
  for (int i = 0; i < frames; ++i) {
    const PointTable t = seq->frame(i);
    Cloud c;
    c.sensor_origin = t.sensor_origin;
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (t.label[k] == kLabelBack && t.xyz[k].allFinite()) c.points.push_back(t.xyz[k]);
    }
    out.push_back(std::move(c));
  }
  return out;
}

std::string message_of(const std::function<void()>& call) {
  try {
    call();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no std::invalid_argument)";
}

// Quarter resolution (424 x 240: ~1 point per 10 mm cell) hung v1 in a hash that never grew;
// now a track over it returns a finite rigid step every frame, including the keyframe path.
TEST(FastTrackInputs, QuarterResolutionTrackReturns) {
  const auto backs = synthetic_backs({"subject=s1", "camera.width=424", "camera.height=240"}, 4);
  ASSERT_GT(backs[0].points.size(), 3000u);
  ASSERT_LT(backs[0].points.size(), 12000u);
  auto b = fast_track();
  Eigen::Isometry3d guess = Eigen::Isometry3d::Identity();
  for (int k = 1; k < 4; ++k) {
    const RegistrationResult r = b->align(backs[k - 1], backs[k], guess);
    EXPECT_TRUE(finite_rigid(r.T_target_source)) << "frame " << k << ": " << r.status;
    guess = r.T_target_source;
  }
}

// Sparse: every 40th point of the patch (500 points, one per voxel and cell).
TEST(FastTrackInputs, SparseCloudReturns) {
  Cloud a, b;
  const Cloud full_a = patch_cloud(1), full_b = patch_cloud(2, motion(1));
  for (std::size_t i = 0; i < full_a.points.size(); i += 40) a.points.push_back(full_a.points[i]);
  for (std::size_t i = 0; i < full_b.points.size(); i += 40) b.points.push_back(full_b.points[i]);
  const RegistrationResult r = fast_track()->align(a, b, motion(1));
  EXPECT_TRUE(finite_rigid(r.T_target_source)) << r.status;
}

// Millimetres by mistake, as source and as target: a clear error naming the cloud.
TEST(FastTrackInputs, MillimetreCloudsAreAClearError) {
  Cloud mm = patch_cloud(1);
  for (auto& p : mm.points) p *= 1000.0f;
  const std::string as_source =
      message_of([&] { fast_track()->align(mm, patch_cloud(2), Eigen::Isometry3d::Identity()); });
  EXPECT_NE(as_source.find("source cloud"), std::string::npos) << as_source;
  EXPECT_NE(as_source.find("units?"), std::string::npos) << as_source;
  const std::string as_target =
      message_of([&] { fast_track()->align(patch_cloud(2), mm, Eigen::Isometry3d::Identity()); });
  EXPECT_NE(as_target.find("target cloud"), std::string::npos) << as_target;
}

// 200 m from the origin (inside the guard's 1 km, float spacing 15 um): as accurate as at the
// origin (not the same bits: the voxel grid cuts the patch elsewhere); 7 km (v1's segfault): a
// clear error.
TEST(FastTrackInputs, FarFromOriginGivesTheSameAnswerOrAClearError) {
  const Eigen::Isometry3d truth = motion(3);
  const Eigen::Isometry3d guess = motion(2);
  const RegistrationResult here = fast_track()->align(patch_cloud(1), patch_cloud(2, truth), guess);
  const Eigen::Translation3d far(200.0, -50.0, 0.0);
  const Cloud a = patch_cloud(1, Eigen::Isometry3d(far)), b = patch_cloud(2, far * truth);
  const Eigen::Isometry3d far_guess = far * guess * far.inverse();
  const RegistrationResult there = fast_track()->align(a, b, far_guess);
  ASSERT_TRUE(finite_rigid(there.T_target_source)) << there.status;
  EXPECT_EQ(there.status, "ok");
  const Eigen::Isometry3d back = far.inverse() * there.T_target_source * far;
  EXPECT_LT(centre_error_mm(back, truth), 0.5);
  EXPECT_LT(centre_error_mm(here.T_target_source, truth), 0.5);
  const Eigen::Translation3d km(7000.0, 0.0, 0.0);
  const std::string msg = message_of([&] {
    fast_track()->align(patch_cloud(1, Eigen::Isometry3d(km)), patch_cloud(2, km * truth),
                        Eigen::Isometry3d::Identity());
  });
  EXPECT_NE(msg.find("from the origin"), std::string::npos) << msg;
}

// A single point and an empty cloud, fresh and in the middle of a track: a clear error, and
// the track after it starts afresh (nothing half-updated in the model).
TEST(FastTrackInputs, SinglePointAndEmptyAreAClearErrorAndLeaveTheModelSound) {
  const Cloud one{{Eigen::Vector3f(0.0f, 0.0f, 0.86f)}};
  const Cloud none;
  auto b = fast_track();
  const Cloud f0 = patch_cloud(10, motion(0)), f1 = patch_cloud(11, motion(1)),
              f2 = patch_cloud(12, motion(2));
  b->align(f0, f1, Eigen::Isometry3d::Identity());
  for (const Cloud* bad : {&one, &none}) {
    const std::string as_target = message_of([&] { b->align(f1, *bad, motion(1)); });
    EXPECT_NE(as_target.find("target cloud has"), std::string::npos) << as_target;
    const std::string as_source = message_of([&] { b->align(*bad, f1, motion(1)); });
    EXPECT_NE(as_source.find("source cloud has"), std::string::npos) << as_source;
  }
  // f1 is still the last good target: the track goes on, as a fresh backend's would.
  auto fresh = fast_track();
  fresh->align(f0, f1, Eigen::Isometry3d::Identity());
  const auto r = b->align(f1, f2, motion(1) * motion(0).inverse());
  const auto q = fresh->align(f1, f2, motion(1) * motion(0).inverse());
  EXPECT_TRUE(r.T_target_source.isApprox(q.T_target_source, 0.0)) << r.status;
}

// A fresh call (its source not a target given before) is v1's pair registration bit for bit,
// whatever came before it: model=false, a repeat, and a call after a track all agree.
TEST(FastTrackModel, AFreshPairSeesNoEarlierCall) {
  const Cloud s = patch_cloud(1), t = patch_cloud(2, motion(5));
  const auto alone = fast_track(false)->align(s, t, Eigen::Isometry3d::Identity());
  auto b = fast_track();
  const auto first = b->align(s, t, Eigen::Isometry3d::Identity());
  const auto again = b->align(s, t, Eigen::Isometry3d::Identity());
  b->align(t, patch_cloud(3, motion(6)), motion(1));  // a continued call in between
  const auto after = b->align(s, t, Eigen::Isometry3d::Identity());
  for (const auto* r : {&first, &again, &after}) {
    EXPECT_TRUE(r->T_target_source.isApprox(alone.T_target_source, 0.0));
    EXPECT_EQ(r->fitness_m, alone.fitness_m);
  }
  EXPECT_LT(centre_error_mm(alone.T_target_source, motion(5)), 0.5);
}

// The track protocol's chain (frame k-1 onto k, guess = the last step, T_k0 = step * T_k-1,0)
// over 40 frames of a rigidly moving patch, each with its own noise: with the model every
// frame's chained pose stays within 1.5 mm at the centre (one registration's error, mostly a
// slide along the smooth surface), and the last 10 frames are on average under half the error
// of model=false's frame-to-frame chain, whose errors add up (v1: 4.5 mm at frame 40).
TEST(FastTrackModel, ATrackDoesNotDrift) {
  auto run = [](bool model) {
    auto b = fast_track(model);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity(), step = Eigen::Isometry3d::Identity();
    Cloud previous = patch_cloud(100, motion(0));
    std::vector<double> errors;
    for (int k = 1; k <= 40; ++k) {
      const Cloud next = patch_cloud(100 + k, motion(k));
      const RegistrationResult r = b->align(previous, next, step);
      EXPECT_EQ(r.status, "ok") << "frame " << k;
      step = r.T_target_source;
      T = step * T;
      errors.push_back(centre_error_mm(T, motion(k)));
      previous = next;
    }
    return errors;
  };
  const std::vector<double> with_model = run(true), chained = run(false);
  for (std::size_t k = 0; k < with_model.size(); ++k) {
    EXPECT_LT(with_model[k], 1.5) << "frame " << k + 1;
  }
  const auto mean_of_last_10 = [](const std::vector<double>& v) {
    double sum = 0.0;
    for (std::size_t k = v.size() - 10; k < v.size(); ++k) sum += v[k];
    return sum / 10.0;
  };
  EXPECT_LT(mean_of_last_10(with_model), 0.5 * mean_of_last_10(chained));
}

// Same calls, same answers, byte for byte (two backends fed one track).
TEST(FastTrackModel, Deterministic) {
  auto a = fast_track(), b = fast_track();
  Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
  Cloud previous = patch_cloud(200);
  for (int k = 1; k <= 6; ++k) {
    const Cloud next = patch_cloud(200 + k, motion(3 * k));
    const auto ra = a->align(previous, next, step), rb = b->align(previous, next, step);
    ASSERT_TRUE(ra.T_target_source.isApprox(rb.T_target_source, 0.0)) << "frame " << k;
    EXPECT_EQ(ra.fitness_m, rb.fitness_m);
    step = ra.T_target_source;
    previous = next;
  }
}

}  // namespace
}  // namespace bathbench
