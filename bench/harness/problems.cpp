#include "bench/harness/problems.hpp"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "algorithms/registration/exec_answer.hpp"
#include "algorithms/registration/guards.hpp"
#include "bench/harness/protocols.hpp"
#include "datasets/io/atomic_file.hpp"
#include "datasets/io/cloud_io.hpp"

namespace bathbench::harness {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr const char* kFormat = "bathbench.problems/1";

// "000_tilt_s1": the sequence's place in the suite, then its label in file-name characters.
std::string problem_id(std::size_t index, const std::string& label) {
  std::ostringstream id;
  id << std::setw(3) << std::setfill('0') << index << "_";
  for (char c : label) id << (std::isalnum(static_cast<unsigned char>(c)) ? c : '_');
  return id.str();
}

void write_points(const std::string& path, const Points& points) {
  PointTable table;
  table.xyz = points;
  table.width = static_cast<uint32_t>(points.size());
  write_pcd(path, table, PcdEncoding::kBinary);
}

Points read_points(const std::string& path) {
  Points out;
  for (const auto& p : read_pcd(path).xyz) {
    if (p.allFinite()) out.push_back(p);
  }
  return out;
}

json matrix_json(const Eigen::Isometry3d& T) {
  return transform_json(T);
}

Eigen::Isometry3d matrix_of(const json& values, const std::string& where) {
  if (!values.is_array() || values.size() != 16) {
    throw std::runtime_error(where + ": expected 16 numbers (4x4, row-major)");
  }
  Eigen::Isometry3d T;
  for (int k = 0; k < 16; ++k) {
    if (!values[k].is_number()) throw std::runtime_error(where + ": not a number");
    T.matrix()(k / 4, k % 4) = values[k].get<double>();
  }
  return T;
}

Eigen::Isometry3d read_init(const std::string& path) {
  std::istringstream in(read_file(path));
  json values = json::array();
  double v = 0.0;
  while (in >> v) values.push_back(v);
  if (!in.eof()) throw std::runtime_error(path + ": not a list of numbers");
  return matrix_of(values, path);
}

json read_json(const std::string& path) {
  try {
    return json::parse(read_file(path));
  } catch (const json::parse_error& e) {
    throw std::runtime_error(path + ": not valid JSON (" + std::string(e.what()) + ")");
  }
}

}  // namespace

json export_problems(const Suite& suite, const SequenceOpener& open, const std::string& dir) {
  json index = {{"format", kFormat},
                {"suite", suite.name},
                {"suite_file", suite.file},
                {"protocol", "pair"},
                {"problems", json::array()}};
  for (std::size_t s = 0; s < suite.sequences.size(); ++s) {
    const SequenceSpec& spec = suite.sequences[s];
    const auto sequence = open(spec);
    const SequenceInfo& info = sequence->info();
    if (info.frame_count < 2) {
      throw std::invalid_argument("sequence '" + info.name + "' has " +
                                  std::to_string(info.frame_count) +
                                  " frame(s); a pair problem needs 2");
    }
    // The pair protocol's problem (protocols.cpp, run_pair): the first frame onto the last.
    const int i = 0, j = info.frame_count - 1;
    const std::string id = problem_id(s, spec.label());
    const PointTable source_frame = sequence->frame(i);
    const PointTable target_frame = sequence->frame(j);
    const Cloud source = input_cloud(source_frame), target = input_cloud(target_frame);
    const fs::path problem = fs::path(dir) / "problems" / id;
    const fs::path truth = fs::path(dir) / "truth" / id;
    fs::create_directories(problem);
    fs::create_directories(truth);
    write_points((problem / "source.pcd").string(), source.points);
    write_points((problem / "target.pcd").string(), target.points);
    write_file_atomically((problem / "init.txt").string(), "1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n");
    // What the score recomputes the ground truth from, exactly as truth_between() does.
    const bool has_truth = info.has_meshes && source_frame.has_ground_truth();
    if (has_truth) {
      write_pcd((truth / "source_frame.pcd").string(), source_frame, PcdEncoding::kBinary);
      write_ply_mesh((truth / "source_mesh.ply").string(), sequence->mesh(i));
      write_ply_mesh((truth / "target_mesh.ply").string(), sequence->mesh(j));
    }
    const json truth_json = {{"format", kFormat},
                             {"id", id},
                             {"ground_truth", has_truth},
                             {"T_chair_camera", matrix_json(info.T_chair_camera)}};
    write_file_atomically((truth / "truth.json").string(), truth_json.dump(2) + "\n");
    index["problems"].push_back(
        {{"id", id},
         {"sequence", spec.to_json()},
         {"source_frame", i},
         {"target_frame", j},
         {"inputs", source_frame.has_ground_truth() ? "back_points" : "all_points"},
         {"n_source_points", source.points.size()},
         {"n_target_points", target.points.size()},
         {"ground_truth", has_truth},
         {"answer", id + ".json"}});
  }
  write_file_atomically((fs::path(dir) / "index.json").string(), index.dump(2) + "\n");
  return index;
}

