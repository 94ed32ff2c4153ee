#pragma once
// A table of named, documented settings bound to the fields of a backend's settings struct, so
// that `key=value` overrides (command line, suites) reach them by name. Every number is declared
// with the range it may take, next to its default, unit and doc. An unknown key, a value that
// does not parse or one outside its range is an error (std::invalid_argument naming the key, the
// value and the range), so a bad value stops at the edge instead of inside an algorithm.
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace bathbench {

/// The values a number may take, both ends included (integers are compared exactly).
struct Range {
  double min;
  double max;
};

struct Setting {
  std::string name;
  std::string type;  ///< "double", "int", "bool", "string" (one of a list) or "text"
  std::string unit;  ///< "m", "s", "deg", "" for counts and flags
  std::string doc;
  std::string default_value;
  std::string range;  ///< "min..max" for numbers, "true|false", or the allowed strings "a|b"
  std::function<std::string()> get;
  std::function<void(const std::string&)> set;  ///< throws std::invalid_argument
};

class SettingsTable {
 public:
  /// Binds `field` (its current value is the default, which must lie in `range`: a
  /// std::logic_error otherwise, a bug of the table's author).
  void add(const std::string& name, double* field, const std::string& unit, Range range,
           const std::string& doc);
  void add(const std::string& name, int* field, const std::string& unit, Range range,
           const std::string& doc);
  void add(const std::string& name, bool* field, const std::string& doc);
  void add(const std::string& name, std::string* field, std::vector<std::string> allowed,
           const std::string& doc);

  /// One of `allowed` held as something else (an enum): `get` names the field's value, `set`
  /// stores a name already checked against `allowed`.
  void add_choice(const std::string& name, std::vector<std::string> allowed,
                  std::function<std::string()> get, std::function<void(const std::string&)> set,
                  const std::string& doc);

  /// Free text (e.g. a command line): `check` throws std::invalid_argument for a value it
  /// refuses; the message is prefixed with the setting's name.
  void add_text(const std::string& name, std::string* field,
                std::function<void(const std::string&)> check, const std::string& doc);

  /// Keeps `old_name` working as another name of the setting `name` for one release (issue 12:
  /// one key per concept across backends). find() and set() accept it; all() lists `name` only,
  /// whose doc says so.
  void alias(const std::string& old_name, const std::string& name);

  const std::vector<Setting>& all() const { return settings_; }
  const Setting& find(const std::string& name) const;  ///< throws on an unknown name
  void set(const std::string& name, const std::string& value);
  /// Parses "key=value"; throws when there is no '='.
  void set_assignment(const std::string& assignment);

 private:
  std::vector<Setting> settings_;
  std::vector<std::pair<std::string, std::string>> aliases_;  ///< (old name, name)
};

}  // namespace bathbench
