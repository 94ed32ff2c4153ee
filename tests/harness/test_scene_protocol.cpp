// The scene protocol through the harness: one record per cell with the pipeline's scores, the
// Figure 5, 9 and 13 analogues under DIR/images/, Table 3, and pipeline settings that a suite
// names wrongly rejected when it is read.
#include <gtest/gtest.h>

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

Suite scene_suite(const std::string& pipeline) {
  // Three frames at full resolution: segmentation needs the real pixel density.
  const std::string text =
      R"({"format": "bathbench.suite/1", "name": "scene_test", "repeats": 3, "warmup": 1,
          "protocols": ["scene"], "variants": ["icp"], "pipeline": )" +
      pipeline + R"(, "sequences": [{"scenario": "../postures/tilt.json",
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
  EXPECT_NE(table3.find("| tilting | ICP | 3 | "), std::string::npos) << table3;
  EXPECT_NE(table3.find(" | 0.0 | 1 / 1 |"), std::string::npos) << table3;  // none flagged, ok
  EXPECT_TRUE(fs::exists(out / "table3_path.csv"));
  fs::remove_all(out);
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
