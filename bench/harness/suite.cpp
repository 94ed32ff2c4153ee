#include "bench/harness/suite.hpp"

#include <algorithm>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "algorithms/pipeline/pipeline_settings.hpp"
#include "bench/harness/baselines.hpp"
#include "datasets/io/atomic_file.hpp"

namespace bathbench::harness {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw std::invalid_argument(file_ + ": " + key + ": " + what);
  }

  void only_keys(const json& object, const std::string& where,
                 const std::set<std::string>& allowed) const {
    if (!object.is_object()) fail(where, "must be an object");
    for (const auto& item : object.items()) {
      if (!allowed.count(item.key())) {
        fail(where.empty() ? item.key() : where + "." + item.key(), "unknown key");
      }
    }
  }

  std::string text(const json& value, const std::string& key) const {
    if (!value.is_string()) fail(key, "must be a string");
    return value.get<std::string>();
  }

  // An integer in [minimum, maximum]; a value beyond int (4294967297) is refused, not wrapped.
  int positive_int(const json& value, const std::string& key, int minimum,
                   int maximum = 1000000) const {
    const bool in_range = value.is_number_unsigned()
                              ? value.get<unsigned long long>() <= static_cast<unsigned>(maximum) &&
                                    value.get<unsigned long long>() >=
                                        static_cast<unsigned long long>(std::max(minimum, 0))
                              : value.is_number_integer() && value.get<long long>() >= minimum &&
                                    value.get<long long>() <= maximum;
    if (!in_range) {
      fail(key,
           "must be an integer in " + std::to_string(minimum) + ".." + std::to_string(maximum));
    }
    return static_cast<int>(value.get<long long>());
  }

  // A finite number in [minimum, maximum].
  double number(const json& value, const std::string& key, double minimum, double maximum) const {
    if (!value.is_number() || !(value.get<double>() >= minimum && value.get<double>() <= maximum)) {
      fail(key, "must be a number in " + std::to_string(minimum) + ".." + std::to_string(maximum));
    }
    return value.get<double>();
  }

  // A non-empty, increasing list of numbers in [minimum, maximum].
  std::vector<double> increasing(const json& value, const std::string& key, double minimum,
                                 double maximum) const {
    if (!value.is_array() || value.empty() || value.size() > 64) {
      fail(key, "must be an array of 1 to 64 numbers");
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < value.size(); ++i) {
      const std::string at = key + "[" + std::to_string(i) + "]";
      out.push_back(number(value[i], at, minimum, maximum));
      if (i > 0 && out[i] <= out[i - 1]) fail(at, "must be larger than the value before it");
    }
    return out;
  }

  // {"key": value}: strings stay as they are, numbers and booleans as JSON writes them.
  Overrides overrides(const json& value, const std::string& key) const {
    if (!value.is_object()) fail(key, "must be an object of key: value");
    Overrides out;
    for (const auto& item : value.items()) {
      const json& v = item.value();
      if (v.is_string()) {
        out[item.key()] = v.get<std::string>();
      } else if (v.is_number() || v.is_boolean()) {
        out[item.key()] = v.dump();
      } else {
        fail(key + "." + item.key(), "must be a string, number or boolean");
      }
    }
    return out;
  }

 private:
  std::string file_;
};

std::string join_path(const fs::path& base, const std::string& relative) {
  const fs::path p(relative);
  return (p.is_absolute() ? p : base / p).lexically_normal().string();
}

void parse_perturbation(const Reader& r, const json& p, PerturbationOptions& out) {
  r.only_keys(p, "perturbation",
              {"angles_deg", "offsets_mm", "draws", "seed", "success_margin_mm"});
  if (p.contains("angles_deg"))
    out.angles_deg = r.increasing(p["angles_deg"], "perturbation.angles_deg", 0.0, 180.0);
  if (p.contains("offsets_mm"))
    out.offsets_mm = r.increasing(p["offsets_mm"], "perturbation.offsets_mm", 0.0, 2000.0);
  if (p.contains("draws")) out.draws = r.positive_int(p["draws"], "perturbation.draws", 1, 10000);
  if (p.contains("seed")) out.seed = r.positive_int(p["seed"], "perturbation.seed", 0);
  if (p.contains("success_margin_mm")) {
    out.success_margin_mm =
        r.number(p["success_margin_mm"], "perturbation.success_margin_mm", 0.0, 1000.0);
  }
}

}  // namespace

json SequenceSpec::to_json() const {
  if (!folder.empty()) return json{{"folder", folder}};
  return json{{"scenario", scenario}, {"set", set}};
}

