#pragma once
// The protocols of DESIGN.md: each is one function that runs a cell (one sequence, one backend
// variant) through its warm-up and timed repeats and returns one result record per repeat.
// A new protocol (the pipeline's `scene`) is one more function and one line in protocols().
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "algorithms/registration/backend.hpp"
#include "bench/harness/baselines.hpp"
#include "bench/harness/metrics.hpp"
#include "bench/harness/suite.hpp"
#include "datasets/sequence/sequence.hpp"

namespace bathbench::harness {

struct ProtocolContext {
  const SequenceSource& sequence;
  Backend& backend;  ///< configured (variant settings and threads applied)
  const Suite& suite;
  int repeats = 5;
  int warmup = 1;
  nlohmann::json base;                   ///< the fields every record of this cell carries
  std::function<bool()> stop_requested;  ///< checked between runs
  std::function<void(const std::string& what)> tick;  ///< after each run, warm-up or timed
  std::string out_dir;  ///< the run's output folder (figures go to out_dir/images), or ""
  /// The backend again when it is a baseline (baselines.hpp), else null: the rigid oracle is
  /// handed the ground-truth transform before each align().
  BaselineBackend* baseline = nullptr;
  /// The scene pipeline's settings for this cell: the suite's, then the sequence's over them.
  Overrides pipeline;
};

using ProtocolFn = std::vector<nlohmann::json> (*)(const ProtocolContext&);

struct ProtocolEntry {
  std::string name;
  ProtocolFn run;
};

/// Every protocol, by name ("pair", "track", "scene", "session", "perturbation").
const std::vector<ProtocolEntry>& protocols();
/// Throws std::invalid_argument naming the known protocols.
const ProtocolEntry& find_protocol(const std::string& name);

std::vector<nlohmann::json> run_pair(const ProtocolContext& context);
std::vector<nlohmann::json> run_track(const ProtocolContext& context);

// Building blocks for protocols.

/// Registration input from a frame: finite back points (label 2) when the frame has labels,
/// otherwise every finite point; sensor origin = the camera origin (0, 0, 0), camera frame.
Cloud input_cloud(const PointTable& frame);

struct TimedAlign {
  RegistrationResult result;
  bool ok = false;         ///< false when align() threw
  std::string error;       ///< what it threw
  double runtime_s = 0.0;  ///< wall time of the align() call
  double cpu_s = 0.0;      ///< CPU time of the process (all threads) during it
};
/// Ground-truth correspondences of frame i (read as `source_frame`) onto frame j; empty when
/// the sequence has no meshes or the frame no labels.
Correspondences truth_between(const SequenceSource& sequence, const PointTable& source_frame, int i,
                              int j);
/// Hands the rigid oracle (when `baseline` is one) the transform that takes a chain standing at
/// `before` (= T_{i,0}) onto the best rigid transform of `truth` (frame 0 -> j).
void give_truth(BaselineBackend* baseline, const Correspondences& truth,
                const Eigen::Isometry3d& before = Eigen::Isometry3d::Identity());

/// One align() call timed with a steady clock; an exception becomes ok = false.
TimedAlign timed_align(Backend& backend, const Cloud& source, const Cloud& target,
                       const Eigen::Isometry3d& T_guess);

double median(std::vector<double> values);  ///< of a non-empty list
double process_cpu_s();                     ///< [s] CPU time of the process so far (all threads)
/// Nearest-rank percentile (share 0..1) of a non-empty list.
double percentile(std::vector<double> values, double share);

nlohmann::json transform_json(const Eigen::Isometry3d& T);  ///< 16 numbers, row-major
/// Named stage times plus other_s, so that they add up to runtime_s.
nlohmann::json stages_json(const StageTimes& stages, double runtime_s);
/// The metric fields of a record (rmse_mm ... n_points); NaN becomes null.
void put_metrics(nlohmann::json& record, const PairMetrics& metrics);
/// A registration's status, transform, times, stages and iterations into a record.
void put_alignment(nlohmann::json& record, const TimedAlign& run);
/// A record whose registration failed: `status`, and null transform, times and metrics.
void put_failure(nlohmann::json& record, const std::string& status);

}  // namespace bathbench::harness
