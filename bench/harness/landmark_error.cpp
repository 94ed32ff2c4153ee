#include "bench/harness/landmark_error.hpp"

#include <algorithm>
#include <cmath>

namespace bathbench::harness {

LandmarkError landmark_error(const LandmarkFrame& moved, const LandmarkFrame& target) {
  LandmarkError out;
  double sum = 0.0, worst = 0.0;
  for (const auto& [name, p] : moved) {
    const auto it = target.find(name);
    if (it == target.end()) continue;  // not seen in the target frame (occluded)
    const double d = (p - it->second).norm();
    sum += d * d;
    worst = std::max(worst, d);
    ++out.count;
  }
  if (out.count > 0) {
    out.rmse_mm = 1000.0 * std::sqrt(sum / out.count);
    out.max_mm = 1000.0 * worst;
  }
  return out;
}

LandmarkFrame move_landmarks(const LandmarkFrame& frame, const PointMotion& motion) {
  LandmarkFrame out;
  for (const auto& [name, p] : frame) out[name] = motion(p);
  return out;
}

void put_landmark_error(nlohmann::json& record, const LandmarkError& error) {
  const auto number = [](double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
  };
  record["landmark_rmse_mm"] = number(error.rmse_mm);
  record["landmark_max_mm"] = number(error.max_mm);
  record["landmarks"] = error.count;
}

}  // namespace bathbench::harness
