#include "algorithms/registration/settings.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace bathbench {
namespace {

std::string format_double(double value) {
  std::ostringstream out;
  out.precision(std::numeric_limits<double>::max_digits10);
  out << value;
  // Shortest form that reads back the same value.
  for (int digits = 1; digits <= std::numeric_limits<double>::max_digits10; ++digits) {
    std::ostringstream shorter;
    shorter.precision(digits);
    shorter << value;
    if (std::strtod(shorter.str().c_str(), nullptr) == value) return shorter.str();
  }
  return out.str();
}

[[noreturn]] void bad_value(const std::string& name, const std::string& value,
                            const std::string& expected) {
  throw std::invalid_argument("setting '" + name + "': '" + value + "' is not " + expected);
}

std::string range_text(const Range& range, bool integer) {
  if (integer) {
    return std::to_string(static_cast<long long>(range.min)) + ".." +
           std::to_string(static_cast<long long>(range.max));
  }
  return format_double(range.min) + ".." + format_double(range.max);
}

void check_default(const std::string& name, double value, const Range& range, bool integer) {
  if (!(value >= range.min && value <= range.max)) {
    throw std::logic_error("setting '" + name + "': default " + format_double(value) +
                           " is outside its declared range " + range_text(range, integer));
  }
}

}  // namespace

void SettingsTable::add(const std::string& name, double* field, const std::string& unit,
                        Range range, const std::string& doc) {
  check_default(name, *field, range, false);
  const std::string text = range_text(range, false);
  settings_.push_back({name, "double", unit, doc, format_double(*field), text,
                       [field] { return format_double(*field); },
                       [name, field, range, text](const std::string& value) {
                         char* end = nullptr;
                         const double parsed = std::strtod(value.c_str(), &end);
                         if (value.empty() || *end != '\0' || !std::isfinite(parsed)) {
                           bad_value(name, value, "a finite number");
                         }
                         if (!(parsed >= range.min && parsed <= range.max)) {
                           bad_value(name, value, "in the range " + text);
                         }
                         *field = parsed;
                       }});
}

void SettingsTable::add(const std::string& name, int* field, const std::string& unit, Range range,
                        const std::string& doc) {
  check_default(name, *field, range, true);
  const std::string text = range_text(range, true);
  settings_.push_back({name, "int", unit, doc, std::to_string(*field), text,
                       [field] { return std::to_string(*field); },
                       [name, field, range, text](const std::string& value) {
                         char* end = nullptr;
                         errno = 0;
                         const long long parsed = std::strtoll(value.c_str(), &end, 10);
                         if (value.empty() || *end != '\0' || errno == ERANGE) {
                           bad_value(name, value, "an integer");
                         }
                         if (!(static_cast<double>(parsed) >= range.min &&
                               static_cast<double>(parsed) <= range.max)) {
                           bad_value(name, value, "in the range " + text);
                         }
                         *field = static_cast<int>(parsed);
                       }});
}

void SettingsTable::add(const std::string& name, bool* field, const std::string& doc) {
  settings_.push_back({name, "bool", "", doc, *field ? "true" : "false", "true|false",
                       [field] { return std::string(*field ? "true" : "false"); },
                       [name, field](const std::string& value) {
                         if (value == "true" || value == "1") {
                           *field = true;
                         } else if (value == "false" || value == "0") {
                           *field = false;
                         } else {
                           bad_value(name, value, "true or false");
                         }
                       }});
}

void SettingsTable::add(const std::string& name, std::string* field,
                        std::vector<std::string> allowed, const std::string& doc) {
  std::string text;
  for (const auto& a : allowed) text += (text.empty() ? "" : "|") + a;
  const auto allows = [allowed](const std::string& value) {
    return std::find(allowed.begin(), allowed.end(), value) != allowed.end();
  };
  if (!allows(*field)) {
    throw std::logic_error("setting '" + name + "': default '" + *field + "' is not one of " +
                           text);
  }
  settings_.push_back({name, "string", "", doc, *field, text, [field] { return *field; },
                       [name, field, allows, text](const std::string& value) {
                         if (!allows(value)) bad_value(name, value, "one of " + text);
                         *field = value;
                       }});
}

void SettingsTable::add_choice(const std::string& name, std::vector<std::string> allowed,
                               std::function<std::string()> get,
                               std::function<void(const std::string&)> set,
                               const std::string& doc) {
  std::string text;
  for (const auto& a : allowed) text += (text.empty() ? "" : "|") + a;
  const std::string value = get();
  if (std::find(allowed.begin(), allowed.end(), value) == allowed.end()) {
    throw std::logic_error("setting '" + name + "': default '" + value + "' is not one of " + text);
  }
  settings_.push_back(
      {name, "string", "", doc, value, text, get, [name, allowed, text, set](const std::string& v) {
         if (std::find(allowed.begin(), allowed.end(), v) == allowed.end())
           bad_value(name, v, "one of " + text);
         set(v);
       }});
}

void SettingsTable::add_text(const std::string& name, std::string* field,
                             std::function<void(const std::string&)> check,
                             const std::string& doc) {
  settings_.push_back({name, "text", "", doc, *field, "any text", [field] { return *field; },
                       [name, field, check](const std::string& value) {
                         try {
                           check(value);
                         } catch (const std::invalid_argument& e) {
                           throw std::invalid_argument("setting '" + name + "': " + e.what());
                         }
                         *field = value;
                       }});
}

void SettingsTable::alias(const std::string& old_name, const std::string& name) {
  for (auto& setting : settings_) {
    if (setting.name == old_name) throw std::logic_error("alias '" + old_name + "' is a setting");
  }
  for (auto& setting : settings_) {
    if (setting.name != name) continue;
    aliases_.emplace_back(old_name, name);
    setting.doc += " (formerly " + old_name + ", still accepted)";
    return;
  }
  throw std::logic_error("alias '" + old_name + "' of an unknown setting '" + name + "'");
}

const Setting& SettingsTable::find(const std::string& name) const {
  std::string current = name;
  for (const auto& [old_name, to] : aliases_) {
    if (old_name == name) current = to;
  }
  for (const auto& setting : settings_) {
    if (setting.name == current) return setting;
  }
  std::string known;
  for (const auto& setting : settings_) known += (known.empty() ? "" : ", ") + setting.name;
  throw std::invalid_argument("unknown setting '" + name + "' (known: " + known + ")");
}

void SettingsTable::set(const std::string& name, const std::string& value) {
  find(name).set(value);
}

void SettingsTable::set_assignment(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw std::invalid_argument("setting '" + assignment + "' is not of the form key=value");
  }
  set(assignment.substr(0, eq), assignment.substr(eq + 1));
}

}  // namespace bathbench
