// ROS 2 bag import (issue 18): bags written here in rosbag2's sqlite3 layout with a CDR encoder
// of the test's own (not the reader's), read back and checked against the analytic geometry of
// a tilted plane; split bags, big-endian messages and 32-bit float depth; bad bags fail naming
// the file and the problem; `bathbench import --ros2` writes the folder or nothing (exit 2).
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/wait.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "datasets/recorded/ros2_bag.hpp"
#include "datasets/sequence/sequence_folder.hpp"
#include "tests/io/test_support.hpp"

namespace bathbench {
namespace {

namespace fs = std::filesystem;
using test::error_of;
using test::scratch_dir;

const std::string kDepth = "/camera/camera/depth/image_rect_raw";
const std::string kInfo = "/camera/camera/depth/camera_info";
const std::string kColor = "/camera/camera/color/image_raw";

// ---- a CDR encoder (XCDR1), written from the OMG layout: aligned from the header's end ----
class Cdr {
 public:
  explicit Cdr(bool big) : big_(big) { out_ = {0, uint8_t(big ? 0 : 1), 0, 0}; }
  void u8(uint8_t v) { out_.push_back(v); }
  void u32(uint32_t v) { put(&v, 4); }
  void i32(int32_t v) { put(&v, 4); }
  void f64(double v) { put(&v, 8); }
  void str(const std::string& s) {
    u32(uint32_t(s.size() + 1));
    out_.insert(out_.end(), s.begin(), s.end());
    out_.push_back(0);
  }
  void header(double t) {
    i32(int32_t(std::floor(t)));
    u32(uint32_t(std::lround((t - std::floor(t)) * 1e9)));
    str("camera_depth_optical_frame");
  }
  const std::vector<uint8_t>& bytes() const { return out_; }

