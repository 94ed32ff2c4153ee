// `exec`: a registration method in any language, run as a command per registration (issue 18
// item 3): `COMMAND... SOURCE.pcd TARGET.pcd INIT.txt OUT.json` in a private temporary folder.
// The protocol is in algorithms/registration/README.md ("exec: your own method").
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "algorithms/registration/exec_process.hpp"
#include "algorithms/registration/registry.hpp"
#include "algorithms/registration/stopwatch.hpp"
#include "datasets/io/atomic_file.hpp"
#include "datasets/io/cloud_io.hpp"

namespace bathbench {
namespace {

using nlohmann::json;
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

// JSON has no NaN; Python's json.dump writes NaN / Infinity anyway. They become null, which the
// transform reader turns into NaN for the output guard to flag (a NaN answer is a result, not a
// broken file).
json parse_answer(const std::string& text, const std::string& where) {
  try {
    return json::parse(text);
  } catch (const json::parse_error&) {
  }
  static const std::regex non_finite(R"((-?Infinity|NaN)(?=\s*[,\]}]))");
  try {
    return json::parse(std::regex_replace(text, non_finite, "null"));
  } catch (const json::parse_error& e) {
    throw std::runtime_error(where + " is not valid JSON (" + e.what() + ")");
  }
}

Eigen::Isometry3d transform_of(const json& answer, const std::string& where) {
  const json* T = answer.contains("T_target_source") ? &answer["T_target_source"] : nullptr;
  if (T == nullptr || !T->is_array() || T->size() != 16) {
    throw std::runtime_error(where +
                             ": \"T_target_source\" must be an array of 16 numbers "
                             "(4x4, row-major)");
  }
  Eigen::Isometry3d out;
  for (int k = 0; k < 16; ++k) {
    const json& v = (*T)[k];
    if (!v.is_number() && !v.is_null()) {
      throw std::runtime_error(where + ": T_target_source[" + std::to_string(k) +
                               "] is not a number");
    }
    out.matrix()(k / 4, k % 4) = v.is_null() ? std::nan("") : v.get<double>();
  }
  return out;
}

// The command's named stages (the StageTimes names, with or without "_s"); its other keys are
// kept out of the record rather than guessed at.
void read_stages(const json& answer, const std::string& where, double command_wall_s,
                 StageTimes& stages) {
  if (!answer.contains("stages_s")) return;
  const json& in = answer["stages_s"];
  if (!in.is_object()) throw std::runtime_error(where + ": \"stages_s\" must be an object");
  const std::vector<std::pair<std::string, double StageTimes::*>> names = {
      {"downsample", &StageTimes::downsample_s}, {"normals", &StageTimes::normals_s},
      {"keypoints", &StageTimes::keypoints_s},   {"features", &StageTimes::features_s},
      {"coarse", &StageTimes::coarse_s},         {"fine", &StageTimes::fine_s}};
  double sum = 0.0;
  for (const auto& [key, value] : in.items()) {
    if (!value.is_number() || !std::isfinite(value.get<double>()) || value.get<double>() < 0) {
      throw std::runtime_error(where + ": stages_s." + key + " is not a time >= 0");
    }
    for (const auto& [name, field] : names) {
      if (key == name || key == name + "_s") {
        stages.*field = value.get<double>();
        sum += value.get<double>();
      }
    }
  }
  // Stages measured inside the command fit in its wall time as bathbench measured it.
  if (sum > command_wall_s) {
    throw std::runtime_error(where + ": the stages add up to " + std::to_string(sum) +
                             " s, more than the command's own wall time of " +
                             std::to_string(command_wall_s) + " s");
  }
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
      result.status = "timeout: still running after " + std::to_string(s_.timeout_s) +
                      " s, its process group was killed";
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
    if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
      throw std::runtime_error(with_log(where + " is empty", run));
    }
    const json answer = parse_answer(text, where);
    if (!answer.is_object()) throw std::runtime_error(where + " is not a JSON object");
    if (!answer.contains("status") || !answer["status"].is_string()) {
      throw std::runtime_error(where + ": \"status\" must be a string (\"ok\" or what failed)");
    }
    result.T_target_source = transform_of(answer, where);
    result.status = answer["status"].get<std::string>();
    result.converged = result.status == "ok";
    if (!result.converged) result.status = "command: " + result.status;
    if (answer.contains("fitness_m")) {
      if (!answer["fitness_m"].is_number()) throw std::runtime_error(where + ": bad fitness_m");
      result.fitness_m = answer["fitness_m"].get<double>();
    }
    if (answer.contains("iterations")) {
      if (!answer["iterations"].is_number_integer()) {
        throw std::runtime_error(where + ": \"iterations\" is not an integer");
      }
      result.iterations = answer["iterations"].get<int>();
    }
    read_stages(answer, where, run.wall_s, result.stages);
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
