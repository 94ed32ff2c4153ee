#include "bench/harness/run_matrix.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace bathbench::harness {

std::vector<Cell> build_matrix(const Suite& suite) {
  std::vector<Cell> cells;
  int index = 0;
  const std::vector<std::string> no_names;
  // A sequence that names its protocols has no cells of the others (indices stay on the grid).
  const auto runs_protocol = [&](int s, const std::string& protocol) {
    const auto& only = suite.sequences[s].protocols;
    return only.empty() || std::find(only.begin(), only.end(), protocol) != only.end();
  };
  for (int s = 0; s < static_cast<int>(suite.sequences.size()); ++s) {
    for (const auto& protocol : suite.protocols) {
      const auto only = suite.protocol_variants.find(protocol);
      if (!runs_protocol(s, protocol)) {
        index += static_cast<int>(suite.variants.size());
        continue;
      }
      for (int v = 0; v < static_cast<int>(suite.variants.size()); ++v, ++index) {
        const auto& names = only == suite.protocol_variants.end() ? no_names : only->second;
        if (only != suite.protocol_variants.end() &&
            std::none_of(names.begin(), names.end(),
                         [&](const std::string& n) { return suite.variants[v].named(n); })) {
          continue;
        }
        cells.push_back({index, s, v, protocol});
      }
    }
  }
  for (int s = 0; s < static_cast<int>(suite.sequences.size()); ++s) {
    for (const auto& protocol : suite.protocols) {
      for (int b = 0; b < static_cast<int>(suite.baselines.size()); ++b, ++index) {
        if (runs_protocol(s, protocol)) cells.push_back({index, s, b, protocol, true});
      }
    }
  }
  return cells;
}

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  const auto bad = [&] {
    return std::invalid_argument("--shard: '" + text + "' is not K/N with 1 <= K <= N");
  };
  if (slash == std::string::npos) throw bad();
  const std::string k_text = text.substr(0, slash), n_text = text.substr(slash + 1);
  char* end_k = nullptr;
  char* end_n = nullptr;
  const long k = std::strtol(k_text.c_str(), &end_k, 10);
  const long n = std::strtol(n_text.c_str(), &end_n, 10);
  if (k_text.empty() || n_text.empty() || *end_k != '\0' || *end_n != '\0' || n < 1 || k < 1 ||
      k > n || n > 1000000) {
    throw bad();
  }
  return {static_cast<int>(k), static_cast<int>(n)};
}

std::vector<Cell> shard_slice(const std::vector<Cell>& cells, const Shard& shard) {
  std::vector<Cell> out;
  for (const auto& cell : cells) {
    if (cell.index % shard.n == shard.k - 1) out.push_back(cell);
  }
  return out;
}

}  // namespace bathbench::harness
