// The procedural seated body: presets, anthropometry, mesh, labels, skinning and sign conventions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <stdexcept>

#include "datasets/synthetic/anthropometry.hpp"
#include "datasets/synthetic/body.hpp"
#include "datasets/synthetic/skinned_body.hpp"
#include "datasets/synthetic/spine_motion.hpp"
#include "tests/synthetic/body_test_util.hpp"

namespace bathbench {
namespace {

using test::extent;
using test::kabsch_residual;
using test::rms_motion;
using test::vertices_with_label;

const SkinnedBody& skinned(const Body& b) {
  return dynamic_cast<const SkinnedBody&>(b);
}

/// Vertices whose largest skin weight is on a bone with this name.
std::vector<int> vertices_of_bone(const SkinnedBody& b, const std::string& name) {
  std::vector<int> ids;
  for (std::size_t v = 0; v < b.skin().size(); ++v)
    if (b.bones()[b.skin()[v].bone[0]].name == name) ids.push_back(static_cast<int>(v));
  return ids;
}

bool same_bytes(const Mesh& a, const Mesh& b) {
  return a.vertices.size() == b.vertices.size() && a.triangles.size() == b.triangles.size() &&
         std::memcmp(a.vertices.data(), b.vertices.data(),
                     a.vertices.size() * sizeof(a.vertices[0])) == 0 &&
         std::memcmp(a.triangles.data(), b.triangles.data(),
                     a.triangles.size() * sizeof(a.triangles[0])) == 0;
}

class ProceduralBody : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    s1_ = make_procedural_body(subject_preset("s1")).release();
    s2_ = make_procedural_body(subject_preset("s2")).release();
  }
  static void TearDownTestSuite() {
    delete s1_;
    delete s2_;
  }
  static Body* s1_;
  static Body* s2_;
};
Body* ProceduralBody::s1_ = nullptr;
Body* ProceduralBody::s2_ = nullptr;

TEST(SubjectPreset, PaperSubjects) {
  const Subject s1 = subject_preset("s1"), s2 = subject_preset("s2");
  EXPECT_EQ(s1.name, "s1");
  EXPECT_DOUBLE_EQ(s1.stature_m, 1.60);
  EXPECT_DOUBLE_EQ(s1.mass_kg, 50.0);
  EXPECT_EQ(s1.sex, "female");
  EXPECT_DOUBLE_EQ(s2.stature_m, 1.75);
  EXPECT_DOUBLE_EQ(s2.mass_kg, 70.0);
  EXPECT_EQ(s2.sex, "male");
  try {
    subject_preset("s3");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("s3"), std::string::npos);
  }
}

TEST(MakeBody, SpecValues) {
  EXPECT_NE(make_body("procedural", subject_preset("s1")), nullptr);
  try {
    make_body("smpl", subject_preset("s1"));
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("smpl"), std::string::npos);
  }
  EXPECT_THROW(make_body("makehuman:", subject_preset("s1")), std::invalid_argument);
  EXPECT_THROW(make_body("makehuman:/nonexistent/folder", subject_preset("s1")),
               std::runtime_error);
}

