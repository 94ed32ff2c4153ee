// Issue 19: the non-rigid backend `nonrigid_graph` on the back-like patch (a curved 40 x 50 cm
// sheet with a spine groove and shoulder-blade bumps): a known smooth bend is recovered by its
// local motion far better than by any rigid transform, the identity stays the identity, bad input
// is refused with a clear message in a child process with a hang timeout, and the same input
// gives the same bits.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <string>

#include "algorithms/registration/regional.hpp"
#include "algorithms/registration/registry.hpp"
#include "datasets/patch/back_patch.hpp"

namespace bathbench {
namespace {

const BackPatchSettings kPatch;

// A smooth bend: the patch turns about the x axis through its centre by an angle growing with
// height (±bend_deg at the top and bottom edges: ±15 mm at 3.4°), bulges toward the camera by a
// sideways bow (bow_m at the centre column, 0 at the side edges), then moves rigidly.
Eigen::Vector3d bent(const Eigen::Vector3d& p, const Eigen::Isometry3d& rigid,
                     double amount = 1.0) {
  const double kBendDeg = 3.4 * amount, kBowM = 0.006 * amount;
  const Eigen::Vector3d centre = back_patch_centre(kPatch);
  const double angle = kBendDeg * M_PI / 180.0 * (p.y() - centre.y()) / (0.5 * kPatch.height_m);
  const double u = (p.x() - centre.x()) / (0.5 * kPatch.width_m);
  const Eigen::Vector3d bow(0.0, 0.0, -kBowM * std::cos(0.5 * M_PI * std::clamp(u, -1.0, 1.0)));
  return rigid * (centre + Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()) * (p - centre) + bow);
}

Eigen::Isometry3d small_motion() {
  const Eigen::Vector3d centre = back_patch_centre(kPatch);
  return Eigen::Translation3d(centre + Eigen::Vector3d(0.004, -0.003, 0.002)) *
         Eigen::AngleAxisd(1.5 * M_PI / 180.0, Eigen::Vector3d(0.3, 1.0, 0.2).normalized()) *
         Eigen::Translation3d(-centre);
}

// The patch is sampled sparser than a D455 back (20k points over 0.2 m^2: a 6 mm cell, the
// default, holds ~4 points, fewer than a plane needs), so its target planes take 15 mm cells.
std::unique_ptr<Backend> nonrigid() {
  auto backend = make_backend("nonrigid_graph");
  backend->settings().set("cell_m", "0.015");
  return backend;
}

Cloud patch_cloud(std::uint64_t seed) {
  Cloud cloud;
  cloud.points = sample_back_patch(kPatch, seed);
  return cloud;
}

// The noiseless surface on an inner 19 x 19 grid (the outer 1/20 left out: the sampled patch's
// edge, where the target has no points beyond).
std::vector<Eigen::Vector3d> grid() {
  std::vector<Eigen::Vector3d> out;
  for (int i = 1; i < 20; ++i) {
    for (int j = 1; j < 20; ++j) {
      out.push_back(back_patch_point(kPatch, (i / 20.0 - 0.5) * kPatch.width_m,
                                     (j / 20.0 - 0.5) * kPatch.height_m));
    }
  }
  return out;
}

struct BendFrames {
  Cloud source, half, more, full;  // the patch; moved and bent by 1/2, 3/4 and all of the bend
};

BendFrames bend_frames() {
  BendFrames f;
  f.source = patch_cloud(41);
  f.half = patch_cloud(43);
  f.more = patch_cloud(45);
  f.full = patch_cloud(44);
  for (auto& p : f.half.points) p = bent(p.cast<double>(), small_motion(), 0.5).cast<float>();
  for (auto& p : f.more.points) p = bent(p.cast<double>(), small_motion(), 0.75).cast<float>();
  for (auto& p : f.full.points) p = bent(p.cast<double>(), small_motion()).cast<float>();
  return f;
}

std::unique_ptr<Backend> with_reuse(bool on, int iterations = 5) {
  auto backend = nonrigid();
  backend->settings().set("reuse_reference", on ? "true" : "false");
  backend->settings().set("reference_iterations", std::to_string(iterations));
  return backend;
}

TEST(NonrigidGraph, IsListedAndHasALocalMotion) {
  auto backend = nonrigid();
  ASSERT_NE(local_motion_of(*backend), nullptr);
  const Eigen::Vector3d p = back_patch_centre(kPatch);
  EXPECT_LT((local_motion_of(*backend)->move(p) - p).norm(), 1e-12);  // before any align()
}

// The true skin normal at bent(p): from the bent surface's two tangents.
Eigen::Vector3d bent_normal(const Eigen::Vector3d& p, const Eigen::Isometry3d& rigid) {
  constexpr double h = 1e-4;
  const Eigen::Vector3d du = bent(p + Eigen::Vector3d(h, 0, 0), rigid) - bent(p, rigid);
  const Eigen::Vector3d dv = bent(p + Eigen::Vector3d(0, h, 0), rigid) - bent(p, rigid);
  return du.cross(dv).normalized();
}

TEST(NonrigidGraph, RecoversAKnownSmoothBendFarBelowTheRigidFloor) {
  const Eigen::Isometry3d rigid = small_motion();
  const Cloud source = patch_cloud(41);
  Cloud target = patch_cloud(42);
  for (auto& p : target.points) p = bent(p.cast<double>(), rigid).cast<float>();
  auto backend = nonrigid();
  const auto result = backend->align(source, target, rigid);
  ASSERT_TRUE(result.converged) << result.status;
  const LocalMotion& local = *local_motion_of(*backend);
  const auto points = grid();
  Eigen::Matrix3Xd from(3, points.size()), to(3, points.size());
  double bend_sq = 0.0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    from.col(k) = points[k];
    to.col(k) = bent(points[k], rigid);
    bend_sq += (to.col(k) - rigid * points[k]).squaredNorm();
  }
  // The rigid floor: the best rigid transform from the truth itself.
  const Eigen::Isometry3d best(Eigen::umeyama(from, to, false));
  double floor_sq = 0.0, floor_normal_sq = 0.0, local_sq = 0.0, local_normal_sq = 0.0,
         returned_sq = 0.0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Eigen::Vector3d normal = bent_normal(points[k], rigid);
    const Eigen::Vector3d floor_error = best * points[k] - to.col(k);
    const Eigen::Vector3d local_error = local.move(points[k]) - to.col(k);
    floor_sq += floor_error.squaredNorm();
    floor_normal_sq += std::pow(floor_error.dot(normal), 2);
    local_sq += local_error.squaredNorm();
    local_normal_sq += std::pow(local_error.dot(normal), 2);
    returned_sq += (result.T_target_source * points[k] - to.col(k)).squaredNorm();
  }
  const auto rms_mm = [&](double sq) { return 1e3 * std::sqrt(sq / points.size()); };
  std::printf(
      "[ nonrigid ] bend %.2f mm RMS; rigid floor %.3f mm (normal %.3f), align()'s T "
      "%.3f mm, local motion %.3f mm (normal %.3f)\n",
      rms_mm(bend_sq), rms_mm(floor_sq), rms_mm(floor_normal_sq), rms_mm(returned_sq),
      rms_mm(local_sq), rms_mm(local_normal_sq));
  ASSERT_GT(rms_mm(bend_sq), 4.0);          // the set-up: a bend of several millimetres...
  ASSERT_GT(rms_mm(floor_normal_sq), 3.0);  // ...that no rigid transform follows
  // Along the skin normal (what keeps the brush on the skin) the bend is recovered to 0.6 mm
  // (the patch's noise is 1 mm); across it a smooth sheet leaves the motion barely observable
  // and the error is mostly the rigid start's, yet the whole error is still far below the floor.
  EXPECT_LT(rms_mm(local_normal_sq), 0.6);
  EXPECT_LT(rms_mm(local_normal_sq), 0.2 * rms_mm(floor_normal_sq));
  EXPECT_LT(rms_mm(local_sq), 0.6 * rms_mm(floor_sq));
  EXPECT_GT(rms_mm(returned_sq), rms_mm(floor_sq) - 1e-9);  // align()'s T is rigid
}

