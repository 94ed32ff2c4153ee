#include "reports/html/svg_chart.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace bathbench::report {
namespace {

std::string num(double v, int digits = 1) {
  return svg_number(v, digits);
}

}  // namespace

// Tick step of 1, 2 or 5 × 10^k giving about five ticks up to top.
double tick_step(double top) {
  if (!(top > 0.0)) return 1.0;
  const double raw = top / 5.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10.0 * p;
}

int tick_digits(double step) {
  return step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
}

namespace {

double data_max(const BarChart& c) {
  double m = 0.0;
  for (const auto& g : c.values) {
    for (const auto& v : g) {
      for (double x : {v.value, v.hi}) {
        if (std::isfinite(x)) m = std::max(m, x);
      }
    }
  }
  for (double r : c.reference) {
    if (std::isfinite(r)) m = std::max(m, r);
  }
  return m;
}

}  // namespace

std::string svg_number(double v, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

std::string escape_xml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char ch : text) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

std::string series_color(std::size_t i) {
  static const std::array<const char*, 8> palette = {"#0072B2", "#D55E00", "#009E73", "#E69F00",
                                                     "#CC79A7", "#56B4E9", "#F0E442", "#000000"};
  return palette[i % palette.size()];
}

double nice_axis_max(const BarChart& chart) {
  const double m = data_max(chart);
  if (!(m > 0.0)) return 1.0;
  const double step = tick_step(m);
  return std::ceil(m / step - 1e-9) * step;
}

