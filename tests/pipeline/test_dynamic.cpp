// Section 3.3: the path follows chained registrations; failures and jumps leave it in place.
#include <gtest/gtest.h>

#include <deque>

#include "algorithms/pipeline/dynamic_path.hpp"
#include "algorithms/registration/regional.hpp"

namespace bathbench {
namespace {

// A backend that answers from a script: the transform (and status) of each call, in order.
class ScriptedBackend final : public Backend {
 public:
  std::deque<RegistrationResult> script;
  std::vector<Eigen::Isometry3d> guesses;
  std::string name() const override { return "scripted"; }
  std::string label() const override { return "scripted"; }
  std::string description() const override { return "test double"; }
  SettingsTable& settings() override { return table_; }
  RegistrationResult align_impl(const Cloud&, const Cloud&,
                                const Eigen::Isometry3d& guess) override {
    guesses.push_back(guess);
    RegistrationResult r = script.front();
    script.pop_front();
    return r;
  }

 private:
  SettingsTable table_;
};

// A scripted backend with a local motion: points with x > 0.04 m move 10 mm further along z
// than the rigid step says (a back region bending), the rest move rigidly.
class BendingBackend final : public Backend, public LocalMotion {
 public:
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  std::string name() const override { return "bending"; }
  std::string label() const override { return "bending"; }
  std::string description() const override { return "test double"; }
  SettingsTable& settings() override { return table_; }
  RegistrationResult align_impl(const Cloud&, const Cloud&, const Eigen::Isometry3d&) override {
    RegistrationResult r;
    r.T_target_source = T;
    r.converged = true;
    r.status = "ok";
    return r;
  }
  Eigen::Vector3d move(const Eigen::Vector3d& p) const override {
    return T * p + (p.x() > 0.04 ? Eigen::Vector3d(0, 0, 0.01) : Eigen::Vector3d::Zero());
  }

 private:
  SettingsTable table_;
};

RegistrationResult ok_result(const Eigen::Isometry3d& T) {
  RegistrationResult r;
  r.T_target_source = T;
  r.converged = true;
  r.status = "ok";
  return r;
}

Eigen::Isometry3d motion(double deg, const Eigen::Vector3d& axis, const Eigen::Vector3d& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(deg * M_PI / 180.0, axis.normalized()).toRotationMatrix();
  T.translation() = t;
  return T;
}

// A plane back at depth z: n x n points `step` apart.
Cloud back_cloud(int n = 20, float step = 0.01f, float z = 0.9f) {
  Cloud c;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) c.points.emplace_back(step * i, step * j, z);
  return c;
}

std::vector<PathPoint> preset() {
  std::vector<PathPoint> p(3);
  p[0].position = {0.0, 0.0, 0.9};
  p[1].position = {0.05, 0.02, 0.88};
  p[2].position = {0.1, 0.1, 0.92};
  for (auto& q : p) q.normal = Eigen::Vector3d(0, 0, -1);
  return p;
}

TEST(DynamicPath, ChainsTheStepsAndMovesPositionsAndNormals) {
  ScriptedBackend backend;
  const Eigen::Isometry3d A = motion(2.0, {0, 1, 0}, {0.005, 0, 0.002});
  const Eigen::Isometry3d B = motion(-1.5, {1, 0, 1}, {0, 0.004, 0});
  backend.script = {ok_result(A), ok_result(B)};
  DynamicPath dyn(backend, DynamicPathSettings{}, preset(), back_cloud());
  EXPECT_TRUE(dyn.update(back_cloud()).moved);
  const FrameUpdate u = dyn.update(back_cloud());
  ASSERT_TRUE(u.moved);
  EXPECT_TRUE(u.T_total.isApprox(B * A, 1e-12));       // Eq. (23): T = T_{1,2} T_{0,1}
  EXPECT_TRUE(backend.guesses[1].isApprox(A, 1e-12));  // warm start from the last step
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR((dyn.path()[i].position - B * A * preset()[i].position).norm(), 0.0, 1e-12);
    EXPECT_NEAR((dyn.path()[i].normal - (B * A).linear() * preset()[i].normal).norm(), 0.0, 1e-12);
  }
}