TEST(NonrigidGraph, TheIdentityStaysTheIdentity) {
  auto backend = nonrigid();
  const auto result = backend->align(patch_cloud(7), patch_cloud(8), Eigen::Isometry3d::Identity());
  ASSERT_TRUE(result.converged) << result.status;
  const LocalMotion& local = *local_motion_of(*backend);
  double sq = 0.0, worst = 0.0;
  for (const auto& p : grid()) {
    const double d = (local.move(p) - p).norm();
    sq += d * d;
    worst = std::max(worst, d);
  }
  const double rms_mm = 1e3 * std::sqrt(sq / grid().size());
  // Its rigid base on the same input: the noise leaves it a few tenths of a millimetre off too.
  auto base = make_backend("fast_track");
  const auto base_result =
      base->align(patch_cloud(7), patch_cloud(8), Eigen::Isometry3d::Identity());
  double base_sq = 0.0;
  for (const auto& p : grid()) base_sq += (base_result.T_target_source * p - p).squaredNorm();
  const double base_mm = 1e3 * std::sqrt(base_sq / grid().size());
  std::printf("[ nonrigid ] identity: fast_track %.3f mm RMS\n", base_mm);
  EXPECT_LT(rms_mm, base_mm + 0.2);
  std::printf("[ nonrigid ] identity: local motion %.3f mm RMS, %.3f mm max\n", rms_mm,
              1e3 * worst);
  EXPECT_LT(rms_mm, 0.6);
  EXPECT_LT(1e3 * worst, 1.2);
}

