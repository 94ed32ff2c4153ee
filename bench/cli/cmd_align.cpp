// `bathbench align`: one registration of two point cloud files.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "algorithms/registration/registry.hpp"
#include "bench/cli/arg_parser.hpp"
#include "bench/cli/cloud_convert.hpp"
#include "datasets/io/atomic_file.hpp"
#include "datasets/io/cloud_io.hpp"

namespace bathbench::cli {
namespace {

// 16 whitespace-separated numbers, row-major, a rigid transform.
Eigen::Isometry3d read_transform(const std::string& path) {
  std::istringstream in(read_file(path));  // refuses a FIFO or directory without blocking
  std::vector<double> values;
  std::string token;
  while (in >> token) {
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (*end != '\0' || !std::isfinite(v)) {
      throw std::runtime_error(path + ": '" + token + "' is not a finite number");
    }
    values.push_back(v);
  }
  if (values.size() != 16) {
    throw std::runtime_error(path + ": expected 16 numbers (4x4, row-major), found " +
                             std::to_string(values.size()));
  }
  Eigen::Matrix4d M;
  for (int i = 0; i < 16; ++i) M(i / 4, i % 4) = values[i];
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  if ((M.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9 ||
      (R * R.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-4 || R.determinant() < 0) {
    throw std::runtime_error(path +
                             ": not a rigid transform (rotation not orthonormal or "
                             "last row not 0 0 0 1)");
  }
  Eigen::Isometry3d T;
  T.matrix() = M;
  return T;
}

nlohmann::json row_major(const Eigen::Isometry3d& T) {
  nlohmann::json out = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) out.push_back(T.matrix()(r, c));
  }
  return out;
}

}  // namespace

int cmd_align(const Args& args) {
  ArgParser parser("align",
                   "--backend B --source A.pcd --target B.pcd [--init T.txt] [--set key=value]... "
                   "[--json]");
  parser.option("backend", "registration backend (see bathbench list)", true);
  parser.option("source", "source cloud (.pcd or .ply)", true);
  parser.option("target", "target cloud (.pcd or .ply)", true);
  parser.option("init", "initial guess: 16 numbers, 4x4 row-major T_target_source");
  parser.repeated("set", "backend setting key=value");
  parser.flag("json", "print one JSON object");
  if (!parser.parse(args)) return 0;

  auto backend = make_backend(*parser.get("backend"));
  for (const auto& assignment : parser.all("set")) backend->settings().set_assignment(assignment);
  const Eigen::Isometry3d guess =
      parser.get("init") ? read_transform(*parser.get("init")) : Eigen::Isometry3d::Identity();
  const auto source_path = *parser.get("source");
  const auto target_path = *parser.get("target");
  const auto source = cloud_from_file(source_path);
  const auto target = cloud_from_file(target_path);

  RegistrationResult result;
  try {
    result = backend->align(source.cloud, target.cloud, guess);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source_path + " -> " + target_path + ": " + e.what());
  }

  const auto& st = result.stages;
  const nlohmann::json stages = {{"downsample", st.downsample_s}, {"normals", st.normals_s},
                                 {"keypoints", st.keypoints_s},   {"features", st.features_s},
                                 {"coarse", st.coarse_s},         {"fine", st.fine_s},
                                 {"exchange", st.exchange_s},     {"total", st.total_s}};
  if (parser.has("json")) {
    const nlohmann::json out = {{"backend", backend->name()},
                                {"T_target_source", row_major(result.T_target_source)},
                                {"converged", result.converged},
                                {"status", result.status},
                                {"fitness_mm", result.fitness_m * 1e3},
                                {"iterations", result.iterations},
                                {"n_source", result.n_source},
                                {"n_target", result.n_target},
                                {"n_keypoints_source", result.n_keypoints_source},
                                {"n_keypoints_target", result.n_keypoints_target},
                                {"dropped_nan_source", source.dropped},
                                {"dropped_nan_target", target.dropped},
                                {"runtime_s", st.total_s},
                                {"stages_s", stages}};
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << "backend: " << backend->name() << "\nT_target_source:\n"
              << std::fixed << std::setprecision(6) << result.T_target_source.matrix() << "\n"
              << "converged: " << (result.converged ? "yes" : "no") << "  status: " << result.status
              << "\nfitness (inlier RMSE): " << std::setprecision(3) << result.fitness_m * 1e3
              << " mm  iterations: " << result.iterations << "\nstages [s]:";
    for (const auto& [name, seconds] : stages.items()) {
      std::cout << " " << name << "=" << std::setprecision(4) << seconds.get<double>();
    }
    std::cout << "\n";
  }
  return 0;  // non-convergence is a result (see status), not a usage error
}

}  // namespace bathbench::cli
