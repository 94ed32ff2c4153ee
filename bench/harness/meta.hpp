#pragma once
// The `meta` object of results.json: what was run, on what, built how (STYLE.md §10).
#include <nlohmann/json.hpp>
#include <string>

namespace bathbench::harness {

struct MetaInput {
  std::string suite_file;
  std::string suite_name;
  nlohmann::json suite_content;
  std::string command_line;
  int threads = 1;
  int repeats = 5;
  int warmup = 1;
  std::string shard = "1/1";
  int cells_total = 0;
  int cells_in_shard = 0;
  /// The gate's fixed calibration workload timed in this process (bench/gate/calibration.hpp),
  /// so `compare --speed-reference calibration` can divide runtimes by it; null: not run.
  nlohmann::json calibration;
};

/// Git revision (`git rev-parse HEAD` at run time in the source tree, else the one CMake saw at
/// configure time), compiler, flags, build type, host name, CPU model, date (UTC) and the inputs
/// above.
nlohmann::json collect_meta(const MetaInput& input);

/// The work tree at `source_dir`: its HEAD revision ("" outside a work tree) and whether a
/// tracked file differs from it. Read-only: git runs with --no-optional-locks, so the probe
/// never creates .git/index.lock or rewrites the index in the user's tree (issue 16).
struct GitState {
  std::string revision;
  bool dirty = false;
};
GitState probe_git(const std::string& source_dir);

/// Fields of results.json that hold times or dates: they differ between otherwise equal runs.
bool is_time_field(const std::string& key);

}  // namespace bathbench::harness
