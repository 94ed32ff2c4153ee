#pragma once
// The paper's two tables made from results.json (pair-protocol records), beside the paper's own
// values (Tables 1-2 of the paper, /work/shared/paper/README.md), plus a track table when the
// results hold track runs. Markdown for people, CSV (long format) for scripts.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace bathbench::harness {

struct Table {
  std::string markdown;
  std::string csv;
};

/// Table 1: runtime per posture x variant, median over repeats and subjects with [min-max],
/// an average row, the paper's Table 1 beside it and the paper's reductions (66.18 %, 96.29 %).
Table runtime_table(const nlohmann::json& results);
/// Table 2: RMSE and x/y/z (chair frame) per posture x variant, the rigid floor, an average row,
/// the paper's Table 2 beside the paper's algorithm.
Table rmse_table(const nlohmann::json& results);
/// Track protocol: per-frame latency (median, p95) and the accumulated error at the last frame.
Table track_table(const nlohmann::json& results);
/// Table 3, scene protocol: per posture x variant (mean over subjects) segmentation IoU, path
/// RMSE and maximum, normal and tangential maxima, the share of path points within the
/// 12 mm / 37.5 mm brush tolerance, and the frames the path did not follow.
Table path_table(const nlohmann::json& results);
/// Table 4, session protocol (session_table.cpp): per session x subject x reference x clock x
/// backend, the within-tolerance share beside the static path's, time out of tolerance, the worst
/// frame, normal/tangential RMSE, drift, registered and missed frames, latency and lag.
Table session_table(const nlohmann::json& results);
/// Table 5, perturbation protocol (perturbation_table.cpp): per sequence x backend the share of
/// perturbed starts that reached the rigid floor plus the margin, by angle and by offset.
Table perturbation_table(const nlohmann::json& results);
/// Table 6, accuracy-latency fronts (fronts_table.cpp; written when the run has sweeps): every
/// variant and sweep point per protocol, the fronts, and each backend's speed at equal accuracy.
Table fronts_table(const nlohmann::json& results);
bool has_protocol(const nlohmann::json& results, const std::string& protocol);

/// Writes table1_runtime.{md,csv}, table2_rmse.{md,csv} and (with track runs)
/// table_track.{md,csv}, table3_path.{md,csv}, table4_session.{md,csv} and
/// table5_perturbation.{md,csv} (each with its protocol's runs) into out_dir, atomically.
void write_tables(const std::string& out_dir, const nlohmann::json& results);
/// Every file name write_tables() may write (the tables `run` owns in its out dir).
std::vector<std::string> table_file_names();

}  // namespace bathbench::harness
