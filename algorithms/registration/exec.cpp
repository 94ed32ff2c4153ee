// `exec`: a registration method in any language, run as a command per registration (issue 18
// item 3): `COMMAND... SOURCE.pcd TARGET.pcd INIT.txt OUT.json` in a private temporary folder.
// The protocol is in algorithms/registration/README.md ("exec: your own method").
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "algorithms/registration/exec_answer.hpp"
#include "algorithms/registration/exec_process.hpp"
#include "algorithms/registration/registry.hpp"
#include "algorithms/registration/stopwatch.hpp"
#include "datasets/io/atomic_file.hpp"
#include "datasets/io/cloud_io.hpp"

namespace bathbench {
namespace {

namespace fs = std::filesystem;

struct ExecSettings {
  std::string command;     ///< split by split_command(); the four paths are appended
  double timeout_s = 120;  ///< [s] per call; then the command's process group is killed
  int threads = 1;         ///< handed over as OMP_NUM_THREADS and BATHBENCH_THREADS
};

// A folder of our own under $TMPDIR (or /tmp), removed with everything in it on every way out.
class TempDir {
 public:
  TempDir() {
    const char* base = std::getenv("TMPDIR");
    std::string pattern =
        std::string(base != nullptr && *base != '\0' ? base : "/tmp") + "/bathbench-exec-XXXXXX";
    if (::mkdtemp(pattern.data()) == nullptr) {
      throw std::runtime_error("exec: cannot create a temporary folder from " + pattern);
    }
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

void write_cloud(const std::string& path, const Cloud& cloud) {
  PointTable table;
  table.xyz = cloud.points;
  table.width = static_cast<uint32_t>(cloud.points.size());
  table.sensor_origin = cloud.sensor_origin;
  write_pcd(path, table, PcdEncoding::kBinary);  // binary: the simplest for a reader of one's own
}

std::string matrix_text(const Eigen::Isometry3d& T) {
  std::ostringstream out;
  out << std::setprecision(17);
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) out << T.matrix()(r, c) << (c == 3 ? "\n" : " ");
  }
  return out.str();
}

std::string with_log(const std::string& what, const ProcessRun& run) {
  return run.log_tail.empty() ? what : what + "; its output ends:\n" + run.log_tail;
}

class ExecBackend final : public Backend {
 public:
  ExecBackend() {
    table_.add_text(
        "command", &s_.command, [](const std::string& value) { split_command(value); },
        "the command, split into words like a shell's simple command but without one ('...', "
        "\"...\", \\); run as COMMAND SOURCE.pcd TARGET.pcd INIT.txt OUT.json");
    table_.add("timeout_s", &s_.timeout_s, "s", {0.01, 86400},
               "per call; then the command's process group is killed and the status is timeout");
    table_.add("threads", &s_.threads, "", {1, 256},
               "handed to the command as OMP_NUM_THREADS and BATHBENCH_THREADS");
  }
  std::string name() const override { return "exec"; }
  std::string label() const override { return "External command"; }
  std::string description() const override {
    return "Runs the 'command' setting per registration with the clouds as PCD files, the "
           "guess as 16 numbers and an OUT.json to write (algorithms/registration/README.md). "
           "Its time is its own wall and CPU time; writing and reading the files is the "
           "exchange stage.";
  }
  SettingsTable& settings() override { return table_; }

  RegistrationResult align_impl(const Cloud& source, const Cloud& target,
                                const Eigen::Isometry3d& T_guess) override {
    std::vector<std::string> argv = split_command(s_.command);
    if (argv.empty()) {
      throw std::invalid_argument(
          "exec: setting 'command' is empty (give it with --set "
          "command=... or a variant's \"set\")");
    }
    Stopwatch total;
    Stopwatch watch;
    RegistrationResult result;
    const TempDir dir;
    const std::string out_path = dir.file("out.json");
    write_cloud(dir.file("source.pcd"), source);
    write_cloud(dir.file("target.pcd"), target);
    write_file_atomically(dir.file("init.txt"), matrix_text(T_guess));
    for (const char* name : {"source.pcd", "target.pcd", "init.txt"})
      argv.push_back(dir.file(name));
    argv.push_back(out_path);
    double exchange_s = watch.lap();

    const std::string threads = std::to_string(s_.threads);
    const ProcessRun run =
        run_process(argv, {"OMP_NUM_THREADS=" + threads, "BATHBENCH_THREADS=" + threads},
                    s_.timeout_s, dir.file("command.log"));
    watch.lap();
    result.child_cpu_s = run.cpu_s;
    result.n_source = static_cast<int>(source.points.size());
    result.n_target = static_cast<int>(target.points.size());
    const std::string who = "exec: '" + s_.command + "'";
    if (run.timed_out) {
      result.T_target_source = T_guess;
      std::ostringstream why;
      why << "timeout: still running after " << s_.timeout_s << " s, its process group was killed";
      result.status = why.str();
      result.stages.exchange_s = exchange_s;
      result.stages.total_s = total.seconds();
      return result;
    }
    if (run.signal != 0) {
      throw std::runtime_error(
          with_log(who + " was killed by signal " + std::to_string(run.signal), run));
    }
    if (run.exit_code != 0) {
      throw std::runtime_error(
          with_log(who + " exited with code " + std::to_string(run.exit_code), run));
    }
    if (!fs::exists(out_path)) {
      throw std::runtime_error(with_log(who + " exited 0 but wrote no OUT.json", run));
    }
    const std::string where = who + ": its OUT.json";
    const std::string text = read_file(out_path);
    RegistrationResult answer;
    try {
      answer = read_answer(text, where, run.wall_s);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(with_log(e.what(), run));
    }
    answer.child_cpu_s = result.child_cpu_s;
    answer.n_source = result.n_source;
    answer.n_target = result.n_target;
    result = answer;
    // The guards of backend.cpp judge T (NaN, non-rigid, unchanged guess) after this returns.
    result.stages.exchange_s = exchange_s + watch.lap();
    result.stages.total_s = total.seconds();
    return result;
  }

 private:
  ExecSettings s_;
  SettingsTable table_;
};

}  // namespace

std::unique_ptr<Backend> make_exec_backend() {
  return std::make_unique<ExecBackend>();
}

}  // namespace bathbench
