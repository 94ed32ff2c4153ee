#include "datasets/sequence/synthetic_sequence.hpp"

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "datasets/sequence/camera_model.hpp"
#include "datasets/sequence/depth_sensor.hpp"
#include "datasets/sequence/rasterizer.hpp"

namespace bathbench {
namespace {

// Stream numbers of stream_seed: frame i uses stream i, the background its own stream.
constexpr uint64_t kBackgroundStream = 0xB0C6F0D5ull << 20;
// The d455 model's hole patches: one stream per sequence, the same in every frame.
constexpr uint64_t kPatchStream = 0xFA7C4ull << 24;

void check_body(const BodySurface& s, std::size_t triangles, const std::string& origin) {
  if (s.triangle_label.size() != s.mesh.triangles.size()) {
    throw std::runtime_error(origin + ": body gives " + std::to_string(s.triangle_label.size()) +
                             " labels for " + std::to_string(s.mesh.triangles.size()) +
                             " triangles");
  }
  if (triangles != s.mesh.triangles.size()) {
    throw std::runtime_error(origin + ": body changed its triangle count between postures");
  }
}

// The posterior-most point of the back (the camera stands distance_to_back behind it).
double back_z(const BodySurface& s) {
  double z = -1e9, z_any = -1e9;
  for (std::size_t t = 0; t < s.mesh.triangles.size(); ++t) {
    for (int c = 0; c < 3; ++c) {
      const double vz = s.mesh.vertices[s.mesh.triangles[t][c]].z();
      z_any = std::max(z_any, vz);
      if (s.triangle_label[t] == kLabelBack) z = std::max(z, vz);
    }
  }
  return z > -1e9 ? z : z_any;
}

std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

SyntheticSequence::SyntheticSequence(Scenario scenario, std::unique_ptr<Body> body)
    : scenario_(std::move(scenario)), body_(std::move(body)), scene_(make_bath_scene()) {
  if (!body_) throw std::invalid_argument("SyntheticSequence: no body");
  const std::string origin = scenario_.file.empty() ? scenario_.name : scenario_.file;
  const BodySurface start = body_->pose(posture_at(scenario_, 0.0));
  body_triangles_ = static_cast<int>(start.mesh.triangles.size());
  check_body(start, start.mesh.triangles.size(), origin);
  labels_ = start.triangle_label;
  markers_ = place_skin_markers(start);
  labels_.insert(labels_.end(), scene_.triangle_label.begin(), scene_.triangle_label.end());
  if (scenario_.occluder.enabled) {
    back_extent_ = back_extent(start);
    const SceneMesh robot = make_occluder(scenario_.occluder, back_extent_, start, 0.0);
    occluder_triangles_ = static_cast<int>(robot.mesh.triangles.size());
    labels_.insert(labels_.end(), robot.triangle_label.begin(), robot.triangle_label.end());
  }

  info_.name = scenario_.name + "_" + scenario_.subject;
  info_.posture = scenario_.posture;
  info_.frame_count = scenario_.frame_count();
  info_.fps =
      scenario_.duration_s > 0.0 ? (info_.frame_count - 1) / scenario_.duration_s : scenario_.fps;
  info_.camera = intrinsics_from_fov(scenario_.camera);
  info_.T_chair_camera = chair_camera_pose(scenario_.camera, back_z(start));
  for (int i = 0; i < info_.frame_count; ++i)
    info_.frame_times_s.push_back(scenario_.frame_time_s(i));
  info_.has_meshes = true;
  info_.has_background = true;
  // Text values; those starting with '{' are JSON objects (sequence_folder writes them so).
  std::string set = "{";
  for (const auto& [k, v] : scenario_.set) {
    set += (set.size() > 1 ? "," : "") + json_string(k) + ":" + json_string(v);
  }
  info_.generator = {{"subject", scenario_.subject},
                     {"body", scenario_.body},
                     {"seed", std::to_string(scenario_.seed)},
                     {"version", kSyntheticGeneratorVersion},
                     {"scenario", scenario_.file},
                     {"set", set + "}"}};
  // The scenario's sections as JSON text, for the manifest's generator block.
  const nlohmann::json effective = nlohmann::json::parse(scenario_.effective_json);
  for (const char* section : {"motion", "breathing", "sway", "noise", "camera"}) {
    info_.generator[section] = effective.at(section).dump();
  }
  // The ideal model's noise block stays as it was before noise.model existed (same bytes).
  if (scenario_.noise.model == NoiseModel::kIdeal) {
    nlohmann::json noise = effective.at("noise");
    noise.erase("model");
    noise.erase("d455");
    info_.generator["noise"] = noise.dump();
  }
  // The fields of a subject not given by a preset alone (so that a preset's manifest is unchanged).
  if (scenario_.custom_subject) {
    const Subject& p = scenario_.person;
    info_.generator["subject_fields"] = nlohmann::json{
        {"sex", p.sex},
        {"height_m", p.stature_m},
        {"mass_kg", p.mass_kg},
        {"age_years", p.age_years}}.dump();
  }
  // Sessions and drift only where used, so that a posture scenario's manifest is unchanged.
  if (scenario_.session) {
    for (const char* section : {"start_hold_s", "segments"}) {
      info_.generator[section] = effective.at(section).dump();
    }
  }
  // The occluder only where enabled, so that the manifest without it is unchanged.
  if (scenario_.occluder.enabled) info_.generator["occluder"] = effective.at("occluder").dump();
  const DriftSettings& d = scenario_.drift;
  if (d.trunk_sigma_deg > 0.0 || d.arm_sigma_deg > 0.0 || d.pelvis_sigma_m > 0.0) {
    info_.generator["drift"] = effective.at("drift").dump();
  }
}

Mesh SyntheticSequence::posed_mesh(int index) const {
  if (index < 0 || index >= info_.frame_count) {
    throw std::out_of_range(info_.name + ": frame " + std::to_string(index) + " of " +
                            std::to_string(info_.frame_count));
  }
  std::lock_guard<std::mutex> lock(cache_mutex_);
  if (cached_index_ == index) return cached_mesh_;
  const double t = info_.frame_times_s[static_cast<std::size_t>(index)];
  BodySurface body = body_->pose(posture_at(scenario_, t));
  check_body(body, static_cast<std::size_t>(body_triangles_), info_.name);
  const Eigen::Isometry3d T_camera_body =
      info_.T_chair_camera.inverse() * rigid_motion_at(scenario_, t);
  const Eigen::Isometry3d T_camera_chair = info_.T_chair_camera.inverse();
  SceneMesh robot;  // chair frame; it touches the posed body as the chair frame sees it
  if (scenario_.occluder.enabled) {
    BodySurface in_chair = body;
    const Eigen::Isometry3d T_chair_body = rigid_motion_at(scenario_, t);
    for (auto& p : in_chair.mesh.vertices) p = (T_chair_body * p.cast<double>()).cast<float>();
    robot = make_occluder(scenario_.occluder, back_extent_, in_chair, t);
  }
  Mesh m;
  m.vertices.reserve(body.mesh.vertices.size() + scene_.mesh.vertices.size());
  for (const auto& p : body.mesh.vertices)
    m.vertices.push_back((T_camera_body * p.cast<double>()).cast<float>());
  for (const auto& p : scene_.mesh.vertices)
    m.vertices.push_back((T_camera_chair * p.cast<double>()).cast<float>());
  m.triangles = std::move(body.mesh.triangles);
  const int offset = static_cast<int>(body.mesh.vertices.size());
  for (const auto& tri : scene_.mesh.triangles)
    m.triangles.push_back(tri + Eigen::Vector3i::Constant(offset));
  if (scenario_.occluder.enabled) {
    const int first = static_cast<int>(m.vertices.size());
    for (const auto& p : robot.mesh.vertices)
      m.vertices.push_back((T_camera_chair * p.cast<double>()).cast<float>());
    for (const auto& tri : robot.mesh.triangles)
      m.triangles.push_back(tri + Eigen::Vector3i::Constant(first));
  }
  cached_index_ = index;
  cached_mesh_ = m;
  return m;
}

Mesh SyntheticSequence::mesh(int index) const {
  return posed_mesh(index);
}

PointTable SyntheticSequence::frame(int index) const {
  const Mesh m = posed_mesh(index);
  const RasterImage image = rasterize(m, info_.camera);
  return simulate_depth_sensor(image, labels_, info_.camera, scenario_.noise,
                               stream_seed(scenario_.seed, static_cast<uint64_t>(index)),
                               stream_seed(scenario_.seed, kPatchStream));
}

std::optional<double> SyntheticSequence::occluded_back_share(int index) const {
  Mesh m = posed_mesh(index);
  const RasterImage with = rasterize(m, info_.camera);
  m.triangles.resize(m.triangles.size() - static_cast<std::size_t>(occluder_triangles_));
  const RasterImage without = occluder_triangles_ > 0 ? rasterize(m, info_.camera) : with;
  std::size_t back = 0, hidden = 0;
  for (std::size_t i = 0; i < without.face.size(); ++i) {
    if (without.face[i] < 0 || labels_[static_cast<std::size_t>(without.face[i])] != kLabelBack)
      continue;
    ++back;
    hidden +=
        with.face[i] >= 0 && labels_[static_cast<std::size_t>(with.face[i])] == kLabelOccluder;
  }
  return back > 0 ? static_cast<double>(hidden) / static_cast<double>(back) : 0.0;
}

std::optional<PointTable> SyntheticSequence::background() const {
  // The scene alone, with face indices into the combined mesh (scene triangles follow the body's).
  const Eigen::Isometry3d T_camera_chair = info_.T_chair_camera.inverse();
  Mesh m;
  m.vertices.reserve(scene_.mesh.vertices.size() + 1);
  m.vertices.push_back(Eigen::Vector3f::Zero());  // the body's triangles, collapsed to nothing
  for (const auto& p : scene_.mesh.vertices)
    m.vertices.push_back((T_camera_chair * p.cast<double>()).cast<float>());
  m.triangles.assign(static_cast<std::size_t>(body_triangles_), Eigen::Vector3i::Zero());
  for (const auto& tri : scene_.mesh.triangles)
    m.triangles.push_back(tri + Eigen::Vector3i::Ones());
  const RasterImage image = rasterize(m, info_.camera);
  return simulate_depth_sensor(image, labels_, info_.camera, scenario_.noise,
                               stream_seed(scenario_.seed, kBackgroundStream),
                               stream_seed(scenario_.seed, kPatchStream));
}

std::unique_ptr<SyntheticSequence> make_synthetic_sequence(
    const std::string& scenario_path, const std::vector<std::string>& overrides) {
  Scenario scenario = load_scenario(scenario_path, overrides);
  std::unique_ptr<Body> body = make_body(scenario.body, scenario.person);
  return std::make_unique<SyntheticSequence>(std::move(scenario), std::move(body));
}

}  // namespace bathbench
