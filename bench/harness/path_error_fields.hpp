#pragma once
// The record fields of a path error (algorithms/pipeline/path_error.hpp), spelled once for the
// scene protocol's records and `bathbench plan`'s metrics.json (issue 12: the two writers had
// drifted apart; the scene records lacked path_points_unanchored). Millimetres.
#include <nlohmann/json.hpp>

#include "algorithms/pipeline/path_error.hpp"

namespace bathbench::harness {

/// path_rmse_mm, path_max_mm, path_normal_rmse_mm, path_normal_max_mm, path_tangential_rmse_mm,
/// path_tangential_max_mm, path_within_tolerance, path_points_scored, path_points_unanchored.
nlohmann::json path_error_fields(const PathError& e);

}  // namespace bathbench::harness
