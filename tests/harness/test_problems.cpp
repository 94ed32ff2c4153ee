// Issue 18 item 3: `export` writes the pair protocol's problem of each sequence as files, the
// ground truth apart; `score` gives an answer the pair protocol's own metrics, bit for bit, and
// names a missing or invalid answer as a failure.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "bench/harness/problems.hpp"
#include "bench/harness/runner.hpp"
#include "fake_sequence.hpp"

namespace bathbench::harness {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

std::unique_ptr<SequenceSource> open_fake(const SequenceSpec& spec) {
  test::FakeMotion motion;
  motion.frames = 3;
  if (spec.set.count("seed")) motion.seed = std::stoull(spec.set.at("seed"));
  return std::make_unique<test::FakeSequence>(motion);
}

Suite fake_suite() {
  const json text = json::parse(R"({"format": "bathbench.suite/1", "name": "fake", "repeats": 1,
    "warmup": 0, "baselines": [], "variants": ["icp"], "protocols": ["pair"],
    "sequences": [{"scenario": "fake", "set": {"seed": "7"}},
                  {"scenario": "fake", "set": {"seed": "8"}}]})");
  return parse_suite(text, "fake_suite.json", "out");
}

class Problems : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::path(::testing::TempDir()) / ("problems_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "answers");
  }
  void TearDown() override { fs::remove_all(root_); }
  void answer(const std::string& id, const std::string& text) {
    std::ofstream(root_ / "answers" / (id + ".json")) << text;
  }
  fs::path root_;
};

TEST_F(Problems, ExportKeepsTheTruthApartAndScoreMatchesThePairProtocol) {
  const Suite suite = fake_suite();
  const json index = export_problems(suite, open_fake, (root_ / "p").string());
  ASSERT_EQ(index.at("problems").size(), 2u);
  const std::string id = index["problems"][0].at("id");
  EXPECT_EQ(id, "000_fake");
  for (const char* f : {"source.pcd", "target.pcd", "init.txt"}) {
    EXPECT_TRUE(fs::exists(root_ / "p" / "problems" / id / f)) << f;
  }
  // Nothing of the truth among the problems.
  for (const auto& e : fs::recursive_directory_iterator(root_ / "p" / "problems")) {
    EXPECT_EQ(e.path().filename().string().find("mesh"), std::string::npos) << e.path();
    EXPECT_NE(e.path().filename(), "truth.json");
  }
  EXPECT_TRUE(fs::exists(root_ / "p" / "truth" / id / "source_mesh.ply"));

  // The pair protocol's records of icp on the same sequences, and their T as the answers.
  RunOptions options;
  options.progress = false;
  options.command_line = "test";
  const json runs = run_suite(suite, options, open_fake).results.at("runs");
  ASSERT_EQ(runs.size(), 2u);
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const json answer_json = {{"T_target_source", runs[k].at("T_target_source")},
                              {"status", runs[k].at("status")}};
    answer(index["problems"][k].at("id"), answer_json.dump());
  }
  const json scores = score_answers((root_ / "p").string(), (root_ / "answers").string());
  ASSERT_EQ(scores.at("records").size(), 2u);
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const json& s = scores["records"][k];
    SCOPED_TRACE(s.at("id").get<std::string>());
    EXPECT_EQ(s.at("status"), runs[k].at("status"));
    for (const char* key :
         {"rmse_mm", "rmse_x_mm", "floor_rmse_mm", "rot_err_deg", "trans_err_mm", "rmse_normal_mm",
          "nn_rmse_mm", "nn_rmse_z_mm", "nn_voxel_rmse_mm", "n_points"}) {
      ASSERT_TRUE(s.at(key).is_number()) << key;
      EXPECT_EQ(s.at(key), runs[k].at(key)) << key;  // bit for bit
    }
  }
  EXPECT_EQ(scores["summary"].at("successful"), 2);
  EXPECT_GT(scores["records"][0].at("rmse_mm").get<double>(), 0.0);
}

TEST_F(Problems, AMissingOrInvalidAnswerIsAFailureNamedInTheScores) {
  const json index = export_problems(fake_suite(), open_fake, (root_ / "p").string());
  const std::string first = index["problems"][0].at("id"), second = index["problems"][1].at("id");
  answer(first, R"({"status": "ok", "T_target_source": [2,0,0,0, 0,2,0,0, 0,0,2,0, 0,0,0,1]})");
  const json scores = score_answers((root_ / "p").string(), (root_ / "answers").string());
  const json& flagged = scores["records"][0];
  EXPECT_FALSE(flagged.at("success").get<bool>());
  EXPECT_NE(flagged.at("status").get<std::string>().find("non-rigid"), std::string::npos);
  const json& missing = scores["records"][1];
  EXPECT_FALSE(missing.at("success").get<bool>());
  EXPECT_EQ(missing.at("status").get<std::string>().rfind("missing answer: ", 0), 0u);
  EXPECT_TRUE(missing.at("rmse_mm").is_null());
  EXPECT_EQ(scores["summary"].at("missing"), json::array({second}));
  EXPECT_EQ(scores["summary"].at("successful"), 0);

  answer(second, "{\"status\": \"ok\"");
  const json again = score_answers((root_ / "p").string(), (root_ / "answers").string());
  EXPECT_EQ(again["summary"].at("invalid"), json::array({second}));
  EXPECT_NE(again["records"][1].at("status").get<std::string>().find("not valid JSON"),
            std::string::npos);
  EXPECT_NE(scores_table(again).find("0 of 2 successful"), std::string::npos);
}

TEST_F(Problems, AFolderExportDidNotWriteIsNamed) {
  try {
    score_answers((root_ / "answers").string(), (root_ / "answers").string());
    FAIL() << "scored a folder without index.json";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no index.json"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace bathbench::harness
