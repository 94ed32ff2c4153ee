#pragma once
// Joining the results.json files of the shards of one suite (`bathbench merge`).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace bathbench::harness {

/// Reads and checks a results file (format bathbench.results/1); throws naming the path.
nlohmann::json read_results(const std::string& path);

/// The union of the parts' runs, sorted as one whole run writes them, with the first part's
/// meta plus `merged_from` (names), `shards` and `parts` (each part's shard, host, CPU model,
/// calibration and completeness). Throws std::invalid_argument when the parts come from different
/// suites or splits (`--shard K/N` with another N), two parts hold the same run (cell, repeat), or,
/// unless `partial`, a shard K of N is missing or stopped before its end (meta.complete
/// false): the message names those shards. With `partial` they are listed in the meta's
/// `missing_shards` and `incomplete_shards` instead, and `complete` is false.
nlohmann::json merge_results(const std::vector<nlohmann::json>& parts,
                             const std::vector<std::string>& names, bool partial = false);

}  // namespace bathbench::harness
