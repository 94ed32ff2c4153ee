// Issue 18 item 3: the `exec` backend. The worked Python example (examples/python_open3d) aligns
// a moved back patch where the identity does not; every way a command can fail or lie (missing,
// not executable, exit 1, past its timeout, no/empty/garbage OUT.json, NaN, a non-rigid T
// claimed "ok", stages longer than its run) is a clear error or a flagged status, never a crash
// or a hang; the temporary files are gone afterwards.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "algorithms/registration/exec_process.hpp"
#include "algorithms/registration/registry.hpp"
#include "datasets/patch/back_patch.hpp"

namespace bathbench {
namespace {

namespace fs = std::filesystem;

// What every call must finish well within (the slowest, the Python example, takes ~2 s).
constexpr double kHangS = 60.0;

// A folder of this test's own; TMPDIR points into it so that the backend's temporary folders
// can be counted.
class Exec : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::path(::testing::TempDir()) / ("exec_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "tmp");
    ::setenv("TMPDIR", (root_ / "tmp").c_str(), 1);
  }
  void TearDown() override {
    EXPECT_TRUE(fs::is_empty(root_ / "tmp")) << "a temporary folder was left behind";
    ::unsetenv("TMPDIR");
    fs::remove_all(root_);
  }
  // An executable sh script; `body` follows "#!/bin/sh", with $4 the OUT.json path.
  std::string script(const std::string& name, const std::string& body, bool executable = true) {
    const fs::path path = root_ / name;
    std::ofstream(path) << "#!/bin/sh\n" << body << "\n";
    ::chmod(path.c_str(), executable ? 0755 : 0644);
    return path.string();
  }
  std::unique_ptr<Backend> backend(const std::string& command, double timeout_s = kHangS) {
    auto b = make_backend("exec");
    b->settings().set("command", command);
    b->settings().set("timeout_s", std::to_string(timeout_s));
    return b;
  }
  // Runs align() and returns what it threw ("" when it returned), timing the call.
  std::string error_of(Backend& b, RegistrationResult* result = nullptr) {
    const auto start = std::chrono::steady_clock::now();
    std::string what;
    try {
      const RegistrationResult r = b.align(source_, target_, Eigen::Isometry3d::Identity());
      if (result != nullptr) *result = r;
    } catch (const std::exception& e) {
      what = e.what();
      if (what.empty()) what = "(empty message)";
    }
    seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds_, kHangS) << "a hang";
    return what;
  }

  static Cloud patch(std::uint64_t seed, const Eigen::Isometry3d& T) {
    BackPatchSettings settings;
    settings.points = 8000;
    Cloud cloud;
    cloud.points = sample_back_patch(settings, seed, T);
    return cloud;
  }
  // The true motion: 6 mm and 1.7 degrees about an oblique axis, the size of a track step.
  static Eigen::Isometry3d motion() {
    return Eigen::Translation3d(0.004, -0.003, 0.003) *
           Eigen::AngleAxisd(0.03, Eigen::Vector3d(0.3, 1.0, 0.2).normalized());
  }
  // RMSE [m] over the source points between where T and the true motion put them.
  double truth_rmse_m(const Eigen::Isometry3d& T) const {
    double sum = 0.0;
    for (const auto& p : source_.points) {
      sum += (T * p.cast<double>() - motion() * p.cast<double>()).squaredNorm();
    }
    return std::sqrt(sum / double(source_.points.size()));
  }

  fs::path root_;
  Cloud source_ = patch(1, Eigen::Isometry3d::Identity());
  Cloud target_ = patch(2, motion());  // other samples of the moved surface
  double seconds_ = 0.0;
};

// A command writing `json` (single-quoted inside the script) to OUT.json and exiting 0.
std::string writes(const std::string& json) {
  return "printf '%s' '" + json + "' > \"$4\"";
}

TEST(SplitCommand, SplitsLikeAShellWithoutOne) {
  using V = std::vector<std::string>;
  EXPECT_EQ(split_command("python3  a.py --x 1"), (V{"python3", "a.py", "--x", "1"}));
  EXPECT_EQ(split_command("'/my dir/run' \"a b\" c\\ d"), (V{"/my dir/run", "a b", "c d"}));
  EXPECT_EQ(split_command("say \"q\\\"uote\" '$HOME' *"), (V{"say", "q\"uote", "$HOME", "*"}));
  EXPECT_EQ(split_command("a''b \"\""), (V{"ab", ""}));
  EXPECT_TRUE(split_command("   ").empty());
  EXPECT_THROW(split_command("run 'open"), std::invalid_argument);
  EXPECT_THROW(split_command("run \"open"), std::invalid_argument);
  EXPECT_THROW(split_command("run \\"), std::invalid_argument);
}

