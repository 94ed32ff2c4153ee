// The perturbation protocol (issue 13): the starts lie exactly at the grid's angle and offset from
// the answer and are the same for the same seed; a run gives one record per draw; doing nothing
// succeeds only from the answer, the oracle everywhere, a registration from near starts; Table 5
// and the suite's perturbation block.
#include <gtest/gtest.h>

#include <cmath>

#include "bench/harness/perturbation_protocol.hpp"
#include "bench/harness/runner.hpp"
#include "bench/harness/sequences.hpp"
#include "bench/harness/tables.hpp"

namespace bathbench::harness {
namespace {

using nlohmann::json;

const std::string kSuiteFile = std::string(BATHBENCH_SOURCE_DIR) + "/scenarios/suites/test.json";

Eigen::Isometry3d some_pose() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.05, -0.02, 0.4);
  return T;
}

TEST(Perturbation, StartsLieAtTheGridsAngleAndOffsetFromTheAnswer) {
  const Eigen::Isometry3d T_best = some_pose();
  const Eigen::Vector3d centre(0.1, 0.2, 1.5);
  for (double angle : {0.0, 10.0, 30.0}) {
    for (double offset : {0.0, 25.0, 100.0}) {
      for (int draw = 0; draw < 5; ++draw) {
        const Eigen::Isometry3d start =
            perturbed_start(T_best, centre, angle, offset, 1, 2, 3, draw);
        const Eigen::Isometry3d move = start * T_best.inverse();
        EXPECT_NEAR(Eigen::AngleAxisd(move.linear()).angle() * 180.0 / M_PI, angle, 1e-9);
        EXPECT_NEAR(1e3 * (move * centre - centre).norm(), offset, 1e-9);  // the centre shifts
      }
    }
  }
}

TEST(Perturbation, TheSameKeyGivesTheSameStartAndAnotherDrawAnother) {
  const Eigen::Isometry3d T = some_pose();
  const Eigen::Vector3d c(0.0, 0.0, 1.0);
  const auto a = perturbed_start(T, c, 20.0, 50.0, 7, 1, 2, 0).matrix();
  EXPECT_EQ(a, perturbed_start(T, c, 20.0, 50.0, 7, 1, 2, 0).matrix());  // bit for bit
  EXPECT_GT((a - perturbed_start(T, c, 20.0, 50.0, 7, 1, 2, 1).matrix()).norm(), 1e-3);
  EXPECT_GT((a - perturbed_start(T, c, 20.0, 50.0, 8, 1, 2, 0).matrix()).norm(), 1e-3);
}

// Axes uniform on the sphere: over many draws the mean axis is near zero and each component's
// mean square near 1/3.
TEST(Perturbation, AxesAreSpreadOverTheSphere) {
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sq = Eigen::Vector3d::Zero();
  const int n = 2000;
  for (int d = 0; d < n; ++d) {
    const Eigen::AngleAxisd aa(
        perturbed_start(I, Eigen::Vector3d::Zero(), 90.0, 0.0, 1, 0, 0, d).linear());
    sum += aa.axis();
    sq += aa.axis().cwiseAbs2();
  }
  EXPECT_LT((sum / n).norm(), 0.06);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(sq[k] / n, 1.0 / 3.0, 0.03);
}

Suite perturbation_suite(const std::string& variants, const std::string& grid) {
  const std::string text =
      R"({"format": "bathbench.suite/1", "name": "perturbation_test", "repeats": 1,
          "warmup": 0, "protocols": ["perturbation"], "variants": )" +
      variants + R"(, "perturbation": )" + grid + R"(,
          "sequence_set": {"frames": 3, "camera.width": 424, "camera.height": 240},
          "sequences": [{"scenario": "../postures/tilt.json", "subjects": ["s1"]}]})";
  return parse_suite(json::parse(text), kSuiteFile, "out");
}

