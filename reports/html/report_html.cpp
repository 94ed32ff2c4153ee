#include "reports/html/report_html.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "datasets/io/atomic_file.hpp"
#include "reports/html/distribution_charts.hpp"
#include "reports/html/fronts_charts.hpp"
#include "reports/html/markdown.hpp"
#include "reports/html/perturbation_charts.hpp"
#include "reports/html/record_fields.hpp"
#include "reports/html/session_charts.hpp"
#include "reports/html/svg_chart.hpp"
#include "reports/html/viewer.hpp"
#include "reports/results/statistics.hpp"

namespace bathbench::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::vector<std::string> kPaperPostures = {"tilt", "twist", "arch", "arm_swing"};

std::string base64(const std::string& bytes) {
  static const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned n = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += abc[(n >> 18) & 63];
    out += abc[(n >> 12) & 63];
    out += abc[(n >> 6) & 63];
    out += abc[n & 63];
  }
  if (i < bytes.size()) {
    unsigned n = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) n |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += abc[(n >> 18) & 63];
    out += abc[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? abc[(n >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string text_of(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_null()) return "–";
  return v.dump();
}

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "–";
  char t[64];
  std::snprintf(t, sizeof t, "%.*f", digits, v);
  return t;
}

// ---- the runs, grouped by posture and variant (the tables' order) ----

struct Grouped {
  std::vector<std::string> postures;         // paper order first, then the rest sorted
  std::vector<std::string> variants;         // first appearance
  std::map<std::string, std::string> label;  // variant -> table label
  std::map<std::pair<std::string, std::string>, std::vector<const json*>> cells;
  std::string protocol;
};

Grouped group_runs(const json& results) {
  Grouped g;
  // A reference into results, never into a temporary: the cells keep pointers to the records.
  static const json kNoRuns = json::array();
  const json& runs = results.contains("runs") ? results.at("runs") : kNoRuns;
  std::set<std::string> protocols;
  for (const json& r : runs) protocols.insert(r.value("protocol", ""));
  g.protocol = protocols.count("pair") || protocols.empty() ? "pair" : *protocols.begin();
  std::set<std::string> others;
  for (const json& r : runs) {
    if (r.value("protocol", "") != g.protocol) continue;
    const std::string v = r.value("variant", r.value("backend", "?"));
    const std::string p = r.value("posture", "");
    if (std::find(g.variants.begin(), g.variants.end(), v) == g.variants.end()) {
      g.variants.push_back(v);
      const std::string label = r.value("label", v);
      g.label[v] = label == v ? v : label + " [" + v + "]";
    }
    if (std::find(kPaperPostures.begin(), kPaperPostures.end(), p) == kPaperPostures.end()) {
      others.insert(p);
    }
    g.cells[{p, v}].push_back(&r);
  }
  for (const auto& p : kPaperPostures) {
    for (const auto& v : g.variants) {
      if (g.cells.count({p, v})) {
        g.postures.push_back(p);
        break;
      }
    }
  }
  g.postures.insert(g.postures.end(), others.begin(), others.end());
  return g;
}

std::vector<double> numbers(const std::vector<const json*>& runs, const std::string& key) {
  std::vector<double> out;
  for (const json* r : runs) {
    const auto it = r->find(key);
    if (it != r->end() && it->is_number()) out.push_back(it->get<double>());
  }
  return out;
}

// Median over every record of the cell (repeats and subjects), whisker min–max.
BarValue median_bar(const std::vector<const json*>& runs, const std::string& key) {
  const auto v = numbers(runs, key);
  if (v.empty()) return {};
  return {results::finite_median(v), *std::min_element(v.begin(), v.end()),
          *std::max_element(v.begin(), v.end())};
}

BarChart chart_for(const Grouped& g, const std::string& key, const std::string& title,
                   const std::string& y_label) {
  BarChart c;
  c.title = title;
  c.y_label = y_label;
  c.groups = g.postures;
  for (const auto& v : g.variants) c.series.push_back(g.label.at(v));
  for (const auto& p : g.postures) {
    std::vector<BarValue> row;
    for (const auto& v : g.variants) {
      const auto it = g.cells.find({p, v});
      row.push_back(it == g.cells.end() ? BarValue{} : median_bar(it->second, key));
    }
    c.values.push_back(row);
  }
  return c;
}

std::string charts_section(const Grouped& g) {
  std::ostringstream s;
  s << "<section id=\"charts\"><h2>Charts</h2>\n";
  if (g.postures.empty()) {
    s << "<p>No runs to chart.</p></section>\n";
    return s.str();
  }
  s << "<p>Protocol <code>" << escape_html(g.protocol)
    << "</code>. Bars: the median over every record of a posture and backend (repeats and "
       "subjects); whiskers: their minimum and maximum. Hover a bar for its value.</p>\n";
  BarChart runtime =
      chart_for(g, "runtime_s", "Running time by posture and backend", "runtime [s]");
  runtime.width_px = 900;
  s << "<div class=\"charts\">" << bar_chart_svg(runtime) << "</div>\n";

  // RMSE and its chair-frame components; the components share one scale so they compare.
  std::vector<BarChart> axes = {
      chart_for(g, "rmse_x_mm", "RMSE x (lateral)", "RMSE x [mm]"),
      chart_for(g, "rmse_y_mm", "RMSE y (up)", "RMSE y [mm]"),
      chart_for(g, "rmse_z_mm", "RMSE z (toward the camera)", "RMSE z [mm]")};
  BarChart total = chart_for(g, "rmse_mm", "RMSE (Table 2)", "RMSE [mm]");
  total.width_px = 660;
  total.reference_label = "rigid floor (Kabsch), median";
  for (const auto& p : g.postures) {
    std::vector<const json*> all;
    for (const auto& v : g.variants) {
      const auto it = g.cells.find({p, v});
      if (it != g.cells.end()) all.insert(all.end(), it->second.begin(), it->second.end());
    }
    total.reference.push_back(results::finite_median(numbers(all, "floor_rmse_mm")));
  }
  double shared = 0.0;
  for (const auto& c : axes) shared = std::max(shared, nice_axis_max(c));
  s << "<div class=\"charts\">" << bar_chart_svg(total);
  for (auto& c : axes) {
    c.y_max = shared;
    c.width_px = 660;
    s << bar_chart_svg(c);
  }
  s << "</div>\n<p>RMSE as DESIGN.md defines it: ground-truth back points moved by the estimate "
       "against where the same surface points went, per chair axis (X lateral, Y up, Z toward "
       "the camera). The dashed line is the best any rigid transform can do on that posture "
       "(the back bends).</p>\n</section>\n";
  return s.str();
}

// Tables derived from the runs when the harness's table files are not there.
std::string derived_tables(const Grouped& g) {
  std::ostringstream s;
  s << "<p>No table files were found beside the results; these are derived from the runs "
       "(median over repeats and subjects).</p>\n<table>\n<tr><th>posture</th>";
  for (const auto& v : g.variants) {
    s << "<th>" << escape_html(g.label.at(v)) << "<br>runtime [s]</th><th>RMSE [mm]</th>";
  }
  s << "</tr>\n";
  for (const auto& p : g.postures) {
    s << "<tr><td>" << escape_html(p) << "</td>";
    for (const auto& v : g.variants) {
      const auto it = g.cells.find({p, v});
      const auto none = std::vector<const json*>{};
      const auto& runs = it == g.cells.end() ? none : it->second;
      s << "<td class=\"num\">" << fixed(results::finite_median(numbers(runs, "runtime_s")), 3)
        << "</td><td class=\"num\">" << fixed(results::finite_median(numbers(runs, "rmse_mm")), 2)
        << "</td>";
    }
    s << "</tr>\n";
  }
  s << "</table>\n";
  return s.str();
}

std::string tables_section(const std::string& out_dir, const Grouped& g) {
  std::vector<fs::path> files;
  if (fs::is_directory(out_dir)) {
    for (const auto& e : fs::directory_iterator(out_dir)) {
      const std::string name = e.path().filename().string();
      if (name.rfind("table", 0) == 0 && e.path().extension() == ".md") files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  std::ostringstream s;
  s << "<section id=\"tables\"><h2>Tables</h2>\n";
  if (files.empty()) s << derived_tables(g);
  for (const auto& f : files) {
    s << "<div class=\"table-file\"><p class=\"file\">" << escape_html(f.filename().string())
      << " (with a .csv beside it)</p>\n"
      << markdown_to_html(read_file(f.string())) << "</div>\n";
  }
  s << "</section>\n";
  return s.str();
}

// ---- figures ----

struct Figure {
  json info;
  fs::path png;
};

const std::vector<std::pair<std::string, std::string>>& figure_kinds() {
  static const std::vector<std::pair<std::string, std::string>> kinds = {
      {"back", "Body and back (Figure 9 analogue)"},
      {"regions", "Back regions (Figure 5 analogue)"},
      {"pair", "Alignment before and after motion (Figure 10 analogue)"},
      {"error", "Per-point error on the back"},
      {"error_maps", "Per-point error maps, normal and tangential: rigid against non-rigid"},
      {"path", "Preset and dynamic bathing paths (Figure 13 analogue)"},
      {"session_path", "Session keyframes: the path in use against the true path"},
      {"other", "Other images"}};
  return kinds;
}

std::size_t rank(const std::vector<std::string>& order, const std::string& key) {
  const auto it = std::find(order.begin(), order.end(), key);
  return static_cast<std::size_t>(it - order.begin());
}

std::vector<Figure> find_figures(const std::string& out_dir, const Grouped& g) {
  std::vector<Figure> figures;
  const fs::path dir = fs::path(out_dir) / "images";
  if (!fs::is_directory(dir)) return figures;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".png") continue;
    Figure f;
    f.png = e.path();
    fs::path side = e.path();
    side.replace_extension(".json");
    if (fs::exists(side)) {
      try {
        f.info = json::parse(read_file(side.string()));
      } catch (const json::exception& ex) {
        throw std::runtime_error(side.string() + ": not JSON: " + ex.what());
      }
      if (f.info.value("format", "") != "bathbench.figure/1") f.info = json::object();
    }
    if (!f.info.contains("kind")) {
      f.info = {{"kind", "other"}, {"title", e.path().filename().string()}, {"caption", ""}};
    }
    figures.push_back(std::move(f));
  }
  std::vector<std::string> postures = kPaperPostures;
  postures.insert(postures.end(), g.postures.begin(), g.postures.end());
  const auto key = [&](const Figure& f) {
    return std::make_tuple(rank(postures, f.info.value("posture", "")), f.info.value("posture", ""),
                           f.info.value("subject", ""),
                           rank(g.variants, f.info.value("backend", "")), f.png.filename());
  };
  std::sort(figures.begin(), figures.end(),
            [&](const Figure& a, const Figure& b) { return key(a) < key(b); });
  return figures;
}

std::string figures_section(const std::vector<Figure>& figures, const ReportOptions& o) {
  std::ostringstream s;
  s << "<section id=\"figures\"><h2>Figures</h2>\n";
  if (figures.empty()) s << "<p>No images were written for this run.</p>\n";
  for (const auto& note : o.notes) s << "<p class=\"note\">" << escape_html(note) << "</p>\n";
  for (const auto& [kind, heading] : figure_kinds()) {
    std::vector<const Figure*> of_kind;
    for (const auto& f : figures) {
      if (f.info.value("kind", "other") == kind) of_kind.push_back(&f);
    }
    if (of_kind.empty()) continue;
    s << "<h3>" << escape_html(heading) << "</h3>\n";
    // Alignment figures and error maps: one row per posture and subject with the backends
    // across, as in the paper's Figure 10; the other kinds in one flowing row.
    std::string row = "\n";  // never a real row name
    for (const Figure* f : of_kind) {
      const bool rows = kind == "pair" || kind == "error" || kind == "error_maps";
      const std::string who =
          rows ? f->info.value("posture", "") + " · " + f->info.value("subject", "") : "";
      if (who != row) {
        if (row != "\n") s << "</div>\n";
        if (!who.empty()) s << "<h4>" << escape_html(who) << "</h4>\n";
        s << "<div class=\"figures\">\n";
        row = who;
      }
      const std::string src = o.inline_images
                                  ? "data:image/png;base64," + base64(read_file(f->png.string()))
                                  : "images/" + f->png.filename().string();
      // Shown at the PNG's own size (discs stay crisp), scaled down only past 1360 px.
      const int w = f->info.value("width_px", 400);
      s << "<figure style=\"width:" << std::min(1360, w) << "px\"><img src=\"" << src << "\" alt=\""
        << escape_html(f->info.value("title", "")) << "\"";
      if (f->info.contains("width_px")) {
        s << " width=\"" << f->info.at("width_px").get<int>() << "\" height=\""
          << f->info.at("height_px").get<int>() << "\"";
      }
      s << "><figcaption><strong>" << escape_html(f->info.value("title", "")) << "</strong> "
        << escape_html(f->info.value("caption", "")) << " <span class=\"file\">"
        << escape_html(f->png.filename().string()) << "</span></figcaption></figure>\n";
    }
    s << "</div>\n";
  }
  s << "</section>\n";
  return s.str();
}

// ---- failed runs and meta ----

std::string failures_section(const json& results) {
  std::ostringstream rows;
  std::size_t n = 0, total = 0;
  if (results.contains("runs")) {
    for (const json& r : results.at("runs")) {
      ++total;
      if (r.value("status", "") == "ok") continue;
      ++n;
      rows << "<tr>";
      for (const char* k : {"protocol", "variant", "posture", "subject", "repeat", "status"}) {
        rows << "<td>" << escape_html(r.contains(k) ? text_of(r.at(k)) : "–") << "</td>";
      }
      rows << "</tr>\n";
    }
  }
  std::ostringstream s;
  s << "<section id=\"failures\"><h2>Runs that did not succeed</h2>\n";
  if (n == 0) {
    s << "<p>All " << total << " runs have status ok.</p>\n";
  } else {
    s << "<p>" << n << " of " << total << " runs did not have status ok; they are left out of "
      << "the charts' RMSE where they have no numbers.</p>\n<table><tr><th>protocol</th>"
      << "<th>variant</th><th>posture</th><th>subject</th><th>repeat</th><th>status</th></tr>\n"
      << rows.str() << "</table>\n";
  }
  s << "</section>\n";
  return s.str();
}

std::string meta_section(const json& results) {
  std::ostringstream s;
  s << "<section id=\"meta\"><h2>Run meta data</h2>\n";
  const json meta = results.value("meta", json::object());
  if (meta.empty()) s << "<p>results.json has no meta object.</p>\n";
  s << "<table class=\"meta\">\n";
  for (const auto& [k, v] : meta.items()) {
    if (v.is_structured()) continue;
    s << "<tr><th>" << escape_html(k) << "</th><td>" << escape_html(text_of(v)) << "</td></tr>\n";
  }
  s << "</table>\n";
  for (const auto& [k, v] : meta.items()) {
    if (!v.is_structured()) continue;
    s << "<details><summary>" << escape_html(k) << "</summary><pre>" << escape_html(v.dump(2))
      << "</pre></details>\n";
  }
  s << "</section>\n";
  return s.str();
}

const char* kStyle = R"(
body{font-family:system-ui,-apple-system,"Segoe UI",Helvetica,Arial,sans-serif;margin:24px auto;
max-width:1400px;padding:0 16px;color:#1b1b1b;line-height:1.4}
h1{margin-bottom:4px}h2{border-bottom:2px solid #ddd;padding-bottom:4px;margin-top:36px}
nav a{margin-right:14px}
table{border-collapse:collapse;margin:8px 0 16px;font-size:14px}
th,td{border:1px solid #ccc;padding:3px 8px;vertical-align:top}
th{background:#f3f3f3;text-align:left}td.num{text-align:right;font-variant-numeric:tabular-nums}
table.meta th{width:200px}
.charts{display:flex;flex-wrap:wrap;gap:12px;margin:8px 0}
.chart{border:1px solid #ddd}
.figures{display:flex;flex-wrap:wrap;gap:16px}
figure{margin:0;border:1px solid #ddd;padding:8px;max-width:100%;background:#fff}
figure img{max-width:100%;height:auto;display:block;border:1px solid #eee}
figcaption{font-size:13px;margin-top:6px}
.file{color:#777;font-size:12px}
.note{color:#8a4b00}
pre{background:#f7f7f7;padding:8px;overflow:auto;font-size:12px}
code{background:#f3f3f3;padding:0 3px}
)";

}  // namespace

std::string report_html(const std::string& out_dir, const json& results,
                        const ReportOptions& options) {
  const Grouped g = group_runs(results);
  const json meta = results.value("meta", json::object());
  std::ostringstream s;
  s << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>"
    << escape_html(options.title) << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n";
  s << "<h1>" << escape_html(options.title) << "</h1>\n<p>";
  for (const char* k : {"suite", "date", "git_revision", "git_dirty", "build_type"}) {
    if (!meta.contains(k)) continue;
    json v = meta.at(k);
    if (v.is_object()) v = v.value("name", v.value("file", json()));  // meta.suite: {file, name}
    if (v.is_structured() || v.is_null()) continue;
    s << escape_html(k) << ": <code>" << escape_html(text_of(v)) << "</code> ";
  }
  const std::size_t n_runs = results.contains("runs") ? results.at("runs").size() : 0;
  s << "· " << n_runs << " runs · " << g.variants.size() << " backends · " << g.postures.size()
    << " postures. Times in seconds, distances in millimetres.</p>\n";
  const std::string distributions = distribution_charts_section(results);
  const std::string perturbation = perturbation_charts_section(results);
  const std::string fronts = fronts_charts_section(results);
  const std::string sessions = session_charts_section(results);
  const std::string viewer = viewer_section(out_dir, options.three_dir);
  s << "<nav>" << (viewer.empty() ? "" : "<a href=\"#viewer\">3D view</a>")
    << "<a href=\"#tables\">Tables</a><a href=\"#charts\">Charts</a>"
    << (distributions.empty() ? "" : "<a href=\"#distributions\">Distributions</a>")
    << (fronts.empty() ? "" : "<a href=\"#fronts\">Fronts</a>")
    << (perturbation.empty() ? "" : "<a href=\"#perturbation\">Perturbation</a>")
    << (sessions.empty() ? "" : "<a href=\"#sessions\">Sessions</a>")
    << "<a href=\"#figures\">Figures</a><a href=\"#failures\">Failed runs</a><a "
       "href=\"#meta\">Meta data</a></nav>\n";
  if (std::find(g.variants.begin(), g.variants.end(), "3dcs_icp") != g.variants.end()) {
    s << "<p><strong>Note:</strong> the paper never defines its 3Dcs-ICP; bathbench reads it as "
         "3D Shape Context (3DSC) descriptors + SAC-IA + ICP.</p>\n";
  }
  // The 3D view first: what a reader opens the page to look at (and the screenshot test's view).
  s << viewer << tables_section(out_dir, g) << charts_section(g) << fronts << distributions
    << perturbation << sessions << figures_section(find_figures(out_dir, g), options)
    << failures_section(results) << meta_section(results) << "</body>\n</html>\n";
  return s.str();
}

void write_report_html(const std::string& out_dir, const json& results,
                       const ReportOptions& options) {
  fs::create_directories(out_dir);
  write_file_atomically((fs::path(out_dir) / "report.html").string(),
                        report_html(out_dir, results, options));
}

}  // namespace bathbench::report
