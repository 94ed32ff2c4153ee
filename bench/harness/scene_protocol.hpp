#pragma once
// The `scene` protocol (DESIGN.md): raw frames through the paper's whole pipeline —
// preprocessing, back segmentation, the bow path on frame 0, registration frame to frame, the
// dynamic path — scored against ground truth (segmentation precision/recall/IoU, path error
// along the skin normal and tangential, the share within the brush tolerance); its table is
// path_table() in tables.hpp. Millimetres and seconds in the records.
#include <nlohmann/json.hpp>
#include <vector>

#include "bench/harness/protocols.hpp"

namespace bathbench::harness {

/// One record per repeat; the pipeline's metrics do not depend on the repeat, its times do.
std::vector<nlohmann::json> run_scene(const ProtocolContext& context);

}  // namespace bathbench::harness