// White & Panjabi's levels: the shares add to 1; per level the lumbar spine carries the most
// flexion and the thoracic spine the most axial rotation.
TEST(SpineMotion, SharesFollowTheRangesOfMotion) {
  const Eigen::Vector3d all = spine_share(0, kSpineLevels - 1);
  EXPECT_NEAR((all - Eigen::Vector3d::Ones()).norm(), 0.0, 1e-12);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i = 0; i < kSpineLevels; ++i) sum += spine_share(i, i);
  EXPECT_NEAR((sum - Eigen::Vector3d::Ones()).norm(), 0.0, 1e-12);
  const Eigen::Vector3d l4l5 = spine_share(spine_level("L4-L5"), spine_level("L4-L5"));
  const Eigen::Vector3d t4t5 = spine_share(spine_level("T4-T5"), spine_level("T4-T5"));
  EXPECT_GT(l4l5.x(), 3.0 * t4t5.x());
  EXPECT_GT(t4t5.z(), 3.0 * l4l5.z());
  const Eigen::Vector3d lumbar = spine_share(spine_level("L1-L2"), spine_level("L5-S1"));
  EXPECT_NEAR(lumbar.x(), 74.0 / 150.0, 1e-12);
  EXPECT_NEAR(lumbar.z(), 9.0 / 83.0, 1e-12);
  EXPECT_THROW(spine_level("C5-C6"), std::invalid_argument);
  // Signs: flexion takes +Y toward -Z, bend toward +X, twist takes -Z (the front) toward -X.
  Posture p;
  p.flexion_deg = 30;
  EXPECT_LT((spine_rotation(p, Eigen::Vector3d::Ones()) * Eigen::Vector3d::UnitY()).z(), -0.4);
  p = Posture{};
  p.lateral_bend_deg = 30;
  EXPECT_GT((spine_rotation(p, Eigen::Vector3d::Ones()) * Eigen::Vector3d::UnitY()).x(), 0.4);
  p = Posture{};
  p.axial_twist_deg = 30;
  EXPECT_LT((spine_rotation(p, Eigen::Vector3d::Ones()) * -Eigen::Vector3d::UnitZ()).x(), -0.4);
}

TEST(SkinnedBodyPose, RejectsNonFinitePostures) {
  const auto body = make_procedural_body(subject_preset("s1"));
  Posture p;
  p.axial_twist_deg = std::nan("");
  try {
    body->pose(p);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("axial_twist_deg"), std::string::npos);
  }
}

std::vector<double> breadths(const Anthropometry& a) {
  return {a.biacromial,    a.chest_breadth,      a.chest_depth,
          a.waist_breadth, a.waist_depth,        a.hip_breadth_sitting,
          a.buttock_depth, a.neck_circumference, a.thigh_circumference};
}
std::vector<double> lengths(const Anthropometry& a) {
  return {a.sitting_height,
          a.cervicale_sitting,
          a.acromion_sitting,
          a.back_length,
          a.upper_arm,
          a.forearm,
          a.thigh,
          a.shank,
          a.buttock_knee};
}

TEST(Anthropometry, MonotoneInStatureAndMass) {
  for (const char* sex : {"female", "male"}) {
    const Anthropometry small = anthropometry_for({"a", 1.55, 60.0, sex});
    const Anthropometry tall = anthropometry_for({"b", 1.85, 60.0, sex});
    const Anthropometry heavy = anthropometry_for({"c", 1.55, 85.0, sex});
    const auto bs = breadths(small), bh = breadths(heavy), ls = lengths(small), lt = lengths(tall),
               lh = lengths(heavy);
    for (std::size_t i = 0; i < ls.size(); ++i) {
      EXPECT_GT(lt[i], ls[i]) << sex << " length " << i;
      EXPECT_DOUBLE_EQ(lh[i], ls[i]) << sex << " lengths do not depend on mass, " << i;
    }
    for (std::size_t i = 0; i < bs.size(); ++i) EXPECT_GT(bh[i], bs[i]) << sex << " breadth " << i;
  }
  EXPECT_THROW(anthropometry_for({"x", 0.5, 50.0, "female"}), std::invalid_argument);
  EXPECT_THROW(anthropometry_for({"x", 1.6, 50.0, "other"}), std::invalid_argument);
}