 private:
  void put(const void* v, std::size_t n) {
    while ((out_.size() - 4) % n != 0) out_.push_back(0);
    uint8_t b[8];
    std::memcpy(b, v, n);  // this machine is little-endian (x86-64, arm64)
    for (std::size_t k = 0; k < n; ++k) out_.push_back(b[big_ ? n - 1 - k : k]);
  }
  bool big_;
  std::vector<uint8_t> out_;
};

// The test camera: not centred, not square, so a swapped fx/fy or cx/cy shows.
struct Camera {
  uint32_t width = 64, height = 48;
  double fx = 50.0, fy = 53.0, cx = 30.6, cy = 22.2;
};

std::vector<uint8_t> camera_info(const Camera& c, bool big = false) {
  Cdr m(big);
  m.header(0.0);
  m.u32(c.height);
  m.u32(c.width);
  m.str("plumb_bob");
  m.u32(5);
  for (int k = 0; k < 5; ++k) m.f64(0.0);
  for (double v : {c.fx, 0.0, c.cx, 0.0, c.fy, c.cy, 0.0, 0.0, 1.0}) m.f64(v);
  for (double v : {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0}) m.f64(v);
  for (double v : {c.fx, 0.0, c.cx, 0.0, 0.0, c.fy, c.cy, 0.0, 0.0, 0.0, 1.0, 0.0}) m.f64(v);
  for (int k = 0; k < 6; ++k) m.u32(0);  // binning x, y; roi x, y, height, width
  m.u8(0);                               // roi do_rectify
  return m.bytes();
}

// The tilted plane n . p = d0, as in the RealSense test: z(u, v) = d0 / (n . ray(u, v)).
const Eigen::Vector3d kNormal = Eigen::Vector3d(0.2, -0.1, 1.0).normalized();

double plane_z(const Camera& c, double d0, int u, int v) {
  return d0 / kNormal.dot(Eigen::Vector3d((u - c.cx) / c.fx, (v - c.cy) / c.fy, 1.0));
}

bool in_hole(int u, int v) {
  return u >= 10 && u < 14 && v >= 5 && v < 9;
}

// Frame i's depth image: "16UC1" in `units_m`, or "32FC1" in metres.
std::vector<uint8_t> depth_image(const Camera& c, int i, double t, const std::string& encoding,
                                 double units_m, bool big, uint32_t width_said = 0) {
  const bool f32 = encoding == "32FC1";
  const uint32_t px = f32 ? 4 : 2;
  std::vector<uint8_t> data;
  for (int v = 0; v < int(c.height); ++v) {
    for (int u = 0; u < int(c.width); ++u) {
      const double z = in_hole(u, v) ? 0.0 : plane_z(c, 0.8 + 0.01 * i, u, v);
      uint8_t b[4];
      if (f32) {
        const float f = in_hole(u, v) ? std::nanf("") : float(z);
        std::memcpy(b, &f, 4);
      } else {
        const auto raw = uint16_t(std::lround(z / units_m));
        std::memcpy(b, &raw, 2);
      }
      for (uint32_t k = 0; k < px; ++k) data.push_back(b[big ? px - 1 - k : k]);
    }
  }
  Cdr m(big);
  m.header(t);
  m.u32(c.height);
  m.u32(width_said ? width_said : c.width);
  m.str(encoding);
  m.u8(big ? 1 : 0);
  m.u32(c.width * px);
  m.u32(uint32_t(data.size()));
  for (uint8_t b : data) m.u8(b);
  return m.bytes();
}

struct Message {
  std::string topic;
  int64_t t_ns;
  std::vector<uint8_t> data;
};

// One rosbag2 sqlite3 storage file: its two tables, the topics and the messages.
void write_db3(const fs::path& file, const std::vector<std::pair<std::string, std::string>>& topics,
               const std::vector<Message>& messages) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db,
                         "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type "
                         "TEXT NOT NULL, serialization_format TEXT NOT NULL, offered_qos_profiles "
                         "TEXT NOT NULL);"
                         "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, "
                         "timestamp INTEGER NOT NULL, data BLOB NOT NULL);",
                         nullptr, nullptr, nullptr),
            SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db, "INSERT INTO topics VALUES (?, ?, ?, 'cdr', '')", -1, &st, nullptr);
  for (std::size_t k = 0; k < topics.size(); ++k) {
    sqlite3_bind_int64(st, 1, int64_t(k + 1));
    sqlite3_bind_text(st, 2, topics[k].first.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(st, 3, topics[k].second.c_str(), -1, SQLITE_TRANSIENT);
    ASSERT_EQ(sqlite3_step(st), SQLITE_DONE);
    sqlite3_reset(st);
  }
  sqlite3_finalize(st);
  sqlite3_prepare_v2(db, "INSERT INTO messages (topic_id, timestamp, data) VALUES (?, ?, ?)", -1,
                     &st, nullptr);
  for (const Message& m : messages) {
    int64_t id = 0;
    for (std::size_t k = 0; k < topics.size(); ++k) id = topics[k].first == m.topic ? k + 1 : id;
    sqlite3_bind_int64(st, 1, id);
    sqlite3_bind_int64(st, 2, m.t_ns);
    sqlite3_bind_blob(st, 3, m.data.data(), int(m.data.size()), SQLITE_TRANSIENT);
    ASSERT_EQ(sqlite3_step(st), SQLITE_DONE);
    sqlite3_reset(st);
  }
  sqlite3_finalize(st);
  sqlite3_close(db);
}

struct BagSpec {
  Camera cam;
  int frames = 3;
  std::string encoding = "16UC1";
  double units_m = 0.001;
  int big_frame = -1;    ///< this frame's message is big-endian CDR with big-endian pixels
  int split_at = -1;     ///< frames from here go into a second storage file
  int bad_frame = -1;    ///< this frame says it is 1 px wider than it is
  int repeat_time = -1;  ///< this frame gets its predecessor's receive time
  bool info = true, color = true;
  std::string metadata_extra;
};

const std::vector<std::pair<std::string, std::string>> kTopics = {
    {kDepth, "sensor_msgs/msg/Image"},
    {kInfo, "sensor_msgs/msg/CameraInfo"},
    {kColor, "sensor_msgs/msg/Image"}};

