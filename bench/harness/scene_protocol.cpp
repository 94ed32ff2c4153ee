#include "bench/harness/scene_protocol.hpp"

#include <chrono>

#include "algorithms/pipeline/pipeline_settings.hpp"
#include "algorithms/pipeline/scene_pipeline.hpp"
#include "bench/harness/metrics.hpp"
#include "bench/harness/scene_figures.hpp"

namespace bathbench::harness {
namespace {

using nlohmann::json;

void put_path_error(json& r, const PathError& e) {
  r["path_rmse_mm"] = e.rmse_m * 1e3;
  r["path_max_mm"] = e.max_m * 1e3;
  r["path_normal_rmse_mm"] = e.normal_rmse_m * 1e3;
  r["path_normal_max_mm"] = e.normal_max_m * 1e3;
  r["path_tangential_rmse_mm"] = e.tangential_rmse_m * 1e3;
  r["path_tangential_max_mm"] = e.tangential_max_m * 1e3;
  r["path_within_tolerance"] = e.within_share;
  r["path_points_scored"] = e.n_points;
}

}  // namespace

std::vector<json> run_scene(const ProtocolContext& c) {
  // The pipeline's scores do not depend on the repeat and frames 1..n time themselves (each
  // one a warm registration), so the scene protocol runs once: no warm-up, one record. The
  // progress bar still counts the cell's warm-up and repeats.
  ScenePipelineSettings settings;  // the paper's pipeline with bathbench's defaults, bow path
  SettingsTable table = pipeline_settings_table(settings);
  for (const auto& [key, value] : c.suite.pipeline) table.set(key, value);
  if (c.stop_requested()) return {};
  const auto start = std::chrono::steady_clock::now();
  const SceneRun run = run_scene_pipeline(c.sequence, c.backend, settings);
  const double runtime_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  json record = c.base;
  record["repeat"] = 0;
  record["source_frame"] = run.frames.empty() ? 0 : run.frames.front().index;
  record["target_frame"] = run.frames.empty() ? 0 : run.frames.back().index;
  record["pipeline"] = c.suite.pipeline;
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
  put_path_error(record, run.path_error);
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
  if (!c.out_dir.empty() && run.preset.ok) {
    const report::FigureLabel label{c.base.value("posture", ""), c.base.value("subject", ""),
                                    c.base.value("variant", ""), ""};
    write_scene_figures(c.out_dir, run, c.sequence.info().T_chair_camera, label);
  }
  for (int k = 0; k < c.warmup + c.repeats; ++k) c.tick(k == 0 ? "scene" : "scene (runs once)");
  return {record};
}

}  // namespace bathbench::harness
