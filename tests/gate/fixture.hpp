#pragma once
// A hand-made results file (bathbench.results/1) for the gate's tests.
#include <nlohmann/json.hpp>
#include <string>

namespace bathbench::gate {

// A results file of a small suite: {icp, paper} x {tilt (generated), twist (recorded)} x
// {pair, track} x 2 repeats, with made-up but plausible numbers.
inline nlohmann::json make_results() {
  using nlohmann::json;
  json runs = json::array();
  int cell = 0;
  for (const std::string sequence : {"tilt", "twist"}) {
    for (const std::string protocol : {"pair", "track"}) {
      for (const std::string variant : {"icp", "paper"}) {
        for (int repeat = 0; repeat < 2; ++repeat) {
          const double rmse = variant == "icp" ? 6.0 : 3.0;
          runs.push_back({{"cell", cell},
                          {"backend", variant},
                          {"variant", variant},
                          {"scenario", sequence},
                          {"subject", "s1"},
                          {"posture", sequence},
                          {"protocol", protocol},
                          {"repeat", repeat},
                          {"status", "ok"},
                          {"converged", true},
                          {"runtime_s", (variant == "icp" ? 0.10 : 0.50) + 0.01 * repeat},
                          {"rmse_mm", rmse},
                          {"rmse_x_mm", rmse / 2},
                          {"rmse_y_mm", rmse / 3},
                          {"rmse_z_mm", rmse / 4},
                          {"floor_rmse_mm", 1.5},
                          {"rot_err_deg", 0.5},
                          {"trans_err_mm", 2.0},
                          {"nn_rmse_mm", 1.0}});
        }
        ++cell;
      }
    }
  }
  const json suite = {{"format", "bathbench.suite/1"},
                      {"name", "smoke"},
                      {"repeats", 2},
                      {"threads", 1},
                      {"protocols", {"pair", "track"}},
                      {"sequence_set", {{"frames", 4}}},
                      {"variants", {"icp", "paper"}}};
  return {{"format", "bathbench.results/1"},
          {"meta",
           {{"git_revision", "0123456789abcdef"},
            {"repeats", 2},
            {"threads", 1},
            {"complete", true},
            {"suite", {{"file", "smoke.json"}, {"name", "smoke"}, {"content", suite}}}}},
          {"runs", runs}};
}

}  // namespace bathbench::gate
