#include "bench/harness/tables.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

#include "bench/harness/protocols.hpp"  // median
#include "datasets/io/atomic_file.hpp"

namespace bathbench::harness {
namespace {

using nlohmann::json;
using Values = std::vector<double>;

// The paper's published numbers (Tables 1 and 2; shared/paper/README.md).
const std::map<std::string, std::map<std::string, double>>& paper_runtime_s() {
  static const std::map<std::string, std::map<std::string, double>> table = {
      {"paper",
       {{"tilt", 1.538},
        {"twist", 1.482},
        {"arch", 1.401},
        {"arm_swing", 1.274},
        {"average", 1.424}}},
      {"3dcs_icp",
       {{"tilt", 4.355},
        {"twist", 4.257},
        {"arch", 4.279},
        {"arm_swing", 3.953},
        {"average", 4.211}}},
      {"standard_cf",
       {{"tilt", 40.210},
        {"twist", 36.649},
        {"arch", 41.002},
        {"arm_swing", 35.704},
        {"average", 38.391}}},
  };
  return table;
}
constexpr double kPaperReductionVs3dcs = 66.18;      // [%]
constexpr double kPaperReductionVsStandard = 96.29;  // [%]

struct PaperRmse {
  double rmse, x, y, z;  // [mm]
};
const std::map<std::string, PaperRmse>& paper_rmse_mm() {
  static const std::map<std::string, PaperRmse> table = {
      {"tilt", {6.96, 4.97, 2.35, 3.48}},    {"twist", {7.14, 3.08, 2.39, 5.99}},
      {"arch", {7.74, 2.85, 3.07, 6.51}},    {"arm_swing", {3.20, 0.68, 1.63, 2.63}},
      {"average", {6.26, 2.89, 2.36, 4.65}},
  };
  return table;
}

const std::vector<std::string> kPaperPostures = {"tilt", "twist", "arch", "arm_swing"};

std::string posture_title(const std::string& posture) {
  static const std::map<std::string, std::string> names = {{"tilt", "tilting"},
                                                           {"twist", "twisting"},
                                                           {"arch", "arching"},
                                                           {"arm_swing", "arm swinging"},
                                                           {"sit_up", "sitting up"}};
  const auto it = names.find(posture);
  return it == names.end() ? (posture.empty() ? "(unknown)" : posture) : it->second;
}

double mean(const Values& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / double(v.size());
}

std::string fixed(double value, int digits) {
  if (!std::isfinite(value)) return "–";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

std::string csv_number(std::optional<double> value) {
  if (!value || !std::isfinite(*value)) return "";
  char text[64];
  std::snprintf(text, sizeof text, "%.6g", *value);
  return text;
}

struct Column {
  std::string variant, backend, label;
};

// The records of one protocol, grouped as the tables need them.
struct View {
  std::vector<Column> columns;        // variants in order of first appearance
  std::vector<std::string> postures;  // paper order first, then the rest sorted
  std::map<std::pair<std::string, std::string>, std::vector<const json*>> cells;  // posture,variant
};

View make_view(const json& results, const std::string& protocol) {
  View view;
  std::vector<std::string> others;
  for (const json& run : results.at("runs")) {
    if (run.value("protocol", "") != protocol) continue;
    const std::string variant = run.at("variant").get<std::string>();
    const std::string posture = run.value("posture", "");
    if (std::none_of(view.columns.begin(), view.columns.end(),
                     [&](const Column& c) { return c.variant == variant; })) {
      view.columns.push_back({variant, run.value("backend", variant), run.value("label", variant)});
    }
    if (std::find(kPaperPostures.begin(), kPaperPostures.end(), posture) == kPaperPostures.end() &&
        std::find(others.begin(), others.end(), posture) == others.end()) {
      others.push_back(posture);
    }
    view.cells[{posture, variant}].push_back(&run);
  }
  // Columns in the suite's order (meta.variants), whatever order the shards came in.
  const json order = results.value("meta", json::object()).value("variants", json::array());
  const auto rank = [&](const Column& c) {
    for (std::size_t i = 0; i < order.size(); ++i) {
      if (order[i] == c.variant) return i;
    }
    return order.size();
  };
  std::stable_sort(view.columns.begin(), view.columns.end(),
                   [&](const Column& a, const Column& b) { return rank(a) < rank(b); });
  for (const auto& p : kPaperPostures) {
    for (const auto& c : view.columns) {
      if (view.cells.count({p, c.variant})) {
        view.postures.push_back(p);
        break;
      }
    }
  }
  std::sort(others.begin(), others.end());
  view.postures.insert(view.postures.end(), others.begin(), others.end());
  return view;
}

std::string column_title(const Column& c) {
  return c.variant == c.backend ? c.label : c.label + " [" + c.variant + "]";
}

Values numbers(const std::vector<const json*>& runs, const std::string& key) {
  Values out;
  for (const json* run : runs) {
    const auto it = run->find(key);
    if (it != run->end() && it->is_number()) out.push_back(it->get<double>());
  }
  return out;
}

// Mean over sequences (subjects) of the median over repeats; NaN when nothing is there.
double per_sequence_mean(const std::vector<const json*>& runs, const std::string& key) {
  std::map<std::string, Values> by_sequence;
  for (const json* run : runs) {
    const auto it = run->find(key);
    if (it != run->end() && it->is_number()) {
      by_sequence[run->value("sequence", json()).dump()].push_back(it->get<double>());
    }
  }
  if (by_sequence.empty()) return NAN;
  Values medians;
  for (const auto& [sequence, values] : by_sequence) medians.push_back(median(values));
  return mean(medians);
}

int count_ok(const std::vector<const json*>& runs) {
  int n = 0;
  for (const json* run : runs) n += run->value("status", "") == "ok" ? 1 : 0;
  return n;
}

std::string meta_line(const json& results) {
  const json& meta = results.value("meta", json::object());
  std::ostringstream out;
  out << "Measured by bathbench: suite `" << meta.value("suite", json::object()).value("name", "?")
      << "`, git " << meta.value("git_revision", "?").substr(0, 12) << ", "
      << meta.value("threads", 0) << " thread(s) on " << meta.value("cpu_model", "?") << ", "
      << meta.value("build_type", "?") << " build, " << meta.value("date", "?") << ".";
  return out.str();
}

const Column* find_column(const View& view, const std::string& backend) {
  for (const auto& c : view.columns) {
    if (c.variant == backend) return &c;
  }
  for (const auto& c : view.columns) {
    if (c.backend == backend) return &c;
  }
  return nullptr;
}

}  // namespace

bool has_protocol(const json& results, const std::string& protocol) {
  for (const json& run : results.at("runs")) {
    if (run.value("protocol", "") == protocol) return true;
  }
  return false;
}

Table runtime_table(const json& results) {
  const View view = make_view(results, "pair");
  std::ostringstream md, csv;
  md << "# Table 1: running time per registration (s)\n\n"
     << "Pair protocol (the first frame registered onto the last, ground-truth back points as "
        "input). Each cell: the median over all timed repeats of both subjects, [min–max] in s; "
        "`paper (s)` is the paper's Table 1 (i5-10500, PCL 1.8.1). Data generation and file "
        "reading are outside the timed region.\n\n"
     << meta_line(results) << "\n\n| posture |";
  csv << "posture,variant,backend,label,median_s,min_s,max_s,runs,failed,paper_s\n";
  for (const auto& c : view.columns) {
    md << " " << column_title(c) << " (s) |";
    if (paper_runtime_s().count(c.backend)) md << " paper (s) |";
  }
  md << "\n|---|";
  for (const auto& c : view.columns)
    md << (paper_runtime_s().count(c.backend) ? "---:|---:|" : "---:|");
  md << "\n";

  std::map<std::string, Values> medians;  // variant -> per-posture medians
  std::map<std::string, std::map<std::string, double>> by_posture;  // variant -> posture -> median
  for (const auto& posture : view.postures) {
    md << "| " << posture_title(posture) << " |";
    for (const auto& c : view.columns) {
      const auto it = view.cells.find({posture, c.variant});
      const std::vector<const json*> runs =
          it == view.cells.end() ? std::vector<const json*>{} : it->second;
      const Values t = numbers(runs, "runtime_s");
      std::optional<double> paper;
      if (paper_runtime_s().count(c.backend) && paper_runtime_s().at(c.backend).count(posture)) {
        paper = paper_runtime_s().at(c.backend).at(posture);
      }
      if (t.empty()) {
        md << " – |";
      } else {
        const double m = median(t);
        medians[c.variant].push_back(m);
        by_posture[c.variant][posture] = m;
        md << " " << fixed(m, 3) << " [" << fixed(*std::min_element(t.begin(), t.end()), 3) << "–"
           << fixed(*std::max_element(t.begin(), t.end()), 3) << "] |";
      }
      if (paper_runtime_s().count(c.backend)) md << " " << (paper ? fixed(*paper, 3) : "–") << " |";
      csv << posture << "," << c.variant << "," << c.backend << ",\"" << c.label << "\","
          << csv_number(t.empty() ? std::nullopt : std::optional<double>(median(t))) << ","
          << csv_number(t.empty() ? std::nullopt
                                  : std::optional<double>(*std::min_element(t.begin(), t.end())))
          << ","
          << csv_number(t.empty() ? std::nullopt
                                  : std::optional<double>(*std::max_element(t.begin(), t.end())))
          << "," << runs.size() << "," << runs.size() - count_ok(runs) << "," << csv_number(paper)
          << "\n";
    }
    md << "\n";
  }
  std::map<std::string, double> average;
  md << "| **average** |";
  for (const auto& c : view.columns) {
    const bool have = medians.count(c.variant) != 0;
    if (have) average[c.variant] = mean(medians.at(c.variant));
    md << " " << (have ? fixed(average[c.variant], 3) : "–") << " |";
    std::optional<double> paper;
    if (paper_runtime_s().count(c.backend)) {
      paper = paper_runtime_s().at(c.backend).at("average");
      md << " " << fixed(*paper, 3) << " |";
    }
    csv << "average," << c.variant << "," << c.backend << ",\"" << c.label << "\","
        << csv_number(have ? std::optional<double>(average[c.variant]) : std::nullopt) << ",,,,,"
        << csv_number(paper) << "\n";
  }
  md << "\n\nThe average row is the mean of the posture rows, as in the paper. The reductions "
        "compare the averages over the postures both methods have: 1 − t_paper / t_other.\n";

  const Column* ours = find_column(view, "paper");
  const std::pair<const char*, double> rivals[] = {{"3dcs_icp", kPaperReductionVs3dcs},
                                                   {"standard_cf", kPaperReductionVsStandard}};
  for (const auto& [backend, paper_share] : rivals) {
    const Column* other = find_column(view, backend);
    if (ours == nullptr || other == nullptr) continue;
    // Over the postures both have (all of them in a complete run), as the paper's averages.
    Values mine, theirs;
    for (const auto& [posture, t] : by_posture[ours->variant]) {
      const auto it = by_posture[other->variant].find(posture);
      if (it == by_posture[other->variant].end()) continue;
      mine.push_back(t);
      theirs.push_back(it->second);
    }
    if (mine.empty()) continue;
    const double share = 100.0 * (1.0 - mean(mine) / mean(theirs));
    md << "\nReduction of the average time of " << column_title(*ours) << " against "
       << column_title(*other) << ": **" << fixed(share, 2)
       << " %** (paper: " << fixed(paper_share, 2) << " %).\n";
    csv << "reduction_vs_" << backend << "," << ours->variant << "," << ours->backend << ",\""
        << ours->label << "\"," << csv_number(share) << ",,,,," << csv_number(paper_share) << "\n";
  }
  return {md.str(), csv.str()};
}

Table rmse_table(const json& results) {
  const View view = make_view(results, "pair");
  std::ostringstream md, csv;
  md << "# Table 2: registration error (mm)\n\n"
     << "Pair protocol. RMSE over the ground-truth correspondences of the source's back points "
        "(DESIGN.md, metrics); x/y/z per axis of the chair frame (X lateral, Y up, Z toward the "
        "camera). Each value: the mean over subjects of the median over repeats, in mm. `rigid "
        "floor`: the RMSE of the best rigid transform (Kabsch), below which no rigid "
        "registration can go: the back deforms. `paper`: the paper's Table 2 (its algorithm "
        "only).\n\n"
     << meta_line(results) << "\n\n"
     << "| posture | backend | RMSE (mm) | x (mm) | y (mm) | z (mm) | rigid floor (mm) | gap to "
        "floor (mm) | rot. err. (deg) | trans. err. (mm) | ok / runs | paper RMSE (mm) | paper x "
        "(mm) | paper y (mm) | paper z (mm) |\n"
     << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  csv << "posture,variant,backend,label,rmse_mm,rmse_x_mm,rmse_y_mm,rmse_z_mm,floor_rmse_mm,"
         "gap_mm,rot_err_deg,trans_err_mm,nn_rmse_mm,ok,runs,paper_rmse_mm,paper_x_mm,"
         "paper_y_mm,paper_z_mm\n";
  const char* keys[] = {"rmse_mm",       "rmse_x_mm",   "rmse_y_mm",    "rmse_z_mm",
                        "floor_rmse_mm", "rot_err_deg", "trans_err_mm", "nn_rmse_mm"};
  std::map<std::string, std::map<std::string, Values>> rows;  // variant -> key -> per posture
  const auto emit = [&](const std::string& posture, const Column& c,
                        std::map<std::string, double> v, const std::string& counts, int ok, int n) {
    const double gap = v["rmse_mm"] - v["floor_rmse_mm"];
    std::optional<PaperRmse> paper;
    if (c.backend == "paper" && paper_rmse_mm().count(posture)) paper = paper_rmse_mm().at(posture);
    md << "| " << (posture == "average" ? "**average**" : posture_title(posture)) << " | "
       << column_title(c) << " | " << fixed(v["rmse_mm"], 2) << " | " << fixed(v["rmse_x_mm"], 2)
       << " | " << fixed(v["rmse_y_mm"], 2) << " | " << fixed(v["rmse_z_mm"], 2) << " | "
       << fixed(v["floor_rmse_mm"], 2) << " | " << fixed(gap, 2) << " | "
       << fixed(v["rot_err_deg"], 2) << " | " << fixed(v["trans_err_mm"], 2) << " | " << counts
       << " | ";
    if (paper) {
      md << fixed(paper->rmse, 2) << " | " << fixed(paper->x, 2) << " | " << fixed(paper->y, 2)
         << " | " << fixed(paper->z, 2) << " |\n";
    } else {
      md << " | | | |\n";
    }
    csv << posture << "," << c.variant << "," << c.backend << ",\"" << c.label << "\"";
    for (const char* key : keys) {
      csv << "," << csv_number(v[key]);
      if (std::string(key) == "floor_rmse_mm") csv << "," << csv_number(gap);
    }
    csv << "," << (ok >= 0 ? std::to_string(ok) : "") << "," << (n >= 0 ? std::to_string(n) : "")
        << "," << (paper ? csv_number(paper->rmse) : "") << ","
        << (paper ? csv_number(paper->x) : "") << "," << (paper ? csv_number(paper->y) : "") << ","
        << (paper ? csv_number(paper->z) : "") << "\n";
  };
  for (const auto& posture : view.postures) {
    for (const auto& c : view.columns) {
      const auto it = view.cells.find({posture, c.variant});
      if (it == view.cells.end()) continue;
      std::map<std::string, double> v;
      for (const char* key : keys) {
        v[key] = per_sequence_mean(it->second, key);
        if (std::isfinite(v[key])) rows[c.variant][key].push_back(v[key]);
      }
      const int ok = count_ok(it->second), n = static_cast<int>(it->second.size());
      emit(posture, c, v, std::to_string(ok) + " / " + std::to_string(n), ok, n);
    }
  }
  for (const auto& c : view.columns) {
    std::map<std::string, double> v;
    for (const char* key : keys) {
      const Values& per_posture = rows[c.variant][key];
      v[key] = per_posture.empty() ? NAN : mean(per_posture);
    }
    emit("average", c, v, "", -1, -1);
  }
  md << "\nThe average rows are the means of the posture rows, as in the paper. The paper's "
        "conclusion quotes other per-axis means (2.64 / 2.61 / 5.17 mm) than its Table 2; the "
        "table's are shown.\n";
  return {md.str(), csv.str()};
}

Table track_table(const json& results) {
  const View view = make_view(results, "track");
  std::ostringstream md, csv;
  md << "# Track protocol: per-frame latency and accumulated error\n\n"
     << "Frame k−1 registered onto frame k, warm-started from the previous increment, chained "
        "to frame 0. Latency per registration in s (median and 95th percentile over frames, "
        "then the median over repeats and the mean over subjects); the error of the chained "
        "transform at the last frame in mm.\n\n"
     << meta_line(results) << "\n\n"
     << "| posture | backend | frames | latency median (s) | latency p95 (s) | final RMSE (mm) | "
        "rigid floor (mm) | ok / runs |\n|---|---|---:|---:|---:|---:|---:|---:|\n";
  csv << "posture,variant,backend,label,frames,latency_median_s,latency_p95_s,rmse_mm,"
         "floor_rmse_mm,ok,runs\n";
  for (const auto& posture : view.postures) {
    for (const auto& c : view.columns) {
      const auto it = view.cells.find({posture, c.variant});
      if (it == view.cells.end()) continue;
      const auto& runs = it->second;
      const double frames =
          runs.empty() ? NAN : double(runs.front()->value("frame_latency_s", json::array()).size());
      const double lat = per_sequence_mean(runs, "latency_median_s");
      const double p95 = per_sequence_mean(runs, "latency_p95_s");
      const double rmse = per_sequence_mean(runs, "rmse_mm");
      const double floor_mm = per_sequence_mean(runs, "floor_rmse_mm");
      const int ok = count_ok(runs);
      md << "| " << posture_title(posture) << " | " << column_title(c) << " | " << fixed(frames, 0)
         << " | " << fixed(lat, 4) << " | " << fixed(p95, 4) << " | " << fixed(rmse, 2) << " | "
         << fixed(floor_mm, 2) << " | " << ok << " / " << runs.size() << " |\n";
      csv << posture << "," << c.variant << "," << c.backend << ",\"" << c.label << "\","
          << csv_number(frames) << "," << csv_number(lat) << "," << csv_number(p95) << ","
          << csv_number(rmse) << "," << csv_number(floor_mm) << "," << ok << "," << runs.size()
          << "\n";
    }
  }
  return {md.str(), csv.str()};
}

Table path_table(const json& results) {
  const View view = make_view(results, "scene");
  std::ostringstream md, csv;
  md << "# Table 3: path error of the paper's pipeline (scene protocol)\n\n"
     << "Preprocessing, back segmentation and the bow path on the first frame, each visited frame "
        "registered onto the previous one and the path moved with it (Section 3.3). Errors of "
        "the moved path against where its skin points really went, pooled over the frames, in "
        "mm; the brush tolerance is 12 mm along the skin normal (bristles) and 37.5 mm "
        "tangential (brush head radius). Each value: the mean over subjects.\n\n"
     << meta_line(results) << "\n\n"
     << "| posture | backend | frames | seg. IoU | path RMSE (mm) | max (mm) | normal max (mm) | "
        "tangential max (mm) | within tolerance (%) | flagged frames | ok / runs |\n"
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  csv << "posture,variant,backend,label,frames,seg_iou,path_rmse_mm,path_max_mm,"
         "path_normal_max_mm,path_tangential_max_mm,path_within_tolerance,frames_flagged,ok,"
         "runs\n";
  const char* keys[] = {"seg_iou",
                        "path_rmse_mm",
                        "path_max_mm",
                        "path_normal_max_mm",
                        "path_tangential_max_mm",
                        "path_within_tolerance",
                        "frames_flagged"};
  for (const auto& posture : view.postures) {
    for (const auto& c : view.columns) {
      const auto it = view.cells.find({posture, c.variant});
      if (it == view.cells.end()) continue;
      const auto& runs = it->second;
      double v[7];
      for (int k = 0; k < 7; ++k) v[k] = per_sequence_mean(runs, keys[k]);
      const double frames = per_sequence_mean(runs, "frames");
      const int ok = count_ok(runs);
      md << "| " << posture_title(posture) << " | " << column_title(c) << " | " << fixed(frames, 0)
         << " | " << fixed(v[0], 3) << " | " << fixed(v[1], 2) << " | " << fixed(v[2], 2) << " | "
         << fixed(v[3], 2) << " | " << fixed(v[4], 2) << " | " << fixed(100.0 * v[5], 1) << " | "
         << fixed(v[6], 1) << " | " << ok << " / " << runs.size() << " |\n";
      csv << posture << "," << c.variant << "," << c.backend << ",\"" << c.label << "\","
          << csv_number(frames);
      for (double x : v) csv << "," << csv_number(x);
      csv << "," << ok << "," << runs.size() << "\n";
    }
  }
  return {md.str(), csv.str()};
}

namespace {

constexpr const char* kTableNames[] = {"table1_runtime", "table2_rmse", "table_track",
                                       "table3_path"};

void write_table(const std::filesystem::path& dir, const char* name, const Table& table) {
  write_file_atomically((dir / (std::string(name) + ".md")).string(), table.markdown);
  write_file_atomically((dir / (std::string(name) + ".csv")).string(), table.csv);
}

}  // namespace

void write_tables(const std::string& out_dir, const json& results) {
  const std::filesystem::path dir(out_dir);
  write_table(dir, kTableNames[0], runtime_table(results));
  write_table(dir, kTableNames[1], rmse_table(results));
  if (has_protocol(results, "track")) write_table(dir, kTableNames[2], track_table(results));
  if (has_protocol(results, "scene")) write_table(dir, kTableNames[3], path_table(results));
}

std::vector<std::string> table_file_names() {
  std::vector<std::string> names;
  for (const char* name : kTableNames) {
    for (const char* ext : {".md", ".csv"}) names.push_back(name + std::string(ext));
  }
  return names;
}

}  // namespace bathbench::harness