fs::path write_bag(const fs::path& dir, const BagSpec& s) {
  fs::create_directories(dir);
  std::vector<Message> parts[2];
  int64_t last = 0;
  for (int i = 0; i < s.frames; ++i) {
    // Receive times in integer nanoseconds (a double of 1.7e9 s keeps only ~0.2 us).
    int64_t t_ns = 1700000000LL * 1000000000LL + std::llround(i * 1e9 / 30.0);
    const double t = 1e-9 * double(t_ns);
    if (i == s.repeat_time) t_ns = last;
    last = t_ns;
    auto& part = parts[s.split_at >= 0 && i >= s.split_at ? 1 : 0];
    if (s.info) part.push_back({kInfo, t_ns - 1000, camera_info(s.cam)});
    part.push_back({kDepth, t_ns,
                    depth_image(s.cam, i, t, s.encoding, s.units_m, i == s.big_frame,
                                i == s.bad_frame ? s.cam.width + 1 : 0)});
    if (s.color) part.push_back({kColor, t_ns + 1000, {0, 1, 0, 0}});
  }
  const std::string name = dir.filename().string();
  write_db3(dir / (name + "_0.db3"), kTopics, parts[0]);
  if (s.split_at >= 0) write_db3(dir / (name + "_1.db3"), kTopics, parts[1]);
  std::ofstream(dir / "metadata.yaml") << "rosbag2_bagfile_information:\n  version: 5\n"
                                       << "  storage_identifier: sqlite3\n"
                                       << "  compression_format: \"\"\n"
                                       << s.metadata_extra;
  return dir;
}

void expect_plane(const SequenceSource& seq, const BagSpec& s, double tolerance_m) {
  const Camera& c = s.cam;
  for (int i = 0; i < seq.info().frame_count; ++i) {
    SCOPED_TRACE("frame " + std::to_string(i));
    const PointTable f = seq.frame(i);
    ASSERT_EQ(f.width, c.width);
    ASSERT_EQ(f.height, c.height);
    EXPECT_FALSE(f.has_ground_truth());
    int holes = 0;
    for (int v = 0; v < int(c.height); ++v) {
      for (int u = 0; u < int(c.width); ++u) {
        const Eigen::Vector3d p = f.xyz[std::size_t(v) * c.width + u].cast<double>();
        if (in_hole(u, v)) {
          holes += std::isnan(p.x()) && std::isnan(p.y()) && std::isnan(p.z());
          continue;
        }
        ASSERT_TRUE(p.allFinite()) << u << "," << v;
        EXPECT_NEAR(p.x(), (u - c.cx) * p.z() / c.fx, 1e-6);  // on the pixel's ray
        EXPECT_NEAR(p.y(), (v - c.cy) * p.z() / c.fy, 1e-6);
        EXPECT_LE(std::abs(p.z() - plane_z(c, 0.8 + 0.01 * i, u, v)), tolerance_m);
      }
    }
    EXPECT_EQ(holes, 16);
  }
}

TEST(Ros2Bag, PlaneDeprojectsToTheAnalyticSurface) {
  BagSpec spec;
  spec.big_frame = 1;
  const fs::path bag = write_bag(scratch_dir() / "plane", spec);
  Ros2BagSummary summary;
  const auto seq = open_ros2_bag(bag.string(), {}, &summary);
  const SequenceInfo& info = seq->info();
  EXPECT_EQ(info.name, "plane");
  EXPECT_EQ(info.frame_count, 3);
  EXPECT_EQ(info.camera.width, 64);
  EXPECT_EQ(info.camera.height, 48);
  EXPECT_EQ(info.camera.fx, 50.0);
  EXPECT_EQ(info.camera.fy, 53.0);
  EXPECT_EQ(info.camera.cx, 30.6);
  EXPECT_EQ(info.camera.cy, 22.2);
  EXPECT_FALSE(info.has_meshes);
  ASSERT_EQ(info.frame_times_s.size(), 3u);
  EXPECT_EQ(info.frame_times_s[0], 0.0);
  EXPECT_NEAR(info.frame_times_s[2], 2.0 / 30.0, 1e-8);
  EXPECT_NEAR(info.fps, 30.0, 1e-5);
  EXPECT_EQ(summary.depth_topic, kDepth);  // the colour Image topic is not taken for depth
  EXPECT_EQ(summary.info_topic, kInfo);
  EXPECT_EQ(summary.encoding, "16UC1");
  EXPECT_EQ(summary.depth_units_m, 0.001);
  EXPECT_EQ(summary.storage_files, 1);
  EXPECT_FALSE(summary.distortion_ignored);
  EXPECT_THROW(seq->mesh(0), std::runtime_error);
  EXPECT_THROW(seq->frame(3), std::out_of_range);
  expect_plane(*seq, spec, 0.5 * 0.001 + 1e-6);  // half a depth unit
}

