// `bathbench plan`: the paper's whole pipeline over a posture sequence (Sections 2.1, 3.1-3.3):
// writes paths.csv, paths.json (every frame's path in camera and robot frames, with flags) and
// metrics.json (segmentation and path errors against ground truth, per frame and a summary).
// Lengths in the files are millimetres, times seconds.
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "algorithms/pipeline/pipeline_settings.hpp"
#include "algorithms/pipeline/scene_pipeline.hpp"
#include "algorithms/registration/registry.hpp"
#include "bench/cli/arg_parser.hpp"
#include "bench/harness/out_dir.hpp"
#include "bench/harness/path_error_fields.hpp"
#include "bench/harness/scene_figures.hpp"
#include "datasets/io/atomic_file.hpp"
#include "datasets/sequence/sequence_folder.hpp"
#include "datasets/sequence/synthetic_sequence.hpp"

namespace bathbench::cli {
namespace {

using nlohmann::json;

json mm(const Eigen::Vector3d& p) {
  return {p.x() * 1e3, p.y() * 1e3, p.z() * 1e3};
}
json unit(const Eigen::Vector3d& n) {
  return {n.x(), n.y(), n.z()};
}

json row_major(const Eigen::Isometry3d& T) {
  json out = json::array();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out.push_back(T.matrix()(r, c));
  return out;
}

Eigen::Isometry3d read_transform(const std::string& path) {
  std::istringstream in(read_file(path));  // refuses a FIFO or directory without blocking
  std::vector<double> v;
  double x = 0.0;
  while (in >> x) v.push_back(x);
  if (!in.eof() || v.size() != 16)
    throw std::runtime_error(path + ": expected 16 numbers (T_robot_camera, 4x4 row-major, m)");
  Eigen::Matrix4d M;
  for (int i = 0; i < 16; ++i) M(i / 4, i % 4) = v[i];
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  if ((R * R.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-4 || R.determinant() < 0)
    throw std::runtime_error(path + ": T_robot_camera is not a rigid transform");
  Eigen::Isometry3d T;
  T.matrix() = M;
  return T;
}

json flags_json(const SceneFrame& f) {
  return {{"moved", f.update.moved},
          {"flagged", f.flagged},
          {"registration_failed", f.update.registration_failed},
          {"jump_rejected", f.update.jump_rejected},
          {"segmentation_failed", f.segmentation_status != "ok"}};
}

json segmentation_json(const SegmentationScore& s) {
  return {{"seg_precision", s.precision}, {"seg_recall", s.recall}, {"seg_iou", s.iou}};
}

json landmarks_json(const BackLandmarks& L) {
  return {{"y_hip_mm", L.y_hip * 1e3},
          {"y_waist_mm", L.y_waist * 1e3},
          {"y_shoulder_mm", L.y_shoulder * 1e3},
          {"y_neck_mm", L.y_neck * 1e3},
          {"x_centre_mm", L.x_centre * 1e3},
          {"hip_left_mm", {L.hip_left.x() * 1e3, L.hip_left.y() * 1e3}},
          {"hip_right_mm", {L.hip_right.x() * 1e3, L.hip_right.y() * 1e3}},
          {"shoulder_left_mm", {L.shoulder_left.x() * 1e3, L.shoulder_left.y() * 1e3}},
          {"shoulder_right_mm", {L.shoulder_right.x() * 1e3, L.shoulder_right.y() * 1e3}},
          {"waist_width_mm", L.waist_width_m * 1e3}};
}

json metrics_json(const SceneRun& run, const json& header) {
  json summary = header;
  summary.update(segmentation_json(run.segmentation));
  summary.update(harness::path_error_fields(run.path_error));
  double reg_s = 0.0, pre_s = 0.0, seg_s = 0.0;
  for (const SceneFrame& f : run.frames)
    reg_s += f.registration_s, pre_s += f.preprocess_s, seg_s += f.segmentation_s;
  const double n = static_cast<double>(run.frames.size());
  summary["frames"] = run.frames.size();
  summary["frames_flagged"] = run.n_flagged;
  summary["preprocess_mean_s"] = pre_s / n;
  summary["segmentation_mean_s"] = seg_s / n;
  summary["registration_mean_s"] = n > 1 ? reg_s / (n - 1) : 0.0;
  json frames = json::array();
  for (const SceneFrame& f : run.frames) {
    json r = {{"index", f.index},
              {"t_s", f.t_s},
              {"status", f.update.status},
              {"segmentation_status", f.segmentation_status},
              {"flags", flags_json(f)},
              {"n_valid", f.n_valid},
              {"n_body", f.n_body},
              {"n_back", f.n_back},
              {"step_mm", f.update.step_m * 1e3},
              {"step_deg", f.update.step_deg},
              {"preprocess_s", f.preprocess_s},
              {"segmentation_s", f.segmentation_s},
              {"registration_s", f.registration_s},
              {"landmarks", landmarks_json(f.landmarks)}};
    if (f.has_truth) r.update(segmentation_json(f.segmentation));
    if (f.has_path_error) r.update(harness::path_error_fields(f.path_error));
    frames.push_back(r);
  }
  return {{"format", "bathbench.plan_metrics/1"},
          {"units", "mm, s; shares 0..1"},
          {"summary", summary},
          {"frames", frames}};
}

json paths_json(const SceneRun& run, const json& header, const Eigen::Isometry3d& T_robot_camera,
                const Eigen::Isometry3d& T_chair_camera) {
  json preset = json::array();
  for (const PathPoint& p : run.preset.points)
    preset.push_back({{"t_s", p.t},
                      {"segment", p.segment},
                      {"position_mm", mm(p.position)},
                      {"normal", unit(p.normal)}});
  json frames = json::array();
  for (const SceneFrame& f : run.frames) {
    json points = json::array();
    for (const PathPoint& p : f.path_camera)
      points.push_back({{"t_s", p.t},
                        {"segment", p.segment},
                        {"position_mm", mm(p.position)},
                        {"normal", unit(p.normal)},
                        {"robot_mm", mm(T_robot_camera * p.position)},
                        {"robot_normal", unit(T_robot_camera.linear() * p.normal)}});
    frames.push_back({{"index", f.index},
                      {"t_s", f.t_s},
                      {"status", f.update.status},
                      {"flags", flags_json(f)},
                      {"T_frame_first", row_major(f.update.T_total)},
                      {"points", points}});
  }
  json out = {{"format", "bathbench.paths/1"},
              {"units",
               "position_mm in the camera frame, robot_mm in the robot frame; t_s along "
               "the path at the brush speed"},
              {"T_robot_camera", row_major(T_robot_camera)},
              {"T_chair_camera", row_major(T_chair_camera)},
              {"preset_chair", preset},
              {"frames", frames}};
  out.update(header);
  return out;
}

std::string paths_csv(const SceneRun& run, const Eigen::Isometry3d& T_robot_camera) {
  std::ostringstream out;
  out << std::setprecision(10);
  out << "frame,frame_t_s,point,segment,path_t_s,x_mm,y_mm,z_mm,nx,ny,nz,robot_x_mm,robot_y_mm,"
         "robot_z_mm,moved,registration_failed,jump_rejected,segmentation_failed\n";
  for (const SceneFrame& f : run.frames)
    for (std::size_t k = 0; k < f.path_camera.size(); ++k) {
      const PathPoint& p = f.path_camera[k];
      const Eigen::Vector3d r = T_robot_camera * p.position * 1e3;
      const Eigen::Vector3d q = p.position * 1e3;
      out << f.index << ',' << f.t_s << ',' << k << ',' << p.segment << ',' << p.t << ',' << q.x()
          << ',' << q.y() << ',' << q.z() << ',' << p.normal.x() << ',' << p.normal.y() << ','
          << p.normal.z() << ',' << r.x() << ',' << r.y() << ',' << r.z() << ',' << f.update.moved
          << ',' << f.update.registration_failed << ',' << f.update.jump_rejected << ','
          << (f.segmentation_status != "ok") << '\n';
    }
  return out.str();
}

}  // namespace

int cmd_plan(const Args& args) {
  ArgParser parser("plan",
                   "(--sequence DIR | --scenario FILE [--set key=value]...) --backend B "
                   "--path right-left|up-down|bow [--region whole|upper|lower|left|right|...] "
                   "--out DIR");
  parser.option("sequence", "a recorded or generated sequence folder (bathbench.sequence/1)");
  parser.option("scenario", "a posture scenario, generated in memory");
  parser.repeated("set", "scenario override key=value (with --scenario)");
  parser.option("backend", "registration backend (see bathbench list)", true);
  parser.repeated("backend-set", "backend setting key=value");
  parser.option("path", "preset path: right-left, up-down or bow (default bow)");
  parser.option("region",
                "back region: whole (default), upper, lower, left, right, upper-left, ...");
  parser.repeated("pipeline", "pipeline setting key=value (e.g. frame_step=3, path.zeta_m=0.01)");
  parser.option("robot", "file with T_robot_camera: 16 numbers, 4x4 row-major, metres");
  parser.option("out", "output folder", true);
  parser.flag("no-images", "skip the Figure 5, 9 and 13 analogues under DIR/images/");
  if (!parser.parse(args)) return 0;

  const std::filesystem::path out = *parser.get("out");
  harness::check_out_dir(out.string(), "plan", {"images"});
  const bool has_seq = parser.has("sequence"), has_scn = parser.has("scenario");
  if (has_seq == has_scn)
    throw std::invalid_argument("plan: give exactly one of --sequence, --scenario");
  if (has_seq && !parser.all("set").empty())
    throw std::invalid_argument("plan: --set overrides a --scenario, not a --sequence");

  ScenePipelineSettings settings;
  settings.path.pattern = parse_path_pattern(parser.get_or("path", "bow"));
  settings.path.region = parse_region(parser.get_or("region", "whole"));
  SettingsTable table = pipeline_settings_table(settings);
  for (const auto& a : parser.all("pipeline")) table.set_assignment(a);
  if (parser.get("robot")) settings.T_robot_camera = read_transform(*parser.get("robot"));

  auto backend = make_backend(*parser.get("backend"));
  for (const auto& a : parser.all("backend-set")) backend->settings().set_assignment(a);

  std::unique_ptr<SequenceSource> sequence;
  json source;
  if (has_seq) {
    sequence = open_sequence_folder(*parser.get("sequence"));
    source = {{"folder", *parser.get("sequence")}};
  } else {
    sequence = make_synthetic_sequence(*parser.get("scenario"), parser.all("set"));
    json set = json::object();
    for (const auto& a : parser.all("set")) {
      const auto eq = a.find('=');
      set[a.substr(0, eq)] = eq == std::string::npos ? "" : a.substr(eq + 1);
    }
    source = {{"scenario", *parser.get("scenario")}, {"set", set}};
  }
  const SequenceInfo& info = sequence->info();

  const int total = static_cast<int>(scene_frame_indices(info.frame_count, settings).size());
  const SceneRun run = run_scene_pipeline(*sequence, *backend, settings, [&](int done, int) {
    std::cerr << "\rplan: frame " << done << "/" << total << std::flush;
  });
  std::cerr << "\n";
  if (!run.ok) throw std::runtime_error("plan: " + run.status);

  json pipeline_settings = json::object();
  for (const Setting& s : table.all()) pipeline_settings[s.name] = s.get();
  const json header = {
      {"sequence", source},
      {"name", info.name},
      {"posture", info.posture},
      {"subject", info.generator.count("subject") ? info.generator.at("subject") : ""},
      {"backend", backend->name()},
      {"path", path_pattern_name(settings.path.pattern)},
      {"region", region_name(settings.path.region)},
      {"pipeline_settings", pipeline_settings}};

  // Written to a staging folder and moved into out at the end (bench/harness/out_dir.hpp).
  harness::StagedOutput staged(out.string(), {"paths.csv", "paths.json", "metrics.json", "images"});
  const std::filesystem::path stage = staged.path();
  write_file_atomically((stage / "paths.csv").string(), paths_csv(run, settings.T_robot_camera));
  write_file_atomically(
      (stage / "paths.json").string(),
      paths_json(run, header, settings.T_robot_camera, info.T_chair_camera).dump(1));
  const json metrics = metrics_json(run, header);
  write_file_atomically((stage / "metrics.json").string(), metrics.dump(2));

  std::size_t images = 0;
  if (!parser.has("no-images")) {
    const report::FigureLabel label{info.posture, header["subject"].get<std::string>(),
                                    backend->name(), ""};
    images = harness::write_scene_figures(stage.string(), run, info.T_chair_camera, label).size();
  }
  staged.publish();

  const json& s = metrics["summary"];
  std::cout << std::fixed << std::setprecision(3) << "plan: " << info.name << " ("
            << run.frames.size() << " frames, " << run.n_flagged << " flagged), backend "
            << backend->name() << ", path " << path_pattern_name(settings.path.pattern) << " ("
            << run.preset.points.size() << " points)\n"
            << "  segmentation precision " << s["seg_precision"].get<double>() << "  recall "
            << s["seg_recall"].get<double>() << "  IoU " << s["seg_iou"].get<double>() << "\n"
            << "  path RMSE " << s["path_rmse_mm"].get<double>() << " mm  max "
            << s["path_max_mm"].get<double>() << " mm  normal max "
            << s["path_normal_max_mm"].get<double>() << " mm  tangential max "
            << s["path_tangential_max_mm"].get<double>() << " mm  within tolerance "
            << s["path_within_tolerance"].get<double>() * 100.0 << " %\n"
            << "  wrote " << (out / "metrics.json").string() << ", paths.json, paths.csv";
  if (images > 0) std::cout << " and " << images << " images under " << (out / "images").string();
  std::cout << "\n";
  return 0;
}

}  // namespace bathbench::cli
