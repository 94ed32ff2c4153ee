#pragma once
// The ground-truth error of every point split along the true skin normal and across it (issue
// 19): the one computation behind the records' rmse_normal_mm / rmse_tangential_mm
// (metrics.cpp) and the per-point error maps (track_figures.hpp), so the two cannot disagree.
#include <vector>

#include "bench/harness/metrics.hpp"

namespace bathbench::harness {

/// Per point k, with e_k = moved[k] - s*_k and n_k the true skin normal at s*_k [mm]:
/// normal_mm[k] = |e_k . n_k| (the brush's bristles), tangential_mm[k] = |e_k - (e_k . n_k) n_k|
/// (along the skin, the head radius).
struct ErrorSplit {
  std::vector<double> normal_mm, tangential_mm;
};

/// Throws std::invalid_argument when `moved` and the truth differ in number or the truth has no
/// normals.
ErrorSplit split_errors(const Correspondences& truth, const Vectors& moved);

/// sqrt(mean v^2) in the order given; NaN for no values.
double rms_of(const std::vector<double>& values);

}  // namespace bathbench::harness
