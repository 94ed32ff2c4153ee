#include "bench/harness/merge.hpp"

#include <set>
#include <stdexcept>

#include "bench/harness/run_matrix.hpp"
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

namespace {

// The shards a part holds: its meta.shard, or for an earlier merge its meta.shards.
std::vector<Shard> shards_of(const json& meta, const std::string& name) {
  const json shard = meta.value("shard", json("1/1"));
  const json list = shard == "merged" ? meta.value("shards", json::array()) : json::array({shard});
  std::vector<Shard> out;
  for (const json& text : list) {
    try {
      out.push_back(parse_shard(text.is_string() ? text.get<std::string>() : text.dump()));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("merge: " + name + ": meta.shard: " + e.what());
    }
  }
  return out;
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

// A meta field every part shares, or "mixed (see meta.parts)" (shards on several node types).
json common_value(const json& parts, const std::string& key) {
  for (const json& part : parts) {
    if (part.value(key, json()) != parts.front().value(key, json())) {
      return "mixed (see meta.parts)";
    }
  }
  return parts.empty() ? json() : parts.front().value(key, json());
}

}  // namespace

json merge_results(const std::vector<json>& parts, const std::vector<std::string>& names,
                   bool partial) {
  if (parts.empty()) throw std::invalid_argument("merge: no results given");
  const json& first_meta = parts.front().at("meta");
  const json suite = first_meta.value("suite", json::object()).value("content", json());
  json runs = json::array();
  json shards = json::array();
  std::set<std::pair<int, int>> seen;
  json part_info = json::array();
  std::vector<std::string> incomplete;
  std::set<int> shards_given;
  int split = 0;  // the N of --shard K/N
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
    for (const Shard& shard : shards_of(meta, name)) {
      if (split == 0) split = shard.n;
      if (shard.n != split) {
        throw std::invalid_argument("merge: " + name + ": meta.shard: " + shard.text() +
                                    " is of another split than " + std::to_string(split) +
                                    " shards");
      }
      if (!shards_given.insert(shard.k).second) {
        throw std::invalid_argument("merge: " + name + ": shard " + shard.text() +
                                    " is in two parts");
      }
    }
    cells_run += meta.value("matrix", json::object()).value("cells_in_shard", 0);
    const bool part_complete = meta.value("complete", false);
    complete = complete && part_complete;
    if (!part_complete) incomplete.push_back(meta.value("shard", "?") + " (" + name + ")");
    shards.push_back(meta.value("shard", "?"));
    part_info.push_back({{"file", name},
                         {"shard", meta.value("shard", "?")},
                         {"host", meta.value("host", json())},
                         {"cpu_model", meta.value("cpu_model", json())},
                         {"calibration", meta.value("calibration", json())},  // per node
                         {"complete", part_complete},
                         {"runs", parts[p].at("runs").size()}});
    for (const json& run : parts[p].at("runs")) {
      const auto key = std::make_pair(run.at("cell").get<int>(), run.at("repeat").get<int>());
      if (!seen.insert(key).second) {
        throw std::invalid_argument("merge: " + name + ": run (cell " + std::to_string(key.first) +
                                    ", repeat " + std::to_string(key.second) + ") is in two parts");
      }
      runs.push_back(run);
    }
  }
  std::vector<std::string> missing;
  for (int k = 1; k <= split; ++k) {
    if (shards_given.count(k) == 0) missing.push_back(Shard{k, split}.text());
  }
  if (!partial && (!missing.empty() || !incomplete.empty())) {
    std::string what = "merge:";
    if (!missing.empty()) what += " shards missing: " + join(missing) + ";";
    if (!incomplete.empty()) {
      what += " shards stopped before their end (meta.complete false): " + join(incomplete) + ";";
    }
    throw std::invalid_argument(what +
                                " run them again (scripts/slurm/resume.sh), or merge "
                                "with --partial");
  }
  sort_runs(runs);
  json meta = first_meta;
  meta["merged_from"] = names;
  meta["shards"] = shards;
  meta["shard"] = "merged";
  meta["parts"] = part_info;
  meta["host"] = common_value(part_info, "host");
  meta["cpu_model"] = common_value(part_info, "cpu_model");
  if (partial) {
    meta["missing_shards"] = missing;
    meta["incomplete_shards"] = incomplete;
  }
  // Complete when every part finished and the parts together cover the whole matrix.
  meta["complete"] =
      complete && cells_run == first_meta.value("matrix", json::object()).value("cells", -1);
  return {{"format", kResultsFormat}, {"meta", meta}, {"runs", runs}};
}

}  // namespace bathbench::harness
