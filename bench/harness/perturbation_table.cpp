// Table 5 (issue 13): the perturbation protocol's records, per sequence x backend the share of
// starts from which the backend reached the rigid floor plus the margin, overall, by starting
// angle (over every offset) and by starting offset (over every angle); the whole grid is in the
// CSV and in report.html's heat maps.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "bench/harness/protocols.hpp"
#include "bench/harness/table_format.hpp"
#include "bench/harness/tables.hpp"

namespace bathbench::harness {
namespace {

using nlohmann::json;

struct Tally {
  int runs = 0, successes = 0;
  int with_home = 0, returned = 0;         // records carrying `returned` (older runs do not)
  std::vector<double> rmse_mm, runtime_s;  // of the successful runs
  void add(const json& r) {
    ++runs;
    if (r.contains("returned")) {
      ++with_home;
      returned += r.value("returned", false) ? 1 : 0;
    }
    if (!r.value("success", false)) return;
    ++successes;
    rmse_mm.push_back(json_number(r, "rmse_mm"));
    runtime_s.push_back(json_number(r, "runtime_s"));
  }
  std::string share() const { return runs == 0 ? "–" : fixed(100.0 * successes / runs, 0); }
  std::string returned_share() const {
    return with_home == 0 ? "–" : fixed(100.0 * returned / with_home, 0);
  }
};

std::string name_of(const json& r) {
  const std::string variant = json_text(r, "variant");
  return variant == json_text(r, "backend") ? variant
                                            : variant + " (" + json_text(r, "backend") + ")";
}

}  // namespace

Table perturbation_table(const json& results) {
  using Sequence = std::pair<std::string, std::string>;  // scenario, subject
  std::vector<Sequence> sequences;
  std::map<Sequence, std::vector<std::string>> variants;
  std::map<std::tuple<Sequence, std::string>, std::vector<const json*>> runs;
  std::set<double> angles, offsets;
  double margin = NAN;
  for (const json& r : results.at("runs")) {
    if (json_text(r, "protocol") != "perturbation") continue;
    const Sequence s{json_text(r, "scenario"), json_text(r, "subject")};
    if (!variants.count(s)) sequences.push_back(s);
    auto& names = variants[s];
    const std::string v = name_of(r);
    if (std::find(names.begin(), names.end(), v) == names.end()) names.push_back(v);
    runs[{s, v}].push_back(&r);
    angles.insert(json_number(r, "perturbation_deg"));
    offsets.insert(json_number(r, "perturbation_mm"));
    margin = json_number(r, "success_margin_mm");
  }
  std::ostringstream md, csv;
  md << "# Table 5: robustness to the starting pose (perturbation protocol)\n\n"
     << "The pair (first frame onto the last, ground-truth back points) registered from the best "
        "rigid transform turned by each angle about a random axis through the back's centroid "
        "and shifted by each offset along a random direction (axes and directions uniform on "
        "the sphere, seeded). Success: ground-truth RMSE within the rigid floor + "
     << fixed(margin, 1)
     << " mm. Shares of successful starts in %: over the whole grid, by angle (every offset) "
        "and by offset (every angle). Returned: the share of starts ending within the same "
        "margin of home, where the backend ends when started at the answer itself (home − "
        "floor: how far that lies above the floor; a registration settles on its own optimum "
        "of a bending back). The median ground-truth RMSE and runtime of the successful runs. "
        "`identity` keeps the start (doing nothing), `rigid_oracle` returns "
        "the answer. The whole grid: the CSV and report.html.\n\n"
     << meta_line(results) << "\n";
  csv << "scenario,subject,variant,baseline,angle_deg,offset_mm,runs,successes,success_rate,"
         "returned,returned_rate,home_minus_floor_mm,median_rmse_mm,median_runtime_s\n";
  for (const Sequence& s : sequences) {
    md << "\n## " << s.first << "\n\n| backend | all |";
    for (double a : angles) md << " " << fixed(a, 0) << "° |";
    for (double o : offsets) md << " " << fixed(o, 0) << " mm |";
    md << " returned | home − floor (mm) | RMSE (mm) | runtime (s) |\n|---|---:|";
    for (std::size_t k = 0; k < angles.size() + offsets.size() + 4; ++k) md << "---:|";
    md << "\n";
    for (const std::string& v : variants[s]) {
      const auto& mine = runs[{s, v}];
      Tally all;
      std::map<double, Tally> by_angle, by_offset;
      std::map<std::pair<double, double>, Tally> cells;
      for (const json* r : mine) {
        const double a = json_number(*r, "perturbation_deg"),
                     o = json_number(*r, "perturbation_mm");
        all.add(*r);
        by_angle[a].add(*r);
        by_offset[o].add(*r);
        cells[{a, o}].add(*r);
      }
      const bool baseline = mine.front()->value("baseline", false);
      const double home_gap =
          json_number(*mine.front(), "home_rmse_mm") - json_number(*mine.front(), "floor_rmse_mm");
      md << "| " << v << (baseline ? " *(baseline)*" : "") << " | " << all.share() << " |";
      for (double a : angles) md << " " << by_angle[a].share() << " |";
      for (double o : offsets) md << " " << by_offset[o].share() << " |";
      md << " " << all.returned_share() << " | "
         << (std::isfinite(home_gap) ? fixed(home_gap, 2) : "–") << " | "
         << (all.successes ? fixed(median(all.rmse_mm), 2) : "–") << " | "
         << (all.successes ? fixed(median(all.runtime_s), 3) : "–") << " |\n";
      for (const auto& [key, t] : cells) {
        csv << s.first << "," << s.second << "," << json_text(*mine.front(), "variant") << ","
            << (baseline ? "true" : "false") << "," << csv_number(key.first) << ","
            << csv_number(key.second) << "," << t.runs << "," << t.successes << ","
            << csv_number(double(t.successes) / t.runs) << ","
            << (t.with_home ? std::to_string(t.returned) : "") << ","
            << csv_number(t.with_home ? double(t.returned) / t.with_home : NAN) << ","
            << csv_number(home_gap) << "," << csv_number(t.successes ? median(t.rmse_mm) : NAN)
            << "," << csv_number(t.successes ? median(t.runtime_s) : NAN) << "\n";
      }
    }
  }
  return {md.str(), csv.str()};
}

}  // namespace bathbench::harness
