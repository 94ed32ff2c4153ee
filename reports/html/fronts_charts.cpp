#include "reports/html/fronts_charts.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "reports/html/fronts.hpp"
#include "reports/html/svg_chart.hpp"

namespace bathbench::report {
namespace {

std::string n1(double v) {
  return svg_number(v, 1);
}

std::string scatter_svg(const std::vector<FrontPoint>& all, const std::string& protocol) {
  std::vector<const FrontPoint*> pts;
  std::vector<std::string> groups;
  for (const FrontPoint& p : all) {
    if (p.protocol != protocol || p.baseline || !std::isfinite(p.latency_median_s) ||
        !(p.latency_median_s > 0.0))
      continue;
    pts.push_back(&p);
    if (std::find(groups.begin(), groups.end(), p.group) == groups.end()) groups.push_back(p.group);
  }
  if (pts.empty()) return "";
  const bool pair = protocol == "pair";
  const auto y_value = [&](const FrontPoint& p) {
    return pair ? 100.0 * p.success : p.accuracy_mm;
  };
  double lo = HUGE_VAL, hi = 0.0, y_hi = pair ? 100.0 : 0.0;
  for (const FrontPoint* p : pts) {
    lo = std::min(lo, 1e3 * p->latency_median_s);
    hi = std::max(hi, 1e3 * p->latency_median_s);
    if (std::isfinite(y_value(*p))) y_hi = std::max(y_hi, y_value(*p));
  }
  const double d_lo = std::floor(std::log10(lo)),
               d_hi = std::max(d_lo + 1, std::ceil(std::log10(hi)));
  const double step = tick_step(y_hi > 0 ? y_hi : 1.0);
  const double y_top = step * std::ceil((y_hi > 0 ? y_hi : 1.0) / step - 1e-9);
  const double W = 700, left = 58, right = 12, top = 30;
  const double legend_rows = std::ceil(double(groups.size()) / 3.0);
  const double H = 300 + 20 * legend_rows, bottom = 46 + 20 * legend_rows;
  const double pw = W - left - right, ph = H - top - bottom;
  const auto x_of = [&](double ms) { return left + pw * (std::log10(ms) - d_lo) / (d_hi - d_lo); };
  const auto y_of = [&](double y) { return top + ph * (1.0 - std::clamp(y / y_top, 0.0, 1.0)); };
  const std::string title = protocol + ": accuracy against latency";
  std::ostringstream s;
  s << "<svg class=\"chart\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W
    << ' ' << H << "\" role=\"img\" aria-label=\"" << escape_xml(title)
    << "\">\n<rect x=\"0\" y=\"0\" "
    << "width=\"" << W << "\" height=\"" << H << "\" fill=\"#ffffff\"/>\n<text x=\"" << n1(W / 2)
    << "\" y=\"18\" text-anchor=\"middle\" font-size=\"14\" font-weight=\"bold\">"
    << escape_xml(title) << "</text>\n";
  for (int k = 0; k * step <= y_top * (1 + 1e-9); ++k) {
    const double y = y_of(k * step);
    s << "<line x1=\"" << n1(left) << "\" y1=\"" << n1(y) << "\" x2=\"" << n1(left + pw)
      << "\" y2=\"" << n1(y) << "\" stroke=\"#e3e3e3\"/>\n<text x=\"" << n1(left - 6) << "\" y=\""
      << n1(y + 4) << "\" text-anchor=\"end\" font-size=\"11\">"
      << svg_number(k * step, tick_digits(step)) << "</text>\n";
  }
  for (double d = d_lo; d <= d_hi + 1e-9; d += 1.0) {
    const double x = x_of(std::pow(10.0, d));
    s << "<line x1=\"" << n1(x) << "\" y1=\"" << n1(top) << "\" x2=\"" << n1(x) << "\" y2=\""
      << n1(top + ph) << "\" stroke=\"#e3e3e3\"/>\n<text x=\"" << n1(x) << "\" y=\""
      << n1(top + ph + 14) << "\" text-anchor=\"middle\" font-size=\"11\">"
      << svg_number(std::pow(10.0, d), d < 0 ? int(-d) : 0) << "</text>\n";
  }
  s << "<text x=\"" << n1(left + pw / 2) << "\" y=\"" << n1(top + ph + 30)
    << "\" text-anchor=\"middle\" font-size=\"12\">median latency per "
    << (pair ? "registration" : "registered frame") << " [ms, log]</text>\n<text x=\"14\" y=\""
    << n1(top + ph / 2) << "\" font-size=\"12\" text-anchor=\"middle\" transform=\"rotate(-90 14 "
    << n1(top + ph / 2) << ")\">"
    << (pair ? "success within floor + 2 mm [%]" : "GT RMSE − floor, median [mm]") << "</text>\n";
  s << "<path d=\"M" << n1(left) << ' ' << n1(top) << "V" << n1(top + ph) << "H" << n1(left + pw)
    << "\" stroke=\"#000000\" fill=\"none\"/>\n";
  for (std::size_t g = 0; g < groups.size(); ++g) {
    std::vector<const FrontPoint*> own;
    for (const FrontPoint* p : pts)
      if (p->group == groups[g] && p->on_own_front && std::isfinite(y_value(*p))) own.push_back(p);
    std::sort(own.begin(), own.end(), [](const FrontPoint* a, const FrontPoint* b) {
      return a->latency_median_s < b->latency_median_s;
    });
    std::string d;
    for (const FrontPoint* p : own)
      d += (d.empty() ? "M" : "L") + n1(x_of(1e3 * p->latency_median_s)) + ' ' +
           n1(y_of(y_value(*p)));
    if (own.size() > 1)
      s << "<path d=\"" << d << "\" fill=\"none\" stroke=\"" << series_color(g)
        << "\" stroke-width=\"1.2\"/>\n";
    for (const FrontPoint* p : pts) {
      if (p->group != groups[g] || !std::isfinite(y_value(*p))) continue;
      s << "<circle cx=\"" << n1(x_of(1e3 * p->latency_median_s)) << "\" cy=\""
        << n1(y_of(y_value(*p))) << "\" r=\"" << (p->on_front ? 5 : 3.5) << "\" fill=\""
        << series_color(g) << "\""
        << (p->on_own_front ? "" : " fill-opacity=\"0.25\" stroke-opacity=\"0.25\"")
        << (p->on_front ? " stroke=\"#000000\"" : "") << "><title>" << escape_xml(p->variant)
        << ": " << svg_number(1e3 * p->latency_median_s, 1) << " ms, "
        << (pair ? svg_number(100.0 * p->success, 0) + " %" : svg_number(p->accuracy_mm, 2) + " mm")
        << "</title></circle>\n";
    }
    const double lx = left + (pw / 3.0) * double(g % 3), ly = top + ph + 48 + 20.0 * double(g / 3);
    s << "<circle cx=\"" << n1(lx + 6) << "\" cy=\"" << n1(ly - 4) << "\" r=\"4\" fill=\""
      << series_color(g) << "\"/>\n<text x=\"" << n1(lx + 16) << "\" y=\"" << n1(ly)
      << "\" font-size=\"12\">" << escape_xml(groups[g]) << "</text>\n";
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace

std::string fronts_charts_section(const nlohmann::json& results) {
  if (!has_sweep(results)) return "";
  const std::vector<FrontPoint> points = front_points(results);
  std::vector<std::string> protocols;
  for (const FrontPoint& p : points)
    if (std::find(protocols.begin(), protocols.end(), p.protocol) == protocols.end())
      protocols.push_back(p.protocol);
  std::ostringstream charts;
  for (const std::string& protocol : protocols) charts << scatter_svg(points, protocol);
  if (charts.str().empty()) return "";
  return "<section id=\"fronts\"><h2>Accuracy–latency fronts</h2>\n<p>Every variant and sweep "
         "point (Table 6): points on the front (no other point as accurate and as fast) large "
         "with a black ring, each backend's own front joined, dominated points faint. Lower is "
         "better for the GT RMSE − floor, higher for the pair's success; left is faster.</p>\n"
         "<div class=\"charts\">" +
         charts.str() + "</div>\n</section>\n";
}

}  // namespace bathbench::report
