#include "datasets/sequence/sequence_folder.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "datasets/io/atomic_file.hpp"
#include "datasets/io/untrusted_input.hpp"

namespace bathbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string numbered(const char* folder, int index, const char* ext) {
  char name[64];
  std::snprintf(name, sizeof(name), "%s/%06d.%s", folder, index, ext);
  return name;
}

// Generator values are text; those holding a JSON object or array are written as JSON, plain
// integers as numbers, everything else as strings.
json generator_value(const std::string& text) {
  if (!text.empty() && (text[0] == '{' || text[0] == '[')) {
    try {
      return json::parse(text);
    } catch (const json::exception&) {
      return text;
    }
  }
  if (!text.empty() && text.size() < 19 &&
      text.find_first_not_of("0123456789") == std::string::npos) {
    return std::stoll(text);
  }
  return text;
}

json manifest(const SequenceInfo& info, bool meshes, bool background) {
  json j;
  j["format"] = kSequenceFormat;
  j["name"] = info.name;
  j["posture"] = info.posture;
  j["fps"] = info.fps;
  const CameraIntrinsics& c = info.camera;
  j["camera"] = {{"width", c.width}, {"height", c.height}, {"fx", c.fx},      {"fy", c.fy},
                 {"cx", c.cx},       {"cy", c.cy},         {"model", c.model}};
  json T = json::array();
  const Eigen::Matrix4d M = info.T_chair_camera.matrix();
  for (int r = 0; r < 4; ++r) {
    for (int col = 0; col < 4; ++col) T.push_back(M(r, col));
  }
  j["T_chair_camera"] = T;
  json frames = json::array();
  for (int i = 0; i < info.frame_count; ++i) {
    json f = {{"index", i},
              {"t", info.frame_times_s.at(static_cast<std::size_t>(i))},
              {"cloud", frame_file_name(i)}};
    if (meshes) f["mesh"] = mesh_file_name(i);
    frames.push_back(f);
  }
  j["frames"] = frames;
  if (background) j["background"] = "background.pcd";
  if (!info.generator.empty()) {
    json g = json::object();
    for (const auto& [k, v] : info.generator) g[k] = generator_value(v);
    j["generator"] = g;
  }
  return j;
}

void remove_quietly(const fs::path& p) {
  std::error_code ec;
  fs::remove_all(p, ec);
}

// ---- reading ---------------------------------------------------------------------------------

class FolderSequence final : public SequenceSource {
 public:
  explicit FolderSequence(const std::string& dir);
  const SequenceInfo& info() const override { return info_; }
  PointTable frame(int index) const override;
  Mesh mesh(int index) const override;
  std::optional<PointTable> background() const override;
  const Landmarks* landmarks() const override { return landmarks_ ? &*landmarks_ : nullptr; }

 private:
  void check_index(int index) const;
  std::string manifest_path_;
  SequenceInfo info_;
  std::vector<std::string> clouds_, meshes_;  ///< checked by confined_file(); "" for no mesh
  std::string background_;
  std::optional<Landmarks> landmarks_;
};

[[noreturn]] void bad(const std::string& file, const std::string& field, const std::string& what) {
  throw std::runtime_error(file + ": " + field + ": " + what);
}

const json& field(const json& j, const char* key, const std::string& file,
                  const std::string& where) {
  if (!j.is_object() || !j.contains(key)) bad(file, where + key, "missing");
  return j.at(key);
}

double number(const json& j, const char* key, const std::string& file, const std::string& where) {
  const json& v = field(j, key, file, where);
  if (!v.is_number())
    bad(file, where + key, std::string("expected a number, got ") + v.type_name());
  return v.get<double>();
}

std::string text(const json& j, const char* key, const std::string& file,
                 const std::string& where) {
  const json& v = field(j, key, file, where);
  if (!v.is_string())
    bad(file, where + key, std::string("expected a string, got ") + v.type_name());
  return v.get<std::string>();
}

