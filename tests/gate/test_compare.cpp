// The regression gate on hand-made results files: identical files pass, a 50% worse RMSE, a
// variant slowed 3x against an unchanged reference and a run that now fails are regressions;
// missing runs, different suites and bad files are unusable input (std::invalid_argument).
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <utility>

#include "bench/gate/calibration.hpp"
#include "bench/gate/compare.hpp"
#include "bench/gate/render.hpp"
#include "bench/gate/results_file.hpp"
#include "tests/gate/fixture.hpp"

namespace bathbench::gate {
namespace {

using nlohmann::json;

Comparison compare(const json& baseline, const json& current, const Tolerances& tol = {}) {
  check_results(baseline, "A.json");
  check_results(current, "B.json");
  return compare_results(baseline, current, tol, "A.json", "B.json");
}

const MetricRow& row_of(const Comparison& c, const std::string& variant, const std::string& seq,
                        const std::string& protocol, const std::string& metric) {
  for (const auto& cell : c.cells) {
    if (cell.key.variant != variant || cell.key.scenario != seq || cell.key.protocol != protocol) {
      continue;
    }
    for (const auto& row : cell.rows) {
      if (row.metric == metric) return row;
    }
  }
  throw std::runtime_error("no row " + variant + " " + seq + " " + protocol + " " + metric);
}

// Applies f to every run of one cell.
template <typename F>
void edit_cell(json& results, const std::string& variant, const std::string& seq,
               const std::string& protocol, F f) {
  for (json& run : results["runs"]) {
    if (run["variant"] == variant && run["scenario"] == seq && run["protocol"] == protocol) f(run);
  }
}

std::string unusable_message(const json& baseline, const json& current) {
  try {
    compare(baseline, current);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(GateCompare, IdenticalFilesPass) {
  const json results = make_results();
  const Comparison c = compare(results, results);
  EXPECT_EQ(c.cells.size(), 8u);
  EXPECT_EQ(c.regressions(), 0);
  for (const auto& cell : c.cells) {
    EXPECT_GE(cell.rows.size(), 12u);
    for (const auto& row : cell.rows) EXPECT_NE(row.verdict, Verdict::kImproved) << row.metric;
  }
  EXPECT_NE(render_markdown(c).find("PASS (0 regression(s) in 8 cells)"), std::string::npos);
  EXPECT_EQ(render_json(c)["regressed"], false);
}

// A copy of every pair record as `protocol` with `fields` set: cells of another protocol.
json with_protocol_cells(json results, const std::string& protocol, const json& fields) {
  json added = json::array();
  for (const json& run : results["runs"]) {
    if (run["protocol"] != "pair") continue;
    json r = run;
    r["protocol"] = protocol;
    for (const auto& item : fields.items()) r[item.key()] = item.value();
    added.push_back(r);
  }
  for (const json& r : added) results["runs"].push_back(r);
  return results;
}

// The scene protocol's cells: the path error and the within-tolerance share are gated.
json with_scene_cells(json results) {
  return with_protocol_cells(std::move(results), "scene",
                             {{"path_rmse_mm", 4.0},
                              {"path_normal_max_mm", 6.0},
                              {"path_tangential_max_mm", 20.0},
                              {"path_within_tolerance", 0.98},
                              {"seg_iou", 0.8}});
}

TEST(GateCompare, SceneWithinShareDropAndPathErrorAreRegressions) {
  const json baseline = with_scene_cells(make_results());
  EXPECT_EQ(compare(baseline, baseline).regressions(), 0);
  json current = baseline;
  edit_cell(current, "paper", "tilt", "scene", [](json& r) { r["path_within_tolerance"] = 0.96; });
  Comparison c = compare(baseline, current);
  EXPECT_EQ(row_of(c, "paper", "tilt", "scene", "path_within_tolerance").verdict,
            Verdict::kRegressed);
  EXPECT_EQ(c.regressions(), 1);
  current = baseline;  // a drop within one percentage point passes
  edit_cell(current, "paper", "tilt", "scene", [](json& r) { r["path_within_tolerance"] = 0.975; });
  EXPECT_EQ(compare(baseline, current).regressions(), 0);
  current = baseline;
  edit_cell(current, "icp", "twist", "scene", [](json& r) { r["path_rmse_mm"] = 6.0; });
  c = compare(baseline, current);
  EXPECT_EQ(row_of(c, "icp", "twist", "scene", "path_rmse_mm").verdict, Verdict::kRegressed);
  EXPECT_EQ(c.regressions(), 1);
}

// The session protocol's cells (issue 14): the within-tolerance share over the session, the
// worst frame and the normal error are gated; the drift is shown.
TEST(GateCompare, SessionWithinShareAndWorstFrameAreRegressions) {
  const json baseline = with_protocol_cells(make_results(), "session",
                                            {{"clock", "ideal"},
                                             {"within_tolerance", 0.995},
                                             {"worst_frame_path_rmse_mm", 12.0},
                                             {"path_normal_rmse_mm", 3.0},
                                             {"drift_mm", 1.0},
                                             {"latency_median_s", 0.03}});
  EXPECT_EQ(compare(baseline, baseline).regressions(), 0);
  json current = baseline;
  edit_cell(current, "paper", "tilt", "session", [](json& r) { r["within_tolerance"] = 0.97; });
  Comparison c = compare(baseline, current);
  EXPECT_EQ(row_of(c, "paper", "tilt", "session", "within_tolerance").verdict, Verdict::kRegressed);
  EXPECT_EQ(c.regressions(), 1);
  current = baseline;
  edit_cell(current, "icp", "tilt", "session",
            [](json& r) { r["worst_frame_path_rmse_mm"] = 30.0; });
  c = compare(baseline, current);
  EXPECT_EQ(row_of(c, "icp", "tilt", "session", "worst_frame_path_rmse_mm").verdict,
            Verdict::kRegressed);
  EXPECT_EQ(c.regressions(), 1);
  // A session record without its gated figures is unusable input.
  current = baseline;
  edit_cell(current, "icp", "tilt", "session", [](json& r) { r.erase("within_tolerance"); });
  EXPECT_THROW(check_results(current, "x.json"), std::invalid_argument);
}

// The perturbation protocol's cells (issue 13): the share of starts that reach the rigid floor
// is gated beside the RMSE of the draws; one draw that no longer succeeds is a regression.
TEST(GateCompare, PerturbationStartsThatNoLongerReachTheFloorAreARegression) {
  json baseline = with_protocol_cells(make_results(), "perturbation", {{"success", true}});
  EXPECT_EQ(compare(baseline, baseline).regressions(), 0);
  EXPECT_EQ(
      row_of(compare(baseline, baseline), "icp", "tilt", "perturbation", "reached_floor_share")
          .current,
      1.0);
  json current = baseline;
  bool first = true;
  edit_cell(current, "icp", "tilt", "perturbation", [&](json& r) {
    if (first) r["success"] = false;  // one draw of the cell
    first = false;
  });
  const Comparison c = compare(baseline, current);
  EXPECT_EQ(row_of(c, "icp", "tilt", "perturbation", "reached_floor_share").verdict,
            Verdict::kRegressed);
  EXPECT_EQ(c.regressions(), 1);
}

// The share of starts returning to the backend's own answer-start result is gated the same
// way; a baseline file from before the field existed reports it as new, not as a regression.
TEST(GateCompare, PerturbationStartsThatNoLongerReturnHomeAreARegression) {
  json baseline =
      with_protocol_cells(make_results(), "perturbation", {{"success", false}, {"returned", true}});
  EXPECT_EQ(compare(baseline, baseline).regressions(), 0);
  json current = baseline;
  bool first = true;
  edit_cell(current, "icp", "tilt", "perturbation", [&](json& r) {
    if (first) r["returned"] = false;
    first = false;
  });
  const Comparison c = compare(baseline, current);
  EXPECT_EQ(row_of(c, "icp", "tilt", "perturbation", "returned_home_share").verdict,
            Verdict::kRegressed);
  EXPECT_EQ(c.regressions(), 1);

  json older = with_protocol_cells(make_results(), "perturbation", {{"success", false}});
  const MetricRow row =
      row_of(compare(older, baseline), "icp", "tilt", "perturbation", "returned_home_share");
  EXPECT_EQ(row.verdict, Verdict::kInfo);
  EXPECT_EQ(row.change, "new");
}

// A tracking path falling from ~100 % to 35 % within tolerance on the frames after the
// reference (the arch regression of issue 13) fails the gate, and so does its RMSE.
TEST(GateCompare, ScoredPathShareFallingToAThirdIsARegression) {
  json baseline = with_scene_cells(make_results());
  edit_cell(baseline, "paper", "tilt", "scene", [](json& r) {
    r["scored_path_within_tolerance"] = 0.9996;
    r["scored_path_rmse_mm"] = 9.7;
  });
  EXPECT_EQ(compare(baseline, baseline).regressions(), 0);
  json current = baseline;
  edit_cell(current, "paper", "tilt", "scene", [](json& r) {
    r["scored_path_within_tolerance"] = 0.352;
    r["scored_path_rmse_mm"] = 50.8;
  });
  const Comparison c = compare(baseline, current);
  EXPECT_EQ(row_of(c, "paper", "tilt", "scene", "scored_path_within_tolerance").verdict,
            Verdict::kRegressed);
  EXPECT_EQ(row_of(c, "paper", "tilt", "scene", "scored_path_rmse_mm").verdict,
            Verdict::kRegressed);
  EXPECT_EQ(c.regressions(), 2);
}

// The harness's baselines (no registration) get no speed verdict, however their time moves.
TEST(GateCompare, BaselineCellsAreKeptOutOfTheSpeedCheck) {
  json baseline = make_results();
  json extra = json::array();
  for (const json& run : baseline["runs"]) {
    if (run["variant"] != "icp") continue;
    json r = run;
    r["variant"] = r["backend"] = "identity";
    r["baseline"] = true;
    r["cell"] = r["cell"].get<int>() + 1000;
    extra.push_back(r);
  }
  for (const json& r : extra) baseline["runs"].push_back(r);
  json current = baseline;
  edit_cell(current, "identity", "tilt", "pair",
            [](json& r) { r["runtime_s"] = r["runtime_s"].get<double>() * 50.0; });
  const Comparison c = compare(baseline, current);
  EXPECT_EQ(c.regressions(), 0);
  EXPECT_EQ(row_of(c, "identity", "tilt", "pair", "runtime_s").verdict, Verdict::kInfo);
  EXPECT_THROW(row_of(c, "identity", "tilt", "pair", "speed_ratio"), std::runtime_error);
  // The same slow-down on a variant is judged.
  edit_cell(current, "paper", "tilt", "pair",
            [](json& r) { r["runtime_s"] = r["runtime_s"].get<double>() * 50.0; });
  EXPECT_GE(compare(baseline, current).regressions(), 1);
}

TEST(GateCompare, RmseFiftyPercentWorseFails) {
  const json baseline = make_results();
  json current = baseline;
  edit_cell(current, "paper", "tilt", "pair",
            [](json& run) { run["rmse_mm"] = run["rmse_mm"].get<double>() * 1.5; });
  const Comparison c = compare(baseline, current);
  EXPECT_EQ(c.regressions(), 2);  // rmse_mm and the gap to the floor, in that one cell only
  const MetricRow& rmse = row_of(c, "paper", "tilt", "pair", "rmse_mm");
  EXPECT_EQ(rmse.verdict, Verdict::kRegressed);
  EXPECT_DOUBLE_EQ(*rmse.baseline, 3.0);
  EXPECT_DOUBLE_EQ(*rmse.current, 4.5);
  EXPECT_EQ(row_of(c, "paper", "tilt", "pair", "floor_gap_mm").verdict, Verdict::kRegressed);
  EXPECT_EQ(row_of(c, "paper", "tilt", "track", "rmse_mm").verdict, Verdict::kPass);
  EXPECT_NE(render_markdown(c).find("FAIL (2 regression(s)"), std::string::npos);
}

TEST(GateCompare, PerAxisRmseIsGatedToo) {
  const json baseline = make_results();
  json current = baseline;
  edit_cell(current, "icp", "twist", "track", [](json& run) { run["rmse_z_mm"] = 3.0; });  // 1.5
  const Comparison c = compare(baseline, current);
  EXPECT_EQ(c.regressions(), 1);
  EXPECT_EQ(row_of(c, "icp", "twist", "track", "rmse_z_mm").verdict, Verdict::kRegressed);
}

TEST(GateCompare, AccuracyNeedsBothTolerancesExceeded) {
  const json baseline = make_results();
  Tolerances tol;
  tol.rmse_abs_mm = 0.25;
  tol.rmse_rel = 0.10;
  json current = baseline;
  // paper pair tilt: 3.0 -> 3.2 mm is +6.7% and +0.2 mm: neither exceeded.
  // icp pair tilt: 6.0 -> 6.4 mm is +6.7% and +0.4 mm (its gap to the 1.5 mm floor +8.9%):
  // only the absolute one.
  // paper track tilt: rmse_x 1.5 -> 1.7 mm is +13% but +0.2 mm: only the relative one.
  edit_cell(current, "paper", "tilt", "pair", [](json& run) { run["rmse_mm"] = 3.2; });
  edit_cell(current, "icp", "tilt", "pair", [](json& run) { run["rmse_mm"] = 6.4; });
  edit_cell(current, "paper", "tilt", "track", [](json& run) { run["rmse_x_mm"] = 1.7; });
  EXPECT_EQ(compare(baseline, current, tol).regressions(), 0);
  // icp pair tilt: 6.0 -> 6.7 mm is +11.7% and +0.7 mm: both, a regression.
  edit_cell(current, "icp", "tilt", "pair", [](json& run) { run["rmse_mm"] = 6.7; });
  const Comparison c = compare(baseline, current, tol);
  EXPECT_EQ(row_of(c, "icp", "tilt", "pair", "rmse_mm").verdict, Verdict::kRegressed);
  EXPECT_EQ(row_of(c, "icp", "tilt", "pair", "floor_gap_mm").verdict, Verdict::kRegressed);
  EXPECT_EQ(c.regressions(), 2);
}

TEST(GateCompare, BetterRmseIsAnImprovementNotARegression) {
  const json baseline = make_results();
  json current = baseline;
  edit_cell(current, "paper", "twist", "pair", [](json& run) { run["rmse_mm"] = 2.0; });
  const Comparison c = compare(baseline, current);
  EXPECT_EQ(c.regressions(), 0);
  EXPECT_EQ(row_of(c, "paper", "twist", "pair", "rmse_mm").verdict, Verdict::kImproved);
}

TEST(GateCompare, VariantSlowedThreeTimesFailsTheSpeedCheck) {
  const json baseline = make_results();
  json current = baseline;
  edit_cell(current, "paper", "tilt", "pair",
            [](json& run) { run["runtime_s"] = run["runtime_s"].get<double>() * 3.0; });
  Tolerances tol;
  tol.speed_rel = 0.4;  // a quiet machine's tolerance; the default (3.0) is this one's noise
  const Comparison c = compare(baseline, current, tol);
  EXPECT_EQ(c.regressions(), 1);
  const MetricRow& speed = row_of(c, "paper", "tilt", "pair", "speed_ratio");
  EXPECT_EQ(speed.verdict, Verdict::kRegressed);
  EXPECT_NEAR(*speed.baseline, 0.505 / 0.105, 1e-12);  // medians of the two repeats
  EXPECT_NEAR(*speed.current / *speed.baseline, 3.0, 1e-12);
  EXPECT_EQ(row_of(c, "paper", "tilt", "pair", "runtime_s").verdict, Verdict::kInfo);
}

TEST(GateCompare, WholeMachineThreeTimesSlowerPasses) {
  const json baseline = make_results();
  json current = baseline;
  for (json& run : current["runs"]) run["runtime_s"] = run["runtime_s"].get<double>() * 3.0;
  EXPECT_EQ(compare(baseline, current).regressions(), 0);
  // The same files in absolute seconds: every cell slowed.
  Tolerances absolute;
  absolute.speed_reference = "none";
  absolute.speed_rel = 0.4;
  EXPECT_EQ(compare(baseline, current, absolute).regressions(), 8);
}

TEST(GateCompare, SpeedWithinToleranceAndReferenceRow) {
  const json baseline = make_results();
  json current = baseline;
  edit_cell(current, "paper", "twist", "track",
            [](json& run) { run["runtime_s"] = run["runtime_s"].get<double>() * 1.2; });
  Tolerances tol;
  tol.speed_rel = 0.4;
  const Comparison c = compare(baseline, current, tol);
  EXPECT_EQ(c.regressions(), 0);
  EXPECT_EQ(row_of(c, "icp", "twist", "track", "speed_ratio").note, "the speed reference");
  tol.speed_rel = 0.1;
  EXPECT_EQ(compare(baseline, current, tol).regressions(), 1);
}

TEST(GateCompare, OkRunThatNowFailsIsARegression) {
  const json baseline = make_results();
  json current = baseline;
  edit_cell(current, "paper", "twist", "pair", [](json& run) {
    if (run["repeat"] != 1) return;
    run["status"] = "SAC-IA found no hypothesis";
    run["converged"] = false;
  });
  const Comparison c = compare(baseline, current);
  const MetricRow& status = row_of(c, "paper", "twist", "pair", "status");
  EXPECT_EQ(status.verdict, Verdict::kRegressed);
  EXPECT_NE(status.note.find("repeat 1: SAC-IA found no hypothesis"), std::string::npos);
  const MetricRow& success = row_of(c, "paper", "twist", "pair", "success_rate");
  EXPECT_EQ(success.verdict, Verdict::kRegressed);
  EXPECT_DOUBLE_EQ(*success.baseline, 1.0);
  EXPECT_DOUBLE_EQ(*success.current, 0.5);
  EXPECT_EQ(c.regressions(), 2);  // the other repeat's metrics are unchanged
}

TEST(GateCompare, AllRepeatsFailingLosesTheMetrics) {
  const json baseline = make_results();
  json current = baseline;
  edit_cell(current, "icp", "tilt", "track", [](json& run) {
    run["status"] = "error: too few points";
    for (const char* key : {"runtime_s", "rmse_mm", "rmse_x_mm", "rmse_y_mm", "rmse_z_mm",
                            "floor_rmse_mm", "nn_rmse_mm"}) {
      run[key] = nullptr;
    }
  });
  const Comparison c = compare(baseline, current);
  EXPECT_EQ(row_of(c, "icp", "tilt", "track", "status").verdict, Verdict::kRegressed);
  EXPECT_EQ(row_of(c, "icp", "tilt", "track", "rmse_mm").verdict, Verdict::kRegressed);
  EXPECT_EQ(row_of(c, "icp", "tilt", "track", "rmse_mm").change, "lost");
  // Without its reference the paper's ratio cannot be formed: said, not gated.
  EXPECT_EQ(row_of(c, "paper", "tilt", "track", "speed_ratio").verdict, Verdict::kInfo);
}

TEST(GateCompare, FailedInBothIsNoRegression) {
  json baseline = make_results();
  edit_cell(baseline, "paper", "tilt", "pair", [](json& run) {
    run["status"] = "too few keypoints";
    run["rmse_mm"] = nullptr;
  });
  EXPECT_EQ(compare(baseline, baseline).regressions(), 0);
  json current = make_results();  // now it works: improvements only
  const Comparison c = compare(baseline, current);
  EXPECT_EQ(c.regressions(), 0);
  EXPECT_EQ(row_of(c, "paper", "tilt", "pair", "success_rate").verdict, Verdict::kImproved);
}

TEST(GateCompare, MissingRunIsUnusableAndNamed) {
  const json baseline = make_results();
  json current = baseline;
  json kept = json::array();
  for (const json& run : current["runs"]) {
    if (!(run["variant"] == "paper" && run["scenario"] == "twist" && run["protocol"] == "track")) {
      kept.push_back(run);
    }
  }
  current["runs"] = kept;
  const std::string message = unusable_message(baseline, current);
  EXPECT_NE(message.find("runs missing"), std::string::npos) << message;
  EXPECT_NE(message.find("in A.json but not in B.json:\n  paper | twist/s1/twist | track"),
            std::string::npos)
      << message;
  // And the other way round.
  const std::string reverse = unusable_message(current, baseline);
  EXPECT_NE(reverse.find("in B.json but not in A.json:\n  paper | twist/s1/twist | track"),
            std::string::npos)
      << reverse;
}

TEST(GateCompare, MissingRepeatIsUnusableUnlessTheRepeatCountsDiffer) {
  const json baseline = make_results();
  json current = baseline;
  current["runs"].erase(current["runs"].begin() + 3);  // paper tilt pair, repeat 1
  const std::string message = unusable_message(baseline, current);
  EXPECT_NE(message.find("in A.json but not in B.json:\n  paper | tilt/s1/tilt | pair | repeat 1"),
            std::string::npos)
      << message;
  current["meta"]["repeats"] = 1;  // as `run --repeats 1` records it
  EXPECT_EQ(compare(baseline, current).regressions(), 0);
}

TEST(GateCompare, DifferentSuitesAreUnusable) {
  const json baseline = make_results();
  json renamed = baseline;
  renamed["meta"]["suite"]["name"] = "paper_tables";
  EXPECT_NE(unusable_message(baseline, renamed).find("different suites"), std::string::npos);
  json resized = baseline;
  resized["meta"]["suite"]["content"]["sequence_set"]["frames"] = 8;
  const std::string message = unusable_message(baseline, resized);
  EXPECT_NE(message.find("differs between A.json and B.json in: sequence_set"), std::string::npos)
      << message;
  json threads = baseline;
  threads["meta"]["threads"] = 2;
  EXPECT_NE(unusable_message(baseline, threads).find("different thread counts"), std::string::npos);
  // The text and the repeat count may differ.
  json reworded = baseline;
  reworded["meta"]["suite"]["content"]["description"] = "new words";
  reworded["meta"]["suite"]["content"]["repeats"] = 5;
  EXPECT_EQ(compare(baseline, reworded).regressions(), 0);
}

TEST(GateCompare, MissingSpeedReferenceIsUnusable) {
  const json results = make_results();
  Tolerances tol;
  tol.speed_reference = "gicp";
  EXPECT_THROW(compare_results(results, results, tol, "A.json", "B.json"), std::invalid_argument);
}

TEST(GateCompare, CalibrationReferenceGatesEveryVariant) {
  json baseline = make_results();
  baseline["meta"]["calibration"] = {{"median_s", 0.03}};
  json current = baseline;
  current["meta"]["calibration"]["median_s"] = 0.06;  // a machine twice as slow...
  for (json& run : current["runs"]) run["runtime_s"] = run["runtime_s"].get<double>() * 2.0;
  edit_cell(current, "icp", "tilt", "pair",  // ...and icp itself 3x slower on top
            [](json& run) { run["runtime_s"] = run["runtime_s"].get<double>() * 3.0; });
  Tolerances tol;
  tol.speed_reference = "calibration";
  tol.speed_rel = 0.4;
  const Comparison c = compare(baseline, current, tol);
  EXPECT_EQ(c.regressions(), 1);
  const MetricRow& speed = row_of(c, "icp", "tilt", "pair", "speed_ratio");
  EXPECT_EQ(speed.verdict, Verdict::kRegressed);
  EXPECT_NEAR(*speed.baseline, 0.105 / 0.03, 1e-12);
  EXPECT_NEAR(*speed.current / *speed.baseline, 3.0, 1e-12);
  // A file without a calibration timing cannot be compared that way.
  EXPECT_THROW(compare(make_results(), current, tol), std::invalid_argument);
}

TEST(GateCalibration, FixedWorkDeterministicChecksum) {
  const CalibrationResult a = run_calibration(2), b = run_calibration(1);
  EXPECT_EQ(a.checksum, b.checksum);
  EXPECT_NE(a.checksum, 0u);
  EXPECT_EQ(a.repeats, 2);
  EXPECT_GT(a.median_s, 0.0);
  EXPECT_LE(a.min_s, a.median_s);
  EXPECT_LE(a.median_s, a.max_s);
  EXPECT_THROW(run_calibration(0), std::invalid_argument);
}

TEST(GateResultsFile, BadFilesAreRejectedWithTheirName) {
  const std::string dir = ::testing::TempDir();
  const std::string missing = dir + "gate_no_such_file.json";
  try {
    read_results_file(missing);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(missing + ": cannot be read"), std::string::npos);
  }
  const std::string garbage = dir + "gate_garbage.json";
  std::ofstream(garbage) << "{ not json";
  EXPECT_THROW(read_results_file(garbage), std::invalid_argument);

  json wrong = make_results();
  wrong["format"] = "bathbench.results/2";
  EXPECT_THROW(check_results(wrong, "x.json"), std::invalid_argument);
  json incomplete = make_results();
  incomplete["meta"]["complete"] = false;
  EXPECT_THROW(check_results(incomplete, "x.json"), std::invalid_argument);
  json keyless = make_results();
  keyless["runs"][3].erase("posture");
  try {
    check_results(keyless, "x.json");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "x.json: runs[3].posture: missing or not a string");
  }
}

// A figure that is not a number (or a protocol's field that is missing) makes the file
// unusable, named with the record: never a "regression" (issue 16).
TEST(GateResultsFile, MalformedMetricsAreUnusableAndNamed) {
  struct Case {
    std::function<void(json&)> edit;
    std::string message;
  };
  const Case cases[] = {
      {[](json& r) { r["rmse_mm"] = "3.0"; },
       "x.json: runs[5].rmse_mm (icp | tilt | track, repeat 1): expected a number or null, got "
       "string"},
      {[](json& r) { r["runtime_s"] = json::object(); }, "runs[5].runtime_s"},
      {[](json& r) { r["nn_rmse_mm"] = true; }, "runs[5].nn_rmse_mm"},
      {[](json& r) { r.erase("rmse_mm"); },
       "x.json: runs[5].rmse_mm (icp | tilt | track, repeat 1): missing"},
      {[](json& r) { r["runtime_s"] = nullptr; },
       "runs[5].runtime_s (icp | tilt | track, repeat "
       "1): null in a run whose status is ok"},
      {[](json& r) { r["rmse_mm"] = std::numeric_limits<double>::quiet_NaN(); },
       "runs[5].rmse_mm (icp | tilt | track, repeat 1): not a finite number"},
  };
  for (const Case& c : cases) {
    json results = make_results();
    c.edit(results["runs"][5]);
    try {
      check_results(results, "x.json");
      ADD_FAILURE() << "no throw for " << c.message;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
  }
  // A failed run keeps its figures as null: usable.
  json failed = make_results();
  for (const char* key : {"runtime_s", "rmse_mm"}) failed["runs"][5][key] = nullptr;
  failed["runs"][5]["status"] = "error: too few points";
  EXPECT_NO_THROW(check_results(failed, "x.json"));
  // In the scene protocol the path figures are the required ones.
  json scene = make_results();
  scene["runs"][0]["protocol"] = "scene";
  EXPECT_THROW(check_results(scene, "x.json"), std::invalid_argument);
  scene["runs"][0]["path_rmse_mm"] = 4.0;
  scene["runs"][0]["path_within_tolerance"] = nullptr;
  EXPECT_NO_THROW(check_results(scene, "x.json"));
}

TEST(GateResultsFile, CellsWithTheSameFieldsAreToldApartByTheHarnessCell) {
  json results = make_results();
  // A second tilt sequence (other overrides) gives cells whose five fields repeat.
  json extra = json::array();
  for (json run : results["runs"]) {
    if (run["scenario"] != "tilt") continue;
    run["cell"] = run["cell"].get<int>() + 100;
    extra.push_back(run);
  }
  for (const json& run : extra) results["runs"].push_back(run);
  const std::vector<Cell> cells = group_cells(results);
  ASSERT_EQ(cells.size(), 12u);
  EXPECT_EQ(cells[8].key.ordinal, 2);
  EXPECT_EQ(cells[8].key.sequence_text(), "tilt/s1/tilt #2");
  EXPECT_EQ(cells[8].runs.size(), 2u);
  EXPECT_EQ(compare(results, results).regressions(), 0);
}

}  // namespace
}  // namespace bathbench::gate
