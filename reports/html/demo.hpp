#pragma once
// A demonstration run on synthetic clouds (a curved back-like sheet with a head and arms), for
// looking at the figures and the page before real results exist, and for the report's tests.
// The "estimates" are the true motions disturbed by a per-backend error: the numbers are made
// up and the page says so.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace bathbench::report {

struct DemoOptions {
  std::uint64_t seed = 1;
  int points_per_back = 6000;
  int repeats = 3;
};

/// Writes DIR/images/*.png (+ sidecars) for every figure kind, DIR/results.json and
/// DIR/report.html; returns the results it made.
nlohmann::json write_demo_report(const std::string& out_dir, const DemoOptions& options = {});

}  // namespace bathbench::report