// Runs `body` in a child with an alarm; returns the child's exception message, "returned: ..."
// or what stopped it.
std::string in_child(const std::function<void()>& body) {
  constexpr unsigned kHangTimeoutS = 60;  // each case takes well under a second
  int fds[2];
  if (pipe(fds) != 0) return "pipe failed";
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    alarm(kHangTimeoutS);
    std::string message = "returned";
    try {
      body();
    } catch (const std::invalid_argument& e) {
      message = std::string("invalid_argument: ") + e.what();
    } catch (const std::exception& e) {
      message = std::string("other exception: ") + e.what();
    }
    if (write(fds[1], message.data(), message.size()) < 0) _exit(3);
    _exit(0);
  }
  close(fds[1]);
  std::string out;
  char buffer[512];
  for (ssize_t got; (got = read(fds[0], buffer, sizeof buffer)) > 0;) out.append(buffer, got);
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFSIGNALED(status)) return "killed by signal " + std::to_string(WTERMSIG(status));
  return out;
}

TEST(NonrigidGraph, RefusesBadInputClearlyWithoutCrashOrHang) {
  const Cloud good = patch_cloud(3);
  Cloud empty, nans, few, huge;
  nans.points.assign(500, Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
  few.points.assign(good.points.begin(), good.points.begin() + 10);
  for (const auto& p : good.points) huge.points.push_back(p + Eigen::Vector3f(3e3f, 0.f, 0.f));
  struct Case {
    const char* what;
    const Cloud* source;
    const Cloud* target;
    const char* expected;  ///< a part of the message
  };
  const Case cases[] = {
      {"empty source", &empty, &good, "source cloud has 0 finite points"},
      {"all-NaN target", &good, &nans, "target cloud has 0 finite points"},
      {"10 points", &few, &good, "source cloud has 10 finite points"},
      {"3 km from the origin", &huge, &huge, "beyond 1e+03 m"},
  };
  for (const bool reuse : {false, true}) {
    for (const Case& c : cases) {
      const std::string got = in_child([&] {
        auto backend = with_reuse(reuse);
        // With reuse on, the bad call follows a good one with the same source when it has one.
        if (reuse && c.source->points.size() > 100)
          backend->align(*c.source, patch_cloud(4), Eigen::Isometry3d::Identity());
        backend->align(*c.source, *c.target, Eigen::Isometry3d::Identity());
      });
      EXPECT_NE(got.find("invalid_argument"), std::string::npos)
          << c.what << (reuse ? " (reuse)" : "") << ": " << got;
      EXPECT_NE(got.find(c.expected), std::string::npos)
          << c.what << (reuse ? " (reuse)" : "") << ": " << got;
    }
  }
  auto backend = nonrigid();
  EXPECT_THROW(backend->settings().set("node_spacing_m", "0"), std::invalid_argument);
  EXPECT_THROW(backend->settings().set("rigid", "nonrigid_graph"), std::invalid_argument);
}

TEST(NonrigidGraph, SameInputSameBits) {
  const Cloud source = patch_cloud(41);
  Cloud target = patch_cloud(42);
  for (auto& p : target.points) p = bent(p.cast<double>(), small_motion()).cast<float>();
  std::vector<Eigen::Vector3d> moved[2];
  Eigen::Matrix4d T[2];
  for (int run = 0; run < 2; ++run) {
    auto backend = nonrigid();
    const auto result = backend->align(source, target, small_motion());
    ASSERT_TRUE(result.converged) << result.status;
    T[run] = result.T_target_source.matrix();
    for (const auto& p : grid()) moved[run].push_back(local_motion_of(*backend)->move(p));
  }
  EXPECT_EQ(std::memcmp(T[0].data(), T[1].data(), sizeof(T[0])), 0);
  for (std::size_t k = 0; k < moved[0].size(); ++k)
    ASSERT_EQ(std::memcmp(moved[0][k].data(), moved[1][k].data(), sizeof(moved[0][k])), 0);
}

// reuse_reference (a session registering every frame onto frame 0) on a bend growing from half to
// full (the same rigid motion): the first call is a fresh one; the second, the same source onto a
// new target, builds the graph on the source and starts from the rigid backend's T; the third
// starts from the second's deformation and runs reference_iterations steps only. It must recover
// the bend as well as a fresh fit of the full bend does: its error along the skin normal at most
// 0.1 mm above the fresh fit's (which is ~0.5 mm: the patch's noise is 1 mm), and its motion
// within the fresh fit's own normal error of the fresh motion along the normal, within 1 mm in all
// (a smooth sheet leaves the motion along it barely observable: 2.2 mm of the fresh fit's error).
TEST(NonrigidGraph, ReuseReferenceFollowsTheBendAsAFreshFitDoes) {
  const BendFrames f = bend_frames();
  const Eigen::Isometry3d truth = small_motion();
  auto fresh = with_reuse(false);
  const auto fresh_full = fresh->align(f.source, f.full, truth);
  ASSERT_TRUE(fresh_full.converged) << fresh_full.status;
  double fresh_normal_sq = 0.0;
  for (const auto& p : grid()) {
    fresh_normal_sq +=
        std::pow((local_motion_of(*fresh)->move(p) - bent(p, truth)).dot(bent_normal(p, truth)), 2);
  }
  const double fresh_normal_mm = 1e3 * std::sqrt(fresh_normal_sq / grid().size());
  for (const int iterations : {5, 2}) {
    auto reuse = with_reuse(true, iterations);
    const auto a = reuse->align(f.source, f.half, truth);
    ASSERT_TRUE(a.converged) << a.status;
    // The session's guess: the last T (a still patch: no step).
    const auto b = reuse->align(f.source, f.more, a.T_target_source);
    ASSERT_TRUE(b.converged) << b.status;
    const auto c = reuse->align(f.source, f.full, b.T_target_source);
    ASSERT_TRUE(c.converged) << c.status;
    EXPECT_LE(c.iterations, iterations);  // the warm start alone, no rigid backend
    double diff_sq = 0.0, diff_normal_sq = 0.0, normal_sq = 0.0;
    for (const auto& p : grid()) {
      const Eigen::Vector3d x = local_motion_of(*reuse)->move(p);
      const Eigen::Vector3d n = bent_normal(p, truth);
      const Eigen::Vector3d d = x - local_motion_of(*fresh)->move(p);
      diff_sq += d.squaredNorm();
      diff_normal_sq += std::pow(d.dot(n), 2);
      normal_sq += std::pow((x - bent(p, truth)).dot(n), 2);
    }
    const auto rms_mm = [](double sq) { return 1e3 * std::sqrt(sq / grid().size()); };
    std::printf(
        "[ nonrigid ] reuse, %d steps: %.3f mm RMS from the fresh fit (normal %.3f), normal "
        "error %.3f mm (fresh %.3f)\n",
        iterations, rms_mm(diff_sq), rms_mm(diff_normal_sq), rms_mm(normal_sq), fresh_normal_mm);
    EXPECT_LT(rms_mm(normal_sq), fresh_normal_mm + 0.1);
    EXPECT_LT(rms_mm(diff_normal_sq), fresh_normal_mm);
    EXPECT_LT(rms_mm(diff_sq), 1.0);
    EXPECT_NE(std::memcmp(c.T_target_source.data(), fresh_full.T_target_source.data(),
                          16 * sizeof(double)),
              0);
  }
}

// The cache is keyed on the source's coordinates: a source of the same size with one point moved
// by 0.1 mm is another source, registered afresh (the bits of a fresh backend's call); so is a
// repeat of the last call (the same source onto the same target: a pair's repeats).
TEST(NonrigidGraph, ReuseReferenceIsInvalidatedByAChangedSource) {
  const BendFrames f = bend_frames();
  Cloud nudged = f.source;
  nudged.points[nudged.points.size() / 2].z() += 1e-4f;
  const Eigen::Isometry3d guess = small_motion();
  auto reuse = with_reuse(true);
  ASSERT_TRUE(reuse->align(f.source, f.half, small_motion()).converged);
  const auto changed = reuse->align(nudged, f.full, guess);
  const auto expected = with_reuse(false)->align(nudged, f.full, guess);
  ASSERT_TRUE(expected.converged) << expected.status;
  EXPECT_EQ(std::memcmp(changed.T_target_source.data(), expected.T_target_source.data(),
                        16 * sizeof(double)),
            0);
  // A repeat gives the first call's bits, also after a reuse call.
  auto again = with_reuse(true);
  const auto a = again->align(f.source, f.half, small_motion());
  const auto b = again->align(f.source, f.full, guess);  // a reuse call
  const auto c = again->align(f.source, f.full, guess);  // its repeat: afresh
  const auto fresh = with_reuse(false)->align(f.source, f.full, guess);
  ASSERT_TRUE(a.converged && b.converged && c.converged);
  EXPECT_NE(
      std::memcmp(b.T_target_source.data(), fresh.T_target_source.data(), 16 * sizeof(double)), 0);
  EXPECT_EQ(
      std::memcmp(c.T_target_source.data(), fresh.T_target_source.data(), 16 * sizeof(double)), 0);
}

// rigid_model=true (fast_track's keyframe model for the rigid start): the first call of a track
// is a fresh one, v1's registration, so it gives the default's bits; the next call, whose source
// is the last target, continues onto the keyframe (another start, so other bits) and is as
// accurate on a rigidly moving patch.
TEST(NonrigidGraph, RigidModelContinuesATrack) {
  const Eigen::Isometry3d step = small_motion();
  Cloud frames[3];
  for (int f = 0; f < 3; ++f) {
    frames[f] = patch_cloud(60 + f);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    for (int k = 0; k < f; ++k) pose = step * pose;
    for (auto& p : frames[f].points) p = (pose * p.cast<double>()).cast<float>();
  }
  Eigen::Matrix4d T[2][2];
  double error_mm[2] = {0.0, 0.0};
  for (int model = 0; model < 2; ++model) {
    auto backend = nonrigid();
    backend->settings().set("rigid_model", model ? "true" : "false");
    for (int call = 0; call < 2; ++call) {
      const auto result = backend->align(frames[call], frames[call + 1], step);
      ASSERT_TRUE(result.converged) << result.status;
      T[model][call] = result.T_target_source.matrix();
    }
    double sq = 0.0;  // the second call's motion of frame 1's surface against the truth
    for (const auto& g : grid()) {
      const Eigen::Vector3d p = step * g;
      sq += (local_motion_of(*backend)->move(p) - step * p).squaredNorm();
    }
    error_mm[model] = 1e3 * std::sqrt(sq / grid().size());
  }
  std::printf(
      "[ nonrigid ] rigid track, second call: %.3f mm RMS (each call alone), %.3f mm "
      "(rigid_model)\n",
      error_mm[0], error_mm[1]);
  EXPECT_EQ(std::memcmp(T[0][0].data(), T[1][0].data(), sizeof(T[0][0])), 0);
  EXPECT_NE(std::memcmp(T[0][1].data(), T[1][1].data(), sizeof(T[0][1])), 0);
  EXPECT_LT(error_mm[1], 1.0);
  EXPECT_LT(error_mm[1], error_mm[0] + 0.3);
}

}  // namespace
}  // namespace bathbench
