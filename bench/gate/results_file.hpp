#pragma once
// A results.json (bathbench.results/1, bench/harness/README.md) as the gate reads it: checked,
// then its runs grouped into cells. A cell is one variant on one sequence under one protocol,
// matched between two files by (variant, scenario, subject, posture, protocol).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace bathbench::gate {

/// Reads and checks a results file (see check_results). Throws std::invalid_argument naming the
/// file: unreadable, not JSON, not bathbench.results/1, a run without its key fields, incomplete.
nlohmann::json read_results_file(const std::string& path);
void check_results(const nlohmann::json& results, const std::string& file);

struct CellKey {
  std::string variant, scenario, subject, posture, protocol;
  int ordinal = 1;  ///< n-th cell with these five fields in its file (a suite may repeat them)
  std::string sequence_text() const;  ///< "scenario/subject/posture"
  std::string text() const;           ///< "variant | scenario/subject/posture | protocol"
  bool operator<(const CellKey& other) const;
  bool operator==(const CellKey& other) const;
};

struct Cell {
  CellKey key;
  std::vector<nlohmann::json> runs;  ///< the timed repeats, by `repeat`
};

/// The cells of a checked results file, in the order of their first run.
std::vector<Cell> group_cells(const nlohmann::json& results);

}  // namespace bathbench::gate
