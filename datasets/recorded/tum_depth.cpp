// TUM RGB-D style depth (Sturm et al. 2012): depth.txt lists "timestamp filename" per frame;
// each file is a 16-bit PNG in units of 1/depth_scale metres (5000 per metre by default), 0 for
// no depth. Frames are back-projected with the pinhole intrinsics of intrinsics.json.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "datasets/io/atomic_file.hpp"
#include "datasets/io/untrusted_input.hpp"
#include "datasets/recorded/png16.hpp"
#include "datasets/recorded/recorded.hpp"

namespace bathbench {
namespace {

namespace fs = std::filesystem;

struct TumIntrinsics {
  CameraIntrinsics camera;
  double depth_scale = 5000.0;  ///< raw units per metre
};

double positive_number(const std::string& path, const nlohmann::json& j, const char* key) {
  if (!j.contains(key)) throw std::runtime_error(path + ": missing key '" + key + "'");
  if (!j[key].is_number()) throw std::runtime_error(path + ": '" + key + "' must be a number");
  const double v = j[key].get<double>();
  if (!(v > 0.0) || !std::isfinite(v)) {
    throw std::runtime_error(path + ": '" + key + "' must be positive, got " + j[key].dump());
  }
  return v;
}

TumIntrinsics read_intrinsics(const std::string& path) {
  const std::string text = read_file(path);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(not_json_message(path, text, e.byte));
  }
  if (!j.is_object()) throw std::runtime_error(path + ": expected a JSON object");
  static const char* const known[] = {"width", "height", "fx",          "fy",
                                      "cx",    "cy",     "depth_scale", "model"};
  for (const auto& item : j.items()) {
    if (std::find(std::begin(known), std::end(known), item.key()) == std::end(known)) {
      throw std::runtime_error(path + ": unknown key " + shown_entry(item.key()));
    }
  }
  TumIntrinsics t;
  for (const char* key : {"width", "height"}) {
    const double v = positive_number(path, j, key);
    if (v != std::floor(v) || v > 100000) {
      throw std::runtime_error(path + ": '" + key + "' must be a pixel count, got " +
                               j[key].dump());
    }
  }
  t.camera.width = j["width"].get<int>();
  t.camera.height = j["height"].get<int>();
  t.camera.fx = positive_number(path, j, "fx");
  t.camera.fy = positive_number(path, j, "fy");
  for (const char* key : {"cx", "cy"}) {
    if (!j.contains(key)) throw std::runtime_error(path + ": missing key '" + key + "'");
    if (!j[key].is_number()) throw std::runtime_error(path + ": '" + key + "' must be a number");
  }
  t.camera.cx = j["cx"].get<double>();
  t.camera.cy = j["cy"].get<double>();
  if (j.contains("depth_scale")) t.depth_scale = positive_number(path, j, "depth_scale");
  t.camera.model = "tum";
  if (j.contains("model")) {
    if (!j["model"].is_string()) throw std::runtime_error(path + ": 'model' must be a string");
    t.camera.model = j["model"].get<std::string>();
  }
  return t;
}

class TumDepth final : public SequenceSource {
 public:
  explicit TumDepth(const std::string& dir) : dir_(dir) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw std::runtime_error(dir + ": not a folder");
    const TumIntrinsics intr = read_intrinsics(confined_file(dir, "intrinsics.json", dir));
    depth_scale_ = intr.depth_scale;
    info_.camera = intr.camera;

    const std::string list = confined_file(dir, "depth.txt", dir);
    std::istringstream lines(read_file(list));
    std::string line;
    int line_no = 0;
    std::vector<double> stamps;
    while (std::getline(lines, line)) {
      ++line_no;
      std::istringstream in(line);
      std::string stamp, file, extra;
      if (!(in >> stamp) || stamp[0] == '#') continue;
      double t = 0.0;
      try {
        std::size_t used = 0;
        t = std::stod(stamp, &used);
        if (used != stamp.size() || !std::isfinite(t)) throw std::invalid_argument(stamp);
      } catch (const std::exception&) {
        throw std::runtime_error(list + ": line " + std::to_string(line_no) +
                                 ": the timestamp is not a number");
      }
      if (!(in >> file) || (in >> extra)) {
        throw std::runtime_error(list + ": line " + std::to_string(line_no) +
                                 ": expected 'timestamp filename'");
      }
      if (!stamps.empty() && t < stamps.back()) {
        throw std::runtime_error(list + ": line " + std::to_string(line_no) +
                                 ": timestamps go backwards");
      }
      stamps.push_back(t);
      files_.push_back(confined_file(dir, file, list + ": line " + std::to_string(line_no)));
    }
    if (files_.empty()) throw std::runtime_error(list + ": no frames listed");

    info_.name = fs::path(dir).lexically_normal().filename().string();
    if (info_.name.empty())
      info_.name = fs::path(dir).lexically_normal().parent_path().filename().string();
    info_.frame_count = static_cast<int>(files_.size());
    for (const double t : stamps) info_.frame_times_s.push_back(t - stamps.front());
    const double span = stamps.back() - stamps.front();
    info_.fps =
        files_.size() > 1 && span > 0 ? static_cast<double>(files_.size() - 1) / span : 30.0;
    info_.has_meshes = false;
    info_.has_background = false;
  }

  const SequenceInfo& info() const override { return info_; }

  PointTable frame(int index) const override {
    if (index < 0 || index >= info_.frame_count) {
      throw std::out_of_range("frame " + std::to_string(index) + " of " +
                              std::to_string(info_.frame_count));
    }
    const std::string& path = files_[static_cast<std::size_t>(index)];
    const DepthImage image = read_png16(path);
    const CameraIntrinsics& c = info_.camera;
    if (image.width != c.width || image.height != c.height) {
      throw std::runtime_error(path + ": image is " + std::to_string(image.width) + " x " +
                               std::to_string(image.height) + ", intrinsics.json says " +
                               std::to_string(c.width) + " x " + std::to_string(c.height));
    }
    PointTable t;
    t.width = static_cast<uint32_t>(image.width);
    t.height = static_cast<uint32_t>(image.height);
    t.xyz.resize(image.pixels.size());
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) {
        const uint16_t raw = image.at(x, y);
        Eigen::Vector3f& p = t.xyz[static_cast<std::size_t>(y) * image.width + x];
        if (raw == 0) {
          p.setConstant(nan);
          continue;
        }
        // Pinhole back-projection in the camera optical frame (x right, y down, z forward).
        const double z = raw / depth_scale_;
        p = Eigen::Vector3d((x - c.cx) * z / c.fx, (y - c.cy) * z / c.fy, z).cast<float>();
      }
    }
    return t;
  }

  Mesh mesh(int) const override {
    throw std::runtime_error(dir_ + ": TUM depth data has no meshes");
  }

  std::optional<PointTable> background() const override { return std::nullopt; }

 private:
  std::string dir_;
  double depth_scale_ = 5000.0;
  SequenceInfo info_;
  std::vector<std::string> files_;
};

}  // namespace

std::unique_ptr<SequenceSource> open_tum_depth(const std::string& dir) {
  return std::make_unique<TumDepth>(dir);
}

}  // namespace bathbench