// Ranges: about the 1st to 99th percentile of ANSUR II (Gordon et al. 2014) per sex, rounded
// outward [cm]; s1 is a slim woman (BMI 19.5), s2 a lean man (BMI 22.9).
TEST(Anthropometry, PresetsWithinPublishedRanges) {
  struct Range {
    double lo, hi;
  };
  const Anthropometry f = anthropometry_for(subject_preset("s1"));
  const Anthropometry m = anthropometry_for(subject_preset("s2"));
  auto check = [](double v, Range r, const char* what) {
    EXPECT_GE(v * 100, r.lo) << what;
    EXPECT_LE(v * 100, r.hi) << what;
  };
  check(f.biacromial, {32, 41}, "s1 biacromial");
  check(m.biacromial, {37, 46}, "s2 biacromial");
  check(f.chest_breadth, {23, 33}, "s1 chest breadth");
  check(m.chest_breadth, {27, 38}, "s2 chest breadth");
  check(f.chest_depth, {18, 30}, "s1 chest depth");
  check(m.chest_depth, {20, 32}, "s2 chest depth");
  check(f.waist_breadth, {22, 38}, "s1 waist breadth");
  check(m.waist_breadth, {25, 40}, "s2 waist breadth");
  check(f.hip_breadth_sitting, {32, 48}, "s1 hip breadth sitting");
  check(m.hip_breadth_sitting, {31, 45}, "s2 hip breadth sitting");
  check(f.sitting_height, {78, 93}, "s1 sitting height");
  check(m.sitting_height, {84, 99}, "s2 sitting height");
  check(f.back_length, {35, 45}, "s1 back length C7-waist");
  check(m.back_length, {38, 50}, "s2 back length C7-waist");
}

TEST_F(ProceduralBody, MeshIsCleanClosedAndModerate) {
  for (const Body* b : {s1_, s2_}) {
    const Mesh& m = b->rest().mesh;
    EXPECT_LE(m.triangles.size(), 150000u);
    EXPECT_EQ(b->rest().triangle_label.size(), m.triangles.size());
    for (const auto& v : m.vertices) ASSERT_TRUE(v.allFinite());
    int degenerate = 0;
    for (std::size_t t = 0; t < m.triangles.size(); ++t)
      if (test::triangle_area(m, static_cast<int>(t)) < 1e-9) ++degenerate;  // 0.001 mm^2
    EXPECT_LT(degenerate, static_cast<int>(m.triangles.size() / 1000));
    // Every part is closed and consistently oriented: each directed edge once, its reverse once.
    std::map<std::pair<int, int>, int> directed;
    for (const auto& t : m.triangles)
      for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
    int bad = 0;
    for (const auto& [e, n] : directed)
      if (n != 1 || directed.count({e.second, e.first}) == 0) ++bad;
    EXPECT_EQ(bad, 0);
    // Outward: positive enclosed volume.
    double volume = 0.0;
    for (const auto& t : m.triangles)
      volume += m.vertices[t[0]].cast<double>().dot(
                    m.vertices[t[1]].cast<double>().cross(m.vertices[t[2]].cast<double>())) /
                6.0;
    EXPECT_GT(volume, 0.02);  // [m^3]; the body is 50-70 kg, limbs and torso overlap
  }
}

// Extreme but valid subjects still give a clean closed mesh with a back label.
TEST(ProceduralBodyRange, ExtremeSubjectsStayClean) {
  for (const Subject& subject :
       {Subject{"small", 1.45, 38.0, "female"}, Subject{"heavy", 1.65, 110.0, "female"},
        Subject{"tall", 2.00, 95.0, "male"}}) {
    const auto body = make_procedural_body(subject);
    const BodySurface& s = body->rest();
    for (const auto& v : s.mesh.vertices) ASSERT_TRUE(v.allFinite()) << subject.name;
    std::map<std::pair<int, int>, int> directed;
    for (const auto& t : s.mesh.triangles)
      for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
    int bad = 0;
    for (const auto& [e, n] : directed)
      if (n != 1 || directed.count({e.second, e.first}) == 0) ++bad;
    EXPECT_EQ(bad, 0) << subject.name;
    EXPECT_LE(s.mesh.triangles.size(), 150000u) << subject.name;
    std::cout << "[ measure  ] " << subject.name << ": " << s.mesh.triangles.size()
              << " triangles\n";
    const test::Extent e = extent(s.mesh, vertices_with_label(s, kLabelBack));
    EXPECT_NEAR(e.size().y(), (0.396 - 0.075) * subject.stature_m, 0.03) << subject.name;
  }
}

