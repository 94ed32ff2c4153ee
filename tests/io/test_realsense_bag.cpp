// RealSense .bag import (issue 18): bags written here with the same ROS 1 libraries, in
// librealsense's topic layout (datasets/recorded/README.md), read back and checked against the
// analytic geometry; bad bags fail naming the file; `bathbench import` writes a folder that
// `bathbench run` runs.
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/Float32.h>
#include <std_msgs/UInt32.h>
#include <sys/wait.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>

#include "datasets/io/atomic_file.hpp"
#include "datasets/recorded/realsense_bag.hpp"
#include "datasets/sequence/sequence_folder.hpp"
#include "datasets/sequence/synthetic_sequence.hpp"
#include "tests/io/test_support.hpp"

namespace bathbench {
namespace {

namespace fs = std::filesystem;
using test::error_of;
using test::scratch_dir;

const std::string kDepth = "/device_0/sensor_0/Depth_0/image/data";
const std::string kInfo = "/device_0/sensor_0/Depth_0/info/camera_info";
const std::string kUnits = "/device_0/sensor_0/option/Depth Units/value";
const std::string kColor = "/device_0/sensor_1/Color_0/image/data";

// The test camera: not centred, not square, so a swapped fx/fy or cx/cy shows.
struct Camera {
  uint32_t width = 64, height = 48;
  double fx = 50.0, fy = 53.0, cx = 30.6, cy = 22.2;
};

// A bag in librealsense's layout: file version, intrinsics, depth units, then per frame the
// depth image (raw[i] row-major, 16-bit little- or big-endian) at record time t[i].
struct BagSpec {
  Camera cam;
  float units_m = 0.00025f;
  bool write_units = true;
  bool write_depth = true;
  std::string encoding = "mono16";
  int bad_frame = -1;        // this frame's encoding is bgr8 (found only when it is read)
  uint32_t image_width = 0;  // 0: the camera's
  int color_frames = 0;
  std::vector<std::vector<uint16_t>> raw;
  std::vector<double> t;
  std::vector<bool> big_endian;
};

sensor_msgs::Image depth_image(const BagSpec& s, std::size_t i) {
  sensor_msgs::Image im;
  im.width = s.image_width ? s.image_width : s.cam.width;
  im.height = s.cam.height;
  im.encoding = static_cast<int>(i) == s.bad_frame ? "bgr8" : s.encoding;
  im.step = 2 * im.width;
  const bool big = i < s.big_endian.size() && s.big_endian[i];
  im.is_bigendian = big;
  im.data.resize(std::size_t{im.step} * im.height, 0);
  for (std::size_t k = 0; k < s.raw[i].size() && 2 * k + 1 < im.data.size(); ++k) {
    const uint16_t r = s.raw[i][k];
    im.data[2 * k + (big ? 1 : 0)] = static_cast<uint8_t>(r & 0xff);
    im.data[2 * k + (big ? 0 : 1)] = static_cast<uint8_t>(r >> 8);
  }
  im.header.seq = static_cast<uint32_t>(i);
  im.header.stamp = ros::Time(s.t[i]);
  return im;
}

void write_bag(const fs::path& path, const BagSpec& s) {
  rosbag::Bag bag;
  bag.open(path.string(), rosbag::bagmode::Write);
  const ros::Time t0(s.t.empty() ? 1.0 : s.t.front());
  std_msgs::UInt32 version;
  version.data = 3;
  bag.write("/file_version", t0, version);
  sensor_msgs::CameraInfo ci;
  ci.width = s.cam.width;
  ci.height = s.cam.height;
  ci.K = {s.cam.fx, 0, s.cam.cx, 0, s.cam.fy, s.cam.cy, 0, 0, 1};
  ci.D = {0, 0, 0, 0, 0};
  ci.distortion_model = "Brown Conrady";
  bag.write(kInfo, t0, ci);
  if (s.write_units) {
    std_msgs::Float32 units;
    units.data = s.units_m;
    bag.write(kUnits, t0, units);
  }
  for (std::size_t i = 0; i < s.raw.size(); ++i) {
    if (s.write_depth) bag.write(kDepth, ros::Time(s.t[i]), depth_image(s, i));
    if (static_cast<int>(i) < s.color_frames) {
      sensor_msgs::Image c;
      c.width = 8;
      c.height = 6;
      c.encoding = "rgb8";
      c.step = 24;
      c.data.assign(24 * 6, 128);
      bag.write(kColor, ros::Time(s.t[i] + 0.001), c);
    }
  }
  bag.close();
}

// The tilted plane n . p = d0 seen by the camera: raw depth per pixel (0 in a hole), and the
// analytic depth z(u, v) = d0 / (n . ray(u, v)) with ray = ((u - cx) / fx, (v - cy) / fy, 1).
const Eigen::Vector3d kNormal = Eigen::Vector3d(0.2, -0.1, 1.0).normalized();

double plane_z(const Camera& c, double d0, int u, int v) {
  const Eigen::Vector3d ray((u - c.cx) / c.fx, (v - c.cy) / c.fy, 1.0);
  return d0 / kNormal.dot(ray);
}

bool in_hole(int u, int v) {
  return u >= 10 && u < 14 && v >= 5 && v < 9;
}

BagSpec plane_bag(int frames) {
  BagSpec s;
  for (int i = 0; i < frames; ++i) {
    const double d0 = 0.8 + 0.01 * i;
    std::vector<uint16_t> raw;
    for (int v = 0; v < static_cast<int>(s.cam.height); ++v) {
      for (int u = 0; u < static_cast<int>(s.cam.width); ++u) {
        raw.push_back(in_hole(u, v) ? 0
                                    : static_cast<uint16_t>(
                                          std::lround(plane_z(s.cam, d0, u, v) / s.units_m)));
      }
    }
    s.raw.push_back(raw);
    s.t.push_back(1000.0 + i / 30.0);
    s.big_endian.push_back(i == 2);
  }
  return s;
}

TEST(RealsenseBag, PlaneDeprojectsToTheAnalyticSurface) {
  const fs::path dir = scratch_dir();
  const BagSpec spec = plane_bag(3);
  BagSpec with_color = spec;
  with_color.color_frames = 2;
  write_bag(dir / "plane.bag", with_color);

  RealsenseBagSummary summary;
  const auto seq = open_realsense_bag((dir / "plane.bag").string(), &summary);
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
  EXPECT_NEAR(info.frame_times_s[1], 1.0 / 30.0, 1e-8);  // ros::Time keeps nanoseconds
  EXPECT_NEAR(info.frame_times_s[2], 2.0 / 30.0, 1e-8);
  EXPECT_NEAR(info.fps, 30.0, 1e-5);
  EXPECT_EQ(summary.depth_topic, kDepth);
  EXPECT_EQ(summary.depth_encoding, "mono16");
  EXPECT_FLOAT_EQ(static_cast<float>(summary.depth_units_m), 0.00025f);
  EXPECT_FALSE(summary.distortion_ignored);
  ASSERT_TRUE(summary.color.has_value());
  EXPECT_EQ(summary.color->topic, kColor);
  EXPECT_EQ(summary.color->frames, 2);
  EXPECT_EQ(summary.color->width, 8);
  EXPECT_EQ(summary.color->encoding, "rgb8");
  EXPECT_THROW(seq->mesh(0), std::runtime_error);
  EXPECT_THROW(seq->frame(3), std::out_of_range);

  const Camera& c = spec.cam;
  for (int i = 0; i < 3; ++i) {  // frame 2 is big-endian
    const PointTable f = seq->frame(i);
    ASSERT_EQ(f.width, 64u);
    ASSERT_EQ(f.height, 48u);
    EXPECT_FALSE(f.has_ground_truth());
    const double d0 = 0.8 + 0.01 * i;
    double worst_plane = 0.0;
    int holes = 0;
    for (int v = 0; v < 48; ++v) {
      for (int u = 0; u < 64; ++u) {
        const Eigen::Vector3d p = f.xyz[static_cast<std::size_t>(v) * 64 + u].cast<double>();
        if (in_hole(u, v)) {
          holes += std::isnan(p.x()) && std::isnan(p.y()) && std::isnan(p.z());
          continue;
        }
        ASSERT_TRUE(p.allFinite()) << u << "," << v;
        // On the pixel's ray, and within half a depth unit of the plane along it.
        EXPECT_NEAR(p.x(), (u - c.cx) * p.z() / c.fx, 1e-6);
        EXPECT_NEAR(p.y(), (v - c.cy) * p.z() / c.fy, 1e-6);
        EXPECT_LE(std::abs(p.z() - plane_z(c, d0, u, v)), 0.5 * 0.00025 + 1e-6);
        // n . p - d0 = (z' - z) (n . ray): half a unit along the ray, scaled by n . ray.
        const Eigen::Vector3d ray((u - c.cx) / c.fx, (v - c.cy) / c.fy, 1.0);
        worst_plane = std::max(worst_plane, std::abs(kNormal.dot(p) - d0) / kNormal.dot(ray));
      }
    }
    EXPECT_EQ(holes, 16);
    EXPECT_LE(worst_plane, 0.5 * 0.00025 + 1e-6);
  }
}

TEST(RealsenseBag, NoColourStreamIsReportedAsNone) {
  const fs::path dir = scratch_dir();
  write_bag(dir / "a.bag", plane_bag(1));
  RealsenseBagSummary summary;
  const auto seq = open_realsense_bag((dir / "a.bag").string(), &summary);
  EXPECT_EQ(seq->info().frame_count, 1);
  EXPECT_EQ(seq->info().fps, 30.0);  // one frame: no span to measure
  EXPECT_FALSE(summary.color.has_value());
}

// Each bad bag: the error names the file and says what is wrong.
void expect_error(const fs::path& bag, const std::string& what) {
  const std::string e = error_of([&] { open_realsense_bag(bag.string())->frame(0); });
  EXPECT_EQ(e.rfind(bag.string() + ": ", 0), 0u) << e;
  EXPECT_NE(e.find(what), std::string::npos) << e;
}

TEST(RealsenseBag, BadInputsNameTheFileAndTheProblem) {
  const fs::path dir = scratch_dir();
  {
    std::ofstream(dir / "text.bag") << "this is not a bag\n";
    expect_error(dir / "text.bag", "not a readable ROS 1 bag");
  }
  expect_error(dir / "missing.bag", "not a regular file");
  fs::create_directories(dir / "folder.bag");
  expect_error(dir / "folder.bag", "not a regular file");
  {
    write_bag(dir / "full.bag", plane_bag(3));
    const std::string bytes = read_file((dir / "full.bag").string());
    std::ofstream(dir / "truncated.bag", std::ios::binary) << bytes.substr(0, bytes.size() * 2 / 3);
    expect_error(dir / "truncated.bag", "not a readable ROS 1 bag");
  }
  BagSpec s = plane_bag(2);
  s.write_depth = false;
  write_bag(dir / "nodepth.bag", s);
  expect_error(dir / "nodepth.bag", "no depth stream");

  s = plane_bag(2);
  s.encoding = "rgb8";
  write_bag(dir / "encoding.bag", s);
  expect_error(dir / "encoding.bag", "encoding 'rgb8'");

  s = plane_bag(2);
  s.units_m = 0.0f;
  write_bag(dir / "zero.bag", s);
  expect_error(dir / "zero.bag", "depth scale must be positive");

  s = plane_bag(2);
  s.write_units = false;
  write_bag(dir / "nounits.bag", s);
  expect_error(dir / "nounits.bag", "no depth scale");

  s = plane_bag(1);
  s.cam.width = 100000;
  write_bag(dir / "huge.bag", s);
  expect_error(dir / "huge.bag", "outside 1..8192");

  s = plane_bag(1);
  s.image_width = 32;  // the image is not camera_info's size
  write_bag(dir / "size.bag", s);
  expect_error(dir / "size.bag", "32 x 48, camera_info says 64 x 48");

  s = plane_bag(2);
  s.t[1] = s.t[0];
  write_bag(dir / "time.bag", s);
  expect_error(dir / "time.bag", "time does not increase");
}

// ---- the command line ----

const std::string kBinary = std::string(BATHBENCH_BINARY_DIR) + "/bin/bathbench";

int run_binary(const std::string& args, const fs::path& log) {
  const std::string cmd = kBinary + " " + args + " > '" + log.string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A bag holding a synthetic body's depth (twist, quarter resolution, 4 frames) in 1 mm units,
// so that the imported folder is a realistic recording without ground truth. Only the seat and
// the body keep their depth (as a recording cropped to the chair): the harness registers every
// point of a frame without labels, and the room's would make the test slow.
BagSpec body_bag(Eigen::Isometry3d* T_chair_camera) {
  const auto synth =
      make_synthetic_sequence(std::string(BATHBENCH_SOURCE_DIR) + "/scenarios/postures/twist.json",
                              {"subject=s1", "frames=4", "camera.width=424", "camera.height=240"});
  const SequenceInfo& info = synth->info();
  *T_chair_camera = info.T_chair_camera;
  BagSpec s;
  s.cam = {static_cast<uint32_t>(info.camera.width),
           static_cast<uint32_t>(info.camera.height),
           info.camera.fx,
           info.camera.fy,
           info.camera.cx,
           info.camera.cy};
  s.units_m = 0.001f;
  for (int i = 0; i < info.frame_count; ++i) {
    const PointTable f = synth->frame(i);
    std::vector<uint16_t> raw;
    for (std::size_t k = 0; k < f.size(); ++k) {
      const float z = f.xyz[k].z();
      const bool kept = std::isfinite(z) && f.label[k] != kLabelNone;
      raw.push_back(kept ? static_cast<uint16_t>(std::lround(z / 0.001)) : 0);
    }
    s.raw.push_back(raw);
    s.t.push_back(5.0 + info.frame_times_s[static_cast<std::size_t>(i)]);
  }
  return s;
}

TEST(RealsenseImport, ImportsAndRunsThroughRun) {
  const fs::path dir = scratch_dir();
  Eigen::Isometry3d T_chair_camera;
  write_bag(dir / "body.bag", body_bag(&T_chair_camera));
  std::string T_text;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) T_text += std::to_string(T_chair_camera(r, c)) + ",";
  }
  T_text.pop_back();
  const fs::path out = dir / "seq";
  ASSERT_EQ(run_binary("import --realsense '" + (dir / "body.bag").string() + "' --out '" +
                           out.string() + "' --T-chair-camera " + T_text,
                       dir / "import.log"),
            0)
      << read_file((dir / "import.log").string());
  const std::string log = read_file((dir / "import.log").string());
  EXPECT_NE(log.find("4 frames of 424x240"), std::string::npos) << log;
  EXPECT_NE(log.find("no colour stream"), std::string::npos) << log;

