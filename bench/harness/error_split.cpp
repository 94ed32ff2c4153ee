#include "bench/harness/error_split.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace bathbench::harness {

ErrorSplit split_errors(const Correspondences& truth, const Vectors& moved) {
  if (moved.size() != truth.size())
    throw std::invalid_argument("split_errors: the moved points and the truth differ in number");
  if (truth.normal.size() != truth.size())
    throw std::invalid_argument("split_errors: the truth has no skin normals");
  ErrorSplit out;
  out.normal_mm.reserve(truth.size());
  out.tangential_mm.reserve(truth.size());
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const Eigen::Vector3d error = moved[k] - truth.target[k];
    const double along = error.dot(truth.normal[k]);
    out.normal_mm.push_back(1000.0 * std::abs(along));
    out.tangential_mm.push_back(1000.0 * (error - along * truth.normal[k]).norm());
  }
  return out;
}

double rms_of(const std::vector<double>& values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  for (double v : values) sum += v * v;
  return std::sqrt(sum / static_cast<double>(values.size()));
}

}  // namespace bathbench::harness
