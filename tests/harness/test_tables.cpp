// The tables from hand-made results: medians, ranges, averages, the paper's reductions and the
// per-subject aggregation, checked against values worked out by hand.
#include <gtest/gtest.h>

#include "bench/harness/tables.hpp"

namespace bathbench::harness {
namespace {

using nlohmann::json;

json run(const std::string& variant, const std::string& posture, const std::string& subject,
         double runtime_s, double rmse_mm) {
  static const std::map<std::string, std::string> labels = {
      {"paper", "This paper's algorithm"},
      {"3dcs_icp", "3Dcs-ICP"},
      {"standard_cf", "Standard coarse-fine"},
      {"identity", "No registration (identity)"}};
  return {{"variant", variant},
          {"backend", variant},
          {"label", labels.at(variant)},
          {"posture", posture},
          {"subject", subject},
          {"protocol", "pair"},
          {"status", "ok"},
          {"runtime_s", runtime_s},
          {"sequence", {{"scenario", posture}, {"set", {{"subject", subject}}}}},
          {"rmse_mm", rmse_mm},
          {"rmse_x_mm", 1.0},
          {"rmse_y_mm", 2.0},
          {"rmse_z_mm", 3.0},
          {"floor_rmse_mm", 0.5},
          {"rot_err_deg", 0.1},
          {"trans_err_mm", 0.2},
          {"nn_rmse_mm", 0.3},
          {"nn_voxel_rmse_mm", 4.0},
          {"nn_voxel_rmse_x_mm", 2.0},
          {"nn_voxel_rmse_y_mm", 2.0},
          {"nn_voxel_rmse_z_mm", 2.83},
          {"rmse_normal_mm", 1.5},
          {"rmse_tangential_mm", 2.0}};
}

json results() {
  json runs = json::array();
  // paper on tilt: runtimes 1, 2, 3 (s1) and 5 (s2): median 2.5, range 1-5.
  for (double t : {1.0, 2.0, 3.0}) runs.push_back(run("paper", "tilt", "s1", t, 2.0));
  runs.push_back(run("paper", "tilt", "s2", 5.0, 4.0));
  // paper on arch: 1.5 -> the paper's average = (2.5 + 1.5) / 2 = 2.
  runs.push_back(run("paper", "arch", "s1", 1.5, 6.0));
  // 3dcs_icp: 8 on both -> average 8 -> reduction 1 - 2/8 = 75 %.
  runs.push_back(run("3dcs_icp", "tilt", "s1", 8.0, 9.0));
  runs.push_back(run("3dcs_icp", "arch", "s1", 8.0, 9.0));
  json failed = run("3dcs_icp", "arch", "s2", 0.0, 0.0);
  failed["status"] = "error: too few points";
  failed["runtime_s"] = nullptr;
  failed["rmse_mm"] = nullptr;
  runs.push_back(failed);
  json still = run("identity", "tilt", "s1", 0.001, 12.0);  // a baseline: not in Table 1
  still["baseline"] = true;
  runs.push_back(still);
  json track = run("paper", "tilt", "s1", 100.0, 100.0);
  track["protocol"] = "track";  // not in Tables 1-2
  runs.push_back(track);
  return {{"format", "bathbench.results/1"},
          {"meta", {{"threads", 1}, {"cpu_model", "test cpu"}}},
          {"runs", runs}};
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(Tables, RuntimeTableHasMediansRangesAverageAndReductions) {
  const Table t = runtime_table(results());
  SCOPED_TRACE(t.markdown);
  EXPECT_TRUE(
      contains(t.markdown,
               "| posture | This paper's algorithm (s) | paper (s) | 3Dcs-ICP (s) | paper (s) |"));
  EXPECT_TRUE(contains(t.markdown,
                       "| tilting | 2.500 [1.000–5.000] | 1.538 | 8.000 [8.000–8.000] | 4.355 |"));
  EXPECT_TRUE(contains(t.markdown, "| arching | 1.500 [1.500–1.500] | 1.401 |"));
  EXPECT_TRUE(contains(t.markdown, "| **average** | 2.000 | 1.424 | 8.000 | 4.211 |"));
  EXPECT_TRUE(contains(t.markdown, "**75.00 %** (paper: 66.18 %)"));
  EXPECT_FALSE(contains(t.markdown, "Standard coarse"));  // not in the results
  EXPECT_TRUE(contains(t.csv, "tilt,paper,paper,\"This paper's algorithm\",2.5,1,5,4,0,1.538\n"));
  EXPECT_TRUE(contains(t.csv, "arch,3dcs_icp,3dcs_icp,\"3Dcs-ICP\",8,8,8,2,1,4.279\n"));
  EXPECT_TRUE(
      contains(t.csv, "reduction_vs_3dcs_icp,paper,paper,\"This paper's algorithm\",75,,,,,66.18"));
}

TEST(Tables, ColumnsFollowTheSuiteOrderAndReductionsUseCommonPostures) {
  json r = results();
  r["meta"]["variants"] = {"3dcs_icp", "paper"};
  r["runs"].push_back(run("paper", "twist", "s1", 0.5, 1.0));  // 3dcs_icp has no twist
  const Table t = runtime_table(r);
  SCOPED_TRACE(t.markdown);
  EXPECT_TRUE(
      contains(t.markdown, "| posture | 3Dcs-ICP (s) | paper (s) | This paper's algorithm (s) |"));
  // The average row has twist, (2.5 + 1.5 + 0.5) / 3 = 1.5; the reduction uses tilt and arch
  // only: 1 - 2 / 8 = 75 %.
  EXPECT_TRUE(contains(t.markdown, "| 1.500 | 1.424 |"));
  EXPECT_TRUE(contains(t.markdown, "**75.00 %** (paper: 66.18 %)"));
}

TEST(Tables, RmseTableAveragesSubjectsAndShowsThePaperBesideTheNearestNeighbourColumns) {
  const Table t = rmse_table(results());
  SCOPED_TRACE(t.markdown);
  // tilt: NN 10 mm columns, the paper's Table 2 beside them, NN full resolution, then the
  // ground-truth columns: s1 median over repeats 2, s2 4 -> mean 3; floor 0.5 -> gap 2.5.
  EXPECT_TRUE(contains(t.markdown,
                       "| tilting | This paper's algorithm | 4.00 | 2.00 | 2.00 | 2.83 | 6.96 | "
                       "4.97 | 2.35 | 3.48 | 0.30 | 3.00 | 1.50 | 2.00 | 0.50 | 2.50 | 4 / 4 |"));
  // The failed run counts as a run but adds no value; no paper numbers beside 3Dcs-ICP.
  EXPECT_TRUE(contains(t.markdown,
                       "| arching | 3Dcs-ICP | 4.00 | 2.00 | 2.00 | 2.83 |  |  |  |  "
                       "| 0.30 | 9.00 |"));
  EXPECT_TRUE(contains(t.markdown, "| 1 / 2 |"));
  // average over postures: (3 + 6) / 2 = 4.5, the paper's 6.26 beside the NN columns.
  EXPECT_TRUE(contains(t.markdown,
                       "| **average** | This paper's algorithm | 4.00 | 2.00 | 2.00 | "
                       "2.83 | 6.26 | 2.89 | 2.36 | 4.65 | 0.30 | 4.50 |"));
  // The baseline has its row.
  EXPECT_TRUE(contains(t.markdown, "| tilting | No registration (identity) | 4.00 |"));
  EXPECT_TRUE(contains(t.csv, "tilt,identity,identity,"));
  for (const char* head : {"NN 10 mm RMSE", "GT normal", "GT tangential", "GT rigid floor",
                           "Measurable only with ground truth", "CAMERA"}) {
    EXPECT_TRUE(contains(t.markdown, head)) << head;
  }
}

TEST(Tables, AGapThatRoundsToZeroHasNoSign) {
  // The oracle's RMSE equals its floor up to round-off: a gap of -1e-12 mm reads 0.00.
  json r = results();
  json oracle = run("identity", "twist", "s1", 0.001, 0.5 - 1e-12);
  oracle["baseline"] = true;
  r["runs"].push_back(oracle);
  const Table t = rmse_table(r);
  EXPECT_TRUE(contains(t.markdown, "| 0.50 | 0.00 | 1 / 1 |")) << t.markdown;
  EXPECT_FALSE(contains(t.markdown, "-0.00")) << t.markdown;
}

TEST(Tables, BaselinesAreLeftOutOfTheRuntimeTable) {
  const Table t = runtime_table(results());
  EXPECT_FALSE(contains(t.markdown, "No registration")) << t.markdown;
  EXPECT_FALSE(contains(t.csv, "identity"));
}

TEST(Tables, TrackTableOnlyFromTrackRuns) {
  EXPECT_TRUE(has_protocol(results(), "track"));
  const Table t = track_table(results());
  EXPECT_TRUE(contains(t.markdown, "| tilting | This paper's algorithm |"));
  EXPECT_TRUE(contains(t.markdown, "| 100.00 |"));
}

}  // namespace
}  // namespace bathbench::harness
