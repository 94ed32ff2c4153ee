#include "bench/harness/merge.hpp"

#include <set>
#include <stdexcept>

#include "bench/harness/runner.hpp"
#include "datasets/io/atomic_file.hpp"
#include "datasets/io/untrusted_input.hpp"

namespace bathbench::harness {

using nlohmann::json;

json read_results(const std::string& path) {
  const std::string text = read_file(path);
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw std::invalid_argument(not_json_message(path, text, e.byte));
  }
  if (!j.is_object() || j.value("format", "") != kResultsFormat) {
    throw std::invalid_argument(path + ": format: not " + std::string(kResultsFormat));
  }
  if (!j.contains("meta") || !j["meta"].is_object()) {
    throw std::invalid_argument(path + ": meta: missing");
  }
  if (!j.contains("runs") || !j["runs"].is_array()) {
    throw std::invalid_argument(path + ": runs: missing or not an array");
  }
  return j;
}

json merge_results(const std::vector<json>& parts, const std::vector<std::string>& names) {
  if (parts.empty()) throw std::invalid_argument("merge: no results given");
  const json& first_meta = parts.front().at("meta");
  const json suite = first_meta.value("suite", json::object()).value("content", json());
  json runs = json::array();
  json shards = json::array();
  std::set<std::pair<int, int>> seen;
  bool complete = true;
  int cells_run = 0;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const json& meta = parts[p].at("meta");
    const std::string name = p < names.size() ? names[p] : "part " + std::to_string(p + 1);
    if (meta.value("suite", json::object()).value("content", json()) != suite) {
      throw std::invalid_argument("merge: " + name + ": meta.suite: not the suite of " +
                                  (names.empty() ? "the first part" : names.front()));
    }
    if (meta.value("matrix", json::object()).value("cells", -1) !=
            first_meta.value("matrix", json::object()).value("cells", -1) ||
        meta.value("variants", json()) != first_meta.value("variants", json())) {
      throw std::invalid_argument("merge: " + name +
                                  ": meta.matrix / meta.variants differ (another --backends?)");
    }
    cells_run += meta.value("matrix", json::object()).value("cells_in_shard", 0);
    complete = complete && meta.value("complete", false);
    shards.push_back(meta.value("shard", "?"));
    for (const json& run : parts[p].at("runs")) {
      const auto key = std::make_pair(run.at("cell").get<int>(), run.at("repeat").get<int>());
      if (!seen.insert(key).second) {
        throw std::invalid_argument("merge: " + name + ": run (cell " + std::to_string(key.first) +
                                    ", repeat " + std::to_string(key.second) + ") is in two parts");
      }
      runs.push_back(run);
    }
  }
  sort_runs(runs);
  json meta = first_meta;
  meta["merged_from"] = names;
  meta["shards"] = shards;
  meta["shard"] = "merged";
  // Complete when every part finished and the parts together cover the whole matrix.
  meta["complete"] =
      complete && cells_run == first_meta.value("matrix", json::object()).value("cells", -1);
  return {{"format", kResultsFormat}, {"meta", meta}, {"runs", runs}};
}

}  // namespace bathbench::harness
