#pragma once
// Joining the results.json files of the shards of one suite (`bathbench merge`).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace bathbench::harness {

/// Reads and checks a results file (format bathbench.results/1); throws naming the path.
nlohmann::json read_results(const std::string& path);

/// The union of the parts' runs, sorted as one whole run writes them, with the first part's
/// meta plus `merged_from` (names) and `shards`. Throws std::invalid_argument when the parts
/// come from different suites or two parts hold the same run (cell, repeat).
nlohmann::json merge_results(const std::vector<nlohmann::json>& parts,
                             const std::vector<std::string>& names);

}  // namespace bathbench::harness
