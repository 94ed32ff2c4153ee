#include "algorithms/registration/exec_answer.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <regex>
#include <stdexcept>

namespace bathbench {
namespace {

using nlohmann::json;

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

}  // namespace

RegistrationResult read_answer(const std::string& text, const std::string& where,
                               double max_stages_s) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw std::runtime_error(where + " is empty");
  }
  const json answer = parse_answer(text, where);
  if (!answer.is_object()) throw std::runtime_error(where + " is not a JSON object");
  if (!answer.contains("status") || !answer["status"].is_string()) {
    throw std::runtime_error(where + ": \"status\" must be a string (\"ok\" or what failed)");
  }
  RegistrationResult result;
  result.T_target_source = transform_of(answer, where);
  result.status = answer["status"].get<std::string>();
  result.converged = result.status == "ok";
  if (!result.converged) result.status = "command: " + result.status;
  if (answer.contains("fitness_m") && !answer["fitness_m"].is_null()) {
    if (!answer["fitness_m"].is_number()) {
      throw std::runtime_error(where + ": \"fitness_m\" is not a number");
    }
    result.fitness_m = answer["fitness_m"].get<double>();
  }
  if (answer.contains("iterations")) {
    if (!answer["iterations"].is_number_integer()) {
      throw std::runtime_error(where + ": \"iterations\" is not an integer");
    }
    result.iterations = answer["iterations"].get<int>();
  }
  read_stages(answer, where, max_stages_s, result.stages);
  return result;
}

}  // namespace bathbench
