// Table 6 (issue 15): the accuracy-latency fronts of a run with sweeps (reports/html/fronts.hpp
// defines the points), then the speed of every backend at equal accuracy: per accuracy level the
// fastest point of each backend that reaches it, and its latency over the fastest backend's.
#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "bench/harness/table_format.hpp"
#include "bench/harness/tables.hpp"
#include "reports/html/fronts.hpp"

namespace bathbench::harness {
namespace {

using nlohmann::json;
using report::FrontPoint;

std::string settings_text(const json& point) {
  std::string out;
  for (const auto& item : point.items()) {
    out += (out.empty() ? "" : ", ") + item.key() + "=" +
           (item.value().is_string() ? item.value().get<std::string>() : item.value().dump());
  }
  return out.empty() ? "(defaults)" : out;
}

std::vector<double> levels_for(const std::string& protocol) {
  if (protocol == "pair") return {0.5, 0.8, 0.9, 1.0};
  return {0.25, 0.5, 1.0, 2.0, 4.0};
}

std::string level_text(const std::string& protocol, double level) {
  return protocol == "pair" ? "success ≥ " + fixed(100.0 * level, 0) + " %"
                            : "GT − floor ≤ " + fixed(level, 2) + " mm";
}

}  // namespace

Table fronts_table(const json& results) {
  const std::vector<FrontPoint> points = report::front_points(results);
  std::vector<std::string> protocols;
  for (const FrontPoint& p : points) {
    if (std::find(protocols.begin(), protocols.end(), p.protocol) == protocols.end())
      protocols.push_back(p.protocol);
  }
  std::ostringstream md, csv;
  md << "# Table 6: accuracy–latency fronts\n\n"
     << "Every variant and sweep point of the run, per protocol, pooled over its sequences. "
        "track and session: accuracy = GT RMSE − rigid floor of every tracked frame (median / "
        "95th percentile), latency per registered frame (median / 99th percentile); pair: the "
        "share of registrations within the floor + "
     << fixed(report::kPairSuccessMarginMm, 0)
     << " mm, the median gap, and the runtime. `front`: no other point is at least as "
        "accurate and at least as fast (`own`: none of its backend). Below each protocol: the "
        "fastest point of every backend that reaches each accuracy level, and how many times "
        "slower it is than the fastest backend there; speed-ups are read only from these rows "
        "(equal accuracy, one run).\n\n"
     << meta_line(results) << "\n";
  csv << "protocol,group,variant,settings,baseline,records,frames,accuracy_median_mm,"
         "accuracy_p95_mm,success,latency_median_s,latency_p99_s,on_front,on_own_front\n";
  for (const std::string& protocol : protocols) {
    const bool pair = protocol == "pair";
    md << "\n## " << protocol << "\n\n| backend | settings | front | "
       << (pair ? "success (%) | gap median / p95 (mm)" : "GT − floor median / p95 (mm) | frames")
       << " | latency median / p99 (ms) |\n|---|---|---|---:|---:|---:|\n";
    std::vector<std::string> groups;
    for (const FrontPoint& p : points) {
      if (p.protocol != protocol) continue;
      if (!p.baseline && std::find(groups.begin(), groups.end(), p.group) == groups.end())
        groups.push_back(p.group);
      md << "| " << p.group << (p.baseline ? " *(baseline)*" : "") << " | "
         << settings_text(p.point) << " | "
         << (p.baseline       ? "–"
             : p.on_front     ? "**front**"
             : p.on_own_front ? "own"
                              : "")
         << " | ";
      if (pair) {
        md << fixed(100.0 * p.success, 0) << " | " << fixed(p.accuracy_mm, 2) << " / "
           << fixed(p.accuracy_p95_mm, 2);
      } else {
        md << fixed(p.accuracy_mm, 2) << " / " << fixed(p.accuracy_p95_mm, 2) << " | " << p.frames;
      }
      md << " | " << fixed(1e3 * p.latency_median_s, 1) << " / " << fixed(1e3 * p.latency_p99_s, 1)
         << " |\n";
      csv << protocol << "," << p.group << ",\"" << p.variant << "\",\"" << settings_text(p.point)
          << "\"," << (p.baseline ? "true" : "false") << "," << p.records << "," << p.frames << ","
          << csv_number(p.accuracy_mm) << "," << csv_number(p.accuracy_p95_mm) << ","
          << csv_number(pair ? p.success : NAN) << "," << csv_number(p.latency_median_s) << ","
          << csv_number(p.latency_p99_s) << "," << (p.on_front ? "true" : "false") << ","
          << (p.on_own_front ? "true" : "false") << "\n";
    }
    md << "\nAt equal accuracy (" << protocol << "): the fastest point of each backend, median "
       << "latency in ms (× the fastest backend's at that level; – does not reach it).\n\n| level "
          "|";
    for (const std::string& g : groups) md << " " << g << " |";
    md << "\n|---|";
    for (std::size_t k = 0; k < groups.size(); ++k) md << "---:|";
    md << "\n";
    for (double level : levels_for(protocol)) {
      double fastest = INFINITY;
      for (const std::string& g : groups) {
        if (const FrontPoint* p = report::fastest_at(points, protocol, g, level))
          fastest = std::min(fastest, p->latency_median_s);
      }
      md << "| " << level_text(protocol, level) << " |";
      for (const std::string& g : groups) {
        const FrontPoint* p = report::fastest_at(points, protocol, g, level);
        md << " "
           << (p == nullptr ? "–"
                            : fixed(1e3 * p->latency_median_s, 1) + " (" +
                                  fixed(p->latency_median_s / fastest, 1) + "×)")
           << " |";
      }
      md << "\n";
    }
  }
  return {md.str(), csv.str()};
}

}  // namespace bathbench::harness
