#include "bench/harness/meta.hpp"

#include <unistd.h>

#include <array>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <thread>

#include "bench/harness/build_info.hpp"

namespace bathbench::harness {
namespace {

// First line of a shell command's stdout, "" when it fails.
std::string command_output(const std::string& command) {
  std::FILE* pipe = ::popen((command + " 2>/dev/null").c_str(), "r");
  if (pipe == nullptr) return "";
  std::array<char, 512> buffer{};
  std::string out;
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) out += buffer.data();
  const int status = ::pclose(pipe);
  if (status != 0) return "";
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  }
  return "unknown";
}

// The node a shard ran on (Slurm spreads an array over many): timings compare within one.
std::string host_name() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  ::gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

}  // namespace

GitState probe_git(const std::string& source_dir) {
  // `git status` refreshes the index and writes it back under .git/index.lock unless told not
  // to; a benchmark must not write into the tree it measures.
  const std::string git = "git --no-optional-locks -C '" + source_dir + "' ";
  GitState state;
  state.revision = command_output(git + "rev-parse HEAD");
  if (!state.revision.empty()) {
    state.dirty = !command_output(git + "status --porcelain --untracked-files=no").empty();
  }
  return state;
}

nlohmann::json collect_meta(const MetaInput& in) {
  const GitState git = probe_git(BATHBENCH_BUILD_SOURCE_DIR);
  std::string revision = git.revision;
  std::string revision_source = "run time";
  nlohmann::json dirty = git.dirty;
  if (revision.empty()) {
    revision = BATHBENCH_BUILD_GIT_REVISION;
    revision_source = "configure time";
    dirty = nullptr;  // unknown outside a work tree
  }
  return {
      {"tool", std::string("bathbench ") + BATHBENCH_BUILD_VERSION},
      {"git_revision", revision},
      {"git_revision_from", revision_source},
      {"git_revision_built", BATHBENCH_BUILD_GIT_REVISION},  // configure time, for a stale binary
      {"git_dirty", dirty},
      {"compiler", BATHBENCH_BUILD_COMPILER},
      {"cxx_flags", BATHBENCH_BUILD_FLAGS},
      {"build_type", BATHBENCH_BUILD_TYPE},
      {"threads", in.threads},
      {"host", host_name()},
      {"cpu_model", cpu_model()},
      {"hardware_threads", std::thread::hardware_concurrency()},
      {"date", utc_now()},
      {"suite", {{"file", in.suite_file}, {"name", in.suite_name}, {"content", in.suite_content}}},
      {"command_line", in.command_line},
      {"repeats", in.repeats},
      {"warmup", in.warmup},
      {"shard", in.shard},
      {"matrix", {{"cells", in.cells_total}, {"cells_in_shard", in.cells_in_shard}}},
      {"calibration", in.calibration},
  };
}

bool is_time_field(const std::string& key) {
  return key == "date" || key == "runtime_s" || key == "cpu_s" || key == "stages_s" ||
         key == "latency_median_s" || key == "latency_p95_s" || key == "frame_latency_s" ||
         key == "registration_median_s" || key == "frame_registration_s" || key == "calibration" ||
         key == "latency_p99_s" || key == "latency_max_s" || key == "latency_wall_median_s" ||
         key == "frame_cpu_s";
}

}  // namespace bathbench::harness