std::string SequenceSpec::label() const {
  if (!folder.empty()) return fs::path(folder).filename().string();
  std::string out = fs::path(scenario).stem().string();
  if (const auto it = set.find("subject"); it != set.end()) out += " " + it->second;
  return out;
}

Suite parse_suite(const json& j, const std::string& file, const std::string& out_dir) {
  const Reader r(file);
  r.only_keys(j, "",
              {"format", "name", "description", "repeats", "warmup", "threads", "protocols",
               "sequences", "sequence_set", "variants", "track", "session", "perturbation",
               "pipeline", "protocol_variants", "baselines"});
  Suite suite;
  suite.file = file;
  suite.content = j;
  if (!j.contains("format") || r.text(j["format"], "format") != "bathbench.suite/1") {
    r.fail("format", "must be \"bathbench.suite/1\"");
  }
  suite.name = j.contains("name") ? r.text(j["name"], "name") : fs::path(file).stem().string();
  if (j.contains("description")) suite.description = r.text(j["description"], "description");
  if (j.contains("repeats")) suite.repeats = r.positive_int(j["repeats"], "repeats", 1);
  if (j.contains("warmup")) suite.warmup = r.positive_int(j["warmup"], "warmup", 0);
  if (j.contains("threads")) suite.threads = r.positive_int(j["threads"], "threads", 1, 256);
  if (j.contains("track")) {
    r.only_keys(j["track"], "track", {"stride", "max_frames"});
    const json& t = j["track"];
    if (t.contains("stride")) suite.track.stride = r.positive_int(t["stride"], "track.stride", 1);
    if (t.contains("max_frames")) {
      suite.track.max_frames = r.positive_int(t["max_frames"], "track.max_frames", 0);
      if (suite.track.max_frames == 1) r.fail("track.max_frames", "must be 0 (all) or >= 2");
    }
  }
  if (j.contains("session")) {
    r.only_keys(j["session"], "session", {"clocks", "stride"});
    const json& t = j["session"];
    if (t.contains("clocks")) {
      if (!t["clocks"].is_array() || t["clocks"].empty()) {
        r.fail("session.clocks", "must be a non-empty array of \"ideal\", \"realtime\"");
      }
      suite.session.clocks.clear();
      for (std::size_t i = 0; i < t["clocks"].size(); ++i) {
        const std::string key = "session.clocks[" + std::to_string(i) + "]";
        const std::string clock = r.text(t["clocks"][i], key);
        if (clock != "ideal" && clock != "realtime") r.fail(key, "must be ideal or realtime");
        if (std::count(suite.session.clocks.begin(), suite.session.clocks.end(), clock)) {
          r.fail(key, "'" + clock + "' appears twice");
        }
        suite.session.clocks.push_back(clock);
      }
    }
    if (t.contains("stride")) {
      if (!t["stride"].is_object()) r.fail("session.stride", "must be an object of variant: n");
      for (const auto& item : t["stride"].items()) {
        suite.session.stride[item.key()] =
            r.positive_int(item.value(), "session.stride." + item.key(), 1);
      }
    }
  }
  if (j.contains("perturbation")) parse_perturbation(r, j["perturbation"], suite.perturbation);
  // Pipeline settings (the suite's or a sequence's), checked by name and value.
  const auto pipeline_of = [&](const json& value, const std::string& where) {
    const Overrides out = r.overrides(value, where);
    ScenePipelineSettings settings;
    SettingsTable table = pipeline_settings_table(settings);
    for (const auto& [key, text] : out) {
      try {
        table.set(key, text);
      } catch (const std::invalid_argument& e) {
        r.fail(where + "." + key, e.what());
      }
    }
    return out;
  };
  if (j.contains("pipeline")) suite.pipeline = pipeline_of(j["pipeline"], "pipeline");

  if (!j.contains("protocols") || !j["protocols"].is_array() || j["protocols"].empty()) {
    r.fail("protocols", "must be a non-empty array of protocol names");
  }
  for (std::size_t i = 0; i < j["protocols"].size(); ++i) {
    suite.protocols.push_back(r.text(j["protocols"][i], "protocols[" + std::to_string(i) + "]"));
  }

  if (j.contains("protocol_variants")) {
    const json& pv = j["protocol_variants"];
    if (!pv.is_object()) r.fail("protocol_variants", "must be an object of protocol: [variants]");
    for (const auto& [protocol, names] : pv.items()) {
      const std::string key = "protocol_variants." + protocol;
      if (std::find(suite.protocols.begin(), suite.protocols.end(), protocol) ==
          suite.protocols.end()) {
        r.fail(key, "is not one of the suite's protocols");
      }
      if (!names.is_array() || names.empty()) r.fail(key, "must be a non-empty array of variants");
      for (std::size_t i = 0; i < names.size(); ++i) {
        suite.protocol_variants[protocol].push_back(
            r.text(names[i], key + "[" + std::to_string(i) + "]"));
      }
    }
  }

  if (j.contains("baselines")) {
    if (!j["baselines"].is_array()) r.fail("baselines", "must be an array of baseline names");
    suite.baselines.clear();
    for (std::size_t i = 0; i < j["baselines"].size(); ++i) {
      const std::string key = "baselines[" + std::to_string(i) + "]";
      const std::string name = r.text(j["baselines"][i], key);
      if (!is_baseline(name)) r.fail(key, "'" + name + "' is not identity or rigid_oracle");
      if (std::find(suite.baselines.begin(), suite.baselines.end(), name) !=
          suite.baselines.end()) {
        r.fail(key, "'" + name + "' appears twice");
      }
      suite.baselines.push_back(name);
    }
  }

  const fs::path suite_dir = fs::path(file).parent_path();
  Overrides common;
  if (j.contains("sequence_set")) common = r.overrides(j["sequence_set"], "sequence_set");
  if (!j.contains("sequences") || !j["sequences"].is_array() || j["sequences"].empty()) {
    r.fail("sequences", "must be a non-empty array");
  }
  for (std::size_t i = 0; i < j["sequences"].size(); ++i) {
    const std::string key = "sequences[" + std::to_string(i) + "]";
    const json& s = j["sequences"][i];
    r.only_keys(s, key,
                {"scenario", "set", "subjects", "folder", "relative_to", "protocols", "pipeline"});
    SequenceSpec spec;
    if (s.contains("pipeline")) spec.pipeline = pipeline_of(s["pipeline"], key + ".pipeline");
    if (s.contains("protocols")) {
      const json& p = s["protocols"];
      if (!p.is_array() || p.empty()) r.fail(key + ".protocols", "must be a non-empty array");
      for (std::size_t k = 0; k < p.size(); ++k) {
        const std::string name = r.text(p[k], key + ".protocols[" + std::to_string(k) + "]");
        if (std::find(suite.protocols.begin(), suite.protocols.end(), name) ==
            suite.protocols.end()) {
          r.fail(key + ".protocols[" + std::to_string(k) + "]",
                 "'" + name + "' is not one of the suite's protocols");
        }
        spec.protocols.push_back(name);
      }
    }
    if (s.contains("scenario") == s.contains("folder")) {
      r.fail(key, "needs exactly one of \"scenario\" and \"folder\"");
    }
    if (s.contains("folder")) {
      if (s.contains("set") || s.contains("subjects")) {
        r.fail(key, "a recorded folder takes no \"set\" or \"subjects\"");
      }
      const std::string base = s.contains("relative_to")
                                   ? r.text(s["relative_to"], key + ".relative_to")
                                   : std::string("suite");
      if (base == "suite") {
        spec.folder = join_path(suite_dir, r.text(s["folder"], key + ".folder"));
      } else if (base == "out") {
        spec.folder = join_path(out_dir, r.text(s["folder"], key + ".folder"));
      } else {
        r.fail(key + ".relative_to", "must be \"suite\" or \"out\"");
      }
      suite.sequences.push_back(spec);
      continue;
    }
    if (s.contains("relative_to")) r.fail(key + ".relative_to", "only applies to a folder");
    spec.scenario = join_path(suite_dir, r.text(s["scenario"], key + ".scenario"));
    spec.set = common;
    if (s.contains("set")) {
      for (const auto& [k, v] : r.overrides(s["set"], key + ".set")) spec.set[k] = v;
    }
    if (!s.contains("subjects")) {
      suite.sequences.push_back(spec);
      continue;
    }
    if (!s["subjects"].is_array() || s["subjects"].empty()) {
      r.fail(key + ".subjects", "must be a non-empty array of subject names");
    }
    if (spec.set.count("subject")) r.fail(key + ".subjects", "conflicts with set.subject");
    for (std::size_t k = 0; k < s["subjects"].size(); ++k) {
      SequenceSpec one = spec;
      one.set["subject"] = r.text(s["subjects"][k], key + ".subjects[" + std::to_string(k) + "]");
      suite.sequences.push_back(one);
    }
  }

  if (!j.contains("variants")) r.fail("variants", "is required (an array, or \"all\")");
  const json& variants = j["variants"];
  if (variants.is_string()) {
    if (variants.get<std::string>() != "all") r.fail("variants", "must be an array or \"all\"");
    suite.all_variants = true;
  } else if (variants.is_array() && !variants.empty()) {
    std::set<std::string> seen;
    for (std::size_t i = 0; i < variants.size(); ++i) {
      const std::string key = "variants[" + std::to_string(i) + "]";
      VariantSpec v;
      if (variants[i].is_string()) {
        v.backend = v.variant = variants[i].get<std::string>();
      } else {
        r.only_keys(variants[i], key, {"variant", "backend", "set", "sweep"});
        if (!variants[i].contains("backend")) r.fail(key + ".backend", "is required");
        v.backend = r.text(variants[i]["backend"], key + ".backend");
        v.variant = variants[i].contains("variant")
                        ? r.text(variants[i]["variant"], key + ".variant")
                        : v.backend;
        if (variants[i].contains("set")) v.set = r.overrides(variants[i]["set"], key + ".set");
      }
      if (v.variant.find('@') != std::string::npos) {
        r.fail(key + ".variant", "'" + v.variant + "': '@' is kept for sweep points");
      }
      if (!seen.insert(v.variant).second) {
        r.fail(key + ".variant", "'" + v.variant + "' appears twice (name variants apart)");
      }
      if (!variants[i].is_object() || !variants[i].contains("sweep")) {
        suite.variants.push_back(v);
        continue;
      }
      const json& sweep = variants[i]["sweep"];
      if (!sweep.is_array() || sweep.empty() || sweep.size() > 1000) {
        r.fail(key + ".sweep", "must be an array of 1 to 1000 settings objects");
      }
      for (std::size_t k = 0; k < sweep.size(); ++k) {
        const std::string at = key + ".sweep[" + std::to_string(k) + "]";
        VariantSpec point = v;
        point.sweep = v.variant;
        point.point = r.overrides(sweep[k], at);
        if (point.point.empty()) r.fail(at, "must set at least one setting");
        std::string name;
        for (const auto& [name_k, value] : point.point) {
          point.set[name_k] = value;
          name += (name.empty() ? "" : ",") + name_k + "=" + value;
        }
        point.variant = v.variant + "@" + name;
        if (!seen.insert(point.variant).second) r.fail(at, "'" + name + "' appears twice");
        suite.variants.push_back(point);
      }
    }
  } else {
    r.fail("variants", "must be a non-empty array or \"all\"");
  }
  return suite;
}

