#pragma once
// The `scene` protocol (DESIGN.md): raw frames through the paper's whole pipeline —
// preprocessing, back segmentation, the bow path on frame 0, registration frame to frame, the
// dynamic path — scored against ground truth (segmentation precision/recall/IoU, path error
// along the skin normal and tangential, the share within the brush tolerance), and its table
// (table3_path.{md,csv}). Millimetres and seconds in the records.
#include <nlohmann/json.hpp>
#include <vector>

#include "bench/harness/protocols.hpp"
#include "bench/harness/tables.hpp"

namespace bathbench::harness {

/// One record per repeat; the pipeline's metrics do not depend on the repeat, its times do.
std::vector<nlohmann::json> run_scene(const ProtocolContext& context);

/// Table 3: per posture x variant, segmentation IoU, path RMSE / max, normal and tangential
/// maxima, and the share of path points within the 12 mm / 37.5 mm brush tolerance.
Table path_table(const nlohmann::json& results);

}  // namespace bathbench::harness