TEST(DynamicPath, FailuresAndJumpsDoNotMoveThePath) {
  ScriptedBackend backend;
  const Eigen::Isometry3d A = motion(1.0, {0, 0, 1}, {0.003, 0, 0});
  RegistrationResult failed = ok_result(motion(30.0, {0, 1, 0}, {0, 0, 0}));
  failed.converged = false;
  failed.status = "SAC-IA did not converge";
  const RegistrationResult jump = ok_result(motion(0.0, {0, 1, 0}, {0.08, 0, 0}));  // 80 mm
  const RegistrationResult turn = ok_result(motion(20.0, {0, 1, 0}, {0, 0, 0}));
  backend.script = {ok_result(A), failed, jump, turn, ok_result(A)};
  DynamicPathSettings s;
  s.max_step_m = 0.05;
  s.max_step_rotation_deg = 15.0;
  DynamicPath dyn(backend, s, preset(), back_cloud());
  ASSERT_TRUE(dyn.update(back_cloud()).moved);
  const std::vector<PathPoint> before = dyn.path();
  const FrameUpdate f = dyn.update(back_cloud());
  EXPECT_FALSE(f.moved);
  EXPECT_TRUE(f.registration_failed);
  EXPECT_EQ(f.status, "SAC-IA did not converge");
  const FrameUpdate j = dyn.update(back_cloud());
  EXPECT_FALSE(j.moved);
  EXPECT_TRUE(j.jump_rejected);
  EXPECT_NEAR(j.step_m, 0.08, 1e-9);
  const FrameUpdate r = dyn.update(back_cloud());
  EXPECT_TRUE(r.jump_rejected);
  EXPECT_NEAR(r.step_deg, 20.0, 1e-9);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(dyn.path()[i].position, before[i].position);
  EXPECT_TRUE(dyn.update(back_cloud()).moved);
  EXPECT_TRUE(dyn.T_total().isApprox(A * A, 1e-12));
}

