#include "bench/harness/protocols.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <stdexcept>
#include <utility>

#include "algorithms/registration/regional.hpp"
#include "bench/harness/landmark_error.hpp"
#include "bench/harness/perturbation_protocol.hpp"
#include "bench/harness/scene_protocol.hpp"
#include "bench/harness/session_protocol.hpp"
#include "bench/harness/track_figures.hpp"
#include "reports/results/statistics.hpp"

namespace bathbench::harness {
namespace {

using nlohmann::json;

json number_or_null(double value) {
  return std::isfinite(value) ? json(value) : json(nullptr);
}

void check_frames(const SequenceSource& sequence, int needed) {
  if (sequence.info().frame_count < needed) {
    throw std::invalid_argument("sequence '" + sequence.info().name + "' has " +
                                std::to_string(sequence.info().frame_count) +
                                " frame(s); the protocol needs " + std::to_string(needed));
  }
}

// The metric fields of a record (metrics.hpp), by key.
using MetricField = std::pair<const char*, double PairMetrics::*>;
const std::vector<MetricField>& metric_fields() {
  static const std::vector<MetricField> fields = {
      {"rmse_mm", &PairMetrics::rmse_mm},
      {"rmse_x_mm", &PairMetrics::rmse_x_mm},
      {"rmse_y_mm", &PairMetrics::rmse_y_mm},
      {"rmse_z_mm", &PairMetrics::rmse_z_mm},
      {"floor_rmse_mm", &PairMetrics::floor_rmse_mm},
      {"rot_err_deg", &PairMetrics::rot_err_deg},
      {"trans_err_mm", &PairMetrics::trans_err_mm},
      {"nn_rmse_mm", &PairMetrics::nn_rmse_mm},
      {"rmse_normal_mm", &PairMetrics::rmse_normal_mm},
      {"rmse_tangential_mm", &PairMetrics::rmse_tangential_mm},
      {"nn_rmse_x_mm", &PairMetrics::nn_rmse_x_mm},
      {"nn_rmse_y_mm", &PairMetrics::nn_rmse_y_mm},
      {"nn_rmse_z_mm", &PairMetrics::nn_rmse_z_mm},
      {"nn_voxel_rmse_mm", &PairMetrics::nn_voxel_rmse_mm},
      {"nn_voxel_rmse_x_mm", &PairMetrics::nn_voxel_rmse_x_mm},
      {"nn_voxel_rmse_y_mm", &PairMetrics::nn_voxel_rmse_y_mm},
      {"nn_voxel_rmse_z_mm", &PairMetrics::nn_voxel_rmse_z_mm},
  };
  return fields;
}

// The fields of a record that come from one registration.
json run_record(const json& base, int repeat, int i, int j, const Cloud& source,
                const Cloud& target) {
  json record = base;
  record["repeat"] = repeat;
  record["source_frame"] = i;
  record["target_frame"] = j;
  record["n_source_points"] = source.points.size();
  record["n_target_points"] = target.points.size();
  return record;
}

// The share of the back the robot hid in the source and target frames (issue 17 item 3), where
// the sequence knows it and has something in the view: records without an occluder stay as they
// were.
void put_occlusion(json& record, const SequenceSource& sequence, int i, int j) {
  if (sequence.info().generator.count("occluder") == 0) return;
  const std::optional<double> a = sequence.occluded_back_share(i);
  const std::optional<double> b = sequence.occluded_back_share(j);
  record["occluded_back_share_source"] = a ? json(*a) : json(nullptr);
  record["occluded_back_share_target"] = b ? json(*b) : json(nullptr);
}

// A backend with a local motion (regional.hpp) is scored by where that motion puts each point
// (issue 19), and its rigid T's ground-truth RMSE is kept beside as rigid_rmse_mm; a rigid
// backend's record is what it always was.
const LocalMotion* scored_motion(const Backend& backend) {
  return local_motion_of(backend);
}

PointMotion motion_of(const LocalMotion& local) {
  return [&local](const Eigen::Vector3d& p) { return local.move(p); };
}

// The landmark error of source frame i onto j (issue 18), only for a sequence with landmarks;
// `motion` null: the registration failed (figures null, the shared count kept).
void put_pair_landmarks(json& record, const SequenceSource& sequence, int i, int j,
                        const PointMotion* motion) {
  const Landmarks* marks = sequence.landmarks();
  if (marks == nullptr) return;
  const LandmarkFrame& source = marks->frames.at(static_cast<std::size_t>(i));
  LandmarkError error = landmark_error(motion ? move_landmarks(source, *motion) : source,
                                       marks->frames.at(static_cast<std::size_t>(j)));
  if (motion == nullptr) error.rmse_mm = error.max_mm = NAN;
  put_landmark_error(record, error);
}

}  // namespace

void put_failure(json& record, const std::string& status) {
  record["status"] = status;
  record["converged"] = false;
  record["T_target_source"] = nullptr;
  record["runtime_s"] = nullptr;
  record["cpu_s"] = nullptr;
  record["stages_s"] = nullptr;
  for (const auto& [key, field] : metric_fields()) record[key] = nullptr;
}

void put_alignment(json& record, const TimedAlign& run) {
  record["status"] = run.result.status;
  record["converged"] = run.result.converged;
  record["T_target_source"] = transform_json(run.result.T_target_source);
  record["runtime_s"] = run.runtime_s;
  record["cpu_s"] = run.cpu_s;
  record["stages_s"] = stages_json(run.result.stages, run.runtime_s);
  record["iterations"] = run.result.iterations;
}

Correspondences truth_between(const SequenceSource& sequence, const PointTable& source_frame, int i,
                              int j) {
  if (!sequence.info().has_meshes || !source_frame.has_ground_truth()) return {};
  return ground_truth_correspondences(source_frame, sequence.mesh(i), sequence.mesh(j));
}

// Without ground truth the oracle has no answer and says so.
void give_truth(BaselineBackend* baseline, const Correspondences& truth,
                const Eigen::Isometry3d& before) {
  if (baseline == nullptr || !baseline->needs_truth()) return;
  if (truth.size() < 3) {
    baseline->set_truth(Eigen::Isometry3d::Identity(), false);
    return;
  }
  baseline->set_truth(best_rigid_transform(truth.source, truth.target) * before.inverse());
}

double process_cpu_s() {
  timespec t{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// One median and one nearest-rank percentile in the tree (reports/results/statistics.hpp); the
// protocols pass finite, non-empty lists, on which they are the plain ones.
double median(std::vector<double> values) {
  return results::finite_median(std::move(values));
}

double percentile(std::vector<double> values, double share) {
  return results::finite_percentile(std::move(values), share);
}

const std::vector<ProtocolEntry>& protocols() {
  static const std::vector<ProtocolEntry> table = {
      {"pair", run_pair},
      {"track", run_track},
      {"scene", run_scene},
      {"session", run_session},
      {"perturbation", run_perturbation},
  };
  return table;
}

const ProtocolEntry& find_protocol(const std::string& name) {
  std::string known;
  for (const auto& entry : protocols()) {
    if (entry.name == name) return entry;
    known += (known.empty() ? "" : ", ") + entry.name;
  }
  throw std::invalid_argument("unknown protocol '" + name + "' (known: " + known + ")");
}

Cloud input_cloud(const PointTable& frame) {
  Cloud cloud;  // sensor_origin stays (0, 0, 0): the camera, in the camera frame
  const bool labelled = frame.has_ground_truth();
  for (std::size_t k = 0; k < frame.size(); ++k) {
    if (!frame.xyz[k].allFinite()) continue;
    if (labelled && frame.label[k] != kLabelBack) continue;
    cloud.points.push_back(frame.xyz[k]);
  }
  return cloud;
}

TimedAlign timed_align(Backend& backend, const Cloud& source, const Cloud& target,
                       const Eigen::Isometry3d& T_guess) {
  TimedAlign out;
  const double cpu_start = process_cpu_s();
  const auto start = std::chrono::steady_clock::now();
  try {
    out.result = backend.align(source, target, T_guess);
    out.ok = true;
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  out.runtime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.cpu_s = process_cpu_s() - cpu_start + out.result.child_cpu_s;  // exec: the command's
  return out;
}

json transform_json(const Eigen::Isometry3d& T) {
  json out = json::array();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) out.push_back(T.matrix()(r, c));
  }
  return out;
}

json stages_json(const StageTimes& s, double runtime_s) {
  const double named = s.downsample_s + s.normals_s + s.keypoints_s + s.features_s + s.coarse_s +
                       s.fine_s + s.exchange_s;
  json out{{"downsample_s", s.downsample_s}, {"normals_s", s.normals_s},
           {"keypoints_s", s.keypoints_s},   {"features_s", s.features_s},
           {"coarse_s", s.coarse_s},         {"fine_s", s.fine_s},
           {"other_s", runtime_s - named}};
  if (s.exchange_s > 0) out["exchange_s"] = s.exchange_s;  // exec only: its file exchange
  return out;
}

void put_metrics(json& record, const PairMetrics& m) {
  for (const auto& [key, field] : metric_fields()) record[key] = number_or_null(m.*field);
  record["n_points"] = m.n_points;
}

// Pair (DESIGN.md): the first frame onto the last, ground-truth back points as input, from the
// identity (the paper registers before against after the movement, Section 4).
std::vector<json> run_pair(const ProtocolContext& c) {
  check_frames(c.sequence, 2);
  const SequenceInfo& info = c.sequence.info();
  const int i = 0, j = info.frame_count - 1;
  // Data generation and file reading happen here, outside every timed region.
  const PointTable source_frame = c.sequence.frame(i);
  const PointTable target_frame = c.sequence.frame(j);
  const Cloud source = input_cloud(source_frame), target = input_cloud(target_frame);
  const Correspondences truth = truth_between(c.sequence, source_frame, i, j);
  const Eigen::Isometry3d guess = Eigen::Isometry3d::Identity();
  give_truth(c.baseline, truth);

  std::vector<json> records;
  for (int w = 0; w < c.warmup; ++w) {
    if (c.stop_requested()) return records;
    timed_align(c.backend, source, target, guess);
    c.tick("warm-up");
  }
  for (int r = 0; r < c.repeats; ++r) {
    if (c.stop_requested()) return records;
    const TimedAlign run = timed_align(c.backend, source, target, guess);
    json record = run_record(c.base, r, i, j, source, target);
    record["inputs"] = source_frame.has_ground_truth() ? "back_points" : "all_points";
    put_occlusion(record, c.sequence, i, j);
    if (!run.ok) {
      put_failure(record, "error: " + run.error);
      record["n_points"] = truth.size();
      put_pair_landmarks(record, c.sequence, i, j, nullptr);
    } else {
      put_alignment(record, run);
      // The backend's own fit (RMSE of its inlier correspondences): no ground truth needed.
      if (c.baseline == nullptr) record["fitness_mm"] = number_or_null(run.result.fitness_m * 1e3);
      const PairMetrics rigid = evaluate_pair(truth, run.result.T_target_source,
                                              info.T_chair_camera, source.points, target.points);
      if (const LocalMotion* local = scored_motion(c.backend)) {
        const MovedSource moved =
            move_source(unmoved_source(truth, source.points), motion_of(*local));
        put_metrics(record, evaluate_moved(truth, moved, run.result.T_target_source,
                                           info.T_chair_camera, target.points));
        record["rigid_rmse_mm"] = number_or_null(rigid.rmse_mm);
      } else {
        put_metrics(record, rigid);
      }
      const LocalMotion* local = scored_motion(c.backend);
      const PointMotion motion =
          local != nullptr ? motion_of(*local) : PointMotion([&](const Eigen::Vector3d& p) {
            return run.result.T_target_source * p;
          });
      put_pair_landmarks(record, c.sequence, i, j, &motion);
    }
    records.push_back(record);
    c.tick("repeat " + std::to_string(r + 1) + "/" + std::to_string(c.repeats));
  }
  return records;
}

// Track (DESIGN.md): frame k-1 onto frame k, warm-started from the previous increment (a
// constant-velocity guess), chained to frame 0 as the paper chains T (Eqs. 20-23):
// T_k_0 = T_k_{k-1} * T_{k-1}_0. A registration that throws keeps the guess and is counted.
std::vector<json> run_track(const ProtocolContext& c) {
  check_frames(c.sequence, 2);
  const SequenceInfo& info = c.sequence.info();
  const int limit = c.suite.track.max_frames > 0
                        ? std::min(info.frame_count, c.suite.track.max_frames)
                        : info.frame_count;
  std::vector<int> index;
  for (int f = 0; f < limit; f += c.suite.track.stride) index.push_back(f);
  if (index.size() < 2) throw std::invalid_argument("track: fewer than 2 frames after stride");

  std::vector<Cloud> clouds;
  std::vector<Correspondences> truth(index.size());  // frame 0 -> frame index[k]
  const PointTable first = c.sequence.frame(0);
  for (std::size_t k = 0; k < index.size(); ++k) {
    clouds.push_back(input_cloud(k == 0 ? first : c.sequence.frame(index[k])));
    if (k > 0) truth[k] = truth_between(c.sequence, first, 0, index[k]);
  }
  const std::size_t last = index.size() - 1;

  std::vector<json> records;
  for (int w = 0; w < c.warmup; ++w) {
    if (c.stop_requested()) return records;
    give_truth(c.baseline, truth[1]);
    timed_align(c.backend, clouds[0], clouds[1], Eigen::Isometry3d::Identity());
    c.tick("warm-up");
  }
  for (int r = 0; r < c.repeats; ++r) {
    Eigen::Isometry3d T_k_0 = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d guess = Eigen::Isometry3d::Identity();
    StageTimes stage_sum;
    std::vector<double> latency, frame_cpu, frame_rmse, frame_floor, frame_nn;
    double cpu_s = 0.0;
    std::vector<int> frame_index;
    // A local motion chains point by point: frame 0's points moved through every step's motion.
    const LocalMotion* local = scored_motion(c.backend);
    MovedSource tracked;
    if (local != nullptr) tracked = unmoved_source(truth[last], clouds[0].points);
    // Frame 0's landmarks, moved through every step as the points are (issue 18).
    const Landmarks* marks = c.sequence.landmarks();
    LandmarkFrame marks_moved;
    if (marks != nullptr) marks_moved = marks->frames.at(0);
    std::vector<LandmarkError> frame_marks;
    std::string status = "ok";
    bool converged = true;
    int failed = 0;
    for (std::size_t k = 1; k <= last; ++k) {
      if (c.stop_requested()) return records;  // a half track is no result
      // The oracle's step lands the chain on the best rigid transform of frame 0 -> k.
      give_truth(c.baseline, truth[k], T_k_0);
      const TimedAlign run = timed_align(c.backend, clouds[k - 1], clouds[k], guess);
      Eigen::Isometry3d increment = guess;
      if (run.ok) {
        increment = run.result.T_target_source;
        converged = converged && run.result.converged;
        if (run.result.status != "ok" && status == "ok") {
          status = "frame " + std::to_string(index[k]) + ": " + run.result.status;
        }
        const StageTimes& s = run.result.stages;
        stage_sum.downsample_s += s.downsample_s;
        stage_sum.normals_s += s.normals_s;
        stage_sum.keypoints_s += s.keypoints_s;
        stage_sum.features_s += s.features_s;
        stage_sum.coarse_s += s.coarse_s;
        stage_sum.fine_s += s.fine_s;
        stage_sum.exchange_s += s.exchange_s;
      } else {
        ++failed;
        converged = false;
        if (status == "ok") status = "frame " + std::to_string(index[k]) + ": error: " + run.error;
      }
      T_k_0 = increment * T_k_0;
      guess = increment;
      const PointMotion step =
          local != nullptr && run.ok
              ? motion_of(*local)
              : PointMotion([&](const Eigen::Vector3d& p) { return increment * p; });
      if (local != nullptr) tracked = move_source(tracked, step);
      if (marks != nullptr) {
        marks_moved = move_landmarks(marks_moved, step);
        frame_marks.push_back(
            landmark_error(marks_moved, marks->frames.at(static_cast<std::size_t>(index[k]))));
      }
      latency.push_back(run.runtime_s);
      frame_cpu.push_back(run.cpu_s);
      cpu_s += run.cpu_s;
      frame_index.push_back(index[k]);
      const PairMetrics at_k =
          local != nullptr && truth[k].size() == tracked.truth.size()
              ? evaluate_moved(truth[k], {tracked.truth, {}, {}}, T_k_0, info.T_chair_camera, {})
              : evaluate_pair(truth[k], T_k_0, info.T_chair_camera, {}, {});
      frame_rmse.push_back(at_k.rmse_mm);
      frame_floor.push_back(at_k.floor_rmse_mm);
      // The step's fit to the next frame's surface (NN residual, no ground truth needed).
      frame_nn.push_back(
          1e3 * aligned_nn_residual_m(clouds[k - 1].points, increment, clouds[k].points).rmse_m);
    }
    double total_s = 0.0;
    for (double t : latency) total_s += t;
    json record = run_record(c.base, r, 0, index[last], clouds[0], clouds[last]);
    record["inputs"] = first.has_ground_truth() ? "back_points" : "all_points";
    record["status"] = status;
    record["converged"] = converged;
    record["frames_failed"] = failed;
    record["T_target_source"] = transform_json(T_k_0);
    record["runtime_s"] = total_s;
    record["cpu_s"] = cpu_s;
    record["stages_s"] = stages_json(stage_sum, total_s);
    record["latency_median_s"] = median(latency);
    record["latency_p95_s"] = percentile(latency, 0.95);
    record["latency_p99_s"] = percentile(latency, 0.99);
    record["frame_index"] = frame_index;
    record["frame_latency_s"] = latency;
    record["frame_cpu_s"] = frame_cpu;  // process CPU time: what a dedicated core would take
    json rmse = json::array();
    for (double value : frame_rmse) rmse.push_back(number_or_null(value));
    record["frame_rmse_mm"] = rmse;
    json floor = json::array();
    for (double value : frame_floor) floor.push_back(number_or_null(value));
    record["frame_floor_rmse_mm"] = floor;
    json nn = json::array();
    for (double value : frame_nn) nn.push_back(number_or_null(value));
    record["frame_nn_rmse_mm"] = nn;
    put_occlusion(record, c.sequence, 0, index[last]);
    if (info.generator.count("occluder") > 0) {
      json hidden = json::array();
      for (int f : frame_index) {
        const std::optional<double> share = c.sequence.occluded_back_share(f);
        hidden.push_back(share ? json(*share) : json(nullptr));
      }
      record["frame_occluded_back_share"] = hidden;
    }
    const PairMetrics rigid = evaluate_pair(truth[last], T_k_0, info.T_chair_camera,
                                            clouds[0].points, clouds[last].points);
    if (local != nullptr) {
      put_metrics(record, evaluate_moved(truth[last], tracked, T_k_0, info.T_chair_camera,
                                         clouds[last].points));
      record["rigid_rmse_mm"] = number_or_null(rigid.rmse_mm);
      record["rigid_rmse_normal_mm"] = number_or_null(rigid.rmse_normal_mm);
      record["rigid_rmse_tangential_mm"] = number_or_null(rigid.rmse_tangential_mm);
      if (!c.out_dir.empty() && r == 0) {  // figures off: no cost
        const auto& b = c.suite.baselines;
        const bool oracle_in_run = std::find(b.begin(), b.end(), "rigid_oracle") != b.end();
        const report::FigureLabel label{
            c.base.value("posture", ""), c.base.value("subject", ""), c.base.value("variant", ""),
            "Track protocol, frame 0 → " + std::to_string(index[last]) + ", repeat 0."};
        write_track_error_maps(c.out_dir, {truth[last], tracked.truth, T_k_0, oracle_in_run},
                               info.T_chair_camera, label);
      }
    } else {
      put_metrics(record, rigid);
    }
    if (marks != nullptr) {
      put_landmark_error(record, frame_marks.back());
      json series = json::array();
      for (const LandmarkError& e : frame_marks) series.push_back(number_or_null(e.rmse_mm));
      record["frame_landmark_rmse_mm"] = series;
    }
    records.push_back(record);
    c.tick("repeat " + std::to_string(r + 1) + "/" + std::to_string(c.repeats));
  }
  return records;
}

}  // namespace bathbench::harness