json score_answers(const std::string& problems_dir, const std::string& answers_dir) {
  const std::string index_path = (fs::path(problems_dir) / "index.json").string();
  if (!fs::exists(index_path)) {
    throw std::runtime_error(problems_dir +
                             ": no index.json (write the problems with `bathbench "
                             "export --suite FILE --out " +
                             problems_dir + "`)");
  }
  if (!fs::is_directory(answers_dir)) {
    throw std::runtime_error(answers_dir + ": not a folder of answers");
  }
  const json index = read_json(index_path);
  if (!index.is_object() || index.value("format", "") != kFormat || !index.contains("problems") ||
      !index["problems"].is_array()) {
    throw std::runtime_error(index_path + ": not a " + std::string(kFormat) + " index");
  }
  json records = json::array();
  json missing = json::array(), invalid = json::array();
  int successful = 0;
  for (const json& entry : index["problems"]) {
    const std::string id = entry.value("id", "");
    if (id.empty() || id.find('/') != std::string::npos || id.find("..") != std::string::npos) {
      throw std::runtime_error(index_path + ": a problem has no usable id");
    }
    const fs::path problem = fs::path(problems_dir) / "problems" / id;
    const fs::path truth_dir = fs::path(problems_dir) / "truth" / id;
    const Points source = read_points((problem / "source.pcd").string());
    const Points target = read_points((problem / "target.pcd").string());
    const Eigen::Isometry3d init = read_init((problem / "init.txt").string());
    const json truth_json = read_json((truth_dir / "truth.json").string());
    const Eigen::Isometry3d T_chair_camera =
        matrix_of(truth_json.value("T_chair_camera", json()), (truth_dir / "truth.json").string());
    Correspondences truth;
    if (truth_json.value("ground_truth", false)) {
      truth = ground_truth_correspondences(read_pcd((truth_dir / "source_frame.pcd").string()),
                                           read_ply_mesh((truth_dir / "source_mesh.ply").string()),
                                           read_ply_mesh((truth_dir / "target_mesh.ply").string()));
    }

    json record = {{"id", id},
                   {"sequence", entry.value("sequence", json())},
                   {"source_frame", entry.value("source_frame", 0)},
                   {"target_frame", entry.value("target_frame", 0)},
                   {"n_source_points", source.size()},
                   {"n_target_points", target.size()}};
    const std::string answer_path = (fs::path(answers_dir) / (id + ".json")).string();
    RegistrationResult result;
    std::string failure;
    if (!fs::exists(answer_path)) {
      failure = "missing answer: " + answer_path;
      missing.push_back(id);
    } else {
      try {
        result = read_answer(read_file(answer_path), answer_path,
                             std::numeric_limits<double>::infinity());
        // The output guard every backend's answer passes (NaN, non-rigid, unchanged guess).
        Cloud s, t;
        s.points = source;
        t.points = target;
        check_output(result, init, check_input(s, "source"), check_input(t, "target"));
      } catch (const std::exception& e) {
        failure = std::string("invalid answer: ") + e.what();
        invalid.push_back(id);
      }
    }
    if (!failure.empty()) {
      record["status"] = failure;
      record["converged"] = false;
      record["success"] = false;
      record["T_target_source"] = nullptr;
      // No truth and no clouds: every metric NaN, written as null (as put_failure does).
      put_metrics(record, evaluate_pair({}, init, T_chair_camera, {}, {}));
      record["n_points"] = truth.size();
    } else {
      record["status"] = result.status;
      record["converged"] = result.converged;
      record["success"] = result.status == "ok";
      record["T_target_source"] = transform_json(result.T_target_source);
      record["iterations"] = result.iterations;
      put_metrics(record,
                  evaluate_pair(truth, result.T_target_source, T_chair_camera, source, target));
      successful += result.status == "ok" ? 1 : 0;
    }
    records.push_back(record);
  }
  const int n = static_cast<int>(records.size());
  return {{"format", "bathbench.scores/1"},
          {"problems", problems_dir},
          {"answers", answers_dir},
          {"suite", index.value("suite", "")},
          {"records", records},
          {"summary",
           {{"problems", n},
            {"answered", n - static_cast<int>(missing.size())},
            {"successful", successful},
            {"missing", missing},
            {"invalid", invalid}}}};
}

std::string scores_table(const json& scores) {
  const auto cell = [](const json& record, const char* key) {
    const json& v = record.value(key, json());
    if (!v.is_number()) return std::string("-");
    std::ostringstream out;
    out << std::fixed << std::setprecision(2) << v.get<double>();
    return out.str();
  };
  std::ostringstream out;
  out << "| problem | status | GT RMSE [mm] | floor [mm] | NN RMSE [mm] | NN RMSE 10 mm voxels "
         "[mm] "
         "|\n|---|---|---|---|---|---|\n";
  for (const json& r : scores.at("records")) {
    out << "| " << r.value("id", "") << " | " << r.value("status", "") << " | "
        << cell(r, "rmse_mm") << " | " << cell(r, "floor_rmse_mm") << " | " << cell(r, "nn_rmse_mm")
        << " | " << cell(r, "nn_voxel_rmse_mm") << " |\n";
  }
  const json& s = scores.at("summary");
  out << "\n"
      << s.at("successful").get<int>() << " of " << s.at("problems").get<int>()
      << " successful (status ok); " << s.at("missing").size() << " missing, "
      << s.at("invalid").size() << " invalid\n";
  return out.str();
}

}  // namespace bathbench::harness