TEST(DynamicPath, RegisteringOntoFrameZeroUsesTheTransformAsItIs) {
  ScriptedBackend backend;
  const Eigen::Isometry3d A = motion(2.0, {0, 1, 0}, {0.005, 0, 0.002});  // T_{1,0}
  const Eigen::Isometry3d B = motion(3.0, {1, 0, 1}, {0.004, 0.004, 0});  // T_{2,0}
  backend.script = {ok_result(A), ok_result(B)};
  DynamicPathSettings s;
  s.chain = false;
  DynamicPath dyn(backend, s, preset(), back_cloud());
  ASSERT_TRUE(dyn.update(back_cloud()).moved);
  const FrameUpdate u = dyn.update(back_cloud());
  ASSERT_TRUE(u.moved);
  EXPECT_TRUE(u.T_total.isApprox(B, 1e-12));
  EXPECT_TRUE(u.T_step.isApprox(B * A.inverse(), 1e-12));  // relative to the last frame
  EXPECT_TRUE(backend.guesses[1].isApprox(A * A, 1e-12));  // constant velocity from frame 0
  EXPECT_NEAR((dyn.path()[2].position - B * preset()[2].position).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace bathbench

namespace bathbench {
namespace {

TEST(DynamicPath, ALocalMotionMovesEachPointByItsOwnMotion) {
  BendingBackend backend;
  backend.T.translation() = Eigen::Vector3d(0.0, 0.003, 0.0);
  DynamicPath path(backend, DynamicPathSettings{}, preset(), back_cloud());
  ASSERT_TRUE(path.update(back_cloud()).moved);
  ASSERT_TRUE(path.update(back_cloud()).moved);  // chained: the bend twice, the shift twice
  const auto& p = path.path();
  EXPECT_NEAR((p[0].position - (preset()[0].position + Eigen::Vector3d(0, 0.006, 0))).norm(), 0,
              1e-12);
  for (int k : {1, 2}) {
    const Eigen::Vector3d expected = preset()[k].position + Eigen::Vector3d(0, 0.006, 0.02);
    EXPECT_NEAR((p[k].position - expected).norm(), 0, 1e-12) << k;
    EXPECT_NEAR((p[k].normal - Eigen::Vector3d(0, 0, -1)).norm(), 0, 1e-9) << k;
  }

  DynamicPathSettings rigid;  // switched off: the rigid step alone
  rigid.local_motion = false;
  DynamicPath plain(backend, rigid, preset(), back_cloud());
  ASSERT_TRUE(plain.update(back_cloud()).moved);
  EXPECT_NEAR(
      (plain.path()[2].position - (preset()[2].position + Eigen::Vector3d(0, 0.003, 0))).norm(), 0,
      1e-12);
}

// 2 mm grid over 0.2 x 0.2 m at depth z: dense enough for the path check.
Cloud plane_back(double z) {
  return back_cloud(101, 0.002f, static_cast<float>(z));
}

// preset() moved onto that plane at z = 0.9, inside its edges.
std::vector<PathPoint> path_on_plane() {
  std::vector<PathPoint> p = preset();
  for (auto& q : p) q.position = Eigen::Vector3d(q.position.x() + 0.05, q.position.y() + 0.05, 0.9);
  return p;
}

TEST(DynamicPath, APathLeftOffTheObservedBackIsFlaggedButStillMoves) {
  // The backend reports no motion while the back comes toward the camera: the path moves (by
  // identity, the best estimate there is), and the check measures how far behind the skin it is.
  ScriptedBackend backend;
  backend.script = {ok_result(Eigen::Isometry3d::Identity()),
                    ok_result(Eigen::Isometry3d::Identity()),
                    ok_result(Eigen::Isometry3d::Identity())};
  DynamicPathSettings settings;
  settings.path_check = true;  // off by default
  DynamicPath dyn(backend, settings, path_on_plane(), plane_back(0.9));
  const FrameUpdate still = dyn.update(plane_back(0.9));
  EXPECT_TRUE(still.moved && still.path_checked);
  EXPECT_FALSE(still.path_flagged);
  EXPECT_NEAR(still.check.max_m, 0.0, 1e-6);
  const FrameUpdate near = dyn.update(plane_back(0.897));  // 3 mm: inside the bristles
  EXPECT_TRUE(near.moved);
  EXPECT_FALSE(near.path_flagged);
  EXPECT_NEAR(near.check.max_m, 0.003, 1e-6);
  const FrameUpdate off = dyn.update(plane_back(0.885));  // 15 mm: past them
  EXPECT_TRUE(off.moved);
  EXPECT_EQ(off.status, "ok");
  EXPECT_TRUE(off.path_flagged);
  EXPECT_EQ(off.check.n_over, 3);
  EXPECT_NEAR(off.check.max_m, 0.015, 1e-6);
}

TEST(DynamicPath, ThePathCheckCanBeTurnedOffAndItsSettingsAreChecked) {
  ScriptedBackend backend;
  backend.script = {ok_result(Eigen::Isometry3d::Identity())};
  DynamicPathSettings s;
  s.path_check = false;
  DynamicPath dyn(backend, s, preset(), plane_back(0.9));
  const FrameUpdate u = dyn.update(plane_back(0.85));
  EXPECT_TRUE(u.moved);
  EXPECT_FALSE(u.path_checked);
  EXPECT_FALSE(u.path_flagged);
  EXPECT_TRUE(u.check.distance_m.empty());
  s.path_check = true;
  s.check.radius_m = 0.0;
  try {
    DynamicPath bad(backend, s, preset(), plane_back(0.9));
    ADD_FAILURE() << "a zero radius was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("dynamic.check.radius_m"), std::string::npos);
  }
}

}  // namespace
}  // namespace bathbench