TEST_F(ProceduralBody, BackLabelSizeAndResolution) {
  for (const Body* b : {s1_, s2_}) {
    const BodySurface& s = b->rest();
    const std::vector<int> back = vertices_with_label(s, kLabelBack);
    ASSERT_GT(back.size(), 1000u);
    // Back skin edges: "a few millimetres" (torso grid built at 4 mm).
    std::vector<double> edges;
    for (std::size_t t = 0; t < s.mesh.triangles.size(); ++t) {
      if (s.triangle_label[t] != kLabelBack) continue;
      for (int k = 0; k < 3; ++k)
        edges.push_back((s.mesh.vertices[s.mesh.triangles[t][k]] -
                         s.mesh.vertices[s.mesh.triangles[t][(k + 1) % 3]])
                            .norm());
    }
    std::sort(edges.begin(), edges.end());
    EXPECT_GT(edges[edges.size() / 2], 0.002);
    EXPECT_LT(edges[edges.size() / 2], 0.0055);
    EXPECT_LT(edges[edges.size() * 99 / 100], 0.008);
    // The back faces the camera (+Z) and sits behind the seat centre.
    const test::Extent e = extent(s.mesh, back);
    EXPECT_GT(e.min.z(), 0.0);
  }
  // s1: C7 at 0.396 H = 63 cm down to the top of the buttocks at 0.075 H = 12 cm: about 51 cm
  // high; between the posterior axillary lines of a slim 160 cm woman (biacromial 35 cm, chest
  // 24.5 cm wide): 26-36 cm wide in X.
  const test::Extent e1 = extent(s1_->rest().mesh, vertices_with_label(s1_->rest(), kLabelBack));
  const test::Extent e2 = extent(s2_->rest().mesh, vertices_with_label(s2_->rest(), kLabelBack));
  for (const auto& [name, e] : {std::pair{"s1", e1}, std::pair{"s2", e2}})
    std::cout << "[ measure  ] procedural " << name << ": back label " << e.size().x() * 100
              << " x " << e.size().y() * 100 << " cm (X x Y)\n";
  EXPECT_GT(e1.size().y(), 0.45);
  EXPECT_LT(e1.size().y(), 0.56);
  EXPECT_GT(e1.size().x(), 0.26);
  EXPECT_LT(e1.size().x(), 0.36);
  EXPECT_GT(e2.size().x(), e1.size().x());
  EXPECT_GT(e2.size().y(), e1.size().y());
  EXPECT_NEAR(e1.min.y(), 0.075 * 1.60, 0.01);
  EXPECT_NEAR(e1.max.y(), 0.396 * 1.60, 0.01);
}

TEST_F(ProceduralBody, SeatedInTheChairFrame) {
  for (const Body* b : {s1_, s2_}) {
    const SkinnedBody& sb = skinned(*b);
    const Mesh& m = b->rest().mesh;
    // Buttocks on the seat: the lowest points behind the hip joints are at Y = 0.
    const double hip_z = sb.bones()[1].joint.z();
    double buttock_min_y = 1e9;
    for (const auto& v : m.vertices)
      if (v.z() > hip_z + 0.02 && v.y() < 0.2)
        buttock_min_y = std::min<double>(buttock_min_y, v.y());
    EXPECT_NEAR(buttock_min_y, 0.0, 0.005);
    // Thighs forward (-Z): the knees are far in front of the back.
    double min_z = 1e9;
    for (const auto& v : m.vertices) min_z = std::min<double>(min_z, v.z());
    EXPECT_LT(min_z, -0.3);
  }
  // The head's top is the sitting height (0.523 H).
  double top = -1e9;
  for (const auto& v : s1_->rest().mesh.vertices) top = std::max<double>(top, v.y());
  EXPECT_NEAR(top, 0.523 * 1.60, 0.01);
}

