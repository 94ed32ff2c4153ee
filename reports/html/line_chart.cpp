#include "reports/html/line_chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "reports/html/svg_chart.hpp"

namespace bathbench::report {
namespace {

std::string num(double v, int digits = 1) {
  return svg_number(v, digits);
}

}  // namespace

std::string line_chart_svg(const LineChart& c) {
  const double W = c.width_px, H = c.height_px;
  const double left = 58, right = 12, top = 30;
  const std::size_t entries = c.series.size() + (c.reference_label.empty() ? 0 : 1);
  const double bottom = 40 + 20.0 * static_cast<double>((entries + 2) / 3);
  const double plot_w = W - left - right, plot_h = H - top - bottom;

  const bool x_ref = c.reference_vertical && std::isfinite(c.reference);
  const bool y_ref = !c.reference_vertical && std::isfinite(c.reference);
  double x_max = x_ref ? c.reference : 0.0, y_hi = y_ref ? c.reference : 0.0, y_lo = HUGE_VAL;
  for (const LineSeries& s : c.series) {
    for (std::size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
      if (!std::isfinite(s.y[k])) continue;
      x_max = std::max(x_max, s.x[k]);
      y_hi = std::max(y_hi, s.y[k]);
      if (s.y[k] > 0.0) y_lo = std::min(y_lo, s.y[k]);
    }
  }
  if (!(x_max > 0.0)) x_max = 1.0;
  // Linear: 0 .. a nice top. Log: whole decades around the positive values.
  double y_top = c.y_max > 0.0 ? c.y_max : 0.0, d_lo = 0.0, d_hi = 1.0;
  if (c.log_y) {
    if (!std::isfinite(y_lo)) y_lo = 1e-3;
    d_lo = std::floor(std::log10(y_lo));
    d_hi = std::max(d_lo + 1.0, std::ceil(std::log10(std::max(y_hi, y_lo))));
  } else if (!(y_top > 0.0)) {
    const double step = tick_step(y_hi > 0.0 ? y_hi : 1.0);
    y_top = step * std::ceil((y_hi > 0.0 ? y_hi : 1.0) / step - 1e-9);
  }
  const auto x_of = [&](double x) { return left + plot_w * std::clamp(x / x_max, 0.0, 1.0); };
  const auto y_of = [&](double y) {
    const double f = c.log_y
                         ? (std::log10(std::max(y, std::pow(10.0, d_lo))) - d_lo) / (d_hi - d_lo)
                         : y / y_top;
    return top + plot_h * (1.0 - std::clamp(f, 0.0, 1.0));
  };

  std::ostringstream s;
  s << "<svg class=\"chart\" width=\"" << c.width_px << "\" height=\"" << c.height_px
    << "\" viewBox=\"0 0 " << c.width_px << ' ' << c.height_px << "\" role=\"img\" aria-label=\""
    << escape_xml(c.title) << "\">\n<rect x=\"0\" y=\"0\" width=\"" << c.width_px << "\" height=\""
    << c.height_px << "\" fill=\"#ffffff\"/>\n";
  s << "<text x=\"" << num(W / 2) << "\" y=\"18\" text-anchor=\"middle\" font-size=\"14\" "
    << "font-weight=\"bold\">" << escape_xml(c.title) << "</text>\n";
  // y grid: linear ticks, or one line per decade.
  std::vector<std::pair<double, std::string>> y_ticks;
  if (c.log_y) {
    for (double d = d_lo; d <= d_hi + 1e-9; d += 1.0) {
      const double v = std::pow(10.0, d);
      y_ticks.push_back({v, num(v, d < 0 ? static_cast<int>(-d) : 0)});
    }
  } else {
    const double step = tick_step(y_top);
    for (int k = 0; k * step <= y_top * (1 + 1e-9); ++k)
      y_ticks.push_back({k * step, num(k * step, tick_digits(step))});
  }
  for (const auto& [v, label] : y_ticks) {
    s << "<line x1=\"" << num(left) << "\" y1=\"" << num(y_of(v)) << "\" x2=\""
      << num(left + plot_w) << "\" y2=\"" << num(y_of(v)) << "\" stroke=\"#e3e3e3\"/>\n<text x=\""
      << num(left - 6) << "\" y=\"" << num(y_of(v) + 4) << "\" text-anchor=\"end\" "
      << "font-size=\"11\">" << label << "</text>\n";
  }
  const double x_step = tick_step(x_max);
  for (int k = 0; k * x_step <= x_max * (1 + 1e-9); ++k) {
    s << "<text x=\"" << num(x_of(k * x_step)) << "\" y=\"" << num(top + plot_h + 14)
      << "\" text-anchor=\"middle\" font-size=\"11\">" << num(k * x_step, tick_digits(x_step))
      << "</text>\n";
  }
  s << "<text x=\"" << num(left + plot_w / 2) << "\" y=\"" << num(top + plot_h + 28)
    << "\" text-anchor=\"middle\" font-size=\"12\">" << escape_xml(c.x_label) << "</text>\n";
  s << "<text x=\"14\" y=\"" << num(top + plot_h / 2) << "\" font-size=\"12\" "
    << "text-anchor=\"middle\" transform=\"rotate(-90 14 " << num(top + plot_h / 2) << ")\">"
    << escape_xml(c.y_label) << "</text>\n";
  s << "<path d=\"M" << num(left) << ' ' << num(top) << "V" << num(top + plot_h) << "H"
    << num(left + plot_w) << "\" stroke=\"#000000\" fill=\"none\"/>\n";
  if (y_ref || x_ref) {
    const double x1 = x_ref ? x_of(c.reference) : left, x2 = x_ref ? x1 : left + plot_w;
    const double y1 = x_ref ? top : y_of(c.reference), y2 = x_ref ? top + plot_h : y1;
    s << "<line x1=\"" << num(x1) << "\" y1=\"" << num(y1) << "\" x2=\"" << num(x2) << "\" y2=\""
      << num(y2) << "\" stroke=\"#000000\" stroke-width=\"1.5\" stroke-dasharray=\"5 3\"/>\n";
  }
  // Lines: faint ones first, so that the backend's own line is on top.
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < c.series.size(); ++i) {
      const LineSeries& l = c.series[i];
      if (l.faint != (pass == 0)) continue;
      std::string d;
      bool pen_down = false;
      for (std::size_t k = 0; k < l.x.size() && k < l.y.size(); ++k) {
        if (!std::isfinite(l.y[k])) {
          pen_down = false;
          continue;
        }
        d += (pen_down ? "L" : "M") + num(x_of(l.x[k])) + ' ' + num(y_of(l.y[k]));
        pen_down = true;
      }
      s << "<path d=\"" << d << "\" fill=\"none\" stroke=\"" << series_color(i)
        << "\" stroke-width=\"" << (l.faint ? "1" : "1.5") << "\""
        << (l.faint ? " stroke-opacity=\"0.5\"" : "") << "><title>" << escape_xml(l.name)
        << "</title></path>\n";
    }
  }
  // Legend, three entries per row.
  const double col_w = plot_w / 3.0;
  for (std::size_t e = 0; e < entries; ++e) {
    const double x = left + col_w * static_cast<double>(e % 3);
    const double y = top + plot_h + 48 + 20.0 * static_cast<double>(e / 3);
    const bool is_ref = e == c.series.size();
    s << "<line x1=\"" << num(x) << "\" y1=\"" << num(y - 4) << "\" x2=\"" << num(x + 14)
      << "\" y2=\"" << num(y - 4) << "\" stroke=\"" << (is_ref ? "#000000" : series_color(e))
      << "\" stroke-width=\"2\"" << (is_ref ? " stroke-dasharray=\"5 3\"" : "") << "/>\n<text x=\""
      << num(x + 20) << "\" y=\"" << num(y) << "\" font-size=\"12\">"
      << escape_xml(is_ref ? c.reference_label : c.series[e].name) << "</text>\n";
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace bathbench::report
