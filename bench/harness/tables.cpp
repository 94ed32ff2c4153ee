#include "bench/harness/tables.hpp"

#include "reports/html/fronts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

#include "bench/harness/protocols.hpp"  // median
#include "bench/harness/table_format.hpp"
#include "datasets/io/atomic_file.hpp"
#include "reports/html/fronts.hpp"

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

struct Column {
  std::string variant, backend, label;
  bool baseline = false;  ///< a harness baseline (identity, rigid_oracle), no registration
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
      view.columns.push_back({variant, run.value("backend", variant), run.value("label", variant),
                              run.value("baseline", false)});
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

// A record of a sequence without ground truth (recorded data): scene records say so, pair and
// track records have no ground-truth correspondences (n_points 0).
bool has_truth(const json& run) {
  if (run.contains("ground_truth")) return run.value("ground_truth", false);
  return run.value("n_points", 0) > 0;
}

bool none_has_truth(const std::vector<const json*>& runs) {
  return std::none_of(runs.begin(), runs.end(), [](const json* r) { return has_truth(*r); });
}

// A ground-truth column: "n/a (no ground truth)" where the sequences have none, rather than a
// dash that reads as a failed run.
std::string gt_cell(double value, int digits, bool no_truth) {
  return no_truth && !std::isfinite(value) ? "n/a (no ground truth)" : fixed(value, digits);
}

// Landmark columns (issue 18) appear only when some record of the protocol has the figure, so
// tables of runs without landmarks.json stay as they were.
bool any_landmarks(const View& view) {
  for (const auto& [cell, runs] : view.cells) {
    for (const json* r : runs) {
      if (r->contains("landmark_rmse_mm")) return true;
    }
  }
  return false;
}

std::string landmark_cell(const std::vector<const json*>& runs, double value) {
  const bool none = std::none_of(runs.begin(), runs.end(),
                                 [](const json* r) { return r->contains("landmark_rmse_mm"); });
  return none ? "n/a (no landmarks)" : fixed(value, 2);
}

int count_ok(const std::vector<const json*>& runs) {
  int n = 0;
  for (const json* run : runs) n += run->value("status", "") == "ok" ? 1 : 0;
  return n;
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
  View view = make_view(results, "pair");
  // The baselines do no registration: their time says nothing (as in the gate's speed check).
  view.columns.erase(std::remove_if(view.columns.begin(), view.columns.end(),
                                    [](const Column& c) { return c.baseline; }),
                     view.columns.end());
  std::ostringstream md, csv;
  md << "# Table 1: running time per registration (s)\n\n"
     << "Pair protocol (the first frame registered onto the last, ground-truth back points as "
        "input). Each cell: the median over all timed repeats of both subjects, [min–max] in s; "
        "`paper (s)` is the paper's Table 1 (i5-10500, PCL 1.8.1). Data generation and file "
        "reading are outside the timed region. The baselines (identity, rigid_oracle) do no "
        "registration and are left out.\n\n"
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
  const bool marks = any_landmarks(view);
  std::ostringstream md, csv;
  md << "# Table 2: registration error (mm)\n\n"
     << "Pair protocol, the same registrations measured two ways. **Measurable without ground "
        "truth** (as the paper could, filming people without markers): the nearest-neighbour "
        "RMSE from the aligned source back to the target back, on the 10 mm voxel clouds of the "
        "paper's pipeline (Section 2.1) and at full resolution; x/y/z per axis of the CAMERA "
        "frame (x right, y down, z depth), squares adding up to the total. The paper's Table 2 "
        "(its algorithm only) stands beside these columns. **Measurable only with ground truth** "
        "(bathbench's synthetic sequences): the RMSE of every tracked skin point against where "
        "it really went, split along the true skin normal and across it, and the rigid floor "
        "(the best rigid transform, Kabsch; the back deforms, so no rigid registration goes "
        "lower). Baselines: `identity` (no registration) and `rigid_oracle` (the floor's own "
        "transform). Each value: the mean over subjects of the median over repeats, in mm.\n\n"
     << meta_line(results) << "\n\n"
     << "| posture | backend | NN 10 mm RMSE | x | y | z | paper RMSE | paper x | paper y | "
        "paper z | NN full-res. RMSE | GT RMSE | GT normal | GT tangential | GT rigid floor | "
        "GT gap to floor | ok / runs |"
     << (marks ? " landmark RMSE (mm) |" : "") << "\n"
     << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
     << (marks ? "---:|" : "") << "\n";
  csv << "posture,variant,backend,label,rmse_mm,rmse_x_mm,rmse_y_mm,rmse_z_mm,floor_rmse_mm,"
         "gap_mm,rot_err_deg,trans_err_mm,nn_rmse_mm,ok,runs,paper_rmse_mm,paper_x_mm,"
         "paper_y_mm,paper_z_mm,baseline,rmse_normal_mm,rmse_tangential_mm,nn_rmse_x_mm,"
         "nn_rmse_y_mm,nn_rmse_z_mm,nn_voxel_rmse_mm,nn_voxel_rmse_x_mm,nn_voxel_rmse_y_mm,"
         "nn_voxel_rmse_z_mm"
      << (marks ? ",landmark_rmse_mm,landmark_max_mm" : "") << "\n";
  std::vector<std::string> keys = {
      "rmse_mm",           "rmse_x_mm",          "rmse_y_mm",          "rmse_z_mm",
      "floor_rmse_mm",     "rot_err_deg",        "trans_err_mm",       "nn_rmse_mm",
      "rmse_normal_mm",    "rmse_tangential_mm", "nn_rmse_x_mm",       "nn_rmse_y_mm",
      "nn_rmse_z_mm",      "nn_voxel_rmse_mm",   "nn_voxel_rmse_x_mm", "nn_voxel_rmse_y_mm",
      "nn_voxel_rmse_z_mm"};
  if (marks) keys.insert(keys.end(), {"landmark_rmse_mm", "landmark_max_mm"});
  const std::size_t kOldKeys = 8;  // the CSV's first columns, in their old order
  std::map<std::string, std::map<std::string, Values>> rows;  // variant -> key -> per posture
  std::map<std::string, bool> truth_seen;                     // variant -> any run with GT
  const auto emit = [&](const std::string& posture, const Column& c,
                        std::map<std::string, double> v, const std::string& counts, int ok, int n,
                        bool baseline, bool no_truth, const std::string& landmark) {
    const double gap = v["rmse_mm"] - v["floor_rmse_mm"];
    std::optional<PaperRmse> paper;
    if (c.backend == "paper" && paper_rmse_mm().count(posture)) paper = paper_rmse_mm().at(posture);
    const auto paper_cell = [&](double PaperRmse::*field) {
      return paper ? fixed((*paper).*field, 2) : std::string();
    };
    md << "| " << (posture == "average" ? "**average**" : posture_title(posture)) << " | "
       << column_title(c) << " | " << fixed(v["nn_voxel_rmse_mm"], 2) << " | "
       << fixed(v["nn_voxel_rmse_x_mm"], 2) << " | " << fixed(v["nn_voxel_rmse_y_mm"], 2) << " | "
       << fixed(v["nn_voxel_rmse_z_mm"], 2) << " | " << paper_cell(&PaperRmse::rmse) << " | "
       << paper_cell(&PaperRmse::x) << " | " << paper_cell(&PaperRmse::y) << " | "
       << paper_cell(&PaperRmse::z) << " | " << fixed(v["nn_rmse_mm"], 2) << " | "
       << gt_cell(v["rmse_mm"], 2, no_truth) << " | " << gt_cell(v["rmse_normal_mm"], 2, no_truth)
       << " | " << gt_cell(v["rmse_tangential_mm"], 2, no_truth) << " | "
       << gt_cell(v["floor_rmse_mm"], 2, no_truth) << " | " << gt_cell(gap, 2, no_truth) << " | "
       << counts << " |" << (marks ? " " + landmark + " |" : "") << "\n";
    csv << posture << "," << c.variant << "," << c.backend << ",\"" << c.label << "\"";
    for (std::size_t k = 0; k < kOldKeys; ++k) {
      csv << "," << csv_number(v[keys[k]]);
      if (keys[k] == "floor_rmse_mm") csv << "," << csv_number(gap);
    }
    csv << "," << (ok >= 0 ? std::to_string(ok) : "") << "," << (n >= 0 ? std::to_string(n) : "")
        << "," << (paper ? csv_number(paper->rmse) : "") << ","
        << (paper ? csv_number(paper->x) : "") << "," << (paper ? csv_number(paper->y) : "") << ","
        << (paper ? csv_number(paper->z) : "") << "," << (baseline ? "true" : "false");
    for (std::size_t k = kOldKeys; k < keys.size(); ++k) csv << "," << csv_number(v[keys[k]]);
    csv << "\n";
  };
  for (const auto& posture : view.postures) {
    for (const auto& c : view.columns) {
      const auto it = view.cells.find({posture, c.variant});
      if (it == view.cells.end()) continue;
      std::map<std::string, double> v;
      for (const auto& key : keys) {
        v[key] = per_sequence_mean(it->second, key);
        if (std::isfinite(v[key])) rows[c.variant][key].push_back(v[key]);
      }
      const int ok = count_ok(it->second), n = static_cast<int>(it->second.size());
      const bool no_truth = none_has_truth(it->second);
      truth_seen[c.variant] = truth_seen[c.variant] || !no_truth;
      emit(posture, c, v, std::to_string(ok) + " / " + std::to_string(n), ok, n, c.baseline,
           no_truth, landmark_cell(it->second, v["landmark_rmse_mm"]));
    }
  }
  for (const auto& c : view.columns) {
    std::map<std::string, double> v;
    for (const auto& key : keys) {
      const Values& per_posture = rows[c.variant][key];
      v[key] = per_posture.empty() ? NAN : mean(per_posture);
    }
    emit("average", c, v, "", -1, -1, c.baseline, !truth_seen[c.variant],
         std::isfinite(v["landmark_rmse_mm"]) ? fixed(v["landmark_rmse_mm"], 2) : "n/a (no landmarks)");
  }
  md << "\nThe average rows are the means of the posture rows, as in the paper. The paper's "
        "conclusion quotes other per-axis means (2.64 / 2.61 / 5.17 mm) than its Table 2; the "
        "table's are shown. The paper does not say how its RMSE was computed; with no ground "
        "truth of real skin, a surface residual like the NN columns is what it could measure. "
        "The CSV also has the ground-truth error per chair axis, the rotation and translation "
        "errors.\n";
  if (marks) {
    md << "\nLandmark RMSE: the sequence's named points (landmarks.json, e.g. skin markers) of "
          "the source frame moved by the estimate against the same names in the target frame, "
          "over the names seen in both (the CSV also has the largest).\n";
  }
  return {md.str(), csv.str()};
}

Table track_table(const json& results) {
  const View view = make_view(results, "track");
  const bool marks = any_landmarks(view);
  std::ostringstream md, csv;
  md << "# Track protocol: per-frame latency and accumulated error\n\n"
     << "Frame k−1 registered onto frame k, warm-started from the previous increment, chained "
        "to frame 0. Latency per registration in s (median and 95th percentile over frames, "
        "then the median over repeats and the mean over subjects); the error of the chained "
        "transform at the last frame in mm: against ground truth (RMSE, rigid floor) and, "
        "measurable without it, the nearest-neighbour RMSE of frame 0's points moved by it onto "
        "the last frame's (final NN RMSE).\n\n"
     << meta_line(results) << "\n\n"
     << "| posture | backend | frames | latency median (s) | latency p95 (s) | final RMSE (mm) | "
        "rigid floor (mm) | ok / runs | final NN RMSE (mm) |"
     << (marks ? " final landmark RMSE (mm) |" : "") << "\n|---|---|---:|---:|---:|---:|---:|---:|---:|"
     << (marks ? "---:|" : "") << "\n";
  csv << "posture,variant,backend,label,frames,latency_median_s,latency_p95_s,rmse_mm,"
         "floor_rmse_mm,ok,runs,nn_rmse_mm"
      << (marks ? ",landmark_rmse_mm" : "") << "\n";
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
      const double nn = per_sequence_mean(runs, "nn_rmse_mm");
      const int ok = count_ok(runs);
      const bool no_truth = none_has_truth(runs);
      md << "| " << posture_title(posture) << " | " << column_title(c) << " | " << fixed(frames, 0)
         << " | " << fixed(lat, 4) << " | " << fixed(p95, 4) << " | " << gt_cell(rmse, 2, no_truth)
         << " | " << gt_cell(floor_mm, 2, no_truth) << " | " << ok << " / " << runs.size() << " | "
         << fixed(nn, 2) << " |";
      const double landmark = per_sequence_mean(runs, "landmark_rmse_mm");
      if (marks) md << " " << landmark_cell(runs, landmark) << " |";
      md << "\n";
      csv << posture << "," << c.variant << "," << c.backend << ",\"" << c.label << "\","
          << csv_number(frames) << "," << csv_number(lat) << "," << csv_number(p95) << ","
          << csv_number(rmse) << "," << csv_number(floor_mm) << "," << ok << "," << runs.size()
          << "," << csv_number(nn);
      if (marks) csv << "," << csv_number(landmark);
      csv << "\n";
    }
  }
  return {md.str(), csv.str()};
}

