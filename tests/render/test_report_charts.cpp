// The report's distribution and perturbation charts (issue 13): cumulative shares built from
// values and from pooled histogram counts, a section only when there is something to plot, and
// heat-map cells that print the share of successful starts.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "reports/html/distribution_charts.hpp"
#include "reports/html/perturbation_charts.hpp"

namespace bathbench::report {
namespace {

using nlohmann::json;

TEST(Distributions, StaircaseThroughSortedValuesEndsAtOne) {
  const LineSeries s = cumulative_from_values("a", {3.0, 1.0, 2.0, 2.0});
  ASSERT_EQ(s.x.size(), 8u);
  EXPECT_EQ(s.x.front(), 1.0);
  EXPECT_EQ(s.y[1], 0.25);  // one of four at or below 1
  EXPECT_EQ(s.x[5], 2.0);
  EXPECT_EQ(s.y[5], 0.75);  // three of four at or below 2
  EXPECT_EQ(s.x.back(), 3.0);
  EXPECT_EQ(s.y.back(), 1.0);
}

TEST(Distributions, CountsGiveTheShareAtEachBinsUpperEdge) {
  const LineSeries s = cumulative_from_counts("a", {2.0, 0.0, 6.0}, 0.5);
  ASSERT_EQ(s.x.size(), 4u);
  EXPECT_EQ(s.x[1], 0.5);
  EXPECT_EQ(s.y[1], 0.25);
  EXPECT_EQ(s.y[2], 0.25);
  EXPECT_EQ(s.x[3], 1.5);
  EXPECT_EQ(s.y[3], 1.0);
  EXPECT_TRUE(cumulative_from_counts("empty", {0.0, 0.0}, 0.5).x.empty());
}

json session_run(const std::string& variant, const std::vector<int>& counts) {
  return {{"protocol", "session"},
          {"variant", variant},
          {"clock", "ideal"},
          {"repeat", 0},
          {"point_error_histogram", {{"bin_mm", 0.5}, {"counts", counts}}}};
}

TEST(Distributions, OneChartPerProtocolWithTheBaselinesFaint) {
  json results = {{"runs", json::array()}};
  EXPECT_EQ(distribution_charts_section(results), "");  // nothing to plot, no section
  results["runs"].push_back(
      {{"protocol", "pair"}, {"variant", "icp"}, {"repeat", 0}, {"rmse_mm", 7.0}});
  results["runs"].push_back(
      {{"protocol", "pair"}, {"variant", "icp"}, {"repeat", 1}, {"rmse_mm", 9.0}});
  json still = {{"protocol", "pair"},
                {"variant", "identity"},
                {"repeat", 0},
                {"rmse_mm", 18.0},
                {"baseline", true}};
  results["runs"].push_back(still);
  results["runs"].push_back(session_run("icp", {1, 2}));
  results["runs"].push_back(session_run("icp", {0, 0, 3}));
  const std::string html = distribution_charts_section(results);
  EXPECT_NE(html.find("<section id=\"distributions\">"), std::string::npos);
  EXPECT_NE(html.find("pair: ground-truth RMSE per registration"), std::string::npos);
  EXPECT_NE(html.find("session (ideal clock)"), std::string::npos);
  EXPECT_EQ(html.find("track:"), std::string::npos);  // no track runs, no track chart
  EXPECT_NE(html.find("stroke-opacity=\"0.5\"><title>identity"), std::string::npos);
  EXPECT_NE(html.find("12 mm bristles"), std::string::npos);
}

json draw(const std::string& variant, double angle, double offset, bool success) {
  return {{"protocol", "perturbation"}, {"variant", variant},
          {"scenario", "tilt_s1"},      {"subject", "s1"},
          {"perturbation_deg", angle},  {"perturbation_mm", offset},
          {"success", success}};
}

TEST(PerturbationCharts, EachCellPrintsItsShareOfSuccessfulStarts) {
  json results = {{"runs", json::array()}};
  EXPECT_EQ(perturbation_charts_section(results), "");
  for (bool ok : {true, false}) results["runs"].push_back(draw("icp", 30, 100, ok));
  for (int k = 0; k < 4; ++k) results["runs"].push_back(draw("icp", 0, 0, true));
  const std::string html = perturbation_charts_section(results);
  EXPECT_NE(html.find("<title>30°, 100 mm: 1 of 2</title>"), std::string::npos) << html;
  EXPECT_NE(html.find("<title>0°, 0 mm: 4 of 4</title>"), std::string::npos);
  EXPECT_NE(html.find(">50</text>"), std::string::npos);
  EXPECT_NE(html.find(">100</text>"), std::string::npos);
  // The grid spans both angles and both offsets; the two cells never run stay empty.
  EXPECT_EQ(html.find("<title>0°, 100 mm"), std::string::npos);
}

}  // namespace
}  // namespace bathbench::report
