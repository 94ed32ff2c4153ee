#pragma once
// Everything `run` and `merge` write into an out dir, made from results.json alone.
#include <nlohmann/json.hpp>
#include <string>

namespace bathbench::harness {

/// Creates out_dir and writes results.json, the tables (tables.hpp) and then the report step,
/// every file atomically.
void write_run_outputs(const std::string& out_dir, const nlohmann::json& results);

/// THE REPORT STEP (issue 6): images under out_dir/images/ and out_dir/report.html. The render
/// engineer adds the reports/ calls in bench/harness/report_step.cpp; it runs after the tables.
void write_reports(const std::string& out_dir, const nlohmann::json& results);

}  // namespace bathbench::harness
