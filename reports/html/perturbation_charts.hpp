#pragma once
// The perturbation protocol's heat maps in report.html (issue 13): per sequence and backend, the
// share of starts that reached the rigid floor plus the margin, for every starting angle (rows)
// x offset (columns), the number printed in each cell.
#include <nlohmann/json.hpp>
#include <string>

namespace bathbench::report {

/// A <section id="perturbation">, or "" when the results have no perturbation runs.
std::string perturbation_charts_section(const nlohmann::json& results);

}  // namespace bathbench::report