int SessionOptions::stride_for(const std::string& variant, const std::string& backend) const {
  if (const auto it = stride.find(variant); it != stride.end()) return it->second;
  // A sweep point ("name@key=value") takes its sweep's stride.
  if (const auto at = variant.find('@'); at != std::string::npos) {
    if (const auto it = stride.find(variant.substr(0, at)); it != stride.end()) return it->second;
  }
  if (const auto it = stride.find(backend); it != stride.end()) return it->second;
  return 1;
}

Suite load_suite(const std::string& path, const std::string& out_dir) {
  json j;
  try {
    j = json::parse(read_file(path));
  } catch (const json::parse_error& e) {
    throw std::invalid_argument(path + ": not valid JSON: " + e.what());
  }
  return parse_suite(j, path, out_dir);
}

void expand_all_variants(Suite& suite, const std::vector<std::string>& backend_names) {
  if (!suite.all_variants) return;
  suite.variants.clear();
  // `exec` runs nothing without its command (issue 18): a suite names it with one.
  for (const auto& name : backend_names) {
    if (name == "exec") continue;
    VariantSpec v;
    v.variant = v.backend = name;
    suite.variants.push_back(v);
  }
  suite.all_variants = false;
}

void filter_variants(Suite& suite, const std::vector<std::string>& names) {
  if (names.empty()) return;
  for (const auto& name : names) {
    const bool found =
        std::any_of(suite.variants.begin(), suite.variants.end(),
                    [&](const auto& v) { return v.named(name) || v.backend == name; });
    if (!found) {
      throw std::invalid_argument("--backends: '" + name + "' is not a variant or backend of " +
                                  suite.file);
    }
  }
  std::vector<VariantSpec> kept;
  for (const auto& v : suite.variants) {
    const bool picked = std::any_of(names.begin(), names.end(), [&](const std::string& name) {
      return v.named(name) || v.backend == name;
    });
    if (picked) {
      kept.push_back(v);
    }
  }
  suite.variants = kept;
}

}  // namespace bathbench::harness
