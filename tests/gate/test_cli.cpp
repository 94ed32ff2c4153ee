// `bathbench compare` as CI calls it: the built binary's exit codes (0 pass, 1 regression,
// 2 unusable input) and its table, on hand-made results files.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/gate/fixture.hpp"

namespace bathbench::gate {
namespace {

using nlohmann::json;

const std::string kBinary = std::string(BATHBENCH_BINARY_DIR) + "/bin/bathbench";

std::string scratch(const std::string& name) {
  return ::testing::TempDir() + "gate_cli_" + std::to_string(::getpid()) + "_" + name;
}

std::string write(const std::string& name, const json& content) {
  const std::string path = scratch(name);
  std::ofstream(path) << content.dump(1);
  return path;
}

struct Outcome {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

Outcome run(const std::string& arguments) {
  const std::string log = scratch("log.txt");
  const int status =
      std::system((kBinary + " compare " + arguments + " > " + log + " 2>&1").c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

TEST(GateCli, ExitCodes) {
  const json baseline = make_results();
  const std::string a = write("a.json", baseline);

  Outcome same = run("--baseline " + a + " --current " + a);
  EXPECT_EQ(same.exit_code, 0) << same.output;
  EXPECT_NE(same.output.find("PASS"), std::string::npos);
  EXPECT_NE(same.output.find("| paper | tilt/s1/tilt | pair | speed_ratio |"), std::string::npos)
      << same.output;

  json worse = baseline;
  for (json& run : worse["runs"]) run["rmse_mm"] = run["rmse_mm"].get<double>() * 1.5;
  Outcome regressed = run("--baseline " + a + " --current " + write("worse.json", worse));
  EXPECT_EQ(regressed.exit_code, 1) << regressed.output;
  EXPECT_NE(regressed.output.find("**REGRESSED**"), std::string::npos);
  // Loose enough tolerances let it pass.
  EXPECT_EQ(run("--baseline " + a + " --current " + scratch("worse.json") +
                " --rmse-abs-mm 5 --format json")
                .exit_code,
            0);

  json missing = baseline;
  missing["runs"].erase(missing["runs"].begin());
  Outcome unusable = run("--baseline " + a + " --current " + write("missing.json", missing));
  EXPECT_EQ(unusable.exit_code, 2) << unusable.output;
  EXPECT_NE(unusable.output.find("runs missing"), std::string::npos);
  EXPECT_NE(unusable.output.find("icp | tilt/s1/tilt | pair | repeat 0"), std::string::npos)
      << unusable.output;

  json other = baseline;
  other["meta"]["suite"]["name"] = "variants";
  EXPECT_EQ(run("--baseline " + a + " --current " + write("other.json", other)).exit_code, 2);
  EXPECT_EQ(run("--baseline " + a + " --current " + scratch("no_such.json")).exit_code, 2);
  EXPECT_EQ(run("--baseline " + a + " --current " + a + " --speed-rel -1").exit_code, 2);
  EXPECT_EQ(run("--baseline " + a).exit_code, 2);  // --current missing

  // A malformed figure is unusable input (2), named with its file and record, not a regression.
  for (const json& bad : {json("n/a"), json::object(), json(true)}) {
    json malformed = baseline;
    malformed["runs"][2]["rmse_mm"] = bad;
    const std::string m = write("malformed.json", malformed);
    for (const std::string& order :
         {"--baseline " + a + " --current " + m, "--baseline " + m + " --current " + a}) {
      const Outcome o = run(order);
      EXPECT_EQ(o.exit_code, 2) << o.output;
      EXPECT_NE(o.output.find(m + ": runs[2].rmse_mm (paper | tilt | pair, repeat 0)"),
                std::string::npos)
          << o.output;
    }
  }
  // NaN is not JSON: a syntax error, named by its line and column only.
  const std::string nan_file = scratch("nan.json");
  std::ofstream(nan_file) << "{\"runs\": [NaN]}";
  const Outcome nan = run("--baseline " + a + " --current " + nan_file);
  EXPECT_EQ(nan.exit_code, 2) << nan.output;
  EXPECT_NE(nan.output.find(nan_file + ": not valid JSON (syntax error at line 1, column 11)"),
            std::string::npos)
      << nan.output;
}

// The gate's exit code when a tracking path's within-tolerance share on the frames after the
// reference falls from ~100 % to 35 % (issue 13's arch regression): 1.
TEST(GateCli, ScenePathShareFallingFailsWithExitCodeOne) {
  json baseline = make_results();
  json scene = json::array();
  for (const json& run : baseline["runs"]) {
    if (run["protocol"] != "pair") continue;
    json r = run;
    r["protocol"] = "scene";
    r["cell"] = r["cell"].get<int>() + 100;
    r["path_rmse_mm"] = 9.7;
    r["path_normal_max_mm"] = 8.0;
    r["path_tangential_max_mm"] = 20.0;
    r["path_within_tolerance"] = 0.9996;
    r["scored_path_within_tolerance"] = 0.9996;
    r["scored_path_rmse_mm"] = 9.7;
    r["seg_iou"] = 0.8;
    scene.push_back(r);
  }
  for (const json& r : scene) baseline["runs"].push_back(r);
  const std::string good = write("scene_good.json", baseline);
  EXPECT_EQ(run("--baseline " + good + " --current " + good).exit_code, 0);
  json bad = baseline;
  for (json& r : bad["runs"]) {
    if (r["protocol"] == "scene" && r["variant"] == "paper") {
      r["scored_path_within_tolerance"] = 0.352;
      r["path_within_tolerance"] = 0.352;
    }
  }
  const Outcome failed = run("--baseline " + good + " --current " + write("scene_bad.json", bad));
  EXPECT_EQ(failed.exit_code, 1) << failed.output;
  EXPECT_NE(failed.output.find("scored_path_within_tolerance"), std::string::npos) << failed.output;
}

TEST(GateCli, JsonFormat) {
  const std::string a = write("a.json", make_results());
  const Outcome out = run("--baseline " + a + " --current " + a + " --format json");
  ASSERT_EQ(out.exit_code, 0) << out.output;
  const json report = json::parse(out.output);
  EXPECT_EQ(report["format"], "bathbench.compare/1");
  EXPECT_EQ(report["regressed"], false);
  EXPECT_EQ(report["cells"].size(), 8u);
}

}  // namespace
}  // namespace bathbench::gate
