#pragma once
// The run matrix of a suite: one cell per sequence x protocol x variant, in a fixed order, and
// the deterministic slices of it that `--shard K/N` runs. Repeats stay inside their cell, so a
// cell's warm-up and timed runs always happen in one process.
#include <string>
#include <vector>

#include "bench/harness/suite.hpp"

namespace bathbench::harness {

struct Cell {
  int index = 0;     ///< position in the whole matrix (stable across shards)
  int sequence = 0;  ///< into Suite::sequences
  int variant = 0;   ///< into Suite::variants, or into Suite::baselines when baseline
  std::string protocol;
  bool baseline = false;
};

/// Sequence-major, then protocol, then variant (so one sequence is generated once per process).
/// A cell's index is its place in the full sequence x protocol x variant grid even where
/// protocol_variants leaves cells out, so `--shard K/N` with N = the number of variants runs
/// one variant per process (K-th variant), whatever the suite leaves out.
/// The baselines' cells follow the whole grid (sequence, protocol, baseline), so that the
/// variants' cells keep their indices whatever the suite's baselines are.
std::vector<Cell> build_matrix(const Suite& suite);

struct Shard {
  int k = 1;  ///< 1-based slice number
  int n = 1;  ///< slices
  std::string text() const { return std::to_string(k) + "/" + std::to_string(n); }
};

/// "K/N" with 1 <= K <= N; throws std::invalid_argument otherwise.
Shard parse_shard(const std::string& text);

/// The cells with index % N == K - 1: round-robin, so slow and fast cells spread evenly.
std::vector<Cell> shard_slice(const std::vector<Cell>& cells, const Shard& shard);

}  // namespace bathbench::harness
