#include "bench/harness/error_histogram.hpp"

#include <algorithm>
#include <cmath>

namespace bathbench::harness {

void ErrorHistogram::add_mm(double error_mm) {
  if (!std::isfinite(error_mm)) return;
  const double bin = std::floor(std::max(0.0, error_mm) / kBinMm);
  ++counts_[static_cast<std::size_t>(std::min(bin, double(kBins - 1)))];
}

void ErrorHistogram::add(const PathError& error) {
  const std::size_t n = std::min(error.normal_m.size(), error.tangential_m.size());
  for (std::size_t k = 0; k < n; ++k)
    add_mm(1e3 * std::hypot(error.normal_m[k], error.tangential_m[k]));
}

long long ErrorHistogram::total() const {
  long long sum = 0;
  for (long long c : counts_) sum += c;
  return sum;
}

nlohmann::json ErrorHistogram::to_json() const {
  std::size_t used = counts_.size();
  while (used > 0 && counts_[used - 1] == 0) --used;
  return {{"bin_mm", kBinMm},
          {"counts", std::vector<long long>(counts_.begin(), counts_.begin() + long(used))}};
}

}  // namespace bathbench::harness
