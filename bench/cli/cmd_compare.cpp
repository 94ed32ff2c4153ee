// `bathbench compare --baseline A.json --current B.json [tolerances] [--format md|json]`: the
// regression gate (issue 7). Exit 0 nothing regressed, 1 a regression, 2 unusable input.
#include <cmath>
#include <iostream>
#include <stdexcept>

#include "bench/cli/arg_parser.hpp"
#include "bench/gate/compare.hpp"
#include "bench/gate/render.hpp"
#include "bench/gate/results_file.hpp"

namespace bathbench::cli {
namespace {

double non_negative(const ArgParser& parser, const std::string& name, double fallback) {
  const auto text = parser.get(name);
  if (!text) return fallback;
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(*text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text->size() || !std::isfinite(value) || value < 0) {
    throw std::invalid_argument("compare: --" + name + " '" + *text + "': not a number >= 0");
  }
  return value;
}

}  // namespace

int cmd_compare(const Args& args) {
  const gate::Tolerances defaults;
  ArgParser parser(
      "compare",
      "--baseline A.json --current B.json [--rmse-abs-mm X] [--rmse-rel R] "
      "[--speed-rel S] [--speed-reference VARIANT|calibration|none] [--format md|json]\n"
      "Exit 0: nothing regressed; 1: a regression; 2: unusable input.");
  parser.option("baseline", "results.json of the baseline (e.g. reports/baseline/results.json)",
                true);
  parser.option("current", "results.json to check, of the same suite", true);
  parser.option("rmse-abs-mm", "accuracy tolerance [mm], default " +
                                   std::to_string(defaults.rmse_abs_mm).substr(0, 4));
  parser.option("rmse-rel",
                "accuracy tolerance, share of the baseline; a regression exceeds "
                "both, default " +
                    std::to_string(defaults.rmse_rel).substr(0, 4));
  parser.option("speed-rel", "speed tolerance, share of the baseline speed ratio, default " +
                                 std::to_string(defaults.speed_rel).substr(0, 4));
  parser.option("share-abs",
                "tolerance on the path's within-tolerance share (scene protocol), a drop of "
                "more than this regresses, default " +
                    std::to_string(defaults.share_abs).substr(0, 4));
  parser.option("speed-reference", "variant whose runtime divides the others' (default " +
                                       defaults.speed_reference +
                                       "); calibration: meta.calibration.median_s; none: "
                                       "absolute seconds");
  parser.option("format", "md (default) or json");
  if (!parser.parse(args)) return 0;

  gate::Tolerances tol;
  tol.rmse_abs_mm = non_negative(parser, "rmse-abs-mm", defaults.rmse_abs_mm);
  tol.rmse_rel = non_negative(parser, "rmse-rel", defaults.rmse_rel);
  tol.speed_rel = non_negative(parser, "speed-rel", defaults.speed_rel);
  tol.share_abs = non_negative(parser, "share-abs", defaults.share_abs);
  tol.speed_reference = parser.get_or("speed-reference", defaults.speed_reference);
  const std::string format = parser.get_or("format", "md");
  if (format != "md" && format != "json") {
    throw std::invalid_argument("compare: --format '" + format + "': md or json");
  }

  const std::string baseline_file = *parser.get("baseline"), current_file = *parser.get("current");
  const auto comparison = gate::compare_results(gate::read_results_file(baseline_file),
                                                gate::read_results_file(current_file), tol,
                                                baseline_file, current_file);
  if (format == "json") {
    std::cout << gate::render_json(comparison).dump(2) << "\n";
  } else {
    std::cout << gate::render_markdown(comparison);
  }
  return comparison.regressions() > 0 ? 1 : 0;
}

}  // namespace bathbench::cli
