// `bathbench inspect`: a summary of a sequence folder (frames, points, labels, ground truth).
#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "bench/cli/arg_parser.hpp"
#include "datasets/sequence/occluder.hpp"
#include "datasets/sequence/sequence_folder.hpp"

namespace bathbench::cli {
namespace {

const char* label_name(int label) {
  switch (label) {
    case kLabelNone:
      return "none";
    case kLabelSeat:
      return "seat";
    case kLabelBack:
      return "back";
    case kLabelBody:
      return "body";
    case kLabelOccluder:
      return "occluder";
    default:
      return "other";
  }
}

// The back's ground-truth motion from the first to the last frame: the RMS and largest
// displacement of frame 0's back points, and the best rigid fit (Kabsch, Eigen::umeyama): its
// rotation angle (how far the back turned) and residual, which no rigid registration can go
// below (DESIGN.md, floor_rmse_mm).
struct BackMotion {
  std::size_t points = 0;
  double rms_mm = 0.0;
  double max_mm = 0.0;
  double rigid_rotation_deg = 0.0;
  double rigid_residual_mm = 0.0;
};

// landmarks.json (issue 18): which names, and in how many frames any point is.
struct LandmarkSummary {
  std::vector<std::string> names;  // sorted
  int frames = 0;
};
std::optional<LandmarkSummary> summarize(const Landmarks* marks) {
  if (marks == nullptr) return std::nullopt;
  LandmarkSummary out;
  std::set<std::string> names;
  for (const LandmarkFrame& f : marks->frames) {
    out.frames += f.empty() ? 0 : 1;
    for (const auto& [name, p] : f) names.insert(name);
  }
  out.names.assign(names.begin(), names.end());
  return out;
}

BackMotion back_motion(const SequenceSource& seq, const PointTable& first) {
  BackMotion out;
  const int last = seq.info().frame_count - 1;
  if (!first.has_ground_truth() || !seq.info().has_meshes || last < 1) return out;
  const Mesh m0 = seq.mesh(0), m1 = seq.mesh(last);
  std::vector<Eigen::Vector3d> a, b;
  for (std::size_t k = 0; k < first.size(); ++k) {
    const int f = first.face[k];
    if (first.label[k] != kLabelBack || f < 0 || f >= static_cast<int>(m0.triangles.size()) ||
        f >= static_cast<int>(m1.triangles.size())) {
      continue;
    }
    const auto at = [&](const Mesh& m) {
      const Eigen::Vector3i& t = m.triangles[static_cast<std::size_t>(f)];
      return Eigen::Vector3d((1.0 - first.u[k] - first.v[k]) * m.vertices[t[0]].cast<double>() +
                             first.u[k] * m.vertices[t[1]].cast<double>() +
                             first.v[k] * m.vertices[t[2]].cast<double>());
    };
    a.push_back(at(m0));
    b.push_back(at(m1));
  }
  out.points = a.size();
  if (a.size() < 3) return out;
  Eigen::Matrix3Xd A(3, a.size()), B(3, b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    A.col(static_cast<Eigen::Index>(k)) = a[k];
    B.col(static_cast<Eigen::Index>(k)) = b[k];
  }
  Eigen::Isometry3d T;
  T.matrix() = Eigen::umeyama(A, B, false);
  const double n = static_cast<double>(a.size());
  out.rms_mm = 1e3 * std::sqrt((B - A).colwise().squaredNorm().sum() / n);
  out.max_mm = 1e3 * (B - A).colwise().norm().maxCoeff();
  out.rigid_rotation_deg = Eigen::AngleAxisd(T.linear()).angle() * 180.0 / M_PI;
  const Eigen::Matrix3Xd fitted = (T.linear() * A).colwise() + T.translation();
  out.rigid_residual_mm = 1e3 * std::sqrt((fitted - B).colwise().squaredNorm().sum() / n);
  return out;
}

}  // namespace

int cmd_inspect(const Args& args) {
  ArgParser parser(
      "inspect",
      "DIR [--json]\n\n"
      "  Reads every frame of a bathbench.sequence/1 folder and prints frames, points,\n"
      "  valid points, label counts, whether ground truth and meshes are present, the\n"
      "  camera and T_chair_camera.");
  parser.flag("json", "print one JSON object");
  Args options;
  std::string dir;
  for (const std::string& a : args) {
    if (a.rfind("--", 0) == 0 || a == "-h") {
      options.push_back(a);
    } else if (dir.empty()) {
      dir = a;
    } else {
      throw std::invalid_argument("inspect: one folder expected, got '" + dir + "' and '" + a +
                                  "'");
    }
  }
  if (!parser.parse(options)) return 0;
  if (dir.empty()) throw std::invalid_argument("inspect: which folder? (bathbench inspect DIR)");

  const auto seq = open_sequence_folder(dir);
  const SequenceInfo& info = seq->info();
  const std::optional<LandmarkSummary> marks = summarize(seq->landmarks());
  std::size_t points = 0, valid = 0, min_valid = SIZE_MAX, max_valid = 0, gt_frames = 0;
  std::map<int, std::size_t> labels;
  BackMotion motion;
  for (int i = 0; i < info.frame_count; ++i) {
    const PointTable c = seq->frame(i);
    if (i == 0) motion = back_motion(*seq, c);
    points += c.size();
    std::size_t v = 0;
    for (std::size_t k = 0; k < c.size(); ++k) {
      if (!std::isfinite(c.xyz[k].z())) continue;
      ++v;
      if (c.has_ground_truth()) ++labels[c.label[k]];
    }
    gt_frames += c.has_ground_truth();
    valid += v;
    min_valid = std::min(min_valid, v);
    max_valid = std::max(max_valid, v);
  }
  std::size_t mesh_triangles = 0, mesh_vertices = 0;
  if (info.has_meshes) {
    const Mesh m = seq->mesh(0);
    mesh_triangles = m.triangles.size();
    mesh_vertices = m.vertices.size();
  }
  nlohmann::json T = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) T.push_back(info.T_chair_camera.matrix()(r, c));
  }
  const CameraIntrinsics& cam = info.camera;
  const bool ground_truth = gt_frames == static_cast<std::size_t>(info.frame_count);
  nlohmann::json label_counts = nlohmann::json::object();
  for (const auto& [label, count] : labels) label_counts[label_name(label)] = count;
  const double duration = info.frame_times_s.empty() ? 0.0 : info.frame_times_s.back();
  if (parser.has("json")) {
    nlohmann::json out = {
        {"folder", dir},
        {"name", info.name},
        {"posture", info.posture},
        {"frames", info.frame_count},
        {"fps", info.fps},
        {"duration_s", duration},
        {"points", points},
        {"valid_points", valid},
        {"valid_points_per_frame", {{"min", min_valid}, {"max", max_valid}}},
        {"labels", label_counts},
        {"ground_truth", ground_truth},
        {"meshes", info.has_meshes},
        {"mesh_triangles", mesh_triangles},
        {"mesh_vertices", mesh_vertices},
        {"background", info.has_background},
        {"camera",
         {{"width", cam.width},
          {"height", cam.height},
          {"fx", cam.fx},
          {"fy", cam.fy},
          {"cx", cam.cx},
          {"cy", cam.cy},
          {"model", cam.model}}},
        {"T_chair_camera", T},
        {"back_motion_first_to_last",
         {{"points", motion.points},
          {"rms_mm", motion.rms_mm},
          {"max_mm", motion.max_mm},
          {"rigid_rotation_deg", motion.rigid_rotation_deg},
          {"rigid_residual_mm", motion.rigid_residual_mm}}},
    };
    if (marks) out["landmarks"] = {{"names", marks->names}, {"frames_with_points", marks->frames}};
    nlohmann::json generator = nlohmann::json::object();
    for (const auto& [k, v] : info.generator) generator[k] = v;
    out["generator"] = generator;
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::cout << "sequence      " << dir << "\n"
            << "name          " << info.name << " (posture "
            << (info.posture.empty() ? "?" : info.posture) << ")\n"
            << "frames        " << info.frame_count << " at " << info.fps << " fps, " << duration
            << " s\n"
            << "points        " << points << " ("
            << (info.frame_count ? points / info.frame_count : 0) << " per frame)\n"
            << "valid points  " << valid << " (per frame " << min_valid << " .. " << max_valid
            << ")\n"
            << "ground truth  "
            << (ground_truth ? "yes"
                : gt_frames  ? "in some frames"
                             : "no")
            << "\n";
  if (!labels.empty()) {
    std::cout << "labels       ";
    for (const auto& [label, count] : labels) std::cout << " " << label_name(label) << "=" << count;
    std::cout << "\n";
  }
  std::cout << "meshes        "
            << (info.has_meshes ? "yes (" + std::to_string(mesh_triangles) + " triangles, " +
                                      std::to_string(mesh_vertices) + " vertices)"
                                : std::string("no"))
            << "\n"
            << "background    " << (info.has_background ? "yes" : "no") << "\n";
  if (marks) {
    std::cout << "landmarks     " << marks->names.size() << " names in " << marks->frames << " of "
              << info.frame_count << " frames:";
    for (const std::string& name : marks->names) std::cout << " " << name;
    std::cout << "\n";
  }
  if (motion.points > 0) {
    std::cout << "back motion   first to last frame: " << motion.points << " back points, RMS "
              << motion.rms_mm << " mm (max " << motion.max_mm << " mm), rigid fit turning "
              << motion.rigid_rotation_deg << " deg with residual " << motion.rigid_residual_mm
              << " mm\n";
  }
  std::cout << "camera        " << cam.model << " " << cam.width << "x" << cam.height << " fx "
            << cam.fx << " fy " << cam.fy << " cx " << cam.cx << " cy " << cam.cy << "\n"
            << "T_chair_camera\n"
            << std::fixed << std::setprecision(6);
  for (int r = 0; r < 4; ++r) {
    std::cout << " ";
    for (int c = 0; c < 4; ++c)
      std::cout << " " << std::setw(10) << info.T_chair_camera.matrix()(r, c);
    std::cout << "\n";
  }
  std::cout.unsetf(std::ios::fixed);
  for (const auto& [k, v] : info.generator) {
    if (k == "subject" || k == "seed" || k == "scenario" || k == "set" || k == "version" ||
        k == "body") {
      std::cout << "generator." << std::left << std::setw(9) << k << " " << v << "\n";
    }
  }
  return 0;
}

}  // namespace bathbench::cli
