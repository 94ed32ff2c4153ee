#pragma once
// A suite (scenarios/suites/*.json, format bathbench.suite/1): which sequences, which backend
// variants, which protocols, how many repeats. See bench/harness/README.md for the file format.
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace bathbench::harness {

using Overrides = std::map<std::string, std::string>;  ///< key -> value text

/// One sequence: a scenario generated in memory with overrides, or a recorded folder.
struct SequenceSpec {
  std::string scenario;  ///< scenario file (path as the run sees it), or ""
  Overrides set;         ///< scenario overrides (`generate --set key=value`)
  std::string folder;    ///< recorded folder, or ""
  /// Only these protocols for this sequence ({} = the suite's); cell indices stay on the grid.
  std::vector<std::string> protocols;
  /// Scene pipeline settings for this sequence, over the suite's "pipeline".
  Overrides pipeline;
  /// {"scenario": FILE, "set": {...}} or {"folder": DIR}: what a result record names.
  nlohmann::json to_json() const;
  std::string label() const;  ///< short, for the progress bar
};

/// A backend under a name: {"variant": "paper_fast", "backend": "paper", "set": {...}}. A
/// variant with a "sweep" (a list of settings objects, issue 15) stands for one variant per
/// point, named "<variant>@key=value,...", each with its point's settings over the variant's.
struct VariantSpec {
  std::string variant;
  std::string backend;
  Overrides set;
  std::string sweep;  ///< the swept variant's name ("" when not a sweep point)
  Overrides point;    ///< the sweep point's own settings
  /// The variant's name, or the name of the sweep it belongs to.
  bool named(const std::string& name) const {
    return variant == name || (!sweep.empty() && sweep == name);
  }
};

struct TrackOptions {
  int stride = 1;      ///< register every stride-th frame onto the previous one used
  int max_frames = 0;  ///< frames used from the start (0: all)
};

/// The session protocol's clocks (bench/harness/README.md, "session"; issue 14).
struct SessionOptions {
  /// "ideal": the registered frames are processed in no time (deterministic, the gate's mode);
  /// "realtime": a backend busy with a frame misses the frames that arrive meanwhile. The
  /// session runs once per clock, one record each, in this order.
  std::vector<std::string> clocks = {"ideal"};
  /// Ideal clock only: register every n-th frame, by variant (or backend) name; default 1. Every
  /// frame is still scored, with the path of the last registered frame.
  std::map<std::string, int> stride;
  int stride_for(const std::string& variant, const std::string& backend) const;
};

/// The perturbation protocol's grid (bench/harness/README.md, "perturbation"; issue 13): the
/// pair started from the best rigid transform moved by every angle x offset, `draws` seeded
/// random axes and directions per grid cell.
struct PerturbationOptions {
  std::vector<double> angles_deg = {0.0, 10.0, 20.0, 30.0};
  std::vector<double> offsets_mm = {0.0, 25.0, 50.0, 100.0};
  int draws = 10;
  int seed = 1;
  /// A run succeeds when its ground-truth RMSE is at most the rigid floor plus this.
  double success_margin_mm = 2.0;
};

struct Suite {
  std::string file;  ///< where it was read from
  std::string name;
  std::string description;
  std::vector<SequenceSpec> sequences;
  std::vector<VariantSpec> variants;  ///< empty with all_variants: every registered backend
  bool all_variants = false;
  std::vector<std::string> protocols;  ///< "pair", "track", ...
  int repeats = 5;                     ///< timed runs per cell
  int warmup = 1;                      ///< untimed runs per cell before them
  int threads = 1;                     ///< threads every backend gets
  TrackOptions track;
  SessionOptions session;
  PerturbationOptions perturbation;
  /// The scene protocol's pipeline settings by name (algorithms/pipeline/pipeline_settings.hpp),
  /// e.g. {"frame_step": 3, "path.pattern": "up-down"}; checked when the suite is read.
  Overrides pipeline;
  /// Protocols run by some variants only, e.g. {"scene": ["paper"]}; a protocol not named here
  /// runs every variant. Checked against the variants by check_suite().
  std::map<std::string, std::vector<std::string>> protocol_variants;
  /// The harness's baselines (bench/harness/baselines.hpp) run in every protocol after the
  /// variants' cells: "baselines": ["identity", "rigid_oracle"] (the default), [] for none.
  std::vector<std::string> baselines = {"identity", "rigid_oracle"};
  nlohmann::json content;  ///< the file as read (recorded in results.json meta)
};

/// Parses a suite. Paths of scenarios and folders are relative to the suite file's folder, or
/// to `out_dir` for folders with "relative_to": "out". Unknown keys, wrong types and bad values
/// throw std::invalid_argument naming `file` and the key.
Suite parse_suite(const nlohmann::json& json, const std::string& file, const std::string& out_dir);
Suite load_suite(const std::string& path, const std::string& out_dir);

/// Replaces "variants": "all" by one variant per name in `backend_names` (registry order).
void expand_all_variants(Suite& suite, const std::vector<std::string>& backend_names);

/// Keeps the variants whose variant or backend name is in `names` (the --backends filter);
/// throws std::invalid_argument when a name matches nothing.
void filter_variants(Suite& suite, const std::vector<std::string>& names);

}  // namespace bathbench::harness
