// The built binary on bad --out folders and under SIGTERM / SIGINT (issue 16): exit 2 naming the
// folder before any work; a signalled `generate` leaves nothing, a signalled `run` writes its
// finished runs marked incomplete, which `merge` refuses but with --partial; no staging or
// temporary folder is left. The signal is sent when the child shows progress (a file appears),
// so the test holds no timing threshold; the 60 s wait only catches a hang.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <thread>

#include "datasets/io/atomic_file.hpp"

namespace bathbench {
namespace {

namespace fs = std::filesystem;

const std::string kBinary = std::string(BATHBENCH_BINARY_DIR) + "/bin/bathbench";

fs::path scratch(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("bathbench_cli_out_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// Starts the binary with `args` in the source tree, stdout and stderr to `log`.
pid_t start(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t child = ::fork();
  if (child == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    if (::chdir(BATHBENCH_SOURCE_DIR) != 0) ::_exit(99);
    std::vector<char*> argv{const_cast<char*>(kBinary.c_str())};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(kBinary.c_str(), argv.data());
    ::_exit(98);
  }
  return child;
}

// Waits for the child; -1 when it is still running after 60 s (then it is killed), -2 when a
// signal ended it.
int wait_exit(pid_t child) {
  for (int i = 0; i < 6000; ++i) {
    int status = 0;
    if (::waitpid(child, &status, WNOHANG) == child) {
      return WIFEXITED(status) ? WEXITSTATUS(status) : -2;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  return -1;
}

// Polls until `ready` or the child ends; false if it ended first or 60 s passed.
bool wait_for(pid_t child, const std::function<bool()>& ready) {
  for (int i = 0; i < 6000; ++i) {
    if (ready()) return true;
    if (::waitpid(child, nullptr, WNOHANG) == child) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

// The file's text, "" while it does not exist yet.
std::string text_of(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) ? read_file(p.string()) : std::string();
}

int run_binary(const std::vector<std::string>& args, const fs::path& log) {
  return wait_exit(start(args, log));
}

bool has_entry_starting(const fs::path& dir, const std::string& prefix) {
  if (!fs::is_directory(dir)) return false;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().rfind(prefix, 0) == 0) return true;
  }
  return false;
}

const std::vector<std::string> kSmall = {"--scenario", "scenarios/postures/tilt.json",
                                         "--set",      "camera.width=212",
                                         "--set",      "camera.height=120"};

std::vector<std::string> generate_args(const fs::path& out, int frames) {
  std::vector<std::string> a = {"generate"};
  a.insert(a.end(), kSmall.begin(), kSmall.end());
  a.insert(a.end(), {"--set", "frames=" + std::to_string(frames), "--out", out.string()});
  return a;
}

// Issue 17: the noise model's keys are checked like every scenario key (exit 2, file and key).
TEST(CliOutputs, BadNoiseKeysExitTwoNamingFileAndKeyAndWriteNothing) {
  const fs::path root = scratch("noise_keys");
  const fs::path log = root / "log.txt";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"noise.model=d435", "noise.model: expected \"ideal\" or \"d455\""},
      {"noise.d455.patch_share=0.9", "noise.d455.patch_share: must be in [0, 0.5]"},
      {"noise.d455.bias_d_px=x", "noise.d455.bias_d_px: expected a number"},
  };
  for (const auto& [set, message] : cases) {
    std::vector<std::string> args = generate_args(root / "seq", 2);
    args.insert(args.end() - 2, {"--set", "noise.model=d455", "--set", set});
    if (set.rfind("noise.model=", 0) == 0) args.erase(args.end() - 6, args.end() - 4);
    EXPECT_EQ(run_binary(args, log), 2) << set;
    const std::string said = read_file(log.string());
    EXPECT_NE(said.find("scenarios/postures/tilt.json: " + message), std::string::npos) << said;
    EXPECT_FALSE(fs::exists(root / "seq"));
  }
}

TEST(CliOutputs, OutThatIsAFileIsRefusedBeforeAnyWork) {
  const fs::path root = scratch("file");
  const fs::path file = root / "taken";
  write_file_atomically(file.string(), "keep me");
  const fs::path log = root / "log.txt";
  const std::vector<std::vector<std::string>> commands = {
      {"run", "--suite", "scenarios/suites/smoke.json", "--out", file.string()},
      {"plan", "--scenario", "scenarios/postures/tilt.json", "--backend", "icp", "--out",
       file.string()},
      generate_args(file, 3),
      {"merge", (root / "a.json").string(), "--out", file.string()},
  };
  for (const auto& args : commands) {
    EXPECT_EQ(run_binary(args, log), 2) << args[0];
    const std::string said = read_file(log.string());
    EXPECT_NE(said.find(args[0] + ": --out " + file.string() + ": exists and is not a folder"),
              std::string::npos)
        << said;
    EXPECT_EQ(read_file(file.string()), "keep me");
  }
}

TEST(CliOutputs, SignalledGenerateLeavesNothing) {
  for (const int sig : {SIGTERM, SIGINT}) {
    const fs::path root = scratch("generate_" + std::to_string(sig));
    const fs::path out = root / "seq";
    const pid_t child = start(generate_args(out, 400), root / "log.txt");
    const fs::path first_frame =
        root / ("seq.tmp." + std::to_string(child)) / "frames" / "000000.pcd";
    ASSERT_TRUE(wait_for(child, [&] { return fs::exists(first_frame); }))
        << text_of(root / "log.txt");
    ::kill(child, sig);
    EXPECT_EQ(wait_exit(child), 128 + sig) << text_of(root / "log.txt");
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(has_entry_starting(root, "seq.")) << "a temporary was left";
  }
}

// Issue 18: generate writes the skin markers (not with --no-landmarks), and a bad landmarks.json
// stops `run` before any work: exit 2 naming the file and the key, no --out.
TEST(CliOutputs, GenerateWritesLandmarksAndABadFileStopsRun) {
  const fs::path root = scratch("landmarks");
  ASSERT_EQ(run_binary(generate_args(root / "seq", 2), root / "gen.txt"), 0)
      << read_file((root / "gen.txt").string());
  const nlohmann::json marks =
      nlohmann::json::parse(read_file((root / "seq" / "landmarks.json").string()));
  EXPECT_EQ(marks.at("format"), "bathbench.landmarks/1");
  ASSERT_EQ(marks.at("frames").size(), 2u);
  EXPECT_EQ(marks.at("frames")[1].at("points").size(), 5u);
  std::vector<std::string> plain = generate_args(root / "plain", 2);
  plain.push_back("--no-landmarks");
  ASSERT_EQ(run_binary(plain, root / "gen.txt"), 0);
  EXPECT_FALSE(fs::exists(root / "plain" / "landmarks.json"));

  write_file_atomically((root / "suite.json").string(),
                        R"({"format": "bathbench.suite/1", "name": "marks", "repeats": 1,
                            "warmup": 0, "variants": ["icp"], "protocols": ["pair"],
                            "baselines": [], "sequences": [{"folder": "seq"}]})");
  write_file_atomically((root / "seq" / "landmarks.json").string(),
                        R"({"format": "bathbench.landmarks/1", "unit": "mm", "frames": [
                            {"frame": 2, "points": {"a": [0, 0, 900]}}]})");
  const fs::path log = root / "log.txt";
  EXPECT_EQ(run_binary({"run", "--suite", (root / "suite.json").string(), "--out",
                        (root / "out").string()},
                       log),
            2);
  EXPECT_NE(text_of(log).find("seq/landmarks.json: frames[0].frame: 2 is not a frame of the "
                              "sequence (0..1)"),
            std::string::npos)
      << text_of(log);
  EXPECT_FALSE(fs::exists(root / "out"));
}

