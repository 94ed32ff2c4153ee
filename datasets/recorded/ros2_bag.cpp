// ROS 2 bags through sqlite3 and bathbench's own CDR reader. Layout (rosbag2's sqlite3 storage
// plugin): tables topics(id, name, type, serialization_format, ...) and messages(id, topic_id,
// timestamp [ns, receive time], data [CDR]); a split bag has one .db3 per split, listed in
// metadata.yaml. Message layouts: sensor_msgs/msg/Image and CameraInfo (ROS 2 Humble+).
#include "datasets/recorded/ros2_bag.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "datasets/recorded/cdr.hpp"
#include "datasets/recorded/depth_image.hpp"

namespace bathbench {
namespace {

namespace fs = std::filesystem;

constexpr int kMaxSide = 8192;  // px; a D455 streams at most 1280 x 720 depth
constexpr const char* kImage = "sensor_msgs/msg/Image";
constexpr const char* kCameraInfo = "sensor_msgs/msg/CameraInfo";

[[noreturn]] void bad(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + what);
}

// One read-only storage file and its prepared statements, closed with it.
class Storage {
 public:
  explicit Storage(std::string path) : path_(std::move(path)) {
    if (sqlite3_open_v2(path_.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
      const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
      sqlite3_close(db_);
      db_ = nullptr;
      bad(path_, "cannot open as sqlite3: " + why);
    }
  }
  ~Storage() { sqlite3_close(db_); }
  Storage(const Storage&) = delete;
  Storage& operator=(const Storage&) = delete;
  const std::string& path() const { return path_; }

  // Runs `sql` with integer parameters, calling `row` per result row.
  template <typename Row>
  void query(const std::string& sql, std::initializer_list<sqlite3_int64> params, Row row) const {
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &st, nullptr) != SQLITE_OK) {
      const std::string why = sqlite3_errmsg(db_);
      sqlite3_finalize(st);
      bad(path_, "not rosbag2 sqlite3 storage (" + why + ")");
    }
    int k = 1;
    for (const sqlite3_int64 p : params) sqlite3_bind_int64(st, k++, p);
    int rc;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
      try {
        row(st);
      } catch (...) {
        sqlite3_finalize(st);
        throw;
      }
    }
    const std::string why = sqlite3_errmsg(db_);
    sqlite3_finalize(st);
    if (rc != SQLITE_DONE) bad(path_, "unreadable (" + why + ")");
  }

 private:
  std::string path_;
  sqlite3* db_ = nullptr;
};

std::string text(sqlite3_stmt* st, int column) {
  const unsigned char* t = sqlite3_column_text(st, column);
  return t ? reinterpret_cast<const char*>(t) : "";
}

// The storage files of a bag folder (metadata.yaml's split order: NAME_0.db3, NAME_1.db3, ...)
// or the one file given; compressed and MCAP bags are refused with what to do instead.
std::vector<std::string> storage_files(const std::string& path) {
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) return {path};
  if (!fs::is_directory(path, ec)) bad(path, "no such bag folder or .db3 file");
  const fs::path metadata = fs::path(path) / "metadata.yaml";
  if (fs::is_regular_file(metadata, ec)) {
    std::ifstream in(metadata);
    std::stringstream yaml;
    yaml << in.rdbuf();
    const std::string m = yaml.str();
    std::smatch match;
    if (std::regex_search(m, match, std::regex(R"(storage_identifier:\s*['"]?(\w+))")) &&
        match[1] != "sqlite3") {
      bad(metadata.string(), "storage '" + match[1].str() +
                                 "' is not read; convert the bag to sqlite3 (ros2 bag convert)");
    }
    if (std::regex_search(m, match, std::regex(R"(compression_format:\s*['"]?(\w+))"))) {
      bad(metadata.string(), "compressed (" + match[1].str() +
                                 "); decompress it first (ros2 bag decompress, or convert)");
    }
  }
  std::vector<std::pair<long, std::string>> files;
  bool mcap = false;
  for (const auto& entry : fs::directory_iterator(path, ec)) {
    const std::string name = entry.path().filename().string();
    mcap |= entry.path().extension() == ".mcap";
    if (entry.path().extension() != ".db3") continue;
    std::smatch match;
    const long split = std::regex_search(name, match, std::regex(R"(_(\d+)\.db3$)"))
                           ? std::stol(match[1].str().substr(0, 9))
                           : -1;
    files.push_back({split, entry.path().string()});
  }
  if (files.empty()) {
    bad(path, mcap ? "an MCAP bag; convert it to sqlite3 (ros2 bag convert)" : "no .db3 file");
  }
  std::sort(files.begin(), files.end());
  std::vector<std::string> out;
  for (const auto& f : files) out.push_back(f.second);
  return out;
}

