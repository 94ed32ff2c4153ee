#pragma once
// The regression gate (issue 7): two results files of the same suite, cell by cell, every metric
// with baseline, current, change and verdict. Rules in bench/gate/README.md.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bench/gate/results_file.hpp"

namespace bathbench::gate {

struct Tolerances {
  /// An accuracy figure (RMSE, per-axis RMSE, gap to the rigid floor, NN RMSE) regressed when it
  /// grew by more than rmse_abs_mm AND by more than rmse_rel of its baseline.
  double rmse_abs_mm = 0.25;  ///< [mm]
  double rmse_rel = 0.10;     ///< share of the baseline value
  /// A share where more is better (the scene protocol's path_within_tolerance) regressed when
  /// it dropped by more than this (0.01: one percentage point).
  double share_abs = 0.01;
  /// The speed ratio (median runtime / the reference's median runtime on the same sequence and
  /// protocol, in the same file) regressed when it grew by more than this share.
  double speed_rel = 3.0;  // measured spread 2.24 (bench/gate/README.md) plus margin
  /// The variant whose runtime divides every other's on the same sequence and protocol;
  /// "calibration": meta.calibration.median_s (calibration.hpp) divides every runtime; "none":
  /// absolute seconds (only meaningful on one machine).
  std::string speed_reference = "icp";
};

enum class Verdict { kPass, kRegressed, kImproved, kInfo };
const char* verdict_name(Verdict verdict);  ///< "ok", "REGRESSED", "improved", "info"

struct MetricRow {
  std::string metric;                       ///< e.g. "rmse_mm", "speed_ratio", "status"
  std::optional<double> baseline, current;  ///< numeric rows; empty when n/a
  std::string baseline_text, current_text, change;
  Verdict verdict = Verdict::kInfo;
  std::string note;  ///< why, for regressions and special cases
};

struct CellComparison {
  CellKey key;
  std::vector<MetricRow> rows;
  bool regressed() const;
};

struct Comparison {
  std::string baseline_file, current_file;
  nlohmann::json baseline_meta, current_meta;
  Tolerances tolerances;
  std::vector<CellComparison> cells;
  int regressions() const;  ///< rows with Verdict::kRegressed
};

/// Compares two checked results files (check_results). Unusable input throws
/// std::invalid_argument saying why: different suites or thread counts, cells missing on one
/// side (named), the speed reference absent.
Comparison compare_results(const nlohmann::json& baseline, const nlohmann::json& current,
                           const Tolerances& tolerances, const std::string& baseline_file,
                           const std::string& current_file);

}  // namespace bathbench::gate