Table path_table(const json& results) {
  const View view = make_view(results, "scene");
  std::ostringstream md, csv;
  md << "# Table 3: path error of the paper's pipeline (scene protocol)\n\n"
     << "Preprocessing, back segmentation and the bow path on the first frame, each visited frame "
        "registered onto the previous one and the path moved with it (Section 3.3). Scored on "
        "the frames AFTER the reference frame only (frame 0's path is scored against its own "
        "frame and always lies inside): errors of the moved path against where its skin points "
        "really went, in mm, pooled over those frames (path RMSE, normal and tangential RMSE, "
        "maximum, the share of path points within the brush tolerance of 12 mm along the skin "
        "normal and 37.5 mm across it), and the distribution of the per-frame path RMSE over "
        "the frames (median, 95th percentile, max; the worst frame per subject). Baselines: "
        "`identity` (the path never moves) and `rigid_oracle` (the path moved by the best rigid "
        "transform of the skin each frame). Each value: the mean over subjects. Measurable "
        "without ground truth (recorded data): the surface fit, the nearest-neighbour RMSE from "
        "the moved path's points to the measured points of the frame it was moved onto, pooled "
        "over the frames after frame 0 (its floor is about half the point spacing).\n\n"
     << meta_line(results) << "\n\n"
     << "| posture | backend | scored frames | seg. IoU | path RMSE (mm) | frame RMSE median "
        "(mm) | p95 (mm) | max (mm) | worst frame | normal RMSE (mm) | tangential RMSE (mm) | "
        "point max (mm) | within tolerance (%) | flagged frames | ok / runs | surface fit (mm) "
        "|\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  csv << "posture,variant,backend,label,frames,seg_iou,path_rmse_mm,path_max_mm,"
         "path_normal_max_mm,path_tangential_max_mm,path_within_tolerance,frames_flagged,ok,"
         "runs,baseline,scored_frames,scored_path_rmse_mm,scored_frame_rmse_median_mm,"
         "scored_frame_rmse_p95_mm,scored_frame_rmse_max_mm,scored_path_normal_rmse_mm,"
         "scored_path_tangential_rmse_mm,scored_path_max_mm,scored_path_within_tolerance,"
         "worst_frames,path_surface_rmse_mm\n";
  const char* keys[] = {"seg_iou",
                        "path_rmse_mm",
                        "path_max_mm",
                        "path_normal_max_mm",
                        "path_tangential_max_mm",
                        "path_within_tolerance",
                        "frames_flagged"};
  const char* scored_keys[] = {"scored_frames",
                               "scored_path_rmse_mm",
                               "scored_frame_rmse_median_mm",
                               "scored_frame_rmse_p95_mm",
                               "scored_frame_rmse_max_mm",
                               "scored_path_normal_rmse_mm",
                               "scored_path_tangential_rmse_mm",
                               "scored_path_max_mm",
                               "scored_path_within_tolerance"};
  for (const auto& posture : view.postures) {
    for (const auto& c : view.columns) {
      const auto it = view.cells.find({posture, c.variant});
      if (it == view.cells.end()) continue;
      const auto& runs = it->second;
      double v[7], w[9];
      for (int k = 0; k < 7; ++k) v[k] = per_sequence_mean(runs, keys[k]);
      for (int k = 0; k < 9; ++k) w[k] = per_sequence_mean(runs, scored_keys[k]);
      const double frames = per_sequence_mean(runs, "frames");
      std::string worst;  // per subject, in the records' order
      for (const json* r : runs) {
        const json f = r->value("scored_worst_frame", json());
        if (!f.is_number()) continue;
        worst += (worst.empty() ? "" : " / ") + r->value("subject", std::string()) +
                 (r->value("subject", std::string()).empty() ? "" : ": ") + f.dump();
      }
      const int ok = count_ok(runs);
      const bool no = none_has_truth(runs);
      const double fit = per_sequence_mean(runs, "path_surface_rmse_mm");
      md << "| " << posture_title(posture) << " | " << column_title(c) << " | " << fixed(w[0], 0)
         << " | " << gt_cell(v[0], 3, no) << " | " << gt_cell(w[1], 2, no) << " | "
         << gt_cell(w[2], 2, no) << " | " << gt_cell(w[3], 2, no) << " | " << gt_cell(w[4], 2, no)
         << " | " << (worst.empty() ? (no ? "n/a (no ground truth)" : "–") : worst) << " | "
         << gt_cell(w[5], 2, no) << " | " << gt_cell(w[6], 2, no) << " | " << gt_cell(w[7], 2, no)
         << " | " << gt_cell(100.0 * w[8], 1, no) << " | " << fixed(v[6], 1) << " | " << ok << " / "
         << runs.size() << " | " << fixed(fit, 2) << " |\n";
      csv << posture << "," << c.variant << "," << c.backend << ",\"" << c.label << "\","
          << csv_number(frames);
      for (double x : v) csv << "," << csv_number(x);
      csv << "," << ok << "," << runs.size() << "," << (c.baseline ? "true" : "false");
      for (double x : w) csv << "," << csv_number(x);
      csv << ",\"" << worst << "\"," << csv_number(fit) << "\n";
    }
  }
  md << "\nThe CSV also has the pooled figures over every visited frame, frame 0 included "
        "(path_*), as earlier versions of this table reported them.\n";
  return {md.str(), csv.str()};
}

namespace {

constexpr const char* kTableNames[] = {"table1_runtime", "table2_rmse",    "table_track",
                                       "table3_path",    "table4_session", "table5_perturbation",
                                       "table6_fronts"};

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
  if (has_protocol(results, "session")) write_table(dir, kTableNames[4], session_table(results));
  if (has_protocol(results, "perturbation"))
    write_table(dir, kTableNames[5], perturbation_table(results));
  if (report::has_sweep(results)) write_table(dir, kTableNames[6], fronts_table(results));
}

std::vector<std::string> table_file_names() {
  std::vector<std::string> names;
  for (const char* name : kTableNames) {
    for (const char* ext : {".md", ".csv"}) names.push_back(name + std::string(ext));
  }
  return names;
}

}  // namespace bathbench::harness