TEST_F(ProceduralBody, ZeroPostureIsTheBindMeshAndPosesAreDeterministic) {
  const SkinnedBody& b = skinned(*s1_);
  EXPECT_TRUE(same_bytes(b.pose(Posture{}).mesh, b.bind_mesh()));
  EXPECT_TRUE(same_bytes(b.rest().mesh, b.bind_mesh()));
  Posture p;
  p.flexion_deg = 12.5;
  p.lateral_bend_deg = -7.0;
  p.axial_twist_deg = 9.0;
  p.arm_swing_deg = 20.0;
  p.breathing = 0.7;
  p.sway_m = Eigen::Vector3d(0.003, 0.0, -0.002);
  const BodySurface a = b.pose(p), c = b.pose(p);
  EXPECT_TRUE(same_bytes(a.mesh, c.mesh));
  EXPECT_EQ(a.triangle_label, c.triangle_label);
  EXPECT_EQ(a.mesh.triangles, b.bind_mesh().triangles);
  EXPECT_FALSE(same_bytes(a.mesh, b.bind_mesh()));
}

struct Motion {
  const char* name;
  Posture posture;
};

std::vector<Motion> trunk_motions() {
  Posture tilt, twist, flex;
  tilt.lateral_bend_deg = 15.0;
  twist.axial_twist_deg = 20.0;
  flex.flexion_deg = 20.0;
  return {{"tilt 15", tilt}, {"twist 20", twist}, {"flexion 20", flex}};
}

// The back is not rigid: a rigid fit leaves > 1 mm, and the back moves by centimetres (a 15-20
// deg trunk motion over a 50 cm back moves its upper half by 5-15 cm).
TEST_F(ProceduralBody, TrunkMotionsDeformTheBack) {
  for (const auto& [subject, b] : {std::pair{"s1", s1_}, std::pair{"s2", s2_}}) {
    const BodySurface& rest = b->rest();
    const std::vector<int> back = vertices_with_label(rest, kLabelBack);
    for (const Motion& m : trunk_motions()) {
      const BodySurface posed = b->pose(m.posture);
      const double residual = kabsch_residual(rest.mesh, posed.mesh, back);
      const double motion = rms_motion(rest.mesh, posed.mesh, back);
      std::cout << "[ measure  ] " << subject << " " << m.name << ": back RMS motion "
                << motion * 1000 << " mm, Kabsch residual " << residual * 1000 << " mm\n";
      EXPECT_GT(residual, 0.001) << m.name;
      EXPECT_LT(residual, motion) << m.name;  // identity is a rigid candidate
      EXPECT_GT(motion, 0.01) << m.name;
      EXPECT_LT(motion, 0.15) << m.name;
    }
  }
}

TEST_F(ProceduralBody, ArmSwingMovesArmsNotTheBack) {
  const SkinnedBody& b = skinned(*s1_);
  Posture p;
  p.arm_swing_deg = 30.0;
  const BodySurface posed = b.pose(p);
  const std::vector<int> back = vertices_with_label(b.rest(), kLabelBack);
  const std::vector<int> arm_r = vertices_of_bone(b, "arm_r"), arm_l = vertices_of_bone(b, "arm_l");
  const double back_motion = rms_motion(b.rest().mesh, posed.mesh, back);
  const double arm_motion = rms_motion(b.rest().mesh, posed.mesh, arm_r);
  std::cout << "[ measure  ] arm swing 30: arm RMS " << arm_motion * 1000 << " mm, back RMS "
            << back_motion * 1000 << " mm\n";
  EXPECT_GT(arm_motion, 0.08);  // 30 deg about the shoulder, arm ~0.5 m long
  EXPECT_LT(back_motion, 0.006);
  EXPECT_GT(back_motion, 0.0002);  // the scapulae follow a little
  // Right arm flexes (hand forward, -Z), left extends (+Z).
  Eigen::Vector3d dr = Eigen::Vector3d::Zero(), dl = Eigen::Vector3d::Zero();
  for (int v : arm_r) dr += (posed.mesh.vertices[v] - b.rest().mesh.vertices[v]).cast<double>();
  for (int v : arm_l) dl += (posed.mesh.vertices[v] - b.rest().mesh.vertices[v]).cast<double>();
  EXPECT_LT(dr.z(), 0.0);
  EXPECT_GT(dl.z(), 0.0);
}

