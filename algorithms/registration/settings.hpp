#pragma once
// A table of named, documented settings bound to the fields of a backend's settings struct, so
// that `key=value` overrides (command line, suites) reach them by name. An unknown key or a
// value that does not parse is an error (std::invalid_argument naming the key).
#include <functional>
#include <string>
#include <vector>

namespace bathbench {

struct Setting {
  std::string name;
  std::string type;  ///< "double", "int", "bool" or "string"
  std::string unit;  ///< "m", "s", "deg", "" for counts and flags
  std::string doc;
  std::string default_value;
  std::function<std::string()> get;
  std::function<void(const std::string&)> set;  ///< throws std::invalid_argument
};

class SettingsTable {
 public:
  void add(const std::string& name, double* field, const std::string& unit, const std::string& doc);
  void add(const std::string& name, int* field, const std::string& unit, const std::string& doc);
  void add(const std::string& name, bool* field, const std::string& doc);
  void add(const std::string& name, std::string* field, const std::string& doc);

  const std::vector<Setting>& all() const { return settings_; }
  const Setting& find(const std::string& name) const;  ///< throws on an unknown name
  void set(const std::string& name, const std::string& value);
  /// Parses "key=value"; throws when there is no '='.
  void set_assignment(const std::string& assignment);

 private:
  std::vector<Setting> settings_;
};

}  // namespace bathbench