TEST_F(Exec, TheCommandSettingIsCheckedWhenSet) {
  auto b = make_backend("exec");
  try {
    b->settings().set("command", "run 'open");
    FAIL() << "accepted an unclosed quote";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("setting 'command'"), std::string::npos) << e.what();
  }
  EXPECT_NE(error_of(*b).find("setting 'command' is empty"), std::string::npos);
}

TEST_F(Exec, ThePythonOpen3dExampleAlignsWhereTheIdentityDoesNot) {
  // 1 mm: the patch's noise is 1 mm per point and 8,000 points average it out; the identity is
  // ~20 mm off (0.03 rad at 0.86 m), a wrong or unmoved answer far more than 1 mm.
  constexpr double kBoundM = 0.001;
  ASSERT_GT(truth_rmse_m(Eigen::Isometry3d::Identity()), 10 * kBoundM);
  ASSERT_STRNE(BATHBENCH_PYTHON_OPEN3D, "")
      << "no python3 that imports open3d was found when CMake ran (scripts/setup.sh installs "
         "Debian's python3-open3d)";
  auto b = backend(std::string(BATHBENCH_PYTHON_OPEN3D) + " " + BATHBENCH_SOURCE_DIR +
                   "/examples/python_open3d/p2plane_icp.py");
  RegistrationResult r;
  ASSERT_EQ(error_of(*b, &r), "");
  EXPECT_EQ(r.status, "ok");
  EXPECT_TRUE(r.converged);
  EXPECT_LT(truth_rmse_m(r.T_target_source), kBoundM);
  EXPECT_GT(r.stages.fine_s, 0.0);
  EXPECT_GT(r.stages.exchange_s, 0.0);
  EXPECT_GT(r.child_cpu_s, 0.0);  // the child's CPU (wait4), which the process clock misses
  EXPECT_LE(r.stages.downsample_s + r.stages.normals_s + r.stages.fine_s + r.stages.exchange_s,
            r.stages.total_s);
}

TEST_F(Exec, AnAnswerThatIsTheGuessBackFailsTheSameBound) {
  // The same check as above, on a command that echoes INIT.txt: it must not pass.
  auto b = backend(script("echo.sh",
                          "{ printf '{\"status\":\"ok\",\"T_target_source\":['; "
                          "tr -s ' \\n' ',,' < \"$3\" | sed 's/,$//'; printf ']}'; } > \"$4\""));
  RegistrationResult r;
  ASSERT_EQ(error_of(*b, &r), "");
  EXPECT_GT(truth_rmse_m(r.T_target_source), 0.001);
  EXPECT_TRUE(r.T_target_source.isApprox(Eigen::Isometry3d::Identity()));
}

TEST_F(Exec, AMissingCommandIsNamed) {
  auto b = backend("bathbench-no-such-command --x");
  EXPECT_NE(error_of(*b).find("command 'bathbench-no-such-command' not found in PATH"),
            std::string::npos);
  auto c = backend((root_ / "nope.sh").string());
  EXPECT_NE(error_of(*c).find("not found"), std::string::npos);
}

TEST_F(Exec, ANonExecutableFileIsNamed) {
  auto b = backend(script("plain.sh", writes("{}"), false));
  EXPECT_NE(error_of(*b).find("is not executable"), std::string::npos);
}

TEST_F(Exec, ANonZeroExitShowsItsCodeAndOutput) {
  auto b = backend(script("fail.sh", "echo 'cannot read the clouds' >&2; exit 1"));
  const std::string what = error_of(*b);
  EXPECT_NE(what.find("exited with code 1"), std::string::npos) << what;
  EXPECT_NE(what.find("cannot read the clouds"), std::string::npos) << what;
}