TEST(Perturbation, DoingNothingSucceedsOnlyFromTheAnswerAndTheOracleEverywhere) {
  RunOptions options;
  options.progress = false;
  const Suite suite = perturbation_suite(
      R"(["icp"])", R"({"angles_deg": [0, 30], "offsets_mm": [0, 100], "draws": 2, "seed": 4})");
  const json results = run_suite(suite, options, open_sequence).results;
  int icp_near = 0, records = 0;
  for (const json& r : results.at("runs")) {
    ++records;
    const std::string v = r.at("variant");
    const double angle = r.at("perturbation_deg"), offset = r.at("perturbation_mm");
    SCOPED_TRACE(v + " " + std::to_string(angle) + " " + std::to_string(offset));
    EXPECT_EQ(r.at("protocol"), "perturbation");
    ASSERT_TRUE(r.at("rmse_mm").is_number());
    if (v == "rigid_oracle") {
      EXPECT_TRUE(r.at("success").get<bool>());
    }
    // Doing nothing from the answer is the answer; from 30 degrees or 100 mm it is far off.
    if (v == "identity") {
      EXPECT_EQ(r.at("success").get<bool>(), angle == 0.0 && offset == 0.0);
      if (angle == 0.0 && offset == 0.0) {
        EXPECT_NEAR(r.at("rmse_mm").get<double>(), r.at("floor_rmse_mm").get<double>(), 1e-6);
      }
    }
    if (v == "icp" && angle == 0.0 && offset == 0.0) icp_near += r.at("success").get<bool>();
    // Home is where the backend ends from the answer: the floor itself for both baselines
    // (doing nothing there keeps the answer), so for them returning is succeeding.
    ASSERT_TRUE(r.at("home_rmse_mm").is_number());
    if (v != "icp") {
      EXPECT_NEAR(r.at("home_rmse_mm").get<double>(), r.at("floor_rmse_mm").get<double>(), 1e-6);
      EXPECT_EQ(r.at("returned").get<bool>(), r.at("success").get<bool>());
    } else if (angle == 0.0 && offset == 0.0) {
      EXPECT_TRUE(r.at("returned").get<bool>());  // the same start as home
    }
  }
  EXPECT_EQ(records, 3 * 2 * 2 * 2);  // variants x angles x offsets x draws
  EXPECT_EQ(icp_near, 2);             // ICP started at the answer stays there

  const Table t = perturbation_table(results);
  EXPECT_NE(t.markdown.find("| identity *(baseline)* | 25 |"), std::string::npos) << t.markdown;
  // ...and in the "returned" column: 25 % again, home − floor 0.00 mm.
  EXPECT_NE(t.markdown.find("| 25 | 0.00 |"), std::string::npos) << t.markdown;
  EXPECT_NE(t.markdown.find("| rigid_oracle *(baseline)* | 100 |"), std::string::npos);
  EXPECT_NE(t.csv.find("tilt_s1,s1,identity,true,30,100,2,0,0,0,0,0,"), std::string::npos) << t.csv;
}

TEST(Perturbation, TheSuitesGridIsChecked) {
  const auto fails = [](const std::string& grid, const std::string& what) {
    try {
      perturbation_suite(R"(["icp"])", grid);
      ADD_FAILURE() << grid << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  fails(R"({"angles_deg": [10, 5]})", "perturbation.angles_deg[1]: must be larger");
  fails(R"({"angles_deg": []})", "perturbation.angles_deg: must be an array");
  fails(R"({"offsets_mm": [-1]})", "perturbation.offsets_mm[0]: must be a number in");
  fails(R"({"draws": 0})", "perturbation.draws");
  fails(R"({"success_margin_mm": "2"})", "perturbation.success_margin_mm");
  fails(R"({"axes": 3})", "perturbation.axes: unknown key");
  const Suite s = perturbation_suite(R"(["icp"])", R"({"draws": 3, "success_margin_mm": 1.5})");
  EXPECT_EQ(s.perturbation.draws, 3);
  EXPECT_EQ(s.perturbation.success_margin_mm, 1.5);
  EXPECT_EQ(s.perturbation.angles_deg.size(), 4u);  // the default grid
}

}  // namespace
}  // namespace bathbench::harness
