#pragma once
// Per-point path errors counted in fixed bins (issue 13, "distributions, not only medians"): the
// cumulative error plots of report.html pool them over records exactly, and a session's counts
// do not grow with its length. The error of a path point is the length of its normal and
// tangential components (algorithms/pipeline/path_error.hpp).
#include <nlohmann/json.hpp>
#include <vector>

#include "algorithms/pipeline/path_error.hpp"

namespace bathbench::harness {

class ErrorHistogram {
 public:
  static constexpr double kBinMm = 0.5;  ///< bin k holds [k, k + 1) * 0.5 mm
  static constexpr int kBins = 400;      ///< the last bin also holds everything above 200 mm

  void add_mm(double error_mm);  ///< non-finite errors are left out
  /// Every scored point of one frame's path error.
  void add(const PathError& error);
  long long total() const;
  /// {"bin_mm": 0.5, "counts": [...]}, the counts cut after the last non-empty bin.
  nlohmann::json to_json() const;

 private:
  std::vector<long long> counts_ = std::vector<long long>(kBins, 0);
};

}  // namespace bathbench::harness
