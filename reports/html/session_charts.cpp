#include "reports/html/session_charts.hpp"

#include <map>
#include <sstream>
#include <tuple>
#include <vector>

#include "reports/html/line_chart.hpp"
#include "reports/html/record_fields.hpp"
#include "reports/html/svg_chart.hpp"

namespace bathbench::report {
namespace {

using nlohmann::json;

std::string str(const json& r, const char* key) {
  return r.value(key, std::string());
}

LineSeries line(const json& r, const char* key, double scale, bool faint) {
  LineSeries l;
  l.name = str(r, "variant");
  l.x = record_series(r, "frame_time_s");
  l.y = record_series(r, key);
  for (double& y : l.y) y *= scale;
  l.faint = faint;
  return l;
}

}  // namespace

std::string session_charts_section(const json& results) {
  using Group = std::tuple<std::string, std::string, std::string, std::string>;
  std::vector<Group> order;
  std::map<Group, std::vector<const json*>> groups;
  std::map<std::tuple<std::string, std::string, std::string>, const json*> still;
  if (!results.contains("runs") || !results.at("runs").is_array()) return "";
  for (const json& r : results.at("runs")) {  // pointers into results: not a copy
    if (str(r, "protocol") != "session" || str(r, "status") != "ok") continue;
    const auto where =
        std::make_tuple(str(r, "scenario"), str(r, "subject"), str(r, "registers_onto"));
    if (str(r, "variant") == "identity") {
      still[where] = &r;
      continue;
    }
    const Group g{std::get<0>(where), std::get<1>(where), std::get<2>(where), str(r, "clock")};
    if (!groups.count(g)) order.push_back(g);
    groups[g].push_back(&r);
  }
  if (order.empty()) return "";
  std::ostringstream s;
  s << "<section id=\"sessions\"><h2>Sessions</h2>\n<p>Per frame of each session: the largest "
       "error along the skin normal over the path points in use at that frame's time (the 12 mm "
       "bristles dashed), each backend with the static path (identity) and the rigid oracle "
       "faint beside it; then the latency of every registered frame against the 33 ms between "
       "two D455 frames (log scale).</p>\n";
  for (const Group& g : order) {
    const auto& [session, subject, onto, clock] = g;
    s << "<h3>"
      << escape_xml(session + " · " + subject + " · onto " + onto + " · " + clock + " clock")
      << "</h3>\n<div class=\"charts\">";
    const json* oracle = nullptr;
    for (const json* r : groups[g]) {
      if (str(*r, "variant") == "rigid_oracle") oracle = r;
    }
    const auto where = std::make_tuple(session, subject, onto);
    for (const json* r : groups[g]) {
      if (r == oracle) continue;
      LineChart c;
      c.title = str(*r, "variant") + ": path error along the normal";
      c.x_label = "session time [s]";
      c.y_label = "max normal error [mm]";
      c.series.push_back(line(*r, "frame_path_normal_max_mm", 1.0, false));
      if (still.count(where))
        c.series.push_back(line(*still.at(where), "frame_path_normal_max_mm", 1.0, true));
      if (oracle != nullptr)
        c.series.push_back(line(*oracle, "frame_path_normal_max_mm", 1.0, true));
      c.reference = 12.0;
      c.reference_label = "12 mm bristles";
      s << line_chart_svg(c);
    }
    LineChart latency;
    latency.title = "latency per registered frame";
    latency.x_label = "session time [s]";
    latency.y_label = "latency [ms]";
    latency.log_y = true;
    for (const json* r : groups[g]) {
      if (r->value("baseline", false)) continue;
      latency.series.push_back(line(*r, "frame_latency_s", 1e3, false));
    }
    latency.reference = 1e3 / 30.0;
    latency.reference_label = "33 ms frame period";
    if (!latency.series.empty()) s << line_chart_svg(latency);
    s << "</div>\n";
  }
  s << "</section>\n";
  return s.str();
}

}  // namespace bathbench::report
