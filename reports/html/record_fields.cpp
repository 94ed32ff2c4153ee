#include "reports/html/record_fields.hpp"

#include <algorithm>
#include <cmath>

namespace bathbench::report {

double record_number(const nlohmann::json& record, const char* key) {
  const auto it = record.find(key);
  return it != record.end() && it->is_number() ? it->get<double>() : NAN;
}

std::vector<double> record_series(const nlohmann::json& record, const char* key) {
  std::vector<double> out;
  const auto it = record.find(key);
  if (it == record.end() || !it->is_array()) return out;
  for (const nlohmann::json& v : *it) out.push_back(v.is_number() ? v.get<double>() : NAN);
  return out;
}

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

}  // namespace bathbench::report
