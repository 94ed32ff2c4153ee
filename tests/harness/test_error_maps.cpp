// Issue 19: the track protocol's per-point error maps for a backend with a local motion. The
// values drawn are the ones the record's normal/tangential RMSE come from (error_split.hpp),
// the rigid floor's column is rigid_oracle's result, the same run writes the same bytes, and a
// run without an output folder writes nothing and records the same.
#include <gtest/gtest.h>

#include <filesystem>

#include "bench/harness/error_split.hpp"
#include "bench/harness/runner.hpp"
#include "datasets/io/atomic_file.hpp"
#include "fake_sequence.hpp"

namespace bathbench::harness {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A sheet that turns, shifts and bends 6 mm at its edges over 4 frames: no rigid T follows it.
std::unique_ptr<SequenceSource> open_bending(const SequenceSpec&) {
  test::FakeMotion motion;
  motion.bend_m = 0.006;
  return std::make_unique<test::FakeSequence>(motion);
}

Suite bending_suite(const std::string& baselines) {
  const std::string text =
      R"({"format": "bathbench.suite/1", "name": "maps", "repeats": 1, "warmup": 0,
          "baselines": )" +
      baselines + R"(, "variants": ["regional", "icp"], "protocols": ["track"],
          "sequences": [{"scenario": "fake"}]})";
  return parse_suite(json::parse(text), "maps.json", "out");
}

json run_into(const Suite& suite, const std::string& out_dir) {
  RunOptions options;
  options.progress = false;
  options.command_line = "test";
  options.out_dir = out_dir;
  return run_suite(suite, options, open_bending).results.at("runs");
}

const json& record_of(const json& runs, const std::string& variant) {
  for (const json& r : runs) {
    if (r.at("variant") == variant) return r;
  }
  throw std::runtime_error("no record of " + variant);
}

