#include "bench/harness/scene_protocol.hpp"

#include <chrono>
#include <cmath>

#include "algorithms/pipeline/pipeline_settings.hpp"
#include "algorithms/pipeline/scene_pipeline.hpp"
#include "bench/harness/error_histogram.hpp"
#include "bench/harness/metrics.hpp"
#include "bench/harness/path_error_fields.hpp"
#include "bench/harness/scene_figures.hpp"

namespace bathbench::harness {
namespace {

using nlohmann::json;

// Table 3 scores the frames after the reference only (frame 0's path is scored against its own
// frame and always lies inside): the pooled error of those frames, the distribution of their
// per-frame path RMSE and the worst frame.
void put_scored_frames(json& r, const SceneRun& run) {
  std::vector<PathError> scored;
  std::vector<double> frame_rmse_mm;
  json per_frame = json::array(), per_frame_normal = json::array(),
       per_frame_tangential = json::array();
  int worst = -1;
  double worst_mm = 0.0;
  ErrorHistogram points;
  for (std::size_t k = 0; k < run.frames.size(); ++k) {
    const SceneFrame& f = run.frames[k];
    const bool has = f.has_path_error && f.path_error.n_points > 0;
    per_frame.push_back(has ? json(f.path_error.rmse_m * 1e3) : json());
    per_frame_normal.push_back(has ? json(f.path_error.normal_rmse_m * 1e3) : json());
    per_frame_tangential.push_back(has ? json(f.path_error.tangential_rmse_m * 1e3) : json());
    if (k == 0 || !has) continue;
    scored.push_back(f.path_error);
    points.add(f.path_error);
    const double rmse_mm = f.path_error.rmse_m * 1e3;
    if (frame_rmse_mm.empty() || rmse_mm > worst_mm) {  // the first of equal maxima
      worst = f.index;
      worst_mm = rmse_mm;
    }
    frame_rmse_mm.push_back(rmse_mm);
  }
  r["frame_path_rmse_mm"] = per_frame;
  r["frame_path_normal_rmse_mm"] = per_frame_normal;
  r["frame_path_tangential_rmse_mm"] = per_frame_tangential;
  r["scored_frames"] = scored.size();
  r["scored_point_error_histogram"] = points.to_json();
  if (scored.empty()) {
    for (const char* key :
         {"scored_path_rmse_mm", "scored_path_max_mm", "scored_path_normal_rmse_mm",
          "scored_path_tangential_rmse_mm", "scored_path_within_tolerance",
          "scored_frame_rmse_median_mm", "scored_frame_rmse_p95_mm", "scored_frame_rmse_max_mm",
          "scored_worst_frame"}) {
      r[key] = nullptr;
    }
    return;
  }
  const PathError pooled = pool_path_errors(scored);
  r["scored_path_rmse_mm"] = pooled.rmse_m * 1e3;
  r["scored_path_max_mm"] = pooled.max_m * 1e3;
  r["scored_path_normal_rmse_mm"] = pooled.normal_rmse_m * 1e3;
  r["scored_path_tangential_rmse_mm"] = pooled.tangential_rmse_m * 1e3;
  r["scored_path_within_tolerance"] = pooled.within_share;
  r["scored_frame_rmse_median_mm"] = median(frame_rmse_mm);
  r["scored_frame_rmse_p95_mm"] = percentile(frame_rmse_mm, 0.95);
  r["scored_frame_rmse_max_mm"] = worst_mm;
  r["scored_worst_frame"] = worst;
}

// The path's fit to the surface of the frame it was moved onto, which needs no ground truth:
// the nearest-neighbour RMSE from the path's points to that frame's measured points (all
// finite ones; the path lies on the back, so its nearest measured points are the back's). Its
// floor is about half the point spacing. Frame 0's is the path against the frame it was planned
// on; the pooled figure and the worst frame are over the frames after it.
void put_surface_fit(json& r, const SceneRun& run, const SequenceSource& sequence) {
  json per_frame = json::array();
  double sum_sq = 0.0, worst_mm = 0.0;
  int scored = 0, worst = -1;
  for (std::size_t k = 0; k < run.frames.size(); ++k) {
    const SceneFrame& f = run.frames[k];
    Points path;
    for (const PathPoint& p : f.path_camera) path.push_back(p.position.cast<float>());
    Points measured;
    for (const Eigen::Vector3f& p : sequence.frame(f.index).xyz) {
      if (p.allFinite()) measured.push_back(p);
    }
    const double rmse_mm = 1e3 * nn_rmse_m(path, measured);
    per_frame.push_back(std::isfinite(rmse_mm) ? json(rmse_mm) : json());
    if (k == 0 || !std::isfinite(rmse_mm)) continue;
    sum_sq += rmse_mm * rmse_mm;
    ++scored;
    if (worst < 0 || rmse_mm > worst_mm) {
      worst = f.index;
      worst_mm = rmse_mm;
    }
  }
  r["frame_path_surface_rmse_mm"] = per_frame;
  r["path_surface_rmse_mm"] = scored > 0 ? json(std::sqrt(sum_sq / scored)) : json();
  r["path_surface_worst_mm"] = scored > 0 ? json(worst_mm) : json();
  r["path_surface_worst_frame"] = scored > 0 ? json(worst) : json();
}

// Without meshes (recorded data) the path error and, without labels, the segmentation score
// have nothing to be measured against: null, not the 0 of an empty pool.
void clear_ground_truth_fields(json& r, const SceneRun& run) {
  for (const char* key :
       {"path_rmse_mm", "path_max_mm", "path_normal_rmse_mm", "path_normal_max_mm",
        "path_tangential_rmse_mm", "path_tangential_max_mm", "path_within_tolerance"}) {
    r[key] = nullptr;
  }
  for (const char* key : {"frame_path_within_tolerance", "frame_path_normal_max_mm"}) {
    r[key] = json(std::vector<json>(run.frames.size()));
  }
  bool labelled = false;
  for (const SceneFrame& f : run.frames) labelled = labelled || f.has_truth;
  if (!labelled) {
    for (const char* key : {"seg_precision", "seg_recall", "seg_iou"}) r[key] = nullptr;
  }
}

}  // namespace

std::vector<json> run_scene(const ProtocolContext& c) {
  // The pipeline's scores do not depend on the repeat and frames 1..n time themselves (each
  // one a warm registration), so the scene protocol runs once: no warm-up, one record. The
  // progress bar still counts the cell's warm-up and repeats.
  ScenePipelineSettings settings;  // the paper's pipeline with bathbench's defaults, bow path
  SettingsTable table = pipeline_settings_table(settings);
  for (const auto& [key, value] : c.pipeline) table.set(key, value);
  if (c.stop_requested()) return {};
  const auto start = std::chrono::steady_clock::now();
  // The rigid oracle answers each frame with the best rigid transform of frame 0's skin points
  // onto that frame's (the chain then stands exactly on it, whichever frame is the reference).
  BeforeRegistration oracle;
  PointTable frame0;
  if (c.baseline != nullptr && c.baseline->needs_truth()) {
    frame0 = c.sequence.frame(0);
    oracle = [&](int index, const Eigen::Isometry3d& T_total) {
      const Eigen::Isometry3d before =
          settings.dynamic.chain ? T_total : Eigen::Isometry3d::Identity();
      give_truth(c.baseline, truth_between(c.sequence, frame0, 0, index), before);
    };
  }
  const SceneRun run = run_scene_pipeline(c.sequence, c.backend, settings, {}, oracle);
  const double runtime_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  json record = c.base;
  record["repeat"] = 0;
  record["source_frame"] = run.frames.empty() ? 0 : run.frames.front().index;
  record["target_frame"] = run.frames.empty() ? 0 : run.frames.back().index;
  record["pipeline"] = c.pipeline;
  record["path"] = path_pattern_name(settings.path.pattern);
  record["region"] = region_name(settings.path.region);
  record["status"] = run.status;
  record["converged"] = run.ok && run.n_flagged == 0;
  record["runtime_s"] = runtime_s;
  record["frames"] = run.frames.size();
  record["frames_flagged"] = run.n_flagged;
  record["path_points"] = run.preset.points.size();
  record["seg_precision"] = run.segmentation.precision;
  record["seg_recall"] = run.segmentation.recall;
  record["seg_iou"] = run.segmentation.iou;
  record.update(path_error_fields(run.path_error));
  json latency = json::array(), registration = json::array(), within = json::array(),
       normal_max = json::array(), flagged = json::array();
  std::vector<double> registration_s;
  for (const SceneFrame& f : run.frames) {
    latency.push_back(f.total_s);
    registration.push_back(f.registration_s);
    if (f.index != run.frames.front().index) registration_s.push_back(f.registration_s);
    within.push_back(f.path_error.within_share);
    normal_max.push_back(f.path_error.normal_max_m * 1e3);
    flagged.push_back(f.flagged);
  }
  record["registration_median_s"] = registration_s.empty() ? json() : json(median(registration_s));
  record["frame_latency_s"] = latency;
  record["frame_registration_s"] = registration;
  record["frame_path_within_tolerance"] = within;
  record["frame_path_normal_max_mm"] = normal_max;
  record["frame_flagged"] = flagged;
  put_scored_frames(record, run);
  record["ground_truth"] = c.sequence.info().has_meshes;
  if (!c.sequence.info().has_meshes) clear_ground_truth_fields(record, run);
  put_surface_fit(record, run, c.sequence);
  if (!c.out_dir.empty() && run.preset.ok) {
    const report::FigureLabel label{c.base.value("posture", ""), c.base.value("subject", ""),
                                    c.base.value("variant", ""), ""};
    write_scene_figures(c.out_dir, run, c.sequence.info().T_chair_camera, label);
  }
  for (int k = 0; k < c.warmup + c.repeats; ++k) c.tick(k == 0 ? "scene" : "scene (runs once)");
  return {record};
}

}  // namespace bathbench::harness