  const auto folder = open_sequence_folder(out.string());
  const auto bag = open_realsense_bag((dir / "body.bag").string());
  ASSERT_EQ(folder->info().frame_count, 4);
  EXPECT_FALSE(folder->info().has_meshes);
  EXPECT_EQ(folder->info().camera.fx, bag->info().camera.fx);
  EXPECT_TRUE(folder->info().T_chair_camera.isApprox(T_chair_camera, 1e-5));
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(folder->info().frame_times_s[static_cast<std::size_t>(i)],
                bag->info().frame_times_s[static_cast<std::size_t>(i)], 1e-12);
    test::expect_same(folder->frame(i), bag->frame(i));
  }

  // Done when (issue 18): the imported folder runs through `run`, every protocol.
  nlohmann::json suite = {{"format", "bathbench.suite/1"},
                          {"name", "imported"},
                          {"repeats", 1},
                          {"warmup", 0},
                          {"protocols", {"pair", "track", "scene", "session"}},
                          {"sequences", {{{"folder", out.string()}}}},
                          {"variants", {"icp"}}};
  std::ofstream(dir / "suite.json") << suite.dump(2);
  const fs::path run_out = dir / "run";
  ASSERT_EQ(run_binary("run --quiet --suite '" + (dir / "suite.json").string() + "' --out '" +
                           run_out.string() + "'",
                       dir / "run.log"),
            0)
      << read_file((dir / "run.log").string());
  const auto results = nlohmann::json::parse(read_file((run_out / "results.json").string()));
  std::set<std::string> protocols;
  for (const auto& r : results.at("runs")) {
    if (r.value("baseline", false)) continue;
    const std::string protocol = r.at("protocol");
    protocols.insert(protocol);
    if (protocol == "session") {  // scored against true meshes only: says so
      EXPECT_NE(r.at("status").get<std::string>().find("needs ground truth"), std::string::npos);
      continue;
    }
    EXPECT_EQ(r.at("status"), "ok") << r.dump();
    if (protocol != "scene") {
      EXPECT_TRUE(r.at("nn_rmse_mm").is_number());
      EXPECT_TRUE(r.at("rmse_mm").is_null());
      continue;
    }
    // The path's fit to the measured surface of the frame it was moved onto: the path lies on
    // the back, so its points are within a few mm of measured ones (a path in the wrong frame
    // or place would be decimetres off); its ground-truth error is null, not 0.
    EXPECT_EQ(r.at("ground_truth"), false);
    EXPECT_TRUE(r.at("path_rmse_mm").is_null());
    EXPECT_TRUE(r.at("seg_iou").is_null());
    ASSERT_EQ(r.at("frame_path_surface_rmse_mm").size(), r.at("frames").get<std::size_t>());
    const double fit = r.at("path_surface_rmse_mm").get<double>();
    EXPECT_GT(fit, 0.0);
    EXPECT_LT(fit, 10.0);
  }
  EXPECT_EQ(protocols, (std::set<std::string>{"pair", "track", "scene", "session"}));
  for (const char* table : {"table2_rmse.md", "table_track.md", "table3_path.md"}) {
    EXPECT_NE(read_file((run_out / table).string()).find("n/a (no ground truth)"),
              std::string::npos)
        << table;
  }
}

