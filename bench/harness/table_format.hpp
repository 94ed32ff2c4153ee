#pragma once
// Number formatting, record fields and the provenance line shared by every table (tables.cpp,
// Tables 1-3 and the track table; session_table.cpp, Table 4; perturbation_table.cpp, Table 5).
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace bathbench::harness {

/// `digits` after the point; "–" for NaN or infinity; a value that rounds to zero has no sign.
std::string fixed(double value, int digits);
/// Six significant digits, "" for none or non-finite (a CSV cell).
std::string csv_number(std::optional<double> value);
/// A record's number at `key`, NaN when it is missing or not a number.
double json_number(const nlohmann::json& record, const char* key);
/// A record's text at `key`, "" when it is missing or not a string.
std::string json_text(const nlohmann::json& record, const char* key);
/// "Measured by bathbench: suite ..., git ..., threads on CPU, build, date." from results.meta.
std::string meta_line(const nlohmann::json& results);

}  // namespace bathbench::harness
