#include "bench/harness/session_protocol.hpp"

#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "algorithms/pipeline/pipeline_settings.hpp"
#include "algorithms/pipeline/scene_pipeline.hpp"
#include "algorithms/registration/regional.hpp"
#include "bench/harness/error_histogram.hpp"
#include "bench/harness/flag_score.hpp"
#include "bench/harness/metrics.hpp"
#include "bench/harness/session_figures.hpp"

namespace bathbench::harness {
namespace {

using nlohmann::json;
using WallClock = std::chrono::steady_clock;

// A registration's outcome as the robot sees it: the path and the back's transform, usable from
// ready_s on the session clock.
struct Estimate {
  std::vector<PathPoint> path;                                // camera frame
  Eigen::Isometry3d T_total = Eigen::Isometry3d::Identity();  // T_{frame,0}
  double ready_s = 0.0;
  int frame = 0;  // the frame it was registered on
  /// The method refused that registration (the path stayed where it was), or its path check
  /// found the moved path off the observed back (issue 15).
  bool flagged = false;
  /// With a local motion (issue 19): frame 0's skin points (the truth's s_k) where the chained
  /// local motions put them; empty for a rigid backend, which T_total moves.
  Vectors tracked_truth;
};

// Running sums over the scored frame x path-point pairs: the memory does not grow with the
// session's length (only the per-frame series do, a few numbers per frame).
struct PathSums {
  double n = 0.0, n_within = 0.0, sq = 0.0, sq_normal = 0.0, sq_tangential = 0.0;
  void add(const PathError& e) {
    const double k = e.n_points;
    n += k;
    n_within += e.n_within;
    sq += e.rmse_m * e.rmse_m * k;
    sq_normal += e.normal_rmse_m * e.normal_rmse_m * k;
    sq_tangential += e.tangential_rmse_m * e.tangential_rmse_m * k;
  }
  json rmse_mm(double sum) const { return n > 0 ? json(std::sqrt(sum / n) * 1e3) : json(); }
};

// Per-frame series are rounded to 1 µm and 0.1 ms (the file stays small; sums use full values).
json rounded(double value, double unit) {
  return std::isfinite(value) ? json(std::round(value / unit) * unit) : json();
}

std::vector<Eigen::Vector3d> positions_of(const std::vector<PathPoint>& path) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(path.size());
  for (const PathPoint& p : path) out.push_back(p.position);
  return out;
}

double rms_error_m(const Correspondences& truth, const Vectors& moved) {
  if (truth.size() == 0 || moved.size() != truth.size()) return NAN;
  double sum = 0.0;
  for (std::size_t k = 0; k < truth.size(); ++k) sum += (moved[k] - truth.target[k]).squaredNorm();
  return std::sqrt(sum / double(truth.size()));
}

double rms_error_m(const Correspondences& truth, const Eigen::Isometry3d& T) {
  if (truth.size() == 0) return NAN;
  double sum = 0.0;
  for (std::size_t k = 0; k < truth.size(); ++k)
    sum += (T * truth.source[k] - truth.target[k]).squaredNorm();
  return std::sqrt(sum / double(truth.size()));
}

// A session that could not start: its figures are null (the gate reads them as a failed run).
json failed(json record, const std::string& status) {
  record["status"] = status;
  record["converged"] = false;
  for (const char* key : {"runtime_s", "within_tolerance", "worst_frame_path_rmse_mm",
                          "path_normal_rmse_mm", "drift_mm", "latency_median_s"}) {
    record[key] = nullptr;
  }
  return record;
}

json run_clock(const ProtocolContext& c, const ScenePipelineSettings& s, const std::string& clock,
               int stride, int repeat) {
  const SequenceInfo& info = c.sequence.info();
  const bool realtime = clock == "realtime";
  json record = c.base;
  record["repeat"] = repeat;
  record["clock"] = clock;
  record["stride"] = realtime ? 1 : stride;
  record["pipeline"] = c.pipeline;
  record["path"] = path_pattern_name(s.path.pattern);
  record["region"] = region_name(s.path.region);
  record["registers_onto"] = s.dynamic.chain ? "last accepted frame (Eqs. 20-23)" : "first frame";
  record["fps"] = info.fps;
  // Its figures (within tolerance, time out of it, drift) are the path against the true
  // surface; recorded data has none to score against, and the scene protocol runs on it instead.
  if (!info.has_meshes) {
    record["ground_truth"] = false;
    return failed(record,
                  "session protocol: needs ground truth (the true meshes the path is scored "
                  "against); this sequence has none, run the scene protocol on it instead");
  }
  if (info.frame_count < 2) return failed(record, "session protocol: fewer than 2 frames");
  const auto time_of = [&](int j) {
    return info.frame_times_s.size() == static_cast<std::size_t>(info.frame_count)
               ? info.frame_times_s[j]
               : j / info.fps;
  };
  const auto started = WallClock::now();
  const std::optional<PointTable> background = c.sequence.background();
  const PointTable* bg = background ? &*background : nullptr;
  const Eigen::Isometry3d T_chair_camera = info.T_chair_camera;

  // Frame 0: the preset path (Sections 2.1, 3.1, 3.2), before the session clock starts.
  const PointTable frame0 = c.sequence.frame(0);
  SceneFrame rec0;
  FrameBack back0 = extract_back(frame0, bg, T_chair_camera, s, rec0);
  if (rec0.segmentation_status != "ok")
    return failed(record, "frame 0: " + rec0.segmentation_status);
  const BathingPath preset =
      plan_bathing_path(back0.back_chair, back0.quadrant, T_chair_camera.translation(), s.path);
  if (!preset.ok) return failed(record, "preset path: " + preset.status);
  const std::vector<PathPoint> preset_camera =
      transform_path(preset.points, T_chair_camera.inverse());
  const Mesh mesh0 = c.sequence.mesh(0);
  const std::vector<SurfaceAnchor> anchors =
      anchor_on_mesh(mesh0, positions_of(preset_camera), s.anchor_max_distance_m);
  DynamicPath dynamic(c.backend, s.dynamic, preset_camera, back0.back_camera);
  const double t0 = time_of(0);
  Estimate in_use{preset_camera, Eigen::Isometry3d::Identity(), t0, 0, false, {}};
  std::optional<Estimate> pending;  // realtime: registered, not yet done
  // Issue 19: a local motion is scored by where it puts frame 0's skin points, chained as the
  // dynamic path chains the path (the truth's s_k are the same points in every frame's truth).
  const LocalMotion* local = s.dynamic.local_motion ? local_motion_of(c.backend) : nullptr;
  std::optional<Vectors> tracked;  // the last accepted registration's; none before the first
  double busy_until = t0;

  PathSums sums;
  ErrorHistogram points;  // every scored frame x path point
  FlagScore flag_score;
  std::vector<double> latencies, wall_latencies, lags;
  json flagged_frames = json::array(), path_flagged_frames = json::array();
  json times = json::array(), rmse = json::array(), normal_max = json::array(),
       within = json::array(), latency = json::array(), gt = json::array(), floor = json::array(),
       used = json::array(), check_max = json::array();
  int registered = 0, missed = 0, flagged = 0, path_flagged = 0, frames_out = 0, worst_frame = -1;
  double worst_mm = 0.0, last_gap_mm = NAN, last_gt_mm = NAN;
  SessionKeyframes keyframes(info.frame_count, T_chair_camera);
  for (int j = 1; j < info.frame_count; ++j) {
    if (c.stop_requested()) return {};
    const double t = time_of(j);
    if (realtime && pending && pending->ready_s <= t) {
      in_use = std::move(*pending);
      pending.reset();
    }
    const bool due = realtime ? t >= busy_until : (j % stride == 0 || j == info.frame_count - 1);
    // Frame j's truth, for scoring it and for the oracle's answer: frame 0's skin points there.
    const Mesh mesh = c.sequence.mesh(j);
    const Correspondences truth = ground_truth_correspondences(frame0, mesh0, mesh);
    std::optional<double> frame_latency;
    if (due) {
      const PointTable frame = c.sequence.frame(j);
      const double cpu0 = process_cpu_s();
      const auto wall0 = WallClock::now();
      SceneFrame rec;
      const FrameBack back = extract_back(frame, bg, T_chair_camera, s, rec);
      double cpu = process_cpu_s() - cpu0;
      FrameUpdate update;
      if (rec.segmentation_status != "ok" || back.back_camera.points.size() < 100) {
        update.status = "segmentation: " + rec.segmentation_status;
      } else {
        // The oracle's answer is outside the timed part: it is not the method's work.
        if (c.baseline != nullptr && c.baseline->needs_truth()) {
          give_truth(c.baseline, truth,
                     s.dynamic.chain ? dynamic.T_total() : Eigen::Isometry3d::Identity());
        }
        const double cpu1 = process_cpu_s();
        try {
          update = dynamic.update(back.back_camera);
        } catch (const std::invalid_argument& e) {  // a backend refusing its input
          update = FrameUpdate{};
          update.registration_failed = true;
          update.status = e.what();
        }
        cpu += process_cpu_s() - cpu1;
      }
      if (!update.moved) {
        ++flagged;
        flagged_frames.push_back(j);
      }
      if (update.path_flagged) {  // moved, so never a refused frame too
        ++path_flagged;
        path_flagged_frames.push_back(j);
      }
      check_max.push_back(update.path_checked ? rounded(update.check.max_m * 1e3, 1e-3) : json());
      ++registered;
      latencies.push_back(cpu);
      wall_latencies.push_back(std::chrono::duration<double>(WallClock::now() - wall0).count());
      frame_latency = cpu;
      if (local != nullptr && update.moved) {  // outside the timed part: scoring, not the method
        const Vectors& from = s.dynamic.chain && tracked ? *tracked : truth.source;
        Vectors to;
        to.reserve(from.size());
        for (const auto& p : from) to.push_back(local->move(p));
        tracked = std::move(to);
      }
      Estimate e{dynamic.path(),
                 dynamic.T_total(),
                 t + (realtime ? cpu : 0.0),
                 j,
                 !update.moved || update.path_flagged,
                 tracked ? *tracked : Vectors{}};
      if (realtime) {
        pending = std::move(e);
        busy_until = t + cpu;
      } else {
        in_use = std::move(e);
      }
    } else {
      ++missed;
      check_max.push_back(json());
    }

    // Score frame j with the path in use at its time.
    const PathError err = path_error(positions_of(in_use.path), anchors, mesh, s.error);
    const double gt_m =
        local == nullptr ? rms_error_m(truth, in_use.T_total)
                         : rms_error_m(truth, in_use.tracked_truth.empty() ? truth.source
                                                                           : in_use.tracked_truth);
    const double floor_m =
        truth.size() >= 3 ? rms_error_m(truth, best_rigid_transform(truth.source, truth.target))
                          : NAN;
    sums.add(err);
    points.add(err);
    const double frame_mm = err.rmse_m * 1e3;
    if (err.n_points > 0 && (worst_frame < 0 || frame_mm > worst_mm)) {
      worst_frame = j;
      worst_mm = frame_mm;
    }
    if (err.n_within < err.n_points) ++frames_out;
    flag_score.add(err.n_within < err.n_points, in_use.flagged);
    last_gt_mm = gt_m * 1e3;
    last_gap_mm = (gt_m - floor_m) * 1e3;
    times.push_back(rounded(t, 1e-4));
    rmse.push_back(rounded(frame_mm, 1e-3));
    normal_max.push_back(rounded(err.normal_max_m * 1e3, 1e-3));
    within.push_back(rounded(err.n_points > 0 ? double(err.n_within) / err.n_points : NAN, 1e-4));
    latency.push_back(frame_latency ? rounded(*frame_latency, 1e-4) : json());
    gt.push_back(rounded(gt_m * 1e3, 1e-3));
    floor.push_back(rounded(floor_m * 1e3, 1e-3));
    used.push_back(in_use.frame);
    lags.push_back(t - time_of(in_use.frame));
    keyframes.offer(j, frame_mm, truth.target, mesh, anchors, in_use.path);
  }
  const double wall_s = std::chrono::duration<double>(WallClock::now() - started).count();

  record["status"] = "ok";
  record["converged"] = flagged == 0;
  record["runtime_s"] = wall_s;
  record["frames"] = info.frame_count;
  record["session_s"] = time_of(info.frame_count - 1) - t0;
  record["path_points"] = preset.points.size();
  record["frames_scored"] = info.frame_count - 1;
  record["frames_registered"] = registered;
  record["frames_missed"] = missed;
  record["frames_flagged"] = flagged;
  record["frames_path_flagged"] = path_flagged;
  record["frames_out_of_tolerance"] = frames_out;
  record["within_tolerance"] = sums.n > 0 ? json(sums.n_within / sums.n) : json();
  record["time_out_of_tolerance_s"] = frames_out / info.fps;  // a frame period each
  record["path_rmse_mm"] = sums.rmse_mm(sums.sq);
  record["path_normal_rmse_mm"] = sums.rmse_mm(sums.sq_normal);
  record["path_tangential_rmse_mm"] = sums.rmse_mm(sums.sq_tangential);
  record["worst_frame_path_rmse_mm"] = worst_frame < 0 ? json() : json(worst_mm);
  record["worst_frame"] = worst_frame;
  record["gt_rmse_last_mm"] = std::isfinite(last_gt_mm) ? json(last_gt_mm) : json();
  record["drift_mm"] = std::isfinite(last_gap_mm) ? json(last_gap_mm) : json();
  record["latency_median_s"] = latencies.empty() ? json() : json(median(latencies));
  record["latency_p99_s"] = latencies.empty() ? json() : json(percentile(latencies, 0.99));
  record["latency_max_s"] = latencies.empty() ? json() : json(percentile(latencies, 1.0));
  // Wall time includes the oracle's truth and whatever else the machine ran meanwhile.
  record["latency_wall_median_s"] = wall_latencies.empty() ? json() : json(median(wall_latencies));
  // How far behind the person the path in use is: frame time minus its estimate's frame time.
  record["lag_median_s"] = median(lags);
  record["lag_max_s"] = percentile(lags, 1.0);
  record["flagged_frames"] = flagged_frames;
  record["path_flagged_frames"] = path_flagged_frames;
  record["path_check"] = s.dynamic.path_check;
  flag_score.write(record);
  record["point_error_histogram"] = points.to_json();
  record["frame_time_s"] = times;
  record["frame_path_rmse_mm"] = rmse;
  record["frame_path_normal_max_mm"] = normal_max;
  record["frame_within_tolerance"] = within;
  record["frame_latency_s"] = latency;
  record["frame_gt_rmse_mm"] = gt;
  record["frame_floor_rmse_mm"] = floor;
  record["frame_estimate_of"] = used;
  record["frame_path_check_max_mm"] = check_max;
  if (!c.out_dir.empty()) {
    const std::string onto = s.dynamic.chain ? "chain" : "first";
    const report::FigureLabel label{info.name, c.base.value("subject", ""),
                                    c.base.value("variant", ""),
                                    clock + " clock, registered onto the " +
                                        (s.dynamic.chain ? "last accepted" : "first") + " frame"};
    keyframes.write(c.out_dir, label, clock + "-" + onto);
  }
  return record;
}

}  // namespace

std::vector<json> run_session(const ProtocolContext& c) {
  ScenePipelineSettings settings;  // the scene protocol's pipeline: bow path, chained updates
  SettingsTable table = pipeline_settings_table(settings);
  for (const auto& [key, value] : c.pipeline) table.set(key, value);
  const std::string variant = c.base.value("variant", ""), backend = c.base.value("backend", "");
  const int stride = c.suite.session.stride_for(variant, backend);
  std::vector<json> records;
  // The static path is the same whatever the clock: `identity` runs on the first one only.
  std::vector<std::string> clocks = c.suite.session.clocks;
  if (c.baseline != nullptr && !c.baseline->needs_truth()) clocks.resize(1);
  for (std::size_t k = 0; k < clocks.size(); ++k) {
    if (c.stop_requested()) return records;
    json record = run_clock(c, settings, clocks[k], stride, static_cast<int>(k));
    if (record.is_null()) return records;  // stopped mid-session: nothing half-scored
    records.push_back(std::move(record));
  }
  // The progress bar counts a cell's warm-up and repeats; a session runs once per clock.
  for (int k = 0; k < c.warmup + c.repeats; ++k) c.tick(k == 0 ? "session" : "session (once)");
  return records;
}

}  // namespace bathbench::harness