FolderSequence::FolderSequence(const std::string& dir) {
  manifest_path_ = confined_file(dir, "sequence.json", dir);
  const std::string manifest_text = read_file(manifest_path_);
  json j;
  try {
    j = json::parse(manifest_text);
  } catch (const json::parse_error& e) {
    throw std::runtime_error(not_json_message(manifest_path_, manifest_text, e.byte));
  } catch (const json::out_of_range&) {  // a number beyond double (found by fuzz_sequence)
    throw std::runtime_error(manifest_path_ + ": not valid JSON: a number is out of range");
  }
  const std::string& f = manifest_path_;
  const std::string format = text(j, "format", f, "");
  if (format != kSequenceFormat) {
    bad(f, "format", "expected \"" + std::string(kSequenceFormat) + "\", got \"" + format + "\"");
  }
  info_.name = text(j, "name", f, "");
  info_.posture = j.contains("posture") ? text(j, "posture", f, "") : "";
  info_.fps = number(j, "fps", f, "");
  if (!(info_.fps > 0.0)) bad(f, "fps", "must be positive");
  const json& cam = field(j, "camera", f, "");
  CameraIntrinsics& c = info_.camera;
  const double w = number(cam, "width", f, "camera."), h = number(cam, "height", f, "camera.");
  if (w < 1 || h < 1 || w > 1e6 || h > 1e6 || w != std::floor(w) || h != std::floor(h)) {
    bad(f, "camera.width/height", "must be integers from 1 to 1000000");
  }
  c.width = static_cast<int>(w);
  c.height = static_cast<int>(h);
  c.fx = number(cam, "fx", f, "camera.");
  c.fy = number(cam, "fy", f, "camera.");
  c.cx = number(cam, "cx", f, "camera.");
  c.cy = number(cam, "cy", f, "camera.");
  if (!(c.fx > 0.0 && c.fy > 0.0)) bad(f, "camera.fx/fy", "must be positive");
  c.model = cam.contains("model") ? text(cam, "model", f, "camera.") : "";
  const json& T = field(j, "T_chair_camera", f, "");
  if (!T.is_array() || T.size() != 16) bad(f, "T_chair_camera", "expected 16 numbers (row-major)");
  Eigen::Matrix4d M;
  for (int i = 0; i < 16; ++i) {
    if (!T[i].is_number()) bad(f, "T_chair_camera", "expected 16 numbers (row-major)");
    M(i / 4, i % 4) = T[i].get<double>();
  }
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-5 || R.determinant() < 0.0 ||
      (M.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9) {
    bad(f, "T_chair_camera", "not a rigid transform");
  }
  info_.T_chair_camera.matrix() = M;
  const json& frames = field(j, "frames", f, "");
  if (!frames.is_array() || frames.empty()) bad(f, "frames", "expected a non-empty array");
  bool all_meshes = true;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const std::string where = "frames[" + std::to_string(i) + "].";
    const double index = number(frames[i], "index", f, where);
    if (index != static_cast<double>(i)) bad(f, where + "index", "expected " + std::to_string(i));
    info_.frame_times_s.push_back(number(frames[i], "t", f, where));
    // Every path is confined to the folder now, before any frame is read (issue 16).
    clouds_.push_back(
        confined_file(dir, text(frames[i], "cloud", f, where), f + ": " + where + "cloud"));
    if (frames[i].contains("mesh")) {
      meshes_.push_back(
          confined_file(dir, text(frames[i], "mesh", f, where), f + ": " + where + "mesh"));
    } else {
      all_meshes = false;
      meshes_.emplace_back();
    }
  }
  info_.frame_count = static_cast<int>(frames.size());
  info_.has_meshes = all_meshes;
  if (j.contains("background")) {
    background_ = confined_file(dir, text(j, "background", f, ""), f + ": background");
  }
  info_.has_background = !background_.empty();
  // Optional, found by its name; read and checked now, like the manifest.
  std::error_code ec;
  if (fs::exists(fs::symlink_status(fs::path(dir) / kLandmarksFile, ec))) {
    const std::string path = confined_file(dir, kLandmarksFile, dir + "/" + kLandmarksFile);
    landmarks_ = read_landmarks(path, info_.frame_count);
  }
  if (j.contains("generator")) {
    const json& g = j.at("generator");
    if (!g.is_object()) bad(f, "generator", "expected an object");
    for (auto it = g.begin(); it != g.end(); ++it) {
      info_.generator[it.key()] = it->is_string() ? it->get<std::string>() : it->dump();
    }
  }
}

void FolderSequence::check_index(int index) const {
  if (index < 0 || index >= info_.frame_count) {
    throw std::out_of_range(manifest_path_ + ": frame " + std::to_string(index) + " of " +
                            std::to_string(info_.frame_count));
  }
}

