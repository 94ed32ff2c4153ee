#include "bench/gate/compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <stdexcept>

#include "reports/results/statistics.hpp"

namespace bathbench::gate {
namespace {

using nlohmann::json;
using Value = std::optional<double>;

constexpr std::size_t kListedMissing = 12;  // cells named in a "missing" message

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string signed_fixed(double value, int decimals) {
  return (value >= 0 ? "+" : "") + fixed(value, decimals);
}

std::string value_text(const Value& v, int decimals) {
  return v ? fixed(*v, decimals) : "n/a";
}

Value median(std::vector<double> values) {  // the values are finite (number() below)
  if (values.empty()) return std::nullopt;
  return results::finite_median(std::move(values));
}

bool is_ok(const json& run) {
  return run.value("status", "") == "ok";
}

Value number(const json& run, const char* key) {
  const auto it = run.find(key);
  if (it == run.end() || !it->is_number()) return std::nullopt;
  const double v = it->get<double>();
  return std::isfinite(v) ? Value(v) : std::nullopt;
}

// Median over the cell's repeats that have the value (a field, or a function of the run). A
// repeat whose status is not ok may still have one (a track with a failed frame keeps its
// accumulated error and time), and it is compared too: status and success rate judge the
// failure, the numbers what it costs.
template <typename F>
Value median_of(const Cell& cell, F field) {
  std::vector<double> values;
  for (const json& run : cell.runs) {
    if (const Value v = field(run)) values.push_back(*v);
  }
  return median(values);
}

Value median_field(const Cell& cell, const char* key) {
  return median_of(cell, [key](const json& run) { return number(run, key); });
}

// The share of a cell's records whose boolean `flag` is true (the perturbation protocol's
// `success`); none for an empty cell.
Value share_true(const Cell& cell, const char* flag) {
  const bool any = std::any_of(cell.runs.begin(), cell.runs.end(),
                               [flag](const json& run) { return run.contains(flag); });
  if (!any) return std::nullopt;  // no run records it (an older results file)
  const auto n = std::count_if(cell.runs.begin(), cell.runs.end(), [flag](const json& run) {
    const auto it = run.find(flag);
    return it != run.end() && it->is_boolean() && it->get<bool>();
  });
  return double(n) / double(cell.runs.size());
}

Value floor_gap(const json& run) {
  const Value rmse = number(run, "rmse_mm"), floor = number(run, "floor_rmse_mm");
  return rmse && floor ? Value(*rmse - *floor) : std::nullopt;
}

// RMSE-like figures [mm]: a regression when the growth exceeds both tolerances.
MetricRow accuracy_row(const std::string& metric, const Value& b, const Value& c,
                       const Tolerances& tol) {
  MetricRow row{metric, b, c, value_text(b, 3), value_text(c, 3), "", Verdict::kPass, ""};
  if (!b && !c) return row;
  if (b && !c) {
    row.verdict = Verdict::kRegressed;
    row.change = "lost";
    row.note = "no value now (every repeat failed, or the metric is gone)";
    return row;
  }
  if (!b) {
    row.verdict = Verdict::kInfo;
    row.change = "new";
    return row;
  }
  const double d = *c - *b;
  row.change = signed_fixed(d, 3) + " mm";
  if (*b > 0) row.change += " (" + signed_fixed(100.0 * d / *b, 1) + "%)";
  const auto beyond = [&](double growth) {
    return growth > tol.rmse_abs_mm && growth > tol.rmse_rel * std::abs(*b);
  };
  if (beyond(d)) {
    row.verdict = Verdict::kRegressed;
    row.note = "grew by more than " + fixed(tol.rmse_abs_mm, 2) + " mm and " +
               fixed(100.0 * tol.rmse_rel, 0) + "%";
  } else if (beyond(-d)) {
    row.verdict = Verdict::kImproved;
  }
  return row;
}

// A share (0-1) where more is better: a regression when it drops by more than share_abs.
MetricRow share_row(const std::string& metric, const Value& b, const Value& c,
                    const Tolerances& tol) {
  MetricRow row{metric, b, c, value_text(b, 3), value_text(c, 3), "", Verdict::kPass, ""};
  if (!b || !c) {
    row.verdict = b ? Verdict::kRegressed : Verdict::kInfo;
    row.change = b ? "lost" : "new";
    return row;
  }
  const double d = *c - *b;
  row.change = signed_fixed(100.0 * d, 1) + " pp";
  if (d < -tol.share_abs) {
    row.verdict = Verdict::kRegressed;
    row.note = "dropped by more than " + fixed(100.0 * tol.share_abs, 1) + " percentage points";
  } else if (d > tol.share_abs) {
    row.verdict = Verdict::kImproved;
  }
  return row;
}

MetricRow info_row(const std::string& metric, const Value& b, const Value& c, int decimals,
                   const std::string& unit) {
  MetricRow row{metric,         b, c, value_text(b, decimals), value_text(c, decimals), "",
                Verdict::kInfo, ""};
  if (b && c) row.change = signed_fixed(*c - *b, decimals) + unit;
  return row;
}

// A time or a time ratio: a regression when current / baseline exceeds 1 + speed_rel.
MetricRow speed_row(const std::string& metric, const Value& b, const Value& c, int decimals,
                    const Tolerances& tol) {
  MetricRow row{metric,         b, c, value_text(b, decimals), value_text(c, decimals), "",
                Verdict::kPass, ""};
  if (!b || !c || *b <= 0) {
    row.verdict = Verdict::kInfo;
    row.note = "no time on one side (see status)";
    return row;
  }
  const double factor = *c / *b;
  row.change = "x" + fixed(factor, 3) + " (" + signed_fixed(100.0 * (factor - 1.0), 1) + "%)";
  if (factor > 1.0 + tol.speed_rel) {
    row.verdict = Verdict::kRegressed;
    row.note = "slower by more than " + fixed(100.0 * tol.speed_rel, 0) + "%";
  } else if (factor < 1.0 / (1.0 + tol.speed_rel)) {
    row.verdict = Verdict::kImproved;
  }
  return row;
}

std::string status_summary(const Cell& cell) {
  std::map<std::string, int> counts;
  for (const json& run : cell.runs) ++counts[run.value("status", "")];
  if (counts.size() == 1) return counts.begin()->first;
  std::string text;
  for (const auto& [status, n] : counts) {
    text += (text.empty() ? "" : "; ") + status + " " + std::to_string(n) + "/" +
            std::to_string(cell.runs.size());
  }
  return text;
}

// A repeat that was ok and now is not is always a regression.
MetricRow status_row(const Cell& b, const Cell& c) {
  MetricRow row{"status",          std::nullopt, std::nullopt,   status_summary(b),
                status_summary(c), "",           Verdict::kPass, ""};
  std::map<int, const json*> current;
  for (const json& run : c.runs) current[run.at("repeat").get<int>()] = &run;
  for (const json& run : b.runs) {
    const auto it = current.find(run.at("repeat").get<int>());
    if (it == current.end() || !is_ok(run) || is_ok(*it->second)) continue;
    row.verdict = Verdict::kRegressed;
    row.change = "ok -> failed";
    row.note = "repeat " + std::to_string(it->first) + ": " + it->second->value("status", "");
    return row;
  }
  if (row.baseline_text != row.current_text) row.change = "changed";
  return row;
}

MetricRow success_row(const Cell& b, const Cell& c) {
  const auto count = [](const Cell& cell) {
    return static_cast<int>(std::count_if(cell.runs.begin(), cell.runs.end(), is_ok));
  };
  const int nb = count(b), nc = count(c);
  const double rb = double(nb) / double(b.runs.size()), rc = double(nc) / double(c.runs.size());
  MetricRow row{"success_rate",
                rb,
                rc,
                std::to_string(nb) + "/" + std::to_string(b.runs.size()),
                std::to_string(nc) + "/" + std::to_string(c.runs.size()),
                signed_fixed(100.0 * (rc - rb), 0) + " pp",
                Verdict::kPass,
                ""};
  if (rc < rb - 1e-12) {
    row.verdict = Verdict::kRegressed;
    row.note = "fewer successful repeats";
  } else if (rc > rb + 1e-12) {
    row.verdict = Verdict::kImproved;
  }
  return row;
}

// Suites are the same when their names and their content match, except what may differ between
// a baseline and a current run of the same suite: the text, the repeat counts and the variants
// (whose cells are matched one by one).
void check_same_suite(const json& b, const json& c, const std::string& bf, const std::string& cf) {
  const json& bs = b.at("meta").value("suite", json::object());
  const json& cs = c.at("meta").value("suite", json::object());
  const std::string bn = bs.value("name", ""), cn = cs.value("name", "");
  if (bn != cn) {
    throw std::invalid_argument("different suites: " + bf + " ran '" + bn + "', " + cf + " ran '" +
                                cn + "'");
  }
  static const std::set<std::string> free_keys = {"description", "repeats", "warmup", "variants"};
  const json bc = bs.value("content", json::object()), cc = cs.value("content", json::object());
  std::set<std::string> keys;
  for (const json* content : {&bc, &cc}) {
    if (!content->is_object()) continue;
    for (const auto& item : content->items()) keys.insert(item.key());
  }
  std::string differing;
  for (const auto& key : keys) {
    if (free_keys.count(key)) continue;
    if (bc.value(key, json()) != cc.value(key, json())) differing += " " + key;
  }
  if (!differing.empty()) {
    throw std::invalid_argument("different suites: '" + bn + "' differs between " + bf + " and " +
                                cf + " in:" + differing + " (refresh the baseline)");
  }
  const json bt = b.at("meta").value("threads", json()), ct = c.at("meta").value("threads", json());
  if (bt != ct) {
    throw std::invalid_argument("different thread counts: " + bf + " ran " + bt.dump() + ", " + cf +
                                " ran " + ct.dump() + " (times are not comparable)");
  }
}

std::string list_cells(const std::vector<std::string>& texts) {
  std::string out;
  for (std::size_t i = 0; i < texts.size() && i < kListedMissing; ++i) out += "\n  " + texts[i];
  if (texts.size() > kListedMissing) {
    out += "\n  ... and " + std::to_string(texts.size() - kListedMissing) + " more";
  }
  return out;
}

using CellMap = std::map<CellKey, const Cell*>;

CellMap index_cells(const std::vector<Cell>& cells) {
  CellMap map;
  for (const Cell& cell : cells) map[cell.key] = &cell;
  return map;
}

std::set<int> repeats_of(const Cell& cell) {
  std::set<int> repeats;
  for (const json& run : cell.runs) repeats.insert(run.at("repeat").get<int>());
  return repeats;
}

// Cells on one side only, and (when both files ran the same number of repeats) repeats of a
// cell on one side only.
void check_same_cells(const CellMap& b, const CellMap& c, const std::string& bf,
                      const std::string& cf, bool same_repeats) {
  std::vector<std::string> only_b, only_c;
  const auto missing_repeats = [&](const Cell& from, const Cell& in,
                                   std::vector<std::string>& out) {
    const std::set<int> there = repeats_of(in);
    for (int r : repeats_of(from)) {
      if (!there.count(r)) out.push_back(from.key.text() + " | repeat " + std::to_string(r));
    }
  };
  for (const auto& [key, cell] : b) {
    const auto it = c.find(key);
    if (it == c.end()) {
      only_b.push_back(key.text());
    } else if (same_repeats) {
      missing_repeats(*cell, *it->second, only_b);
      missing_repeats(*it->second, *cell, only_c);
    }
  }
  for (const auto& [key, cell] : c) {
    if (!b.count(key)) only_c.push_back(key.text());
  }
  if (only_b.empty() && only_c.empty()) return;
  std::string message = "runs missing on one side (variant | scenario/subject/posture | protocol)";
  if (!only_b.empty()) message += "\n in " + bf + " but not in " + cf + ":" + list_cells(only_b);
  if (!only_c.empty()) message += "\n in " + cf + " but not in " + bf + ":" + list_cells(only_c);
  throw std::invalid_argument(message);
}

// The reference's median runtime on the same sequence and protocol, in the same file.
Value reference_runtime(const CellMap& cells, const CellKey& key, const std::string& reference) {
  CellKey ref = key;
  ref.variant = reference;
  const auto it = cells.find(ref);
  return it == cells.end() ? std::nullopt : median_field(*it->second, "runtime_s");
}

bool has_variant(const std::vector<Cell>& cells, const std::string& variant) {
  return std::any_of(cells.begin(), cells.end(),
                     [&](const Cell& cell) { return cell.key.variant == variant; });
}

Value ratio(const Value& runtime, const Value& reference) {
  if (!runtime || !reference || *reference <= 0) return std::nullopt;
  return *runtime / *reference;
}

// meta.calibration.median_s: the fixed workload of calibration.hpp, timed by the same process.
Value calibration_seconds(const json& results, const std::string& file) {
  const json calibration = results.at("meta").value("calibration", json::object());
  const Value seconds = calibration.is_object() ? number(calibration, "median_s") : std::nullopt;
  if (!seconds || *seconds <= 0) {
    throw std::invalid_argument(file +
                                ": meta.calibration.median_s: missing (this results file "
                                "has no calibration timing; use --speed-reference VARIANT)");
  }
  return seconds;
}

}  // namespace

const char* verdict_name(Verdict verdict) {
  switch (verdict) {
    case Verdict::kPass:
      return "ok";
    case Verdict::kRegressed:
      return "REGRESSED";
    case Verdict::kImproved:
      return "improved";
    case Verdict::kInfo:
      return "info";
  }
  return "?";
}

bool CellComparison::regressed() const {
  return std::any_of(rows.begin(), rows.end(),
                     [](const MetricRow& r) { return r.verdict == Verdict::kRegressed; });
}

int Comparison::regressions() const {
  int n = 0;
  for (const auto& cell : cells) {
    for (const auto& row : cell.rows) n += row.verdict == Verdict::kRegressed ? 1 : 0;
  }
  return n;
}

Comparison compare_results(const json& baseline, const json& current, const Tolerances& tol,
                           const std::string& bf, const std::string& cf) {
  if (!(tol.rmse_abs_mm >= 0) || !(tol.rmse_rel >= 0) || !(tol.speed_rel >= 0) ||
      !(tol.share_abs >= 0)) {
    throw std::invalid_argument("compare: tolerances must be >= 0");
  }
  check_same_suite(baseline, current, bf, cf);
  const std::vector<Cell> b_cells = group_cells(baseline), c_cells = group_cells(current);
  const CellMap b_map = index_cells(b_cells), c_map = index_cells(c_cells);
  // With different repeat counts (`run --repeats`), the medians are still comparable.
  const bool same_repeats =
      baseline.at("meta").value("repeats", json()) == current.at("meta").value("repeats", json());
  check_same_cells(b_map, c_map, bf, cf, same_repeats);

  const bool relative = tol.speed_reference != "none";
  const bool calibrated = tol.speed_reference == "calibration";
  const auto require_reference = [&](const std::vector<Cell>& cells, const std::string& file) {
    if (has_variant(cells, tol.speed_reference)) return;
    throw std::invalid_argument(file + ": the speed reference variant '" + tol.speed_reference +
                                "' is not in the suite (pass --speed-reference VARIANT, or none "
                                "for absolute seconds on one machine)");
  };
  Value b_calibration, c_calibration;
  if (calibrated) {
    b_calibration = calibration_seconds(baseline, bf);
    c_calibration = calibration_seconds(current, cf);
  } else if (relative) {
    require_reference(b_cells, bf);
    require_reference(c_cells, cf);
  }

  Comparison out{bf, cf, baseline.at("meta"), current.at("meta"), tol, {}};
  for (const Cell& b : b_cells) {
    const Cell& c = *c_map.at(b.key);
    CellComparison cell{b.key, {}};
    cell.rows.push_back(status_row(b, c));
    cell.rows.push_back(success_row(b, c));

    const Value bt = median_field(b, "runtime_s"), ct = median_field(c, "runtime_s");
    // A baseline (identity, rigid_oracle: the harness's, no registration) takes no time worth
    // judging: its time is shown, never a speed verdict.
    const bool is_baseline = !b.runs.empty() && b.runs.front().value("baseline", false);
    if (is_baseline) {
      cell.rows.push_back(info_row("runtime_s", bt, ct, 4, " s"));
    } else if (!relative) {
      cell.rows.push_back(speed_row("runtime_s", bt, ct, 4, tol));
    } else {
      cell.rows.push_back(info_row("runtime_s", bt, ct, 4, " s"));
      if (calibrated) {
        cell.rows.push_back(
            speed_row("speed_ratio", ratio(bt, b_calibration), ratio(ct, c_calibration), 3, tol));
      } else if (b.key.variant == tol.speed_reference) {
        MetricRow row = info_row("speed_ratio", 1.0, 1.0, 3, "");
        row.note = "the speed reference";
        cell.rows.push_back(row);
      } else {
        cell.rows.push_back(speed_row(
            "speed_ratio", ratio(bt, reference_runtime(b_map, b.key, tol.speed_reference)),
            ratio(ct, reference_runtime(c_map, b.key, tol.speed_reference)), 3, tol));
      }
    }
    if (b.key.protocol == "session") {  // the path through a session (issue 14)
      cell.rows.push_back(share_row("within_tolerance", median_field(b, "within_tolerance"),
                                    median_field(c, "within_tolerance"), tol));
      for (const char* key : {"worst_frame_path_rmse_mm", "path_normal_rmse_mm"}) {
        cell.rows.push_back(accuracy_row(key, median_field(b, key), median_field(c, key), tol));
      }
      cell.rows.push_back(
          info_row("drift_mm", median_field(b, "drift_mm"), median_field(c, "drift_mm"), 3, " mm"));
      cell.rows.push_back(info_row("latency_median_s", median_field(b, "latency_median_s"),
                                   median_field(c, "latency_median_s"), 4, " s"));
      out.cells.push_back(std::move(cell));
      continue;
    }
    if (b.key.protocol == "scene") {  // the pipeline's path error (DESIGN.md, scene protocol)
      for (const char* key : {"path_rmse_mm", "path_normal_max_mm", "path_tangential_max_mm"}) {
        cell.rows.push_back(accuracy_row(key, median_field(b, key), median_field(c, key), tol));
      }
      cell.rows.push_back(share_row("path_within_tolerance",
                                    median_field(b, "path_within_tolerance"),
                                    median_field(c, "path_within_tolerance"), tol));
      // The frames after the reference only (frame 0's path always lies inside).
      cell.rows.push_back(share_row("scored_path_within_tolerance",
                                    median_field(b, "scored_path_within_tolerance"),
                                    median_field(c, "scored_path_within_tolerance"), tol));
      cell.rows.push_back(accuracy_row("scored_path_rmse_mm",
                                       median_field(b, "scored_path_rmse_mm"),
                                       median_field(c, "scored_path_rmse_mm"), tol));
      cell.rows.push_back(
          info_row("seg_iou", median_field(b, "seg_iou"), median_field(c, "seg_iou"), 3, ""));
      out.cells.push_back(std::move(cell));
      continue;
    }
    if (b.key.protocol == "perturbation") {  // the starts that still reach the floor (issue 13)
      cell.rows.push_back(share_row("reached_floor_share", share_true(b, "success"),
                                    share_true(c, "success"), tol));
      // ...and the starts that still end where the backend ends from the answer (its basin).
      cell.rows.push_back(share_row("returned_home_share", share_true(b, "returned"),
                                    share_true(c, "returned"), tol));
    }
    for (const char* key : {"rmse_mm", "rmse_x_mm", "rmse_y_mm", "rmse_z_mm"}) {
      cell.rows.push_back(accuracy_row(key, median_field(b, key), median_field(c, key), tol));
    }
    cell.rows.push_back(
        accuracy_row("floor_gap_mm", median_of(b, floor_gap), median_of(c, floor_gap), tol));
    cell.rows.push_back(accuracy_row("nn_rmse_mm", median_field(b, "nn_rmse_mm"),
                                     median_field(c, "nn_rmse_mm"), tol));
    MetricRow floor = info_row("floor_rmse_mm", median_field(b, "floor_rmse_mm"),
                               median_field(c, "floor_rmse_mm"), 3, " mm");
    if (floor.baseline && floor.current &&
        std::abs(*floor.current - *floor.baseline) > 0.01 * std::abs(*floor.baseline)) {
      floor.note = "the floor depends on the data only: did the sequence change?";
    }
    cell.rows.push_back(floor);
    cell.rows.push_back(info_row("rot_err_deg", median_field(b, "rot_err_deg"),
                                 median_field(c, "rot_err_deg"), 3, " deg"));
    cell.rows.push_back(info_row("trans_err_mm", median_field(b, "trans_err_mm"),
                                 median_field(c, "trans_err_mm"), 3, " mm"));
    out.cells.push_back(std::move(cell));
  }
  return out;
}

}  // namespace bathbench::gate