TEST_F(ProceduralBody, BreathingMovesTheBackAFewMillimetres) {
  Posture p;
  p.breathing = 1.0;
  const BodySurface posed = s1_->pose(p);
  const std::vector<int> back = vertices_with_label(s1_->rest(), kLabelBack);
  double max_d = 0.0;
  double mean_dz = 0.0;
  for (int v : back) {
    const Eigen::Vector3f d = posed.mesh.vertices[v] - s1_->rest().mesh.vertices[v];
    max_d = std::max<double>(max_d, d.norm());
    mean_dz += d.z();
  }
  mean_dz /= back.size();
  const double rms = rms_motion(s1_->rest().mesh, posed.mesh, back);
  std::cout << "[ measure  ] breathing 1: back RMS " << rms * 1000 << " mm, max " << max_d * 1000
            << " mm\n";
  EXPECT_GT(max_d, 0.002);
  EXPECT_LT(max_d, 0.006);
  EXPECT_GT(rms, 0.0005);
  EXPECT_GT(mean_dz, 0.0);  // the posterior chest wall moves out, toward the camera
}

TEST_F(ProceduralBody, SwayTranslatesEverything) {
  Posture p;
  p.sway_m = Eigen::Vector3d(0.004, -0.001, 0.006);
  const BodySurface posed = s1_->pose(p);
  double worst = 0.0;
  for (std::size_t v = 0; v < posed.mesh.vertices.size(); ++v)
    worst = std::max<double>(
        worst,
        ((posed.mesh.vertices[v] - s1_->rest().mesh.vertices[v]).cast<double>() - p.sway_m).norm());
  EXPECT_LT(worst, 1e-6);
}

// Signs of body.hpp, checked on the mean motion of the upper back (above the waist).
TEST_F(ProceduralBody, SignConventions) {
  const BodySurface& rest = s1_->rest();
  std::vector<int> upper, right_upper, left_upper;
  for (int v : vertices_with_label(rest, kLabelBack)) {
    if (rest.mesh.vertices[v].y() < 0.45) continue;
    upper.push_back(v);
    (rest.mesh.vertices[v].x() > 0.05f ? right_upper : left_upper).push_back(v);
  }
  auto mean_motion = [&](const Posture& p, const std::vector<int>& ids) {
    const BodySurface s = s1_->pose(p);
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    for (int v : ids) d += (s.mesh.vertices[v] - rest.mesh.vertices[v]).cast<double>();
    return Eigen::Vector3d(d / ids.size());
  };
  Posture flex, bend, twist, recline;
  flex.flexion_deg = 10;
  bend.lateral_bend_deg = 10;
  twist.axial_twist_deg = 10;
  recline.trunk_recline_deg = 10;
  EXPECT_LT(mean_motion(flex, upper).z(), -0.01);    // toward the knees
  EXPECT_GT(mean_motion(bend, upper).x(), 0.01);     // toward the person's right, +X
  EXPECT_GT(mean_motion(recline, upper).z(), 0.01);  // back toward the camera
  const double right_dz = mean_motion(twist, right_upper).z();
  EXPECT_LT(right_dz, -0.003);  // right shoulder forward, chest turns left
  EXPECT_GT(mean_motion(twist, left_upper).z(), 0.003);
}

}  // namespace
}  // namespace bathbench