struct Header {
  double stamp_s;
  std::string frame_id;
};

Header read_header(CdrReader& r) {
  const std::int32_t sec = r.i32();
  const std::uint32_t nanosec = r.u32();
  return {sec + 1e-9 * nanosec, r.string()};
}

class Ros2Bag final : public SequenceSource {
 public:
  Ros2Bag(const std::string& path, const Ros2BagOptions& options, Ros2BagSummary& summary);
  const SequenceInfo& info() const override { return info_; }
  PointTable frame(int index) const override;
  Mesh mesh(int) const override { bad(path_, "a ROS 2 bag has no meshes"); }
  std::optional<PointTable> background() const override { return std::nullopt; }

 private:
  struct Message {
    std::size_t file;
    sqlite3_int64 id, timestamp_ns;
  };
  std::vector<std::uint8_t> blob(const Message& m) const;
  std::string path_;
  std::vector<std::unique_ptr<Storage>> files_;
  std::vector<Message> depth_;
  double units_m_ = 0.001;
  SequenceInfo info_;
};

std::vector<std::uint8_t> Ros2Bag::blob(const Message& m) const {
  std::vector<std::uint8_t> out;
  files_[m.file]->query("SELECT data FROM messages WHERE id = ?", {m.id}, [&](sqlite3_stmt* st) {
    const auto* p = static_cast<const std::uint8_t*>(sqlite3_column_blob(st, 0));
    out.assign(p, p + sqlite3_column_bytes(st, 0));
  });
  return out;
}

