#include "bench/harness/table_format.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

namespace bathbench::harness {

using nlohmann::json;

std::string fixed(double value, int digits) {
  if (!std::isfinite(value)) return "–";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  // A value that rounds to zero reads 0.00, not -0.00 (the oracle's gap to its own floor).
  if (text[0] == '-' && std::strspn(text + 1, "0.") == std::strlen(text + 1)) return text + 1;
  return text;
}

std::string csv_number(std::optional<double> value) {
  if (!value || !std::isfinite(*value)) return "";
  char text[64];
  std::snprintf(text, sizeof text, "%.6g", *value);
  return text;
}

double json_number(const json& record, const char* key) {
  const auto it = record.find(key);
  return it != record.end() && it->is_number() ? it->get<double>() : NAN;
}

std::string json_text(const json& record, const char* key) {
  const auto it = record.find(key);
  return it != record.end() && it->is_string() ? it->get<std::string>() : "";
}

std::string meta_line(const json& results) {
  const json& meta = results.value("meta", json::object());
  std::ostringstream out;
  out << "Measured by bathbench: suite `" << meta.value("suite", json::object()).value("name", "?")
      << "`, git " << meta.value("git_revision", "?").substr(0, 12) << ", "
      << meta.value("threads", 0) << " thread(s) on " << meta.value("cpu_model", "?") << ", "
      << meta.value("build_type", "?") << " build, " << meta.value("date", "?") << ".";
  return out.str();
}

}  // namespace bathbench::harness