TEST(CliOutputs, SigtermedRunWritesTheFinishedRunsMarkedIncomplete) {
  const fs::path root = scratch("run");
  ASSERT_EQ(run_binary(generate_args(root / "seq", 2), root / "gen.txt"), 0)
      << read_file((root / "gen.txt").string());
  // Many timed repeats of one cell: the run is far from done when the first one is.
  write_file_atomically((root / "suite.json").string(),
                        R"({"format": "bathbench.suite/1", "name": "sigterm", "repeats": 100000,
                            "warmup": 0, "variants": ["icp"], "protocols": ["pair"],
                            "baselines": [], "sequences": [{"folder": "seq"}]})");
  const fs::path out = root / "out";
  fs::create_directories(out / "images");
  write_file_atomically((out / "images" / "stale.png").string(), "an earlier run's figure");
  const fs::path log = root / "log.txt";
  const pid_t child =
      start({"run", "--suite", (root / "suite.json").string(), "--out", out.string()}, log);
  ASSERT_TRUE(wait_for(child, [&] { return text_of(log).find("] 2/100000") != std::string::npos; }))
      << text_of(log);
  ::kill(child, SIGTERM);
  EXPECT_EQ(wait_exit(child), 143) << text_of(log);
  const nlohmann::json results = nlohmann::json::parse(read_file((out / "results.json").string()));
  EXPECT_EQ(results["meta"]["complete"], false);
  EXPECT_GE(results["runs"].size(), 2u);
  EXPECT_LT(results["runs"].size(), 100000u);
  EXPECT_TRUE(fs::exists(out / "table1_runtime.md"));
  EXPECT_TRUE(fs::exists(out / "report.html"));
  EXPECT_FALSE(fs::exists(out / "images" / "stale.png"));
  EXPECT_FALSE(has_entry_starting(out, ".bathbench-staging."));

  // merge names the unfinished shard and writes nothing (issue 20); --partial merges it.
  const std::string part = (out / "results.json").string();
  const fs::path merged = root / "merged";
  EXPECT_EQ(run_binary({"merge", part, "--out", merged.string()}, log), 2) << text_of(log);
  EXPECT_NE(text_of(log).find("stopped before their end (meta.complete false): 1/1 (" + part),
            std::string::npos)
      << text_of(log);
  EXPECT_FALSE(fs::exists(merged));
  EXPECT_EQ(run_binary({"merge", part, "--partial", "--out", merged.string()}, log), 0)
      << text_of(log);
  const nlohmann::json partial =
      nlohmann::json::parse(read_file((merged / "results.json").string()));
  EXPECT_EQ(partial["meta"]["complete"], false);
  EXPECT_EQ(partial["meta"]["incomplete_shards"].size(), 1u);
  EXPECT_EQ(partial["runs"].size(), results["runs"].size());
}

}  // namespace
}  // namespace bathbench
