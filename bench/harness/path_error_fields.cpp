#include "bench/harness/path_error_fields.hpp"

namespace bathbench::harness {

nlohmann::json path_error_fields(const PathError& e) {
  return {{"path_rmse_mm", e.rmse_m * 1e3},
          {"path_max_mm", e.max_m * 1e3},
          {"path_normal_rmse_mm", e.normal_rmse_m * 1e3},
          {"path_normal_max_mm", e.normal_max_m * 1e3},
          {"path_tangential_rmse_mm", e.tangential_rmse_m * 1e3},
          {"path_tangential_max_mm", e.tangential_max_m * 1e3},
          {"path_within_tolerance", e.within_share},
          {"path_points_scored", e.n_points},
          {"path_points_unanchored", e.n_unanchored}};
}

}  // namespace bathbench::harness
