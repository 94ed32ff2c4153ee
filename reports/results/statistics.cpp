#include "reports/results/statistics.hpp"

#include <algorithm>
#include <cmath>

namespace bathbench::results {
namespace {

std::vector<double> sorted_finite(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace

double finite_median(std::vector<double> values) {
  const std::vector<double> v = sorted_finite(std::move(values));
  if (v.empty()) return NAN;
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double finite_percentile(std::vector<double> values, double share) {
  const std::vector<double> v = sorted_finite(std::move(values));
  if (v.empty()) return NAN;
  const auto k = static_cast<std::size_t>(std::ceil(share * double(v.size())));
  return v[std::min(v.size(), std::max<std::size_t>(k, 1)) - 1];
}

}  // namespace bathbench::results
