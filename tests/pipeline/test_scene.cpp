// The pipeline on the synthetic generator: landmarks against the body's own anthropometry, and
// the whole scene-to-path run on a short posture sequence against its ground truth.
#include <gtest/gtest.h>

#include "algorithms/pipeline/scene_pipeline.hpp"
#include "algorithms/registration/registry.hpp"
#include "datasets/sequence/synthetic_sequence.hpp"
#include "datasets/synthetic/anthropometry.hpp"

namespace bathbench {
namespace {

std::string scenario(const std::string& name) {
  return std::string(BATHBENCH_SOURCE_DIR) + "/scenarios/postures/" + name + ".json";
}

TEST(ScenePipeline, LandmarksMatchTheGeneratedBody) {
  for (const std::string subject : {"s1", "s2"}) {
    const auto seq = make_synthetic_sequence(scenario("tilt"), {"subject=" + subject});
    const Anthropometry a = anthropometry_for(subject_preset(subject));
    const PointTable frame = seq->frame(0);
    const auto background = seq->background();
    const Eigen::Isometry3d T = seq->info().T_chair_camera;
    const PreprocessResult pre = preprocess(frame, &*background, T, PreprocessSettings{});
    std::vector<Eigen::Vector3f> body;
    for (int i : pre.indices) body.push_back(T.cast<float>() * frame.xyz[i]);
    const BackSegmentation seg = segment_back(body, SegmentationSettings{});
    ASSERT_TRUE(seg.ok) << subject << ": " << seg.status;
    const BackLandmarks& L = seg.landmarks;
    // Shoulder line at the acromion height; its points include the deltoid's soft tissue,
    // which lies up to ~25 mm outside the acromion.
    EXPECT_NEAR(L.y_shoulder, a.acromion_sitting, 0.015) << subject;
    EXPECT_NEAR(-L.shoulder_left.x(), 0.5 * a.biacromial, 0.025) << subject;
    EXPECT_NEAR(L.shoulder_right.x(), 0.5 * a.biacromial, 0.025) << subject;
    EXPECT_GT(L.shoulder_right.x(), 0.5 * a.biacromial - 0.005) << subject;
    // Hip points: the seated hip breadth.
    EXPECT_NEAR(L.hip_right.x() - L.hip_left.x(), a.hip_breadth_sitting, 0.010) << subject;
    // Waist: the thinnest slice has the waist's breadth (within 15 mm). Its height is poorly
    // conditioned (the width changes by a few mm over +-40 mm there; s2 measured 13 and 29 mm
    // above the natural waist in two generator versions), so only the band is asserted.
    EXPECT_NEAR(L.waist_width_m, a.waist_breadth, 0.015) << subject;
    EXPECT_NEAR(L.y_waist, a.waist_sitting, 0.040) << subject;
    EXPECT_GE(L.y_waist, L.y_hip + 0.20);
    EXPECT_LE(L.y_waist, L.y_hip + 0.40);
    EXPECT_NEAR(L.x_centre, 0.0, 0.005) << subject;  // seated upright at the chair's centre
  }
}

TEST(ScenePipeline, FollowsAShortTiltWithinTheBrushTolerance) {
  const auto seq = make_synthetic_sequence(scenario("tilt"), {"frames=4"});
  ASSERT_EQ(seq->info().frame_count, 4);
  auto backend = make_backend("icp");
  ScenePipelineSettings s;
  const SceneRun run = run_scene_pipeline(*seq, *backend, s);
  ASSERT_TRUE(run.ok) << run.status;
  ASSERT_EQ(run.frames.size(), 4u);
  EXPECT_GT(run.preset.points.size(), 100u);
  EXPECT_EQ(run.n_flagged, 0);
  for (const SceneFrame& f : run.frames) {
    EXPECT_EQ(f.segmentation_status, "ok");
    EXPECT_GT(f.segmentation.iou, 0.70) << "frame " << f.index;
    EXPECT_GT(f.segmentation.precision, 0.90) << "frame " << f.index;
    ASSERT_TRUE(f.has_path_error);
    EXPECT_EQ(f.path_error.n_unanchored, 0);
  }
  // Frame 0: the fitted path lies on the skin: RMSE of the fit (depth noise ~1 mm, 10 mm
  // slabs) and, at worst, inside the bristles (the fifth-degree slices bridge the spine groove,
  // measured 5.8 mm there).
  EXPECT_LT(run.frames[0].path_error.rmse_m, 0.0025);
  EXPECT_LT(run.frames[0].path_error.normal_max_m, 0.012);
  EXPECT_GE(run.path_error.within_share, 0.95);
}

}  // namespace
}  // namespace bathbench