TEST_F(Exec, ATimeoutKillsTheWholeProcessGroup) {
  // The script starts a grandchild that would outlive it, records its pid, then sleeps.
  const std::string pid_file = (root_ / "grandchild.pid").string();
  auto b = backend(script("slow.sh", "sleep 300 & echo $! > " + pid_file + "; sleep 300"), 0.5);
  RegistrationResult r;
  ASSERT_EQ(error_of(*b, &r), "");
  EXPECT_EQ(r.status.rfind("timeout", 0), 0u) << r.status;
  EXPECT_FALSE(r.converged);
  EXPECT_TRUE(r.T_target_source.isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_LT(seconds_, 30.0) << "the timeout did not stop the call";
  pid_t grandchild = 0;
  std::ifstream(pid_file) >> grandchild;
  ASSERT_GT(grandchild, 0);
  // Gone, or a zombie waiting for init: killed either way. SIGKILL reaches another process
  // asynchronously, so it may take a moment to die; 10 s of "R" or "S" is a survivor.
  std::string state;
  for (int k = 0; k < 1000; ++k) {
    state.clear();
    std::ifstream stat("/proc/" + std::to_string(grandchild) + "/stat");
    std::string pid, comm;
    if (!(stat >> pid >> comm >> state) || state == "Z") break;
    ::usleep(10000);
  }
  EXPECT_TRUE(state.empty() || state == "Z") << "the grandchild still runs (" << state << ")";
}

TEST_F(Exec, AMissingEmptyOrGarbledAnswerIsAnError) {
  auto none = backend(script("none.sh", "exit 0"));
  EXPECT_NE(error_of(*none).find("wrote no OUT.json"), std::string::npos);
  auto empty = backend(script("empty.sh", ": > \"$4\""));
  EXPECT_NE(error_of(*empty).find("OUT.json is empty"), std::string::npos);
  auto garbage = backend(script("garbage.sh", "echo 'hello, world' > \"$4\""));
  EXPECT_NE(error_of(*garbage).find("is not valid JSON"), std::string::npos);
  auto short_t = backend(script("short.sh", writes(R"({"status":"ok","T_target_source":[1,0]})")));
  EXPECT_NE(error_of(*short_t).find("array of 16 numbers"), std::string::npos);
  auto no_status = backend(
      script("nostatus.sh", writes(R"({"T_target_source":[1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1]})")));
  EXPECT_NE(error_of(*no_status).find("\"status\" must be a string"), std::string::npos);
  auto text_entry = backend(
      script("text.sh",
             writes(R"({"status":"ok","T_target_source":[1,0,0,0,0,1,0,0,0,0,1,0,0,0,"x",1]})")));
  EXPECT_NE(error_of(*text_entry).find("T_target_source[14] is not a number"), std::string::npos);
}

TEST_F(Exec, ANaNTransformIsFlaggedAndTheGuessKept) {
  // Python's json.dump writes NaN, which is not JSON; it is read as a non-finite entry.
  auto b = backend(
      script("nan.sh",
             writes(R"({"status":"ok","T_target_source":[NaN,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1]})")));
  RegistrationResult r;
  ASSERT_EQ(error_of(*b, &r), "");
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.status.find("non-finite transform"), std::string::npos) << r.status;
  EXPECT_TRUE(r.T_target_source.isApprox(Eigen::Isometry3d::Identity()));
}

TEST_F(Exec, ANonRigidTransformClaimedOkIsFlagged) {
  auto b = backend(
      script("scaled.sh",
             writes(R"({"status":"ok","T_target_source":[2,0,0,0,0,2,0,0,0,0,2,0,0,0,0,1]})")));
  RegistrationResult r;
  ASSERT_EQ(error_of(*b, &r), "");
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.status.find("non-rigid transform"), std::string::npos) << r.status;
}

TEST_F(Exec, AFailureStatusIsKeptAndNotConverged) {
  auto b = backend(script(
      "diverged.sh",
      writes(R"({"status":"diverged","T_target_source":[1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1]})")));
  RegistrationResult r;
  ASSERT_EQ(error_of(*b, &r), "");
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.status.rfind("command: diverged", 0), 0u) << r.status;
}

TEST_F(Exec, StagesLongerThanTheCommandsOwnRunAreALie) {
  auto b = backend(script(
      "liar.sh", writes(R"({"status":"ok","T_target_source":[1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1],)"
                        R"("stages_s":{"fine":1000}})")));
  EXPECT_NE(error_of(*b).find("more than the command's own wall time"), std::string::npos);
}

}  // namespace
}  // namespace bathbench
