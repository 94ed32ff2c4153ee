#pragma once
// The accuracy-latency fronts in report.html (issue 15; the points of fronts.hpp): per protocol a
// scatter of every variant and sweep point, latency on a log axis against accuracy, each
// backend's own front joined by a line, points on the overall front solid and dominated points
// faint.
#include <nlohmann/json.hpp>
#include <string>

namespace bathbench::report {

/// A <section id="fronts">, or "" when the run has no sweeps.
std::string fronts_charts_section(const nlohmann::json& results);

}  // namespace bathbench::report
