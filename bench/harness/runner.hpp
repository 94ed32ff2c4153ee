#pragma once
// Runs a suite's matrix (or one shard of it) and returns results.json (bathbench.results/1).
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "bench/harness/run_matrix.hpp"
#include "bench/harness/suite.hpp"
#include "datasets/sequence/sequence.hpp"

namespace bathbench::harness {

inline constexpr const char* kResultsFormat = "bathbench.results/1";

using SequenceOpener = std::function<std::unique_ptr<SequenceSource>(const SequenceSpec&)>;

struct RunOptions {
  Shard shard;
  bool progress = true;      ///< the progress line on stderr
  std::string command_line;  ///< recorded in meta
  std::string out_dir;       ///< protocols that draw (scene) write out_dir/images; "" for none
  std::function<bool()> stop_requested = [] { return false; };
};

struct RunOutcome {
  nlohmann::json results;
  bool interrupted = false;  ///< stopped early: results hold the finished runs only
};

/// Checks before anything runs that every variant's backend exists and takes its settings and
/// every protocol exists; throws std::invalid_argument naming the suite file and the variant.
void check_suite(const Suite& suite);
/// The variant a cell runs: the suite's variant, or for a baseline's cell {name, name, {}}.
VariantSpec variant_of(const Suite& suite, const Cell& cell);

/// Runs the shard's cells in matrix order. The thread count is suite.threads: OpenMP's default
/// and every backend's `threads` setting (unless the variant sets it). Records come out sorted
/// by (cell, repeat), so shards merge into the same bytes as one whole run.
RunOutcome run_suite(const Suite& suite, const RunOptions& options, const SequenceOpener& open);

/// Sorts records by (cell, repeat): the order of a whole run.
void sort_runs(nlohmann::json& runs);

}  // namespace bathbench::harness
