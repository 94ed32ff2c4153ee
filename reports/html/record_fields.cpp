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

}  // namespace bathbench::report
