#include "bench/gate/results_file.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace bathbench::gate {
namespace {

using nlohmann::json;

constexpr const char* kFormat = "bathbench.results/1";
constexpr const char* kKeyFields[] = {"variant", "scenario", "subject", "posture", "protocol"};

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw std::invalid_argument(path + ": read error");
  return text.str();
}

std::string string_field(const json& run, const char* key) {
  const auto it = run.find(key);
  return it != run.end() && it->is_string() ? it->get<std::string>() : std::string();
}

auto tied(const CellKey& k) {
  return std::tie(k.variant, k.scenario, k.subject, k.posture, k.protocol, k.ordinal);
}

}  // namespace

std::string CellKey::sequence_text() const {
  std::string text = scenario + "/" + subject + "/" + posture;
  if (ordinal > 1) text += " #" + std::to_string(ordinal);
  return text;
}

std::string CellKey::text() const {
  return variant + " | " + sequence_text() + " | " + protocol;
}

bool CellKey::operator<(const CellKey& other) const {
  return tied(*this) < tied(other);
}
bool CellKey::operator==(const CellKey& other) const {
  return tied(*this) == tied(other);
}

void check_results(const json& results, const std::string& file) {
  if (!results.is_object() || results.value("format", json()) != kFormat) {
    throw std::invalid_argument(file + ": format: not " + std::string(kFormat));
  }
  if (!results.contains("meta") || !results["meta"].is_object()) {
    throw std::invalid_argument(file + ": meta: missing or not an object");
  }
  if (!results.contains("runs") || !results["runs"].is_array()) {
    throw std::invalid_argument(file + ": runs: missing or not an array");
  }
  if (results["meta"].value("complete", true) != true) {
    throw std::invalid_argument(file +
                                ": meta.complete is false (an interrupted run or one shard; "
                                "merge the shards first)");
  }
  const json& runs = results["runs"];
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const json& run = runs[i];
    const std::string where = file + ": runs[" + std::to_string(i) + "]";
    if (!run.is_object()) throw std::invalid_argument(where + ": not an object");
    for (const char* key : kKeyFields) {
      if (!run.contains(key) || !run[key].is_string()) {
        throw std::invalid_argument(where + "." + key + ": missing or not a string");
      }
    }
    if (!run.contains("status") || !run["status"].is_string()) {
      throw std::invalid_argument(where + ".status: missing or not a string");
    }
    if (!run.contains("repeat") || !run["repeat"].is_number_integer()) {
      throw std::invalid_argument(where + ".repeat: missing or not an integer");
    }
  }
}

json read_results_file(const std::string& path) {
  json results;
  try {
    results = json::parse(read_text(path));
  } catch (const json::parse_error& e) {
    throw std::invalid_argument(path + ": not valid JSON: " + e.what());
  }
  check_results(results, path);
  return results;
}

std::vector<Cell> group_cells(const json& results) {
  std::vector<Cell> cells;
  // A cell is told apart from another with the same five fields by the harness's `cell` index;
  // without one every run with the same fields belongs to one cell.
  std::map<std::pair<CellKey, long long>, std::size_t> index;
  std::map<CellKey, int> seen;  // cells per five-field key so far
  for (const json& run : results.at("runs")) {
    CellKey key{string_field(run, "variant"),  string_field(run, "scenario"),
                string_field(run, "subject"),  string_field(run, "posture"),
                string_field(run, "protocol"), 1};
    const long long harness_cell =
        run.contains("cell") && run["cell"].is_number_integer() ? run["cell"].get<long long>() : -1;
    const auto found = index.find({key, harness_cell});
    if (found != index.end()) {
      cells[found->second].runs.push_back(run);
      continue;
    }
    const int ordinal = ++seen[key];
    index[{key, harness_cell}] = cells.size();
    key.ordinal = ordinal;
    cells.push_back(Cell{key, {run}});
  }
  for (Cell& cell : cells) {
    std::stable_sort(cell.runs.begin(), cell.runs.end(), [](const json& a, const json& b) {
      return a.at("repeat").get<int>() < b.at("repeat").get<int>();
    });
  }
  return cells;
}

}  // namespace bathbench::gate