std::string fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("bathbench_test_error_maps_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

TEST(TrackErrorMaps, ThePanelsRmsAreTheRecordsFigures) {
  const std::string dir = fresh("a");
  const json runs = run_into(bending_suite(R"(["rigid_oracle"])"), dir);
  const json& local = record_of(runs, "regional");
  const json& oracle = record_of(runs, "rigid_oracle");
  // One map, for the local-motion backend only.
  std::vector<std::string> maps;
  for (const auto& e : fs::directory_iterator(fs::path(dir) / "images")) {
    if (e.path().extension() == ".png") maps.push_back(e.path().filename().string());
  }
  ASSERT_EQ(maps, std::vector<std::string>{"error_maps_tilt_s1_regional.png"});
  const json side = json::parse(read_file(dir + "/images/error_maps_tilt_s1_regional.json"));
  EXPECT_EQ(side.at("kind"), "error_maps");
  EXPECT_GE(side.at("width_px").get<int>(), 800);
  const json& cols = side.at("data").at("columns");
  ASSERT_EQ(cols.size(), 3u);
  EXPECT_EQ(side.at("data").at("n_points"), local.at("n_points"));
  // The local motion's column is the record's figure; the rigid summary's is rigid_rmse_*.
  EXPECT_DOUBLE_EQ(cols[2].at("normal_rms_mm").get<double>(),
                   local.at("rmse_normal_mm").get<double>());
  EXPECT_DOUBLE_EQ(cols[2].at("tangential_rms_mm").get<double>(),
                   local.at("rmse_tangential_mm").get<double>());
  EXPECT_DOUBLE_EQ(cols[1].at("normal_rms_mm").get<double>(),
                   local.at("rigid_rmse_normal_mm").get<double>());
  EXPECT_DOUBLE_EQ(cols[1].at("tangential_rms_mm").get<double>(),
                   local.at("rigid_rmse_tangential_mm").get<double>());
  // The floor's column is where rigid_oracle's chain landed (equal but for the chain's rounding).
  EXPECT_NEAR(cols[0].at("normal_rms_mm").get<double>(), oracle.at("rmse_normal_mm").get<double>(),
              1e-9);
  EXPECT_NEAR(cols[0].at("tangential_rms_mm").get<double>(),
              oracle.at("rmse_tangential_mm").get<double>(), 1e-9);
  // The bend is real: the floor is not zero and its error has both parts.
  EXPECT_GT(oracle.at("floor_rmse_mm").get<double>(), 0.5);
  EXPECT_GT(cols[0].at("normal_rms_mm").get<double>(), 0.1);
  EXPECT_GT(cols[0].at("tangential_rms_mm").get<double>(), 0.1);
  // The caption names each panel with its RMS.
  const std::string caption = side.at("caption");
  EXPECT_NE(caption.find("rigid floor"), std::string::npos) << caption;
  EXPECT_NE(caption.find("regional's local motion (RMS normal"), std::string::npos) << caption;

  // Same run, same bytes.
  const std::string again = fresh("b");
  run_into(bending_suite(R"(["rigid_oracle"])"), again);
  EXPECT_EQ(read_file(dir + "/images/error_maps_tilt_s1_regional.png"),
            read_file(again + "/images/error_maps_tilt_s1_regional.png"));

  // Figures off (no output folder): nothing drawn, the same metrics.
  const json off = run_into(bending_suite(R"(["rigid_oracle"])"), "");
  for (const char* key : {"rmse_mm", "rmse_normal_mm", "rmse_tangential_mm", "rigid_rmse_normal_mm",
                          "rigid_rmse_tangential_mm"}) {
    EXPECT_EQ(record_of(off, "regional").at(key), local.at(key)) << key;
  }
}

TEST(TrackErrorMaps, WithoutTheOracleInTheRunNoFloorColumn) {
  const std::string dir = fresh("c");
  run_into(bending_suite("[]"), dir);
  const json side = json::parse(read_file(dir + "/images/error_maps_tilt_s1_regional.json"));
  ASSERT_EQ(side.at("data").at("columns").size(), 2u);
  EXPECT_EQ(side.at("caption").get<std::string>().find("rigid floor"), std::string::npos);
}

// The split itself: e = (3, 0, 4) mm against a normal along z is 4 mm across the skin and 3 mm
// along it, and evaluate_moved's RMSE are the RMS of exactly these values.
TEST(ErrorSplit, AlongTheNormalAndAlongTheSkin) {
  Correspondences truth;
  for (int k = 0; k < 4; ++k) {
    truth.source.emplace_back(0.1 * k, 0.02 * k * k, 0.8);
    truth.target.push_back(truth.source.back());
    truth.normal.emplace_back(0.0, 0.0, 1.0);
  }
  Vectors moved;
  for (const auto& p : truth.target) moved.push_back(p + Eigen::Vector3d(0.003, 0.0, -0.004));
  moved[1] = truth.target[1];
  const ErrorSplit split = split_errors(truth, moved);
  EXPECT_NEAR(split.normal_mm[0], 4.0, 1e-9);
  EXPECT_NEAR(split.tangential_mm[0], 3.0, 1e-9);
  EXPECT_EQ(split.normal_mm[1], 0.0);
  const PairMetrics m = evaluate_moved(truth, {moved, {}, {}}, Eigen::Isometry3d::Identity(),
                                       Eigen::Isometry3d::Identity(), {});
  EXPECT_EQ(m.rmse_normal_mm, rms_of(split.normal_mm));
  EXPECT_EQ(m.rmse_tangential_mm, rms_of(split.tangential_mm));
  EXPECT_NEAR(m.rmse_normal_mm, std::sqrt(3.0 / 4.0) * 4.0, 1e-9);
  moved.pop_back();
  EXPECT_THROW(split_errors(truth, moved), std::invalid_argument);
  truth.normal.clear();
  EXPECT_THROW(split_errors(truth, truth.target), std::invalid_argument);
}

}  // namespace
}  // namespace bathbench::harness
