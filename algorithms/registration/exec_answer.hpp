#pragma once
// The answer file of an external method (issue 18 item 3), read the same way by the exec backend
// (its OUT.json) and by `bathbench score` (a folder of them):
//   {"T_target_source": [16 numbers, row-major], "status": "ok" | what failed,
//    "stages_s": {"downsample": s, ...}, "fitness_m": m, "iterations": n}
// stages_s, fitness_m and iterations are optional. NaN / Infinity (which Python's json writes
// though JSON has neither) and null entries of T are read as NaN, for the output guard to flag.
#include <Eigen/Geometry>
#include <string>

#include "algorithms/registration/backend.hpp"

namespace bathbench {

/// Parses `text` (from `where`, named in every message) into a result: T, status, converged =
/// (status == "ok"; another status becomes "command: <status>"), fitness, iterations and the
/// stages named as in StageTimes ("fine" or "fine_s"; other keys are checked, then left out).
/// Throws std::runtime_error naming `where` for an empty or invalid file, a T that is not 16
/// numbers, a status that is not a string, a stage time < 0, or stages adding up to more than
/// `max_stages_s` (the command's own wall time: more would be a lie).
RegistrationResult read_answer(const std::string& text, const std::string& where,
                               double max_stages_s);

}  // namespace bathbench
