#include "reports/html/distribution_charts.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <vector>

#include "reports/html/line_chart.hpp"
#include "reports/html/svg_chart.hpp"

namespace bathbench::report {
namespace {

using nlohmann::json;

// Per variant, in the order of first appearance: the values, or summed histogram counts.
struct Pool {
  std::vector<std::string> order;
  std::map<std::string, bool> baseline;
  std::map<std::string, std::vector<double>> values;
  std::map<std::string, std::vector<double>> counts;  // bins of bin_mm
  double bin_mm = 0.0;

  void note(const json& r) {
    const std::string v = r.value("variant", "");
    if (!baseline.count(v)) order.push_back(v);
    baseline[v] = r.value("baseline", false);
  }
  void add_value(const json& r, const json& value) {
    note(r);
    if (value.is_number()) values[r.value("variant", "")].push_back(value.get<double>());
  }
  void add_histogram(const json& r, const json& h) {
    if (!h.is_object() || !h.contains("counts") || !h["counts"].is_array()) return;
    note(r);
    bin_mm = h.value("bin_mm", 0.0);
    auto& sum = counts[r.value("variant", "")];
    const json& c = h["counts"];
    if (sum.size() < c.size()) sum.resize(c.size(), 0.0);
    for (std::size_t k = 0; k < c.size(); ++k) sum[k] += c[k].is_number() ? c[k].get<double>() : 0;
  }
};

std::string chart(const Pool& pool, const std::string& title, const std::string& x_label,
                  double reference, const std::string& reference_label) {
  LineChart c;
  c.title = title;
  c.x_label = x_label;
  c.y_label = "share at or below";
  c.y_max = 1.0;
  c.width_px = 660;
  c.reference = reference;
  c.reference_label = reference_label;
  c.reference_vertical = true;
  for (const std::string& v : pool.order) {
    LineSeries s = pool.counts.count(v)
                       ? cumulative_from_counts(v, pool.counts.at(v), pool.bin_mm)
                       : cumulative_from_values(
                             v, pool.values.count(v) ? pool.values.at(v) : std::vector<double>{});
    if (s.x.empty()) continue;
    s.faint = pool.baseline.at(v);
    c.series.push_back(s);
  }
  return c.series.empty() ? "" : line_chart_svg(c);
}

}  // namespace

LineSeries cumulative_from_values(const std::string& name, std::vector<double> v) {
  LineSeries s;
  s.name = name;
  std::sort(v.begin(), v.end());
  const double n = double(v.size());
  for (std::size_t k = 0; k < v.size(); ++k) {
    s.x.push_back(v[k]);
    s.y.push_back(double(k) / n);
    s.x.push_back(v[k]);
    s.y.push_back(double(k + 1) / n);
  }
  return s;
}

LineSeries cumulative_from_counts(const std::string& name, const std::vector<double>& counts,
                                  double bin_mm) {
  LineSeries s;
  s.name = name;
  double total = 0.0, sum = 0.0;
  for (double c : counts) total += c;
  if (!(total > 0.0)) return s;
  s.x.push_back(0.0);
  s.y.push_back(0.0);
  for (std::size_t k = 0; k < counts.size(); ++k) {
    sum += counts[k];
    s.x.push_back(bin_mm * double(k + 1));
    s.y.push_back(sum / total);
  }
  return s;
}

std::string distribution_charts_section(const json& results) {
  if (!results.contains("runs") || !results.at("runs").is_array()) return "";
  Pool pair, track, scene;
  std::map<std::string, Pool> session;  // by clock
  std::vector<std::string> clocks;
  for (const json& r : results.at("runs")) {
    const std::string protocol = r.value("protocol", "");
    // Repeats of one registration give one answer: the first repeat stands for them.
    if (r.value("repeat", 0) != 0 && (protocol == "pair" || protocol == "track")) continue;
    if (protocol == "pair" && r.contains("rmse_mm")) {
      pair.add_value(r, r["rmse_mm"]);
    } else if (protocol == "track" && r.contains("frame_rmse_mm") &&
               r["frame_rmse_mm"].is_array()) {
      for (const json& v : r["frame_rmse_mm"]) track.add_value(r, v);
    } else if (protocol == "scene" && r.contains("scored_point_error_histogram")) {
      scene.add_histogram(r, r["scored_point_error_histogram"]);
    } else if (protocol == "session" && r.contains("point_error_histogram")) {
      const std::string clock = r.value("clock", "");
      if (!session.count(clock)) clocks.push_back(clock);
      session[clock].add_histogram(r, r["point_error_histogram"]);
    }
  }
  std::ostringstream charts;
  charts << chart(pair, "pair: ground-truth RMSE per registration", "GT RMSE [mm]", NAN, "")
         << chart(track, "track: ground-truth RMSE per tracked frame (chained to frame 0)",
                  "GT RMSE [mm]", NAN, "")
         << chart(scene, "scene: error of every path point on the frames after the reference",
                  "path point error [mm]", 12.0, "12 mm bristles");
  for (const std::string& clock : clocks) {
    charts << chart(session.at(clock),
                    "session (" + clock + " clock): error of every path point on every frame",
                    "path point error [mm]", 12.0, "12 mm bristles");
  }
  if (charts.str().empty()) return "";
  return "<section id=\"distributions\"><h2>Error distributions</h2>\n<p>Cumulative: the share "
         "of registrations (pair: every sequence, the first repeat), tracked frames (track) or "
         "path points (scene and session: every scored frame × path point, its error the length "
         "of the normal and tangential components, in 0.5 mm bins) whose error is at most x, "
         "pooled over the postures and subjects of the run. Baselines faint.</p>\n<div "
         "class=\"charts\">" +
         charts.str() + "</div>\n</section>\n";
}

}  // namespace bathbench::report
