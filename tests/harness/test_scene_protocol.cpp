// The scene protocol through the harness: one record per cell with the pipeline's scores, the
// Figure 5, 9 and 13 analogues under DIR/images/, Table 3, and pipeline settings that a suite
// names wrongly rejected when it is read.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "bench/harness/runner.hpp"
#include "bench/harness/sequences.hpp"
#include "bench/harness/tables.hpp"
#include "datasets/io/atomic_file.hpp"

namespace bathbench::harness {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

const std::string kSuiteFile = std::string(BATHBENCH_SOURCE_DIR) + "/scenarios/suites/test.json";

Suite scene_suite(const std::string& pipeline, const std::string& baselines = "[]") {
  // Three frames at full resolution: segmentation needs the real pixel density.
  const std::string text =
      R"({"format": "bathbench.suite/1", "name": "scene_test", "repeats": 3, "warmup": 1,
          "protocols": ["scene"], "variants": ["icp"], "baselines": )" +
      baselines + R"(, "pipeline": )" + pipeline +
      R"(, "sequences": [{"scenario": "../postures/tilt.json",
          "set": {"frames": 3}, "subjects": ["s1"]}]})";
  return parse_suite(json::parse(text), kSuiteFile, "out");
}

TEST(SceneProtocol, RecordsScoresFiguresAndTable3) {
  const fs::path out = fs::temp_directory_path() / "bathbench_test_scene_protocol";
  fs::remove_all(out);
  RunOptions options;
  options.progress = false;
  options.out_dir = out.string();
  const Suite suite = scene_suite(R"({"frame_step": 1})");
  const json results = run_suite(suite, options, open_sequence).results;

  const json& runs = results.at("runs");
  ASSERT_EQ(runs.size(), 1u);  // one record per cell, whatever the repeats
  const json& r = runs[0];
  EXPECT_EQ(r.at("protocol"), "scene");
  EXPECT_EQ(r.at("status"), "ok");
  EXPECT_EQ(r.at("frames"), 3);
  EXPECT_EQ(r.at("source_frame"), 0);
  EXPECT_EQ(r.at("target_frame"), 2);
  EXPECT_EQ(r.at("path"), "bow");
  EXPECT_EQ(r.at("pipeline").at("frame_step"), "1");
  // The generator's labels score the recognised back (test_pipeline_scene measures 0.8).
  EXPECT_GT(r.at("seg_iou").get<double>(), 0.7);
  const double within = r.at("path_within_tolerance").get<double>();
  EXPECT_GE(within, 0.0);
  EXPECT_LE(within, 1.0);
  EXPECT_GT(r.at("path_points_scored").get<int>(), 100);
  EXPECT_EQ(r.at("frame_latency_s").size(), 3u);
  EXPECT_EQ(r.at("frame_flagged").size(), 3u);
  EXPECT_TRUE(r.at("registration_median_s").is_number());

  for (const char* name : {"scene_back_tilt_s1_icp", "regions_tilt_s1_icp", "path_tilt_s1_icp"}) {
    EXPECT_TRUE(fs::exists(out / "images" / (std::string(name) + ".png"))) << name;
    EXPECT_TRUE(fs::exists(out / "images" / (std::string(name) + ".json"))) << name;
  }

  write_tables(out.string(), results);
  const std::string table3 = read_file((out / "table3_path.md").string());
  EXPECT_NE(table3.find("| tilting | ICP | 2 | "), std::string::npos) << table3;  // after frame 0
  EXPECT_NE(table3.find(" | 0.0 | 1 / 1 |"), std::string::npos) << table3;  // none flagged, ok
  EXPECT_TRUE(fs::exists(out / "table3_path.csv"));
  fs::remove_all(out);
}

// The scene's baselines: identity leaves the path where frame 0 put it, rigid_oracle moves it
// by the skin's best rigid transform each frame, which on a tilt (the trunk moves by cm) follows
// the skin far better; Table 3 scores the frames after frame 0 only.
TEST(SceneProtocol, BaselinesAndTheFramesAfterTheReference) {
  RunOptions options;
  options.progress = false;
  const Suite suite = scene_suite(R"({"frame_step": 1})", R"(["identity", "rigid_oracle"])");
  const json runs = run_suite(suite, options, open_sequence).results.at("runs");
  ASSERT_EQ(runs.size(), 3u);
  const json& identity = runs[1];
  const json& oracle = runs[2];
  EXPECT_EQ(identity.at("variant"), "identity");
  EXPECT_EQ(oracle.at("variant"), "rigid_oracle");
  for (const json* r : {&runs[0], &identity, &oracle}) {
    EXPECT_EQ(r->at("status"), "ok");
    EXPECT_EQ(r->at("scored_frames"), 2);  // frames 1 and 2, not frame 0
    EXPECT_EQ(r->at("frame_path_rmse_mm").size(), 3u);
    const int worst = r->at("scored_worst_frame");
    EXPECT_TRUE(worst == 1 || worst == 2) << worst;
    const double median = r->at("scored_frame_rmse_median_mm");
    EXPECT_LE(median, r->at("scored_frame_rmse_max_mm").get<double>());
    // The pooled RMSE of the scored frames lies between their smallest and largest frame RMSE.
    const double f1 = r->at("frame_path_rmse_mm")[1], f2 = r->at("frame_path_rmse_mm")[2];
    const double pooled = r->at("scored_path_rmse_mm");
    EXPECT_GE(pooled, std::min(f1, f2) - 1e-9);
    EXPECT_LE(pooled, std::max(f1, f2) + 1e-9);
    EXPECT_NEAR(r->at("scored_frame_rmse_max_mm").get<double>(), std::max(f1, f2), 1e-9);
    const double n = r->at("scored_path_normal_rmse_mm"),
                 t = r->at("scored_path_tangential_rmse_mm");
    EXPECT_NEAR(n * n + t * t, pooled * pooled, 1e-6 * pooled * pooled);
  }
  EXPECT_EQ(identity.at("baseline"), true);
  EXPECT_EQ(identity.at("frames_flagged"), 0);
  EXPECT_LT(oracle.at("scored_path_rmse_mm").get<double>(),
            identity.at("scored_path_rmse_mm").get<double>());
  const std::string table3 = path_table(run_suite(suite, options, open_sequence).results).markdown;
  EXPECT_NE(table3.find("| tilting | No registration (identity) | 2 | "), std::string::npos)
      << table3;
}

TEST(SceneProtocol, UnknownPipelineSettingIsRejectedWithTheSuiteFile) {
  try {
    scene_suite(R"({"frame_stride": 2})");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("test.json"), std::string::npos) << what;
    EXPECT_NE(what.find("pipeline.frame_stride"), std::string::npos) << what;
  }
  EXPECT_THROW(scene_suite(R"({"frame_step": "many"})"), std::invalid_argument);
}

}  // namespace
}  // namespace bathbench::harness
