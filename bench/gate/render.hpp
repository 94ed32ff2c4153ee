#pragma once
// The gate's output: a Markdown table for people and CI logs, JSON for scripts.
#include <nlohmann/json.hpp>
#include <string>

#include "bench/gate/compare.hpp"

namespace bathbench::gate {

/// A verdict line, the regressions, the tolerances and one table row per cell and metric.
std::string render_markdown(const Comparison& comparison);

/// Format bathbench.compare/1: files, revisions, tolerances, regressed, and every row.
nlohmann::json render_json(const Comparison& comparison);

}  // namespace bathbench::gate
