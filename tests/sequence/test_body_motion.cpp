// With the real procedural body: the back deforms (no rigid fit explains tilt, twist, arch),
// arm swing moves the back little, and a still scenario keeps every point where it was.
#include <gtest/gtest.h>

#include "sequence_test_support.hpp"

namespace bathbench {
namespace {

struct BackMotion {
  std::size_t points = 0;
  double rms_m = 0.0;             // RMS displacement, first to last frame
  double rigid_residual_m = 0.0;  // RMS left after the best rigid fit (Kabsch)
};

BackMotion back_motion(const SyntheticSequence& seq) {
  const PointTable c = seq.frame(0);
  const Mesh m0 = seq.mesh(0), m1 = seq.mesh(seq.info().frame_count - 1);
  std::vector<Eigen::Vector3d> a, b;
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (c.label[k] != kLabelBack) continue;
    a.push_back(test::surface_point(m0, c.face[k], c.u[k], c.v[k]));
    b.push_back(test::surface_point(m1, c.face[k], c.u[k], c.v[k]));
  }
  BackMotion out;
  out.points = a.size();
  Eigen::Matrix3Xd A(3, a.size()), B(3, b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    A.col(static_cast<Eigen::Index>(k)) = a[k];
    B.col(static_cast<Eigen::Index>(k)) = b[k];
  }
  const Eigen::Matrix4d T = Eigen::umeyama(A, B, false);
  const Eigen::Matrix3Xd fitted =
      (T.topLeftCorner<3, 3>() * A).colwise() + T.topRightCorner<3, 1>();
  const double n = static_cast<double>(a.size());
  out.rms_m = std::sqrt((B - A).colwise().squaredNorm().sum() / n);
  out.rigid_residual_m = std::sqrt((fitted - B).colwise().squaredNorm().sum() / n);
  return out;
}

BackMotion posture_motion(const std::string& posture, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> set = {"frames=2", "camera.width=212", "camera.height=120"};
  set.insert(set.end(), extra.begin(), extra.end());
  return back_motion(
      *make_synthetic_sequence(test::source_path("scenarios/postures/" + posture + ".json"), set));
}

TEST(BodyMotion, TiltTwistAndArchDeformTheBack) {
  const BackMotion arm = posture_motion("arm_swing");
  for (const char* posture : {"tilt", "twist", "arch"}) {
    const BackMotion m = posture_motion(posture);
    EXPECT_GT(m.points, 1000u) << posture;
    EXPECT_GT(m.rigid_residual_m, 2e-3) << posture;     // well above float noise: not rigid
    EXPECT_LT(m.rigid_residual_m, m.rms_m) << posture;  // but a rigid fit explains a part
    EXPECT_GT(m.rms_m, 2.0 * arm.rms_m) << posture;     // arm swing moves the back little
  }
}

TEST(BodyMotion, StillScenarioWithTheRealBodyKeepsEveryPoint) {
  const BackMotion m = posture_motion("tilt", {"motion.amplitude_deg=0", "motion.joint=none",
                                               "breathing.amount=0", "sway.amplitude_mm=0"});
  EXPECT_GT(m.points, 1000u);
  EXPECT_LT(m.rms_m, 1e-9);
}

}  // namespace
}  // namespace bathbench
