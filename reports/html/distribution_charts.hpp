#pragma once
// Cumulative error plots in report.html (issue 13, "distributions, not only medians"): for each
// protocol in the results, the share of registrations, tracked frames or path points whose error
// is at most x, one line per backend, the baselines faint. A median hides a tail that a robot
// feels; these show it.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "reports/html/line_chart.hpp"

namespace bathbench::report {

/// A staircase through the sorted values: y = the share of values at or below x.
LineSeries cumulative_from_values(const std::string& name, std::vector<double> values);
/// From bin counts of width `bin_mm`: the share at or below each bin's upper edge.
LineSeries cumulative_from_counts(const std::string& name, const std::vector<double>& counts,
                                  double bin_mm);

/// A <section id="distributions">, or "" when the results have nothing to plot.
std::string distribution_charts_section(const nlohmann::json& results);

}  // namespace bathbench::report
