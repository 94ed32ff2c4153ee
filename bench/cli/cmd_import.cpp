// `bathbench import --realsense FILE.bag | --ros2 BAG --out DIR`: a RealSense (ROS 1) or ROS 2
// recording written as a bathbench.sequence/1 folder without ground truth (issue 18;
// datasets/recorded/README.md).
// Exit 0 written, 2 bad input (nothing written), 130 / 143 stopped by SIGINT / SIGTERM.
#include <Eigen/Geometry>
#include <cmath>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "bench/cli/arg_parser.hpp"
#include "bench/harness/out_dir.hpp"
#include "bench/harness/progress.hpp"
#include "datasets/sequence/sequence_folder.hpp"
#ifdef BATHBENCH_HAVE_ROSBAG
#include "datasets/recorded/realsense_bag.hpp"
#endif
#ifdef BATHBENCH_HAVE_ROS2BAG
#include "datasets/recorded/ros2_bag.hpp"
#endif

namespace bathbench::cli {
namespace {

// "r00 r01 ... r33" (commas or spaces) as a rigid transform, else std::invalid_argument.
Eigen::Isometry3d rigid_transform(std::string text) {
  for (char& c : text) {
    if (c == ',') c = ' ';
  }
  std::istringstream in(text);
  Eigen::Matrix4d M;
  std::string word;
  int n = 0;
  while (in >> word) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(word, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != word.size() || !std::isfinite(v) || n >= 16) n = 17;
    if (n >= 16) break;
    M(n / 4, n % 4) = v;
    ++n;
  }
  const auto fail = [] {
    throw std::invalid_argument(
        "import: --T-chair-camera: expected 16 numbers of a rigid "
        "transform (row-major)");
  };
  if (n != 16) fail();
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-5 || R.determinant() < 0.0 ||
      (M.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9) {
    fail();
  }
  Eigen::Isometry3d T;
  T.matrix() = M;
  return T;
}

// Writes the sequence into `out` (built beside it, renamed at the end); false when stopped.
bool write_imported(const SequenceSource& sequence, const std::string& out) {
  harness::InterruptGuard interrupt;
  SequenceWriteOptions options;
  options.stop_requested = [] { return harness::InterruptGuard::requested(); };
  if (!write_sequence(sequence, out, options)) {
    std::cerr << "import: stopped; nothing written to " << out << "\n";
    return false;
  }
  return true;
}

void print_written(const SequenceInfo& info, const std::string& out, const std::string& topic,
                   const std::string& encoding, double units_m) {
  std::cout << "wrote " << out << ": " << info.frame_count << " frames of " << info.camera.width
            << "x" << info.camera.height << " from " << topic << " (" << encoding << ", "
            << units_m * 1000.0 << " mm per unit, " << info.fps << " fps)\n";
}

[[noreturn, maybe_unused]] void built_without(const std::string& what, const std::string& option,
                                              const std::string& packages) {
  throw std::runtime_error("import: this bathbench was built without " + what + " (" + option +
                           "=OFF); install " + packages + " and configure with -D" + option +
                           "=ON");
}

#ifdef BATHBENCH_HAVE_ROS2BAG
int import_ros2(const ArgParser& parser, const std::string& out, const Eigen::Isometry3d& T) {
  Ros2BagOptions options;
  options.T_chair_camera = T;
  if (parser.has("depth-topic")) options.depth_topic = *parser.get("depth-topic");
  if (parser.has("depth-units-m")) {
    const std::string text = *parser.get("depth-units-m");
    std::size_t used = 0;
    try {
      options.depth_units_m = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != text.size() || !(options.depth_units_m > 0.0) ||
        !std::isfinite(options.depth_units_m) || options.depth_units_m > 1.0) {
      throw std::invalid_argument("import: --depth-units-m '" + text +
                                  "': expected metres per raw unit in (0, 1], e.g. 0.001");
    }
  }
  Ros2BagSummary summary;
  const auto sequence = open_ros2_bag(*parser.get("ros2"), options, &summary);
  if (!write_imported(*sequence, out)) return harness::InterruptGuard::exit_code();
  print_written(sequence->info(), out, summary.depth_topic, summary.encoding,
                summary.depth_units_m);
  if (summary.distortion_ignored) {
    std::cout << "note: camera_info has non-zero distortion (" << summary.distortion_model
              << "); not applied, the pinhole model is used\n";
  }
  std::cout << "intrinsics from " << summary.info_topic << "; " << summary.storage_files
            << " storage file(s)\n";
  return 0;
}
#endif

}  // namespace

