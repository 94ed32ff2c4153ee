#pragma once
// A fixed calibration workload for speed ratios (issue 7): nearest-neighbour look-ups in a voxel
// hash and cross-covariance sums, the inner loop of point-to-point ICP (Eq. 9), on seeded data.
// Timed in the same process as a suite, it lets the gate divide every runtime by it, the
// reference variant's included. Proposed meta field: `calibration` = to_json(result).
#include <cstdint>
#include <nlohmann/json.hpp>

namespace bathbench::gate {

struct CalibrationResult {
  double median_s = 0.0;  ///< [s] median over the timed repeats
  double min_s = 0.0;     ///< [s]
  double max_s = 0.0;     ///< [s]
  int repeats = 0;
  std::uint64_t checksum = 0;  ///< the same on every machine and run (the work is fixed)
};

/// Runs the workload once untimed, then `repeats` times timed (steady clock, one thread).
/// Some tens of milliseconds of one core per repeat.
CalibrationResult run_calibration(int repeats = 5);

nlohmann::json to_json(const CalibrationResult& result);

}  // namespace bathbench::gate
