#pragma once
// Line charts over time as inline SVG text (the session protocol's error and latency over the
// session, issue 14), written like svg_chart.hpp's bar charts: no script, no network, the same
// results give the same bytes.
#include <limits>
#include <string>
#include <vector>

namespace bathbench::report {

struct LineSeries {
  std::string name;
  std::vector<double> x, y;  ///< NaN y: a gap in the line
  bool faint = false;        ///< drawn thin and light (the baselines beside a backend)
};

struct LineChart {
  std::string title;
  std::string x_label, y_label;  ///< with units
  std::vector<LineSeries> series;
  double reference = std::numeric_limits<double>::quiet_NaN();  ///< a dashed horizontal line
  std::string reference_label;
  bool reference_vertical = false;  ///< the dashed line at x = reference instead (a tolerance)
  bool log_y = false;  ///< decades from the smallest positive value (latencies)
  double y_max = 0.0;  ///< > 0: fixed top (linear axis)
  int width_px = 640;
  int height_px = 260;
};

/// An <svg> element meant to sit inside HTML5.
std::string line_chart_svg(const LineChart& chart);

}  // namespace bathbench::report
