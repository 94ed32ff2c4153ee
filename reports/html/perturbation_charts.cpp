#include "reports/html/perturbation_charts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "reports/html/svg_chart.hpp"

namespace bathbench::report {
namespace {

using nlohmann::json;

struct Count {
  int runs = 0, successes = 0;
};

// White (0 %) to a dark blue (100 %), readable in grey scale too; text flips to white on dark.
std::string fill(double share) {
  const double t = std::clamp(share, 0.0, 1.0);
  const int r = int(std::lround(255 - t * (255 - 8)));
  const int g = int(std::lround(255 - t * (255 - 69)));
  const int b = int(std::lround(255 - t * (255 - 148)));
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", r, g, b);
  return text;
}

std::string heat_map_svg(const std::string& title, const std::vector<double>& angles,
                         const std::vector<double>& offsets,
                         const std::map<std::pair<double, double>, Count>& cells) {
  const double cell_w = 46, cell_h = 26, left = 54, top = 40;
  const double W = left + cell_w * double(offsets.size()) + 12;
  const double H = top + cell_h * double(angles.size()) + 40;
  std::ostringstream s;
  s << "<svg class=\"chart\" width=\"" << svg_number(W, 0) << "\" height=\"" << svg_number(H, 0)
    << "\" viewBox=\"0 0 " << svg_number(W, 0) << ' ' << svg_number(H, 0)
    << "\" role=\"img\" aria-label=\"" << escape_xml(title) << "\">\n<rect x=\"0\" y=\"0\" width=\""
    << svg_number(W, 0) << "\" height=\"" << svg_number(H, 0) << "\" fill=\"#ffffff\"/>\n"
    << "<text x=\"" << svg_number(W / 2) << "\" y=\"16\" text-anchor=\"middle\" font-size=\"13\" "
    << "font-weight=\"bold\">" << escape_xml(title) << "</text>\n"
    << "<text x=\"" << svg_number(left + cell_w * double(offsets.size()) / 2) << "\" y=\"32\" "
    << "text-anchor=\"middle\" font-size=\"11\">start offset [mm]</text>\n";
  for (std::size_t o = 0; o < offsets.size(); ++o) {
    s << "<text x=\"" << svg_number(left + cell_w * (double(o) + 0.5)) << "\" y=\""
      << svg_number(top + cell_h * double(angles.size()) + 14)
      << "\" text-anchor=\"middle\" font-size=\"11\">" << svg_number(offsets[o], 0) << "</text>\n";
  }
  s << "<text x=\"" << svg_number(left + cell_w * double(offsets.size()) / 2) << "\" y=\""
    << svg_number(top + cell_h * double(angles.size()) + 30)
    << "\" text-anchor=\"middle\" font-size=\"11\">cells: successful starts [%]</text>\n";
  for (std::size_t a = 0; a < angles.size(); ++a) {
    const double y = top + cell_h * double(a);
    s << "<text x=\"" << svg_number(left - 6) << "\" y=\"" << svg_number(y + cell_h / 2 + 4)
      << "\" text-anchor=\"end\" font-size=\"11\">" << svg_number(angles[a], 0) << "°</text>\n";
    for (std::size_t o = 0; o < offsets.size(); ++o) {
      const double x = left + cell_w * double(o);
      const auto it = cells.find({angles[a], offsets[o]});
      if (it == cells.end() || it->second.runs == 0) continue;
      const double share = double(it->second.successes) / it->second.runs;
      s << "<rect x=\"" << svg_number(x) << "\" y=\"" << svg_number(y) << "\" width=\""
        << svg_number(cell_w) << "\" height=\"" << svg_number(cell_h) << "\" fill=\"" << fill(share)
        << "\" stroke=\"#ffffff\"><title>" << svg_number(angles[a], 0) << "°, "
        << svg_number(offsets[o], 0) << " mm: " << it->second.successes << " of " << it->second.runs
        << "</title></rect>\n<text x=\"" << svg_number(x + cell_w / 2) << "\" y=\""
        << svg_number(y + cell_h / 2 + 4) << "\" text-anchor=\"middle\" "
        << "font-size=\"11\" fill=\"" << (share > 0.55 ? "#ffffff" : "#000000") << "\">"
        << svg_number(100.0 * share, 0) << "</text>\n";
    }
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace

std::string perturbation_charts_section(const json& results) {
  if (!results.contains("runs") || !results.at("runs").is_array()) return "";
  using Sequence = std::pair<std::string, std::string>;
  std::vector<Sequence> sequences;
  std::map<Sequence, std::vector<std::string>> variants;
  std::map<std::pair<Sequence, std::string>, std::map<std::pair<double, double>, Count>> grid;
  std::set<double> angle_set, offset_set;
  for (const json& r : results.at("runs")) {
    if (r.value("protocol", "") != "perturbation") continue;
    if (!r.contains("perturbation_deg") || !r.contains("perturbation_mm")) continue;
    const Sequence s{r.value("scenario", ""), r.value("subject", "")};
    if (!variants.count(s)) sequences.push_back(s);
    const std::string v = r.value("variant", "");
    auto& names = variants[s];
    if (std::find(names.begin(), names.end(), v) == names.end()) names.push_back(v);
    const double a = r["perturbation_deg"].get<double>(), o = r["perturbation_mm"].get<double>();
    angle_set.insert(a);
    offset_set.insert(o);
    Count& c = grid[{s, v}][{a, o}];
    ++c.runs;
    if (r.value("success", false)) ++c.successes;
  }
  if (sequences.empty()) return "";
  const std::vector<double> angles(angle_set.begin(), angle_set.end());
  const std::vector<double> offsets(offset_set.begin(), offset_set.end());
  std::ostringstream s;
  s << "<section id=\"perturbation\"><h2>Robustness to the starting pose</h2>\n<p>Perturbation "
       "protocol: the pair registered from the best rigid transform turned by each angle (rows) "
       "about a random axis through the back's centroid and shifted by each offset (columns) "
       "along a random direction. Each cell: the share of seeded starts that ended within the "
       "rigid floor plus the margin (Table 5). <code>identity</code> keeps the start, "
       "<code>rigid_oracle</code> returns the answer.</p>\n";
  for (const Sequence& seq : sequences) {
    s << "<h3>" << escape_xml(seq.first + " · " + seq.second) << "</h3>\n<div class=\"charts\">";
    for (const std::string& v : variants[seq])
      s << heat_map_svg(v, angles, offsets, grid[{seq, v}]);
    s << "</div>\n";
  }
  s << "</section>\n";
  return s.str();
}

}  // namespace bathbench::report
