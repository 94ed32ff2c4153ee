// The robot's brush and arm in the view (issue 17 item 3): its pixels carry their own label, the
// share of the back it hides is measured (and is exactly 0 without it), frames without it are
// unchanged, the brush moves between frames and sits on the skin, and bad settings name their key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <set>
#include <stdexcept>

#include "datasets/sequence/occluder.hpp"
#include "datasets/sequence/synthetic_sequence.hpp"

namespace bathbench {
namespace {

const std::string kTilt = std::string(BATHBENCH_SOURCE_DIR) + "/scenarios/postures/tilt.json";

std::vector<std::string> quarter(std::vector<std::string> extra = {}) {
  extra.insert(extra.begin(), {"frames=4", "camera.width=424", "camera.height=240"});
  return extra;
}

std::unique_ptr<SyntheticSequence> with_robot(const std::string& subject = "s1") {
  return make_synthetic_sequence(kTilt, quarter({"subject=" + subject, "occluder.enabled=true"}));
}

// The first triangle index of the occluder in the combined mesh.
int first_robot_triangle(const SyntheticSequence& s) {
  const auto& l = s.triangle_labels();
  return static_cast<int>(std::find(l.begin(), l.end(), kLabelOccluder) - l.begin());
}

TEST(Occluder, PixelsCarryTheOccluderLabelAndComeFromItsTriangles) {
  const auto seq = with_robot();
  const int first = first_robot_triangle(*seq);
  ASSERT_LT(first, static_cast<int>(seq->triangle_labels().size()));
  for (int i = 0; i < seq->info().frame_count; ++i) {
    const PointTable f = seq->frame(i);
    std::size_t robot = 0;
    for (std::size_t k = 0; k < f.size(); ++k) {
      if (f.face[k] >= first) {
        EXPECT_EQ(f.label[k], kLabelOccluder) << "frame " << i << " pixel " << k;
      }
      if (f.label[k] == kLabelOccluder) {
        ++robot;
        EXPECT_GE(f.face[k], first);
      }
    }
    EXPECT_GT(robot, 100u) << "frame " << i;  // 75 mm at ~0.9 m is ~20 px across at 424 px
  }
  // The empty chair has no robot.
  const PointTable bg = *seq->background();
  EXPECT_EQ(std::count(bg.label.begin(), bg.label.end(), kLabelOccluder), 0);
}

TEST(Occluder, HidesPartOfTheBackAndNothingWithout) {
  for (const char* subject : {"s1", "s2"}) {
    const auto seq = with_robot(subject);
    const auto none = make_synthetic_sequence(kTilt, quarter({std::string("subject=") + subject}));
    for (int i = 0; i < seq->info().frame_count; ++i) {
      const double share = seq->occluded_back_share(i).value();
      std::printf("%s frame %d: occluded back share %.4f\n", subject, i, share);
      EXPECT_GT(share, 0.0) << subject << " frame " << i;
      EXPECT_LT(share, 0.5) << subject << " frame " << i;
      EXPECT_EQ(none->occluded_back_share(i).value(), 0.0);
      // The measured frames agree: fewer back pixels with the robot in front.
      const PointTable a = seq->frame(i), b = none->frame(i);
      const auto back = [](const PointTable& t) {
        return std::count(t.label.begin(), t.label.end(), kLabelBack);
      };
      EXPECT_LT(back(a), back(b)) << subject << " frame " << i;
    }
  }
}

TEST(Occluder, OffLeavesFramesMeshesAndManifestUnchanged) {
  const auto plain = make_synthetic_sequence(kTilt, quarter());
  const auto off = make_synthetic_sequence(kTilt, quarter({"occluder.enabled=false"}));
  const auto on = with_robot();
  // The same manifest, apart from the recorded override itself.
  auto g_plain = plain->info().generator, g_off = off->info().generator;
  EXPECT_EQ(g_off.at("set"), R"({"camera.height":"240","camera.width":"424","frames":"4",)"
                             R"("occluder.enabled":"false"})");
  g_plain.erase("set");
  g_off.erase("set");
  EXPECT_EQ(g_plain, g_off);
  EXPECT_EQ(plain->info().generator.count("occluder"), 0u);
  EXPECT_EQ(on->info().generator.count("occluder"), 1u);
  EXPECT_EQ(plain->triangle_labels(), off->triangle_labels());
  for (int i = 0; i < plain->info().frame_count; ++i) {
    const PointTable a = plain->frame(i), b = off->frame(i);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      ASSERT_EQ(a.label[k], b.label[k]);
      ASSERT_EQ(a.face[k], b.face[k]);
      ASSERT_EQ(std::memcmp(a.xyz[k].data(), b.xyz[k].data(), sizeof(float) * 3), 0);
    }
    // With the robot, the body and the room are the same triangles at the same places.
    const Mesh m = plain->mesh(i), r = on->mesh(i);
    ASSERT_GT(r.triangles.size(), m.triangles.size());
    EXPECT_TRUE(std::equal(m.triangles.begin(), m.triangles.end(), r.triangles.begin()));
    EXPECT_TRUE(std::equal(m.vertices.begin(), m.vertices.end(), r.vertices.begin()));
  }
}

TEST(Occluder, BrushMovesBetweenFramesAndSitsOffTheSkin) {
  const auto seq = with_robot();
  std::set<std::vector<int>> footprints;
  for (int i = 0; i < seq->info().frame_count; ++i) {
    const PointTable f = seq->frame(i);
    std::vector<int> pixels;
    for (std::size_t k = 0; k < f.size(); ++k) {
      if (f.label[k] == kLabelOccluder) pixels.push_back(static_cast<int>(k));
    }
    footprints.insert(pixels);
  }
  EXPECT_EQ(footprints.size(), 4u);  // every frame shows the robot somewhere else

  // In the chair frame: the brush's skin side is gap_m above the highest back vertex under it.
  const Scenario& sc = seq->scenario();
  const std::unique_ptr<Body> body = make_body(sc.body, sc.person);
  const BodySurface start = body->pose(posture_at(sc, 0.0));
  const BackExtent extent = back_extent(start);
  EXPECT_GT(extent.hi.y() - extent.lo.y(), 0.2);
  for (int i = 0; i < sc.frame_count(); ++i) {
    const double t = sc.frame_time_s(i);
    const BodySurface posed = body->pose(posture_at(sc, t));
    const SceneMesh robot = make_occluder(sc.occluder, extent, posed, t);
    const Eigen::Vector2d c = brush_xy(sc.occluder, extent, t);
    const Eigen::Vector3f face = robot.mesh.vertices[0];  // the brush's axis at the skin side
    EXPECT_NEAR(face.x(), c.x(), 1e-6);
    EXPECT_NEAR(face.y(), c.y(), 1e-6);
    double highest = -1e9;
    for (std::size_t tri = 0; tri < posed.mesh.triangles.size(); ++tri) {
      if (posed.triangle_label[tri] != kLabelBack) continue;
      for (int v = 0; v < 3; ++v) {
        const Eigen::Vector3d p = posed.mesh.vertices[posed.mesh.triangles[tri][v]].cast<double>();
        if ((p.head<2>() - c).norm() <= sc.occluder.brush_diameter_m / 2)
          highest = std::max(highest, p.z());
      }
    }
    ASSERT_GT(highest, -1e8) << "no back under the brush at frame " << i;
    EXPECT_NEAR(face.z() - highest, sc.occluder.gap_m, 1e-5);
    // The brush stays on the back: inside the extent.
    EXPECT_GE(c.x(), extent.lo.x());
    EXPECT_LE(c.x(), extent.hi.x());
    EXPECT_GE(c.y(), extent.lo.y());
    EXPECT_LE(c.y(), extent.hi.y());
  }
}

TEST(Occluder, PathCoversShoulderToLumbarAndSideToSide) {
  OccluderSettings s;
  BackExtent e;
  e.lo = {-0.2, 0.1};
  e.hi = {0.2, 0.6};
  const double r = s.brush_diameter_m / 2;
  EXPECT_NEAR(brush_xy(s, e, 0.0).y(), 0.6 - r, 1e-12);             // the top
  EXPECT_NEAR(brush_xy(s, e, s.period_s / 2).y(), 0.1 + r, 1e-12);  // the bottom
  double lo_x = 1, hi_x = -1;
  for (int k = 0; k <= 400; ++k) {
    const double x = brush_xy(s, e, s.period_s * k / 400.0).x();
    lo_x = std::min(lo_x, x);
    hi_x = std::max(hi_x, x);
  }
  EXPECT_NEAR(lo_x, -0.2 + r, 1e-3);
  EXPECT_NEAR(hi_x, 0.2 - r, 1e-3);
}

void expect_rejected(const std::vector<std::string>& set, const std::string& key) {
  try {
    (void)load_scenario(kTilt, set);
    ADD_FAILURE() << "accepted " << set.back();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tilt.json: " + key + ":"), std::string::npos) << e.what();
  }
}

TEST(Occluder, BadSettingsNameTheirKey) {
  expect_rejected({"occluder.enabled=1"}, "occluder.enabled");
  expect_rejected({"occluder.enabled=true", "occluder.brush_diameter_mm=0"},
                  "occluder.brush_diameter_mm");
  expect_rejected({"occluder.enabled=true", "occluder.period_s=-1"}, "occluder.period_s");
  expect_rejected({"occluder.enabled=true", "occluder.strokes=1.5"}, "occluder.strokes");
  expect_rejected({"occluder.enabled=true", "occluder.base_mm=[1,2]"}, "occluder.base_mm");
  expect_rejected({"occluder.enabled=true", "occluder.colour=red"}, "occluder.colour");
  expect_rejected({"occluder.gap_mm=3"}, "occluder");  // set while off
  EXPECT_NO_THROW((void)load_scenario(kTilt, {"occluder.enabled=true", "occluder.gap_mm=3"}));
}

}  // namespace
}  // namespace bathbench
