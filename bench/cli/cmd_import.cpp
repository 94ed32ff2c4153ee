// `bathbench import --realsense FILE.bag --out DIR`: a RealSense recording written as a
// bathbench.sequence/1 folder without ground truth (issue 18; datasets/recorded/README.md).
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

namespace bathbench::cli {
#ifdef BATHBENCH_HAVE_ROSBAG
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

}  // namespace
#endif

int cmd_import(const Args& args) {
  ArgParser parser(
      "import",
      "--realsense FILE.bag --out DIR [--T-chair-camera 'r00 r01 ... r33']\n\n"
      "  Reads the depth stream of a RealSense Viewer / rs-record bag (ROS 1 bag v2.0), its\n"
      "  intrinsics and depth units, deprojects every frame to the camera frame and writes\n"
      "  DIR/sequence.json and DIR/frames/NNNNNN.pcd (datasets/FORMAT.md), no ground truth.\n"
      "  A colour stream is reported, not stored. The folder is built beside DIR and renamed\n"
      "  at the end. --T-chair-camera: the camera's pose in the chair frame (16 numbers,\n"
      "  row-major, as sequence.json's T_chair_camera); the scene protocol needs it to\n"
      "  find the person. Default: the identity.");
  parser.option("realsense", "the .bag file", true);
  parser.option("out", "output folder (replaced if it already holds a sequence)", true);
  parser.option("T-chair-camera", "16 numbers, row-major, separated by commas or spaces");
  if (!parser.parse(args)) return 0;
  const std::string bag = *parser.get("realsense"), out = *parser.get("out");
#ifndef BATHBENCH_HAVE_ROSBAG
  (void)bag;
  (void)out;
  throw std::runtime_error(
      "import: this bathbench was built without ROS bag support (BATHBENCH_ROSBAG=OFF); install "
      "librosbag-storage-dev libsensor-msgs-dev libstd-msgs-dev libroscpp-core-dev and configure "
      "with -DBATHBENCH_ROSBAG=ON");
#else
  harness::check_out_dir(out, "import");
  const Eigen::Isometry3d T_chair_camera = parser.has("T-chair-camera")
                                               ? rigid_transform(*parser.get("T-chair-camera"))
                                               : Eigen::Isometry3d::Identity();
  RealsenseBagSummary summary;
  const auto sequence = open_realsense_bag(bag, &summary, T_chair_camera);
  harness::InterruptGuard interrupt;
  SequenceWriteOptions options;
  options.stop_requested = [] { return harness::InterruptGuard::requested(); };
  if (!write_sequence(*sequence, out, options)) {
    std::cerr << "import: stopped; nothing written to " << out << "\n";
    return harness::InterruptGuard::exit_code();
  }
  const SequenceInfo& info = sequence->info();
  std::cout << "wrote " << out << ": " << info.frame_count << " frames of " << info.camera.width
            << "x" << info.camera.height << " from " << summary.depth_topic << " ("
            << summary.depth_encoding << ", " << summary.depth_units_m * 1000.0 << " mm per unit, "
            << info.fps << " fps)\n";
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
