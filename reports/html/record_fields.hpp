#pragma once
// Reading a result record's fields in the report's charts and summarising them: a missing or
// non-number value is NaN (reports/results/statistics.hpp summarises them, leaving NaN out).
#include <nlohmann/json.hpp>
#include <vector>

namespace bathbench::report {

/// The record's number at `key`, NaN when missing or not a number.
double record_number(const nlohmann::json& record, const char* key);
/// The record's array at `key` as numbers (null entries NaN); empty when missing.
std::vector<double> record_series(const nlohmann::json& record, const char* key);

}  // namespace bathbench::report