std::string bar_chart_svg(const BarChart& c) {
  const double W = c.width_px, H = c.height_px;
  // Legend under the axis, as many entries per row as fit at about 210 px each.
  const std::size_t n_entries = c.series.size() + (c.reference_label.empty() ? 0 : 1);
  const std::size_t per_row = std::max<std::size_t>(1, static_cast<std::size_t>((W - 70) / 210));
  const double left = 58, right = 12, top = 30;
  const double legend_h = 22.0 * static_cast<double>((n_entries + per_row - 1) / per_row);
  const double bottom = 40 + legend_h;
  const double plot_w = W - left - right, plot_h = H - top - bottom;
  const double y_top = c.y_max > 0.0 ? c.y_max : nice_axis_max(c);
  const double step = tick_step(y_top);
  const auto y_of = [&](double v) {
    return top + plot_h * (1.0 - std::clamp(v / y_top, 0.0, 1.0));
  };

  std::ostringstream s;
  s << "<svg class=\"chart\" width=\"" << c.width_px << "\" height=\"" << c.height_px
    << "\" viewBox=\"0 0 " << c.width_px << ' ' << c.height_px << "\" role=\"img\" aria-label=\""
    << escape_xml(c.title) << "\">\n";
  s << "<rect x=\"0\" y=\"0\" width=\"" << c.width_px << "\" height=\"" << c.height_px
    << "\" fill=\"#ffffff\"/>\n";
  s << "<text x=\"" << num(W / 2)
    << "\" y=\"18\" text-anchor=\"middle\" font-size=\"14\" "
       "font-weight=\"bold\">"
    << escape_xml(c.title) << "</text>\n";
  // Grid and y ticks.
  const int digits = tick_digits(step);
  for (int k = 0; k * step <= y_top * (1 + 1e-9); ++k) {
    const double v = k * step, y = y_of(v);
    s << "<line x1=\"" << num(left) << "\" y1=\"" << num(y) << "\" x2=\"" << num(left + plot_w)
      << "\" y2=\"" << num(y) << "\" stroke=\"#e3e3e3\"/>\n";
    s << "<text x=\"" << num(left - 6) << "\" y=\"" << num(y + 4)
      << "\" text-anchor=\"end\" font-size=\"11\">" << num(v, digits) << "</text>\n";
  }
  s << "<text x=\"14\" y=\"" << num(top + plot_h / 2) << "\" font-size=\"12\" "
    << "text-anchor=\"middle\" transform=\"rotate(-90 14 " << num(top + plot_h / 2) << ")\">"
    << escape_xml(c.y_label) << "</text>\n";
  s << "<line x1=\"" << num(left) << "\" y1=\"" << num(top + plot_h) << "\" x2=\""
    << num(left + plot_w) << "\" y2=\"" << num(top + plot_h) << "\" stroke=\"#000000\"/>\n";
  s << "<line x1=\"" << num(left) << "\" y1=\"" << num(top) << "\" x2=\"" << num(left) << "\" y2=\""
    << num(top + plot_h) << "\" stroke=\"#000000\"/>\n";

  // Bars: each group takes an equal slot; bars fill 80 % of it.
  const std::size_t ng = std::max<std::size_t>(c.groups.size(), 1);
  const std::size_t ns = std::max<std::size_t>(c.series.size(), 1);
  const double slot = plot_w / static_cast<double>(ng);
  const double bar_w = 0.8 * slot / static_cast<double>(ns);
  for (std::size_t g = 0; g < c.groups.size(); ++g) {
    const double x0 = left + slot * static_cast<double>(g) + 0.1 * slot;
    for (std::size_t k = 0; k < c.series.size(); ++k) {
      const BarValue v =
          g < c.values.size() && k < c.values[g].size() ? c.values[g][k] : BarValue{};
      const double x = x0 + bar_w * static_cast<double>(k);
      if (!std::isfinite(v.value)) {
        s << "<text x=\"" << num(x + bar_w / 2) << "\" y=\"" << num(top + plot_h - 4)
          << "\" text-anchor=\"middle\" font-size=\"9\" fill=\"#777777\">n/a</text>\n";
        continue;
      }
      const double y = y_of(v.value);
      s << "<rect x=\"" << num(x + 1) << "\" y=\"" << num(y) << "\" width=\""
        << num(std::max(bar_w - 2, 1.0)) << "\" height=\"" << num(top + plot_h - y) << "\" fill=\""
        << series_color(k) << "\"><title>" << escape_xml(c.series[k]) << ", "
        << escape_xml(c.groups[g]) << ": " << num(v.value, 3) << "</title></rect>\n";
      if (std::isfinite(v.lo) && std::isfinite(v.hi) && v.hi > v.lo) {
        const double xm = x + bar_w / 2, ya = y_of(v.lo), yb = y_of(v.hi);
        s << "<path d=\"M" << num(xm) << ' ' << num(ya) << "V" << num(yb) << "M" << num(xm - 3)
          << ' ' << num(ya) << "h6M" << num(xm - 3) << ' ' << num(yb)
          << "h6\" stroke=\"#333333\" fill=\"none\"/>\n";
      }
    }
    if (g < c.reference.size() && std::isfinite(c.reference[g])) {
      const double y = y_of(c.reference[g]);
      s << "<line x1=\"" << num(x0 - 0.05 * slot) << "\" y1=\"" << num(y) << "\" x2=\""
        << num(x0 + 0.85 * slot) << "\" y2=\"" << num(y)
        << "\" stroke=\"#000000\" stroke-width=\"1.5\" stroke-dasharray=\"5 3\"/>\n";
    }
    s << "<text x=\"" << num(left + slot * (static_cast<double>(g) + 0.5)) << "\" y=\""
      << num(top + plot_h + 16) << "\" text-anchor=\"middle\" font-size=\"12\">"
      << escape_xml(c.groups[g]) << "</text>\n";
  }

  std::vector<std::pair<std::string, std::string>> entries;
  for (std::size_t k = 0; k < c.series.size(); ++k)
    entries.push_back({c.series[k], series_color(k)});
  if (!c.reference_label.empty()) entries.push_back({c.reference_label, ""});
  const double col_w = plot_w / static_cast<double>(per_row);
  for (std::size_t e = 0; e < entries.size(); ++e) {
    const double x = left + col_w * static_cast<double>(e % per_row);
    const double y = top + plot_h + 34 + 22.0 * static_cast<double>(e / per_row);
    if (entries[e].second.empty()) {
      s << "<line x1=\"" << num(x) << "\" y1=\"" << num(y - 4) << "\" x2=\"" << num(x + 14)
        << "\" y2=\"" << num(y - 4)
        << "\" stroke=\"#000000\" stroke-width=\"1.5\" stroke-dasharray=\"5 3\"/>\n";
    } else {
      s << "<rect x=\"" << num(x) << "\" y=\"" << num(y - 10) << "\" width=\"14\" height=\"12\" "
        << "fill=\"" << entries[e].second << "\"/>\n";
    }
    s << "<text x=\"" << num(x + 20) << "\" y=\"" << num(y) << "\" font-size=\"12\">"
      << escape_xml(entries[e].first) << "</text>\n";
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace bathbench::report
