#pragma once
// The landmark error (issue 18): for a sequence with landmarks.json (datasets/FORMAT.md), how far
// the estimate puts each named point of the source frame from the same name in the target frame.
// Needs no meshes, so recorded data with skin markers (the paper's reference [5]) gets a
// ground-truth-like figure. Defined here and nowhere else.
#include <cmath>
#include <nlohmann/json.hpp>

#include "bench/harness/metrics.hpp"
#include "datasets/sequence/landmarks.hpp"

namespace bathbench::harness {

struct LandmarkError {
  double rmse_mm = NAN;  ///< sqrt(mean |T p_i - p_j|^2) over the names in both frames
  double max_mm = NAN;   ///< the largest |T p_i - p_j|
  int count = 0;         ///< names in both frames (0: the figures are NaN)
};

/// `moved` holds the source frame's points already moved into the target frame (T p_i, or a
/// backend's LocalMotion); `target` the target frame's. Names in one frame only are left out.
LandmarkError landmark_error(const LandmarkFrame& moved, const LandmarkFrame& target);

/// Every point of `frame` moved by `motion` (a chain step: apply to the last step's output).
LandmarkFrame move_landmarks(const LandmarkFrame& frame, const PointMotion& motion);

/// `landmark_rmse_mm`, `landmark_max_mm` (null when no name is shared) and `landmarks` (the
/// count) into a record. Protocols call it only for sequences with landmarks, so records of
/// the others stay as they were.
void put_landmark_error(nlohmann::json& record, const LandmarkError& error);

}  // namespace bathbench::harness