int cmd_import(const Args& args) {
  ArgParser parser(
      "import",
      "--realsense FILE.bag | --ros2 BAG --out DIR [--T-chair-camera 'r00 r01 ... r33']\n"
      "       [--depth-topic TOPIC] [--depth-units-m U]\n\n"
      "  --realsense: the depth stream of a RealSense Viewer / rs-record bag (ROS 1 bag v2.0),\n"
      "  its intrinsics and depth units. --ros2: a ROS 2 bag (a folder with metadata.yaml and\n"
      "  .db3 files, or one .db3; sqlite3 storage, CDR), its sensor_msgs/msg/Image depth topic\n"
      "  (the one with 'depth' in its name, or --depth-topic) and the CameraInfo beside it;\n"
      "  16-bit depth in millimetres (ROS's REP 118) unless --depth-units-m says otherwise,\n"
      "  32FC1 in metres. Every frame is deprojected to the camera frame and written as\n"
      "  DIR/sequence.json and DIR/frames/NNNNNN.pcd (datasets/FORMAT.md), no ground truth;\n"
      "  the folder is built beside DIR and renamed at the end. A colour stream is not\n"
      "  stored. --T-chair-camera: the camera's pose in the chair frame (16 numbers,\n"
      "  row-major, as sequence.json's T_chair_camera); the scene protocol needs it to\n"
      "  find the person. Default: the identity.");
  parser.option("realsense", "a RealSense .bag file (ROS 1)");
  parser.option("ros2", "a ROS 2 bag folder or .db3 file");
  parser.option("out", "output folder (replaced if it already holds a sequence)", true);
  parser.option("T-chair-camera", "16 numbers, row-major, separated by commas or spaces");
  parser.option("depth-topic", "--ros2: the depth image topic");
  parser.option("depth-units-m", "--ros2: metres per raw unit of 16-bit depth (default 0.001)");
  if (!parser.parse(args)) return 0;
  if (parser.has("realsense") == parser.has("ros2")) {
    throw std::invalid_argument("import: give one of --realsense FILE.bag or --ros2 BAG");
  }
  if (parser.has("realsense") && (parser.has("depth-topic") || parser.has("depth-units-m"))) {
    throw std::invalid_argument(
        "import: --depth-topic and --depth-units-m are for --ros2 (a RealSense bag names both)");
  }
  const std::string out = *parser.get("out");
  harness::check_out_dir(out, "import");
  const Eigen::Isometry3d T_chair_camera = parser.has("T-chair-camera")
                                               ? rigid_transform(*parser.get("T-chair-camera"))
                                               : Eigen::Isometry3d::Identity();
  if (parser.has("ros2")) {
#ifdef BATHBENCH_HAVE_ROS2BAG
    return import_ros2(parser, out, T_chair_camera);
#else
    built_without("ROS 2 bag support", "BATHBENCH_ROS2BAG", "libsqlite3-dev");
#endif
  }
#ifndef BATHBENCH_HAVE_ROSBAG
  built_without("ROS bag support", "BATHBENCH_ROSBAG",
                "librosbag-storage-dev libsensor-msgs-dev libstd-msgs-dev libroscpp-core-dev");
#else
  RealsenseBagSummary summary;
  const auto sequence = open_realsense_bag(*parser.get("realsense"), &summary, T_chair_camera);
  if (!write_imported(*sequence, out)) return harness::InterruptGuard::exit_code();
  const SequenceInfo& info = sequence->info();
  print_written(info, out, summary.depth_topic, summary.depth_encoding, summary.depth_units_m);
  if (summary.distortion_ignored) {
    std::cout << "note: camera_info has non-zero distortion (" << summary.distortion_model
              << "); not applied, the pinhole model is used\n";
  }
  if (summary.color) {
    std::cout << "colour stream " << summary.color->topic << ": " << summary.color->frames
              << " frames of " << summary.color->width << "x" << summary.color->height << " "
              << summary.color->encoding << ", not stored (bathbench uses depth only)\n";
  } else {
    std::cout << "no colour stream\n";
  }
  return 0;
#endif
}

}  // namespace bathbench::cli
