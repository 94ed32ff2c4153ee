// The contract every registered backend keeps (issue 12 item 5), run over backend_names() so a
// new backend is tested without editing this file: it recovers a known motion of the back-like
// patch from a near guess, and gives the same bytes for the same input, also after its settings
// went through their string form.
// Bad inputs have their own test over every backend (test_bad_inputs.cpp). `exec` needs a
// command to run and has its own tests (test_exec.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "algorithms/registration/registry.hpp"
#include "datasets/patch/back_patch.hpp"
#include "tests/registration/patch_cloud.hpp"

namespace bathbench {
namespace {

// A rotation of `deg` about an axis through the patch's centre, then a shift of `m` metres.
Eigen::Isometry3d motion(double deg, const Eigen::Vector3d& axis, double m,
                         const Eigen::Vector3d& direction) {
  const Eigen::Vector3d centre = back_patch_centre(BackPatchSettings{});
  return Eigen::Translation3d(centre + m * direction.normalized()) *
         Eigen::AngleAxisd(deg * M_PI / 180.0, axis.normalized()) * Eigen::Translation3d(-centre);
}

using test::patch_cloud;

// The truth of every case: 8 degrees and 30 mm; the guess 1.5 degrees and 4 mm off it (about
// what a tracker sees between frames of a fast motion, and well inside a coarse stage's reach).
struct Problem {
  Eigen::Isometry3d truth = motion(8.0, {0.3, 1.0, 0.2}, 0.030, {1.0, -0.5, 0.3});
  Eigen::Isometry3d guess = truth * motion(1.5, {1.0, 0.2, -0.4}, 0.004, {0.2, 1.0, 0.5});
  Cloud source = patch_cloud(41, Eigen::Isometry3d::Identity());
  Cloud target = patch_cloud(42, truth);  // sampled independently of the source
};

bool same_bytes(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return std::memcmp(a.matrix().data(), b.matrix().data(), sizeof(double) * 16) == 0;
}

std::vector<std::string> contract_backends() {
  std::vector<std::string> names;
  for (const std::string& name : backend_names()) {
    if (name != "exec") names.push_back(name);
  }
  return names;
}

class Contract : public ::testing::TestWithParam<std::string> {};

TEST_P(Contract, RecoversAKnownMotionFromANearGuess) {
  const Problem p;
  const Eigen::Vector3d centre = back_patch_centre(BackPatchSettings{});
  const auto result = make_backend(GetParam())->align(p.source, p.target, p.guess);
  EXPECT_EQ(result.status, "ok");
  EXPECT_TRUE(result.converged);
  const Eigen::Isometry3d delta = p.truth.inverse() * result.T_target_source;
  const double angle_deg = Eigen::AngleAxisd(delta.linear()).angle() * 180.0 / M_PI;
  const double centre_mm = (result.T_target_source * centre - p.truth * centre).norm() * 1e3;
  std::printf("[ %s ] %.3f deg, %.2f mm from the truth (guess: 1.5 deg, 4 mm)\n",
              GetParam().c_str(), angle_deg, centre_mm);
  EXPECT_LT(angle_deg, 1.0);
  EXPECT_LT(centre_mm, 3.0);
  EXPECT_GT(result.n_source, 0);
  EXPECT_GE(result.stages.total_s, 0.0);
}

// The same input gives the same bytes, also when every setting was read back as text and set
// again (`--set`, suites and results.json carry settings as text, so nothing may be lost there).
// Every setting says what it is.
TEST_P(Contract, SameInputSameBytesAlsoThroughTheSettingsStringForm) {
  const Problem p;
  auto round_tripped = make_backend(GetParam());
  for (const Setting& s : round_tripped->settings().all()) {
    SCOPED_TRACE(s.name);
    EXPECT_FALSE(s.doc.empty());
    EXPECT_EQ(s.get(), s.default_value);
    round_tripped->settings().set(s.name, s.get());
    EXPECT_EQ(s.get(), s.default_value);
  }
  const auto a = make_backend(GetParam())->align(p.source, p.target, p.guess);
  const auto b = round_tripped->align(p.source, p.target, p.guess);
  EXPECT_TRUE(same_bytes(a.T_target_source, b.T_target_source));
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.fitness_m, b.fitness_m);
}

INSTANTIATE_TEST_SUITE_P(EveryBackend, Contract, ::testing::ValuesIn(contract_backends()),
                         [](const auto& param_info) { return param_info.param; });

}  // namespace
}  // namespace bathbench