TEST(RealsenseImport, BadBagExitsTwoAndWritesNothing) {
  const fs::path dir = scratch_dir();
  BagSpec s = plane_bag(2);
  s.encoding = "bgr8";
  write_bag(dir / "bad.bag", s);
  const fs::path out = dir / "seq";
  EXPECT_EQ(run_binary("import --realsense '" + (dir / "bad.bag").string() + "' --out '" +
                           out.string() + "'",
                       dir / "import.log"),
            2);
  const std::string log = read_file((dir / "import.log").string());
  EXPECT_NE(log.find((dir / "bad.bag").string() + ": "), std::string::npos) << log;
  EXPECT_NE(log.find("encoding 'bgr8'"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out));
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().find("seq.tmp"), std::string::npos) << e.path();
  }
}

// A frame found bad only while writing (frame 2 of 3): exit 2 naming it, and the folder that
// --out held before is kept as it was, with no temporary beside it.
TEST(RealsenseImport, ABadLaterFrameKeepsTheEarlierFolder) {
  const fs::path dir = scratch_dir();
  const fs::path out = dir / "seq";
  write_bag(dir / "good.bag", plane_bag(2));
  ASSERT_EQ(run_binary("import --realsense '" + (dir / "good.bag").string() + "' --out '" +
                           out.string() + "'",
                       dir / "good.log"),
            0);
  const std::string before = read_file((out / "sequence.json").string());
  BagSpec s = plane_bag(3);
  s.bad_frame = 2;
  write_bag(dir / "late.bag", s);
  EXPECT_EQ(run_binary("import --realsense '" + (dir / "late.bag").string() + "' --out '" +
                           out.string() + "'",
                       dir / "late.log"),
            2);
  const std::string log = read_file((dir / "late.log").string());
  EXPECT_NE(log.find((dir / "late.bag").string() + ": depth frame 2: encoding 'bgr8'"),
            std::string::npos)
      << log;
  EXPECT_EQ(read_file((out / "sequence.json").string()), before);
  EXPECT_EQ(open_sequence_folder(out.string())->info().frame_count, 2);
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().find("seq."), std::string::npos) << e.path();
  }
}

}  // namespace
}  // namespace bathbench