TEST(Ros2Bag, FloatDepthSplitStorageAndOwnUnits) {
  BagSpec f32;
  f32.encoding = "32FC1";
  f32.split_at = 2;
  f32.frames = 4;
  const fs::path a = write_bag(scratch_dir() / "f32", f32);
  const auto seq = open_ros2_bag(a.string());
  EXPECT_EQ(seq->info().frame_count, 4);
  expect_plane(*seq, f32, 1e-6);  // float metres: exact to float precision

  BagSpec units;  // 0.1 mm units, told on the command line
  units.units_m = 0.0001;
  const fs::path b = write_bag(scratch_dir() / "units", units);
  Ros2BagOptions options;
  options.depth_units_m = 0.0001;
  expect_plane(*open_ros2_bag(b.string(), options), units, 0.5 * 0.0001 + 1e-6);
  // One .db3 on its own reads the same.
  expect_plane(*open_ros2_bag((b / "units_0.db3").string(), options), units, 0.5 * 0.0001 + 1e-6);
}

TEST(Ros2Bag, BadBagsNameTheFileAndTheProblem) {
  const fs::path dir = scratch_dir();
  const auto fails = [](const fs::path& bag, const std::string& expected,
                        const Ros2BagOptions& options = {}) {
    const std::string what = error_of([&] { open_ros2_bag(bag.string(), options); });
    EXPECT_NE(what.find(expected), std::string::npos) << what;
    EXPECT_NE(what.find(bag.string()), std::string::npos) << what;
  };
  fails(dir / "missing", "no such bag folder");
  fs::create_directories(dir / "empty");
  fails(dir / "empty", "no .db3 file");
  BagSpec zstd;
  zstd.metadata_extra = "  compression_format: zstd\n";
  fails(write_bag(dir / "zstd", zstd), "compressed (zstd)");
  fs::create_directories(dir / "mcap");
  std::ofstream(dir / "mcap" / "mcap_0.mcap") << "x";
  fails(dir / "mcap", "MCAP");
  std::ofstream(dir / "text.db3") << "not a database";
  fails(dir / "text.db3", "not rosbag2 sqlite3 storage");
  BagSpec no_info;
  no_info.info = false;
  fails(write_bag(dir / "no_info", no_info), kInfo + ": no message");
  Ros2BagOptions color;
  color.depth_topic = kColor;  // an Image topic without a camera_info beside it
  fails(write_bag(dir / "color", {}), "/camera/camera/color/camera_info", color);
  Ros2BagOptions nope;
  nope.depth_topic = "/nope";
  fails(write_bag(dir / "nope", {}), "no sensor_msgs/msg/Image topic '/nope'", nope);
  BagSpec bad_size;
  bad_size.bad_frame = 0;
  fails(write_bag(dir / "bad_size", bad_size), "65 x 48, camera_info says 64 x 48");
  BagSpec repeat;
  repeat.repeat_time = 2;
  fails(write_bag(dir / "repeat", repeat), "frame 2's time does not increase");
  BagSpec rgb;
  rgb.encoding = "rgb8";
  fails(write_bag(dir / "rgb", rgb), "encoding 'rgb8'");

  // A truncated message: the first depth frame cut in the middle of its pixels.
  const fs::path cut = write_bag(dir / "cut", {});
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open((cut / "cut_0.db3").c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db,
                         "UPDATE messages SET data = substr(data, 1, 300) WHERE topic_id = 1 AND "
                         "id = (SELECT min(id) FROM messages WHERE topic_id = 1)",
                         nullptr, nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(db);
  fails(cut, "truncated");
}

// The fuzz target's seeds (fuzz/make_seeds.py, a third encoder, in Python) decode to what it
// wrote: depth 0.5 + 0.8 (u + v) / 110 m on the pixel's ray, a 4 x 4 hole.
TEST(Ros2Bag, TheFuzzSeedsDecode) {
  CameraIntrinsics camera;
  camera.width = 64;
  camera.height = 48;
  camera.fx = camera.fy = 50.0;
  camera.cx = 32.0;
  camera.cy = 24.0;
  int seeds = 0;
  for (const auto& e :
       fs::directory_iterator(std::string(BATHBENCH_SOURCE_DIR) + "/fuzz/corpus/ros2_image")) {
    SCOPED_TRACE(e.path().string());
    std::ifstream in(e.path(), std::ios::binary);
    const std::vector<uint8_t> bytes{std::istreambuf_iterator<char>(in),
                                     std::istreambuf_iterator<char>()};
    const PointTable t =
        decode_ros2_depth_image(bytes.data(), bytes.size(), camera, 0.001, e.path().string());
    int holes = 0;
    for (int v = 0; v < 48; ++v) {
      for (int u = 0; u < 64; ++u) {
        const Eigen::Vector3f p = t.xyz[std::size_t(v) * 64 + u];
        if (!p.allFinite()) {
          ++holes;
          continue;
        }
        EXPECT_NEAR(p.z(), 0.5 + 0.8 * (u + v) / 110.0, 0.5e-3 + 1e-6);
        EXPECT_NEAR(p.x(), (u - 32.0) * p.z() / 50.0, 1e-6);
      }
    }
    EXPECT_EQ(holes, 16);
    ++seeds;
  }
  EXPECT_EQ(seeds, 2);
}

// ---- the command line ----

const std::string kBinary = std::string(BATHBENCH_BINARY_DIR) + "/bin/bathbench";

int run_binary(const std::string& args, const fs::path& log) {
  const std::string cmd = kBinary + " " + args + " > '" + log.string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Ros2Import, WritesTheFolderOrNothing) {
  const fs::path dir = scratch_dir();
  const fs::path bag = write_bag(dir / "rec", {});
  const fs::path out = dir / "seq";
  ASSERT_EQ(run_binary("import --ros2 '" + bag.string() + "' --out '" + out.string() + "'",
                       dir / "import.log"),
            0)
      << read_text(dir / "import.log");
  const std::string log = read_text(dir / "import.log");
  EXPECT_NE(log.find("3 frames of 64x48 from " + kDepth + " (16UC1, 1 mm per unit"),
            std::string::npos)
      << log;
  const auto folder = open_sequence_folder(out.string());
  const auto source = open_ros2_bag(bag.string());
  ASSERT_EQ(folder->info().frame_count, 3);
  for (int i = 0; i < 3; ++i) test::expect_same(folder->frame(i), source->frame(i));

  BagSpec rgb;
  rgb.encoding = "rgb8";
  const fs::path bad = write_bag(dir / "bad", rgb);
  const fs::path out2 = dir / "seq2";
  EXPECT_EQ(run_binary("import --ros2 '" + bad.string() + "' --out '" + out2.string() + "'",
                       dir / "bad.log"),
            2);
  EXPECT_NE(read_text(dir / "bad.log").find(bad.string()), std::string::npos);
  EXPECT_FALSE(fs::exists(out2));
  EXPECT_EQ(run_binary("import --ros2 '" + bag.string() + "' --depth-units-m 0 --out '" +
                           out2.string() + "'",
                       dir / "units.log"),
            2);
  EXPECT_NE(read_text(dir / "units.log").find("--depth-units-m '0'"), std::string::npos);
  EXPECT_FALSE(fs::exists(out2));
}

}  // namespace
}  // namespace bathbench