Ros2Bag::Ros2Bag(const std::string& path, const Ros2BagOptions& options, Ros2BagSummary& summary)
    : path_(path) {
  // Topics by name, over every storage file (ids are per file).
  struct Topic {
    std::string type, format;
    std::vector<std::pair<std::size_t, sqlite3_int64>> ids;  // (file, topic id)
  };
  std::map<std::string, Topic> topics;
  for (const std::string& file : storage_files(path)) {
    files_.push_back(std::make_unique<Storage>(file));
    const std::size_t f = files_.size() - 1;
    files_.back()->query("SELECT id, name, type, serialization_format FROM topics", {},
                         [&](sqlite3_stmt* st) {
                           Topic& t = topics[text(st, 1)];
                           t.type = text(st, 2);
                           t.format = text(st, 3);
                           t.ids.push_back({f, sqlite3_column_int64(st, 0)});
                         });
  }
  summary.storage_files = static_cast<int>(files_.size());
  std::string depth = options.depth_topic, images;
  if (depth.empty()) {
    int found = 0;
    for (const auto& [name, t] : topics) {
      if (t.type != kImage) continue;
      images += (images.empty() ? "" : ", ") + name;
      if (name.find("depth") != std::string::npos) {
        depth = found == 0 ? name : depth;
        ++found;
      }
    }
    if (found != 1) {
      bad(path_, std::string(found ? "several" : "no") + " " + kImage +
                     " topics with 'depth' in the name (" + (images.empty() ? "none" : images) +
                     "); name one with --depth-topic");
    }
  }
  const auto it = topics.find(depth);
  if (it == topics.end() || it->second.type != kImage) {
    bad(path_, "no " + std::string(kImage) + " topic '" + depth + "'");
  }
  if (it->second.format != "cdr") {
    bad(path_, depth + ": serialization '" + it->second.format + "', expected cdr");
  }
  const std::string info_topic = depth.substr(0, depth.rfind('/')) + "/camera_info";
  const auto info = topics.find(info_topic);
  if (info == topics.end() || info->second.type != kCameraInfo) {
    bad(path_, "no " + std::string(kCameraInfo) + " topic '" + info_topic + "' beside " + depth);
  }
  summary.depth_topic = depth;
  summary.info_topic = info_topic;

  // Intrinsics from the first camera_info: K = [fx 0 cx; 0 fy cy; 0 0 1].
  std::vector<std::uint8_t> ci;
  for (const auto& file_topic : info->second.ids) {
    const std::size_t f = file_topic.first;  // no structured binding: lambdas capture it (C++17)
    const sqlite3_int64 id = file_topic.second;
    files_[f]->query("SELECT data FROM messages WHERE topic_id = ? ORDER BY timestamp LIMIT 1",
                     {id}, [&](sqlite3_stmt* st) {
                       const auto* p = static_cast<const std::uint8_t*>(sqlite3_column_blob(st, 0));
                       ci.assign(p, p + sqlite3_column_bytes(st, 0));
                     });
    if (!ci.empty()) break;
  }
  if (ci.empty()) bad(path_, info_topic + ": no message");
  CameraIntrinsics& cam = info_.camera;
  {
    CdrReader r(ci.data(), ci.size(), path_ + ": " + info_topic);
    read_header(r);
    const std::uint32_t height = r.u32(), width = r.u32();
    summary.distortion_model = r.string();
    for (const double d : r.f64_sequence()) summary.distortion_ignored |= d != 0.0;
    double k[9];
    r.f64_array(k, 9);
    if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide) {
      bad(path_, info_topic + ": image size " + std::to_string(width) + " x " +
                     std::to_string(height) + " is outside 1.." + std::to_string(kMaxSide));
    }
    cam.width = static_cast<int>(width);
    cam.height = static_cast<int>(height);
    cam.fx = k[0];
    cam.fy = k[4];
    cam.cx = k[2];
    cam.cy = k[5];
    cam.model = "ros2";
    if (!(cam.fx > 0 && cam.fy > 0 && std::isfinite(cam.fx) && std::isfinite(cam.fy) &&
          std::isfinite(cam.cx) && std::isfinite(cam.cy))) {
      bad(path_, info_topic + ": K has no positive, finite focal lengths");
    }
  }
  if (options.depth_units_m != 0.0) {
    if (!(options.depth_units_m > 0.0) || !std::isfinite(options.depth_units_m)) {
      throw std::invalid_argument("depth units must be a positive number of metres");
    }
    units_m_ = options.depth_units_m;
  }

  for (const auto& file_topic : it->second.ids) {
    const std::size_t f = file_topic.first;
    const sqlite3_int64 id = file_topic.second;
    files_[f]->query(
        "SELECT id, timestamp FROM messages WHERE topic_id = ? ORDER BY timestamp, id", {id},
        [&](sqlite3_stmt* st) {
          depth_.push_back({f, sqlite3_column_int64(st, 0), sqlite3_column_int64(st, 1)});
        });
  }
  // Receive times in ns, relative to the first before the conversion to seconds.
  std::vector<double> times;
  for (const Message& m : depth_)
    times.push_back(1e-9 * double(m.timestamp_ns - depth_.front().timestamp_ns));
  set_recorded_frames(info_, times, path_ + ": " + depth);
  info_.name = fs::path(path_).filename().string();
  if (info_.name.empty()) info_.name = fs::path(path_).parent_path().filename().string();
  info_.name = fs::path(info_.name).stem().string();
  info_.T_chair_camera = options.T_chair_camera;
  frame(0);  // the first frame's size, encoding and bytes, checked now
  {
    const std::vector<std::uint8_t> first = blob(depth_.front());
    CdrReader r(first.data(), first.size(), path_ + ": " + depth);
    read_header(r);
    r.u32();
    r.u32();
    summary.encoding = r.string();
  }
  summary.depth_units_m = summary.encoding == "32FC1" ? 1.0 : units_m_;
}

PointTable Ros2Bag::frame(int index) const {
  if (index < 0 || index >= info_.frame_count) {
    throw std::out_of_range(path_ + ": frame " + std::to_string(index) + " of " +
                            std::to_string(info_.frame_count));
  }
  const Message& m = depth_[static_cast<std::size_t>(index)];
  const std::string where = files_[m.file]->path() + ": depth frame " + std::to_string(index);
  const std::vector<std::uint8_t> data = blob(m);
  return decode_ros2_depth_image(data.data(), data.size(), info_.camera, units_m_, where);
}

}  // namespace

PointTable decode_ros2_depth_image(const std::uint8_t* data, std::size_t size,
                                   const CameraIntrinsics& camera, double units_m,
                                   const std::string& where) {
  CdrReader r(data, size, where);
  read_header(r);
  DepthImageView view;
  view.height = r.u32();
  view.width = r.u32();
  view.encoding = r.string();
  view.big_endian = r.u8() != 0;
  view.step = r.u32();
  std::tie(view.data, view.bytes) = r.bytes();
  return deproject_depth(view, camera, units_m, where);
}

std::unique_ptr<SequenceSource> open_ros2_bag(const std::string& path,
                                              const Ros2BagOptions& options,
                                              Ros2BagSummary* summary) {
  Ros2BagSummary local;
  return std::make_unique<Ros2Bag>(path, options, summary ? *summary : local);
}

}  // namespace bathbench
