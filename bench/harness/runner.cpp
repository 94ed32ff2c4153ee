#include "bench/harness/runner.hpp"

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <utility>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "algorithms/registration/registry.hpp"
#include "bench/gate/calibration.hpp"
#include "bench/harness/baselines.hpp"
#include "bench/harness/meta.hpp"
#include "bench/harness/progress.hpp"
#include "bench/harness/protocols.hpp"

namespace bathbench::harness {
namespace {

using nlohmann::json;

bool has_setting(Backend& backend, const std::string& name) {
  for (const auto& setting : backend.settings().all()) {
    if (setting.name == name) return true;
  }
  return false;
}

// A fresh backend with the variant's settings and the run's thread count.
std::unique_ptr<Backend> configured_backend(const Suite& suite, const VariantSpec& variant) {
  std::unique_ptr<Backend> backend;
  try {
    backend = make_backend(variant.backend);
    if (has_setting(*backend, "threads") && !variant.set.count("threads")) {
      backend->settings().set("threads", std::to_string(suite.threads));
    }
    for (const auto& [key, value] : variant.set) backend->settings().set(key, value);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(suite.file + ": variant '" + variant.variant + "': " + e.what());
  }
  return backend;
}

json seed_of(const SequenceSpec& spec, const SequenceInfo& info) {
  std::string text;
  if (const auto it = info.generator.find("seed"); it != info.generator.end()) {
    text = it->second;
  } else if (const auto it2 = spec.set.find("seed"); it2 != spec.set.end()) {
    text = it2->second;
  }
  if (text.empty()) return nullptr;
  char* end = nullptr;
  const unsigned long long value = std::strtoull(text.c_str(), &end, 10);
  return *end == '\0' ? json(value) : json(text);
}

json base_record(const Cell& cell, const SequenceSpec& spec, const SequenceSource& sequence,
                 const VariantSpec& variant, Backend& backend, int threads) {
  const SequenceInfo& info = sequence.info();
  std::string subject;
  if (const auto it = spec.set.find("subject"); it != spec.set.end()) {
    subject = it->second;
  } else if (const auto it2 = info.generator.find("subject"); it2 != info.generator.end()) {
    subject = it2->second;
  }
  json settings = json::object();
  for (const auto& setting : backend.settings().all()) settings[setting.name] = setting.get();
  // The threads the backend ran on: its own setting where it has one (a variant may set it).
  if (has_setting(backend, "threads"))
    threads = std::stoi(backend.settings().find("threads").get());
  json record = {
      {"cell", cell.index},          {"backend", variant.backend}, {"variant", variant.variant},
      {"label", backend.label()},    {"settings", settings},       {"scenario", info.name},
      {"subject", subject},          {"posture", info.posture},    {"protocol", cell.protocol},
      {"seed", seed_of(spec, info)}, {"sequence", spec.to_json()}, {"threads", threads},
  };
  if (!variant.sweep.empty()) {  // a sweep point (issue 15): its sweep and its own settings
    record["sweep"] = variant.sweep;
    record["sweep_point"] = variant.point;
  }
  return record;
}

}  // namespace

VariantSpec variant_of(const Suite& suite, const Cell& cell) {
  if (!cell.baseline) return suite.variants.at(cell.variant);
  VariantSpec baseline;
  baseline.variant = baseline.backend = suite.baselines.at(cell.variant);
  return baseline;
}

void check_suite(const Suite& suite) {
  for (const auto& protocol : suite.protocols) {
    try {
      find_protocol(protocol);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(suite.file + ": protocols: " + e.what());
    }
  }
  for (const auto& variant : suite.variants) configured_backend(suite, variant);
  for (const auto& [protocol, names] : suite.protocol_variants) {
    for (const auto& name : names) {
      const bool known = std::any_of(suite.variants.begin(), suite.variants.end(),
                                     [&](const VariantSpec& v) { return v.named(name); });
      if (!known) {
        throw std::invalid_argument(suite.file + ": protocol_variants." + protocol + ": '" + name +
                                    "' is not a variant of the suite");
      }
    }
  }
  // A stride may name a variant filtered out by --backends, so any backend name counts too.
  std::vector<std::string> names = backend_names();
  const json declared = suite.content.value("variants", json::array());
  for (const json& v : declared.is_array() ? declared : json::array()) {
    if (v.is_object() && v.contains("variant") && v["variant"].is_string())
      names.push_back(v["variant"].get<std::string>());
  }
  for (const auto& [name, stride] : suite.session.stride) {
    const bool known = std::find(names.begin(), names.end(), name) != names.end();
    if (!known) {
      throw std::invalid_argument(suite.file + ": session.stride." + name +
                                  ": not a variant or backend of the suite");
    }
  }
}

void sort_runs(json& runs) {
  std::stable_sort(runs.begin(), runs.end(), [](const json& a, const json& b) {
    const auto key = [](const json& r) {
      return std::make_pair(r.at("cell").get<int>(), r.at("repeat").get<int>());
    };
    return key(a) < key(b);
  });
}

RunOutcome run_suite(const Suite& suite, const RunOptions& options, const SequenceOpener& open) {
  check_suite(suite);
#ifdef _OPENMP
  omp_set_num_threads(suite.threads);  // for any OpenMP region a backend leaves at its default
#endif
  const std::vector<Cell> all = build_matrix(suite);
  const std::vector<Cell> cells = shard_slice(all, options.shard);

  MetaInput meta_input;
  meta_input.suite_file = suite.file;
  meta_input.suite_name = suite.name;
  meta_input.suite_content = suite.content;
  meta_input.command_line = options.command_line;
  meta_input.threads = suite.threads;
  meta_input.repeats = suite.repeats;
  meta_input.warmup = suite.warmup;
  meta_input.shard = options.shard.text();
  meta_input.cells_total = static_cast<int>(all.size());
  meta_input.cells_in_shard = static_cast<int>(cells.size());
  // Timed before the cells, in the same process and on the same thread count as they are.
  if (!cells.empty()) meta_input.calibration = gate::to_json(gate::run_calibration());
  // The code and the date as the run starts: a run of hours may end after the tree moved on.
  json meta = collect_meta(meta_input);

  RunOutcome outcome;
  json runs = json::array();
  Progress progress(static_cast<int>(cells.size()) * (suite.warmup + suite.repeats),
                    options.progress);
  int open_index = -1;
  std::unique_ptr<SequenceSource> sequence;
  for (const Cell& cell : cells) {
    if (options.stop_requested()) {
      outcome.interrupted = true;
      break;
    }
    const SequenceSpec& spec = suite.sequences[cell.sequence];
    const VariantSpec variant = variant_of(suite, cell);
    if (cell.sequence != open_index) {
      progress.set_task("opening " + spec.label());
      sequence = open(spec);
      open_index = cell.sequence;
    }
    BaselineBackend* baseline = nullptr;  // the protocols hand the oracle its answers
    std::unique_ptr<Backend> backend;
    if (cell.baseline) {
      auto made = std::make_unique<BaselineBackend>(variant.backend);
      baseline = made.get();
      backend = std::move(made);
    } else {
      backend = configured_backend(suite, variant);
    }
    progress.set_task(variant.variant + " | " + spec.label() + " | " + cell.protocol);
    ProtocolContext context{*sequence,
                            *backend,
                            suite,
                            suite.repeats,
                            suite.warmup,
                            base_record(cell, spec, *sequence, variant, *backend, suite.threads),
                            options.stop_requested,
                            [&](const std::string& what) { progress.tick(what); },
                            options.out_dir,
                            baseline,
                            suite.pipeline};
    for (const auto& [key, value] : spec.pipeline) context.pipeline[key] = value;
    if (cell.baseline) context.base["baseline"] = true;
    for (auto& record : find_protocol(cell.protocol).run(context)) runs.push_back(record);
  }
  if (options.stop_requested()) outcome.interrupted = true;
  progress.finish(outcome.interrupted ? "interrupted" : "done");

  sort_runs(runs);
  meta["complete"] = !outcome.interrupted;
  json variants = json::array();
  for (const auto& v : suite.variants) variants.push_back(v.variant);
  meta["variants"] = variants;
  meta["baselines"] = suite.baselines;
  outcome.results = {{"format", kResultsFormat}, {"meta", meta}, {"runs", runs}};
  return outcome;
}

}  // namespace bathbench::harness