PointTable FolderSequence::frame(int index) const {
  check_index(index);
  const std::string& path = clouds_[static_cast<std::size_t>(index)];
  PointTable cloud = read_pcd(path);
  if (cloud.width != static_cast<uint32_t>(info_.camera.width) ||
      cloud.height != static_cast<uint32_t>(info_.camera.height)) {
    throw std::runtime_error(
        path + ": " + std::to_string(cloud.width) + "x" + std::to_string(cloud.height) +
        " points, but sequence.json's camera is " + std::to_string(info_.camera.width) + "x" +
        std::to_string(info_.camera.height));
  }
  return cloud;
}

Mesh FolderSequence::mesh(int index) const {
  check_index(index);
  const std::string& name = meshes_[static_cast<std::size_t>(index)];
  if (name.empty())
    throw std::runtime_error(manifest_path_ + ": frame " + std::to_string(index) + " has no mesh");
  return read_ply_mesh(name);
}

std::optional<PointTable> FolderSequence::background() const {
  if (background_.empty()) return std::nullopt;
  return read_pcd(background_);
}

}  // namespace

std::string frame_file_name(int index) {
  return numbered("frames", index, "pcd");
}
std::string mesh_file_name(int index) {
  return numbered("meshes", index, "ply");
}

bool write_sequence(const SequenceSource& source, const std::string& dir,
                    const SequenceWriteOptions& options) {
  const SequenceInfo& info = source.info();
  fs::path target = fs::path(dir).lexically_normal();
  if (!target.empty() && target.filename().empty()) target = target.parent_path();  // "out/"
  if (target.empty() || target == "." || target == "..") {
    throw std::invalid_argument("write_sequence: '" + dir + "' is not a folder name to write");
  }
  if (fs::exists(target)) {
    if (!fs::is_directory(target) ||
        !(fs::is_empty(target) || fs::exists(target / "sequence.json"))) {
      throw std::runtime_error(
          target.string() + ": exists and is not a sequence folder; remove it or choose another");
    }
  }
  const std::string suffix = "." + std::to_string(static_cast<long>(::getpid()));
  const fs::path tmp = target.string() + ".tmp" + suffix;
  const std::string parent = target.parent_path().string();
  for (const char* kind : {".tmp.", ".old."}) {
    remove_stale_temporaries(parent, target.filename().string() + kind);
  }
  remove_quietly(tmp);
  const bool meshes = options.meshes && info.has_meshes;
  std::optional<PointTable> background;
  // The writer's landmarks (generate: skin markers), else the source's own (a folder copied).
  Landmarks landmarks;
  if (!options.landmarks_at && source.landmarks() != nullptr) landmarks = *source.landmarks();
  try {
    fs::create_directories(tmp / "frames");
    if (meshes) fs::create_directories(tmp / "meshes");
    for (int i = 0; i < info.frame_count; ++i) {
      if (options.stop_requested()) {
        remove_quietly(tmp);
        return false;
      }
      write_pcd((tmp / frame_file_name(i)).string(), source.frame(i), options.encoding);
      if (meshes) write_ply_mesh((tmp / mesh_file_name(i)).string(), source.mesh(i));
      if (options.landmarks_at) landmarks.frames.push_back(options.landmarks_at(i));
    }
    if (options.background && info.has_background) background = source.background();
    if (background) write_pcd((tmp / "background.pcd").string(), *background, options.encoding);
    const auto seen = [](const LandmarkFrame& f) { return !f.empty(); };
    if (std::any_of(landmarks.frames.begin(), landmarks.frames.end(), seen)) {
      write_file_atomically((tmp / kLandmarksFile).string(), landmarks_json(landmarks));
    }
    write_file_atomically((tmp / "sequence.json").string(),
                          manifest(info, meshes, background.has_value()).dump(2) + "\n");
    const fs::path old = target.string() + ".old" + suffix;
    if (fs::exists(target)) fs::rename(target, old);
    fs::rename(tmp, target);
    remove_quietly(old);
  } catch (...) {
    remove_quietly(tmp);
    throw;
  }
  return true;
}

std::unique_ptr<SequenceSource> open_sequence_folder(const std::string& dir) {
  return std::make_unique<FolderSequence>(dir);
}

}  // namespace bathbench
