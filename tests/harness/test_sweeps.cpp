// Sweeps and accuracy-latency fronts (issue 15): a swept variant becomes one variant per point
// with its settings, named after them and found by its sweep's name; the fronts mark the points
// no other point beats on both axes, and speed ratios are read at equal accuracy only.
#include <gtest/gtest.h>

#include "bench/harness/run_matrix.hpp"
#include "bench/harness/suite.hpp"
#include "bench/harness/tables.hpp"
#include "reports/html/fronts.hpp"

namespace bathbench::harness {
namespace {

using nlohmann::json;

const std::string kSuiteFile = std::string(BATHBENCH_SOURCE_DIR) + "/scenarios/suites/test.json";

json suite_json(const json& variants) {
  return {{"format", "bathbench.suite/1"},
          {"protocols", {"track", "session"}},
          {"protocol_variants", {{"session", {"o3d"}}}},
          {"session", {{"stride", {{"o3d", 3}}}}},
          {"sequences", {{{"scenario", "../postures/tilt.json"}}}},
          {"variants", variants}};
}

TEST(Sweeps, ASweptVariantIsOneVariantPerPointFoundByTheSweepsName) {
  const json variants = {
      {{"variant", "o3d"},
       {"backend", "o3d_p2plane"},
       {"set", {{"max_iterations", 20}}},
       {"sweep", {{{"voxel_m", 0.01}}, {{"voxel_m", 0.02}, {"max_iterations", 10}}}}},
      "icp"};
  Suite suite = parse_suite(suite_json(variants), kSuiteFile, "out");
  ASSERT_EQ(suite.variants.size(), 3u);
  const VariantSpec& a = suite.variants[0];
  const VariantSpec& b = suite.variants[1];
  EXPECT_EQ(a.variant, "o3d@voxel_m=0.01");
  EXPECT_EQ(b.variant, "o3d@max_iterations=10,voxel_m=0.02");
  EXPECT_EQ(a.sweep, "o3d");
  EXPECT_EQ(a.set.at("max_iterations"), "20");  // the variant's settings, under the point's
  EXPECT_EQ(b.set.at("max_iterations"), "10");
  EXPECT_EQ(b.point.size(), 2u);
  EXPECT_TRUE(a.named("o3d"));
  EXPECT_FALSE(suite.variants[2].named("o3d"));
  // protocol_variants and the session stride by the sweep's name reach every point.
  int session_cells = 0;
  for (const Cell& c : build_matrix(suite)) {
    if (c.protocol == "session" && !c.baseline) {
      ++session_cells;
      EXPECT_TRUE(suite.variants[c.variant].named("o3d"));
    }
  }
  EXPECT_EQ(session_cells, 2);
  EXPECT_EQ(suite.session.stride_for(b.variant, b.backend), 3);
  filter_variants(suite, {"o3d"});  // --backends o3d keeps the whole sweep
  EXPECT_EQ(suite.variants.size(), 2u);
}

TEST(Sweeps, ABadSweepIsAnErrorNamingIt) {
  const auto fails = [](const json& variant, const std::string& what) {
    try {
      parse_suite(suite_json(json::array({variant})), kSuiteFile, "out");
      ADD_FAILURE() << variant.dump() << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  fails({{"backend", "icp"}, {"sweep", json::array()}}, "variants[0].sweep: must be an array");
  fails({{"backend", "icp"}, {"sweep", {json::object()}}}, "variants[0].sweep[0]: must set");
  fails({{"backend", "icp"}, {"sweep", {{{"a", 1}}, {{"a", 1}}}}}, "sweep[1]: 'a=1' appears twice");
  fails({{"backend", "icp"}, {"variant", "x@y"}}, "'@' is kept for sweep points");
}

json track_run(const std::string& variant, const std::string& sweep, double gap_mm,
               double latency_s) {
  json r = {{"protocol", "track"},
            {"variant", variant},
            {"repeat", 0},
            {"frame_rmse_mm", {5.0 + gap_mm, 5.0 + gap_mm}},
            {"frame_floor_rmse_mm", {5.0, 5.0}},
            {"frame_latency_s", {latency_s, latency_s}}};
  if (!sweep.empty()) {
    r["sweep"] = sweep;
    r["sweep_point"] = {{"voxel_m", latency_s}};
  }
  return r;
}

TEST(Fronts, PointsNoOtherBeatsOnBothAxesAreTheFrontAndRatiosAreAtEqualAccuracy) {
  json results = {{"meta", json::object()}, {"runs", json::array()}};
  results["runs"].push_back(track_run("a@fine", "a", 0.4, 0.100));
  results["runs"].push_back(track_run("a@mid", "a", 1.0, 0.050));
  results["runs"].push_back(track_run("a@bad", "a", 3.0, 0.060));  // slower and worse than mid
  results["runs"].push_back(track_run("b", "", 0.9, 0.010));       // beats a@mid on both
  json still = track_run("identity", "", 9.0, 0.0001);
  still["baseline"] = true;
  results["runs"].push_back(still);
  const auto points = report::front_points(results);
  ASSERT_EQ(points.size(), 5u);
  const auto at = [&](const std::string& v) {
    for (const auto& p : points)
      if (p.variant == v) return p;
    throw std::runtime_error(v);
  };
  EXPECT_NEAR(at("a@fine").accuracy_mm, 0.4, 1e-12);
  EXPECT_EQ(at("a@fine").group, "a");
  EXPECT_TRUE(at("a@fine").on_front);
  EXPECT_TRUE(at("b").on_front);
  EXPECT_FALSE(at("a@mid").on_front);  // b is as good and faster
  EXPECT_TRUE(at("a@mid").on_own_front);
  EXPECT_FALSE(at("a@bad").on_own_front);
  EXPECT_FALSE(at("identity").on_front);  // the baseline's 0.1 ms beats nothing: it is left out
  EXPECT_EQ(report::fastest_at(points, "track", "a", 0.5)->variant, "a@fine");
  EXPECT_EQ(report::fastest_at(points, "track", "a", 2.0)->variant, "a@mid");
  EXPECT_EQ(report::fastest_at(points, "track", "b", 0.5), nullptr);
  const Table t = fronts_table(results);
  // At <= 1 mm a's mid point (exactly 1 mm, 50 ms) reaches it, b 10 ms: a is 5x slower there;
  // at <= 0.5 mm only a's fine point does.
  EXPECT_NE(t.markdown.find("| GT − floor ≤ 1.00 mm | 50.0 (5.0×) | 10.0 (1.0×) |"),
            std::string::npos)
      << t.markdown;
  EXPECT_NE(t.markdown.find("| GT − floor ≤ 0.50 mm | 100.0 (1.0×) | – |"), std::string::npos);
  EXPECT_TRUE(report::has_sweep(results));
}

}  // namespace
}  // namespace bathbench::harness
