// The optional MakeHuman hm08 body, read from ../shared/data/makehuman-hm08 (skipped when absent).
#include <gtest/gtest.h>

#include <filesystem>

#include "datasets/synthetic/body.hpp"
#include "datasets/synthetic/makehuman_model.hpp"
#include "tests/synthetic/body_test_util.hpp"

namespace bathbench {
namespace {

std::string folder() {
  const std::string f = std::string(BATHBENCH_SOURCE_DIR) + "/../shared/data/makehuman-hm08";
  return std::filesystem::exists(f + "/base.obj") ? f : "";
}

#define REQUIRE_MAKEHUMAN() \
  if (folder().empty()) GTEST_SKIP() << "no ../shared/data/makehuman-hm08"

TEST(MakeHuman, ReadsTheFilesWithTheirTargets) {
  REQUIRE_MAKEHUMAN();
  // README: applied alone, caucasian-female-young gives about 1.605 m, -male-young 1.748 m.
  const MakeHumanModel f = read_makehuman(folder(), "caucasian-female-young", 0.0);
  const MakeHumanModel m = read_makehuman(folder(), "caucasian-male-young", 0.0);
  EXPECT_NEAR(f.stature_m, 1.605, 0.01);
  EXPECT_NEAR(m.stature_m, 1.748, 0.01);
  EXPECT_EQ(f.vertices.size(), 13380u);
  EXPECT_EQ(f.triangles.size(), 2u * 13378u);
  for (const auto& w : f.weights) {
    double sum = 0.0;
    for (const auto& bw : w) sum += bw.second;
    ASSERT_NEAR(sum, 1.0, 1e-9);
  }
  // Facing -Z: the nose (head's most anterior point) is at lower Z than the back of the head;
  // MakeHuman's .R side is the person's right, +X.
  EXPECT_GT(f.bones[f.bone("upperarm01.R")].head.x(), 0.1);
  EXPECT_LT(f.bones[f.bone("upperarm01.L")].head.x(), -0.1);
  EXPECT_THROW(read_makehuman(folder(), "no-such-target", 0.0), std::runtime_error);
}

TEST(MakeHuman, ScaledToTheSubjectAndSeated) {
  REQUIRE_MAKEHUMAN();
  for (const char* name : {"s1", "s2"}) {
    const Subject subject = subject_preset(name);
    const MakeHumanModel model = read_makehuman(
        folder(), subject.sex == "male" ? "caucasian-male-young" : "caucasian-female-young",
        subject.stature_m);
    EXPECT_NEAR(model.stature_m, subject.stature_m, 0.02) << name;
    const auto body = make_body("makehuman:" + folder(), subject);
    const BodySurface& s = body->rest();
    double min_y = 1e9, max_y = -1e9, min_z = 1e9;
    for (const auto& v : s.mesh.vertices) {
      if (v.z() > 0.0 && v.y() > -0.1)
        min_y = std::min<double>(min_y, v.y());  // behind the seat centre
      max_y = std::max<double>(max_y, v.y());
      min_z = std::min<double>(min_z, v.z());
    }
    EXPECT_NEAR(min_y, 0.0, 0.02) << name << ": buttocks on the seat";
    // Sitting height about 0.52 H (ANSUR II); LBS at 90 deg hips loses a little.
    EXPECT_NEAR(max_y, 0.523 * subject.stature_m, 0.06) << name;
    EXPECT_LT(min_z, -0.3) << name << ": thighs forward";
    const std::vector<int> back = test::vertices_with_label(s, kLabelBack);
    ASSERT_GT(back.size(), 200u);
    const test::Extent e = test::extent(s.mesh, back);
    std::cout << "[ measure  ] makehuman " << name << ": back label " << e.size().x() * 100 << " x "
              << e.size().y() * 100 << " cm, " << s.mesh.triangles.size() << " triangles\n";
    EXPECT_GT(e.size().y(), 0.4);
    EXPECT_LT(e.size().y(), 0.6);
    EXPECT_GT(e.size().x(), 0.25);
    EXPECT_LT(e.size().x(), 0.45);
    EXPECT_GT(e.min.z(), 0.0);
  }
}

TEST(MakeHuman, PostureDeformsTheBack) {
  REQUIRE_MAKEHUMAN();
  const auto body =
      make_body("makehuman:" + folder() + ",target=caucasian-female-young", subject_preset("s1"));
  const BodySurface& rest = body->rest();
  const std::vector<int> back = test::vertices_with_label(rest, kLabelBack);
  Posture tilt, twist, flex;
  tilt.lateral_bend_deg = 15.0;
  twist.axial_twist_deg = 20.0;
  flex.flexion_deg = 20.0;
  for (const auto& [name, p] : std::vector<std::pair<const char*, Posture>>{
           {"tilt 15", tilt}, {"twist 20", twist}, {"flexion 20", flex}}) {
    const BodySurface posed = body->pose(p);
    const double residual = test::kabsch_residual(rest.mesh, posed.mesh, back);
    const double motion = test::rms_motion(rest.mesh, posed.mesh, back);
    std::cout << "[ measure  ] makehuman s1 " << name << ": back RMS motion " << motion * 1000
              << " mm, Kabsch residual " << residual * 1000 << " mm\n";
    EXPECT_GT(residual, 0.001) << name;
    EXPECT_LT(residual, motion) << name;
    EXPECT_GT(motion, 0.01) << name;
    EXPECT_LT(motion, 0.15) << name;
  }
  const BodySurface a = body->pose(flex), b = body->pose(flex);
  EXPECT_EQ(a.mesh.vertices, b.mesh.vertices);
  EXPECT_EQ(a.mesh.triangles, rest.mesh.triangles);
}

TEST(MakeHuman, BadSpecs) {
  EXPECT_THROW(load_makehuman_body("/x,colour=red", subject_preset("s1")), std::invalid_argument);
  EXPECT_THROW(load_makehuman_body(",target=a", subject_preset("s1")), std::invalid_argument);
  EXPECT_THROW(load_makehuman_body("/nonexistent", subject_preset("s1")), std::runtime_error);
}

}  // namespace
}  // namespace bathbench
