// Issue 16's repro commands through the built `bathbench` binary: each exits 0 with a result
// (flagged or not) or 2 with a message naming the key or the cloud. `timeout` turns a hang into
// exit 124, so a regression to the old endless loop fails instead of blocking ctest.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "datasets/io/cloud_io.hpp"

namespace bathbench {
namespace {

const std::string kBinary = std::string(BATHBENCH_BINARY_DIR) + "/bin/bathbench";
constexpr int kHangTimeoutS = 120;  // each command takes a few seconds; this is a hang

struct Outcome {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

std::string scratch(const std::string& name) {
  return ::testing::TempDir() + "registration_cli_" + std::to_string(::getpid()) + "_" + name;
}

Outcome run(const std::string& arguments) {
  const std::string log = scratch("log.txt");
  const std::string command = "timeout " + std::to_string(kHangTimeoutS) + " " + kBinary + " " +
                              arguments + " > " + log + " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

// The quarter-resolution sequence (3 frames of tilt at 424 x 240), made once.
class CliRepros : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = scratch("quarter");
    const Outcome made = run("generate --scenario " + std::string(BATHBENCH_SOURCE_DIR) +
                             "/scenarios/postures/tilt.json --set frames=3 --set camera.width=424"
                             " --set camera.height=240 --out " +
                             folder_);
    ASSERT_EQ(made.exit_code, 0) << made.output;
  }
  static std::string frame(int k) { return folder_ + "/frames/00000" + std::to_string(k) + ".pcd"; }
  static std::string pair() { return " --source " + frame(0) + " --target " + frame(2); }
  static std::string folder_;
};
std::string CliRepros::folder_;

TEST_F(CliRepros, FastTrackAndRegionalReturnOnQuarterResolution) {
  for (const std::string backend : {"fast_track", "regional"}) {
    const Outcome o = run("align --backend " + backend + pair());
    EXPECT_EQ(o.exit_code, 0) << backend << ": " << o.output;
    EXPECT_NE(o.output.find("status:"), std::string::npos) << backend << ": " << o.output;
  }
}

TEST_F(CliRepros, SettingsOutOfRangeAreExitTwoNamingTheKey) {
  const std::pair<const char*, const char*> cases[] = {
      {"paper", "sac_samples=0"},         {"3dcs_icp", "sac_samples=0"},
      {"standard_cf", "sac_samples=0"},   {"paper", "sac_k_correspondences=0"},
      {"o3d_p2plane", "normal_max_nn=0"}, {"paper", "threads=-2"},
      {"pcl_ndt", "max_iterations=0"},
  };
  for (const auto& [backend, assignment] : cases) {
    const Outcome o =
        run("align --backend " + std::string(backend) + " --set " + assignment + pair());
    const std::string key = std::string(assignment).substr(0, std::string(assignment).find('='));
    EXPECT_EQ(o.exit_code, 2) << backend << " " << assignment << ": " << o.output;
    EXPECT_NE(o.output.find("'" + key + "'"), std::string::npos) << o.output;
    EXPECT_NE(o.output.find("not in the range"), std::string::npos) << o.output;
  }
}

// The x1000 pair (icp, pcl_gicp said identity with 0.000 mm; o3d_p2plane a 14 deg turn),
// 5,000 copies of one point (pcl_ndt said ok) and a pair 7 km from the origin (fast_track
// segfaulted): exit 2, the message names the files and says what is wrong.
TEST_F(CliRepros, MisscaledOrDegenerateCloudsAreExitTwo) {
  const auto write_moved = [](int k, const std::string& name, float scale, float shift_x) {
    PointTable t = read_pcd(frame(k));
    for (auto& p : t.xyz) p = p * scale + Eigen::Vector3f(shift_x, 0.0f, 0.0f);
    const std::string path = scratch(name);
    write_pcd(path, t);
    return path;
  };
  const std::string mm_pair = " --source " + write_moved(0, "mm0.pcd", 1000.0f, 0.0f) +
                              " --target " + write_moved(2, "mm2.pcd", 1000.0f, 0.0f);
  for (const std::string backend : {"icp", "pcl_gicp", "o3d_p2plane", "fast_track"}) {
    const Outcome o = run("align --backend " + backend + mm_pair);
    EXPECT_EQ(o.exit_code, 2) << backend << ": " << o.output;
    EXPECT_NE(o.output.find("mm0.pcd"), std::string::npos) << o.output;
    EXPECT_NE(o.output.find("units?"), std::string::npos) << o.output;
  }
  const std::string far_pair = " --source " + write_moved(0, "far0.pcd", 1.0f, 7000.0f) +
                               " --target " + write_moved(2, "far2.pcd", 1.0f, 7000.0f);
  for (const std::string backend : {"fast_track", "regional"}) {
    const Outcome o = run("align --backend " + backend + far_pair);
    EXPECT_EQ(o.exit_code, 2) << backend << ": " << o.output;
    EXPECT_NE(o.output.find("from the origin"), std::string::npos) << o.output;
  }
  PointTable same;
  same.xyz.assign(5000, Eigen::Vector3f(0.01f, -0.02f, 0.86f));
  same.width = 5000;
  const std::string same_path = scratch("same.pcd");
  write_pcd(same_path, same);
  const Outcome o = run("align --backend pcl_ndt --source " + same_path + " --target " + same_path);
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("coincide"), std::string::npos) << o.output;
}

}  // namespace
}  // namespace bathbench
