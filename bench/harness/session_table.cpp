// Table 4 (issue 14): the session protocol's records, one row per session x subject x what the
// path registers onto x clock x backend, the static path (`identity`, clock-independent) in every
// clock's group and each backend's gain over it.
#include <algorithm>
#include <map>
#include <sstream>
#include <tuple>

#include "bench/harness/table_format.hpp"
#include "bench/harness/tables.hpp"

namespace bathbench::harness {
namespace {

using nlohmann::json;

using Group = std::tuple<std::string, std::string, std::string>;  // session, subject, onto

// The longest recovery after a flag; "never" when the last flag was not recovered from, "–"
// without flags (or a record from before issue 15's flag score).
std::string recovery(const json& r) {
  if (json_number(r, "flags_unrecovered") > 0) return "never";
  return fixed(json_number(r, "recovery_frames_max"), 0);
}

}  // namespace

Table session_table(const json& results) {
  std::vector<Group> groups;
  std::map<Group, std::vector<std::string>> clocks;
  std::map<Group, std::vector<const json*>> rows;
  std::map<Group, const json*> static_path;
  for (const json& r : results.at("runs")) {
    if (r.value("protocol", "") != "session") continue;
    const Group g{json_text(r, "scenario"), json_text(r, "subject"),
                  json_text(r, "registers_onto")};
    if (!rows.count(g)) groups.push_back(g);
    auto& cs = clocks[g];
    if (std::find(cs.begin(), cs.end(), json_text(r, "clock")) == cs.end())
      cs.push_back(json_text(r, "clock"));
    if (json_text(r, "variant") == "identity") {
      static_path[g] = &r;
    }
    rows[g].push_back(&r);
  }
  std::ostringstream md, csv;
  md << "# Table 4: bathing sessions (session protocol)\n\n"
     << "The bow path planned on the first frame, then every frame of the session scored against "
        "ground truth with the path in use at its time: the share of frame × path-point pairs "
        "within the brush tolerance (12 mm along the skin normal, 37.5 mm across it), the "
        "seconds in which any path point is out of it, the worst frame's path RMSE, the path "
        "error's normal and tangential RMSE over the session, and the drift (the tracked "
        "back's ground-truth RMSE minus the rigid floor at the last frame). `ideal`: every "
        "stride-th frame registered as it arrives; `realtime`: frames arriving while the "
        "backend is busy are missed (its latency is the process CPU time of preprocessing, "
        "segmentation, registration and the path update per registered frame; the D455 "
        "gives a frame every 33 ms). `flags caught` is the share of the out-of-tolerance frames "
        "whose estimate the "
        "method itself flagged (it refused the registration, or its path check found the moved "
        "path off the observed back along the normal), `false alarms` the share of the frames "
        "within tolerance "
        "it flagged (`flagged` counts the refused and the path-flagged frames apart), `recovery` "
        "the most frames from a flag until the path is back within "
        "tolerance on an unflagged estimate (`never`: not by the session's end). `vs static` is "
        "the gain in within-tolerance share over "
        "the path that never moves (`identity`, the same on every clock), in percentage "
        "points. `rigid_oracle` moves the path by the best rigid transform of the skin.\n\n"
     << meta_line(results) << "\n\n"
     << "| session | subject | registers onto | clock | backend | within tolerance (%) | vs "
        "static (pp) | time out of tolerance (s) | worst frame RMSE (mm) | normal RMSE (mm) | "
        "tangential RMSE (mm) | drift (mm) | registered / missed | stride | latency median / "
        "p99 / max (ms) | lag median / max (s) | flagged refused / path | flags caught (%) | false "
        "alarms (%) | "
        "recovery (frames) | status |\n"
        "|---|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:"
        "|"
        "---:|---|\n";
  csv << "session,subject,registers_onto,clock,variant,backend,baseline,within_tolerance,"
         "vs_static_pp,time_out_of_tolerance_s,worst_frame_path_rmse_mm,path_normal_rmse_mm,"
         "path_tangential_rmse_mm,drift_mm,frames_scored,frames_registered,frames_missed,stride,"
         "latency_median_s,latency_p99_s,latency_max_s,lag_median_s,lag_max_s,frames_flagged,"
         "frames_path_flagged,flag_recall,false_alarm_rate,recovery_frames_max,flags_unrecovered,"
         "status\n";
  for (const Group& g : groups) {
    const json* still = static_path.count(g) ? static_path.at(g) : nullptr;
    const double still_within = still != nullptr ? json_number(*still, "within_tolerance") : NAN;
    for (const std::string& clock : clocks[g]) {
      std::vector<const json*> in_clock;
      for (const json* r : rows[g]) {
        if (json_text(*r, "clock") == clock && json_text(*r, "variant") != "identity")
          in_clock.push_back(r);
      }
      if (still != nullptr) in_clock.insert(in_clock.begin(), still);
      for (const json* r : in_clock) {
        const bool is_still = r == still;
        const double within = json_number(*r, "within_tolerance");
        const double gain = is_still ? NAN : 100.0 * (within - still_within);
        const std::string variant = json_text(*r, "variant");
        const std::string name = variant == json_text(*r, "backend")
                                     ? json_text(*r, "label")
                                     : json_text(*r, "label") + " [" + variant + "]";
        md << "| " << std::get<0>(g) << " | " << std::get<1>(g) << " | " << std::get<2>(g) << " | "
           << (is_still ? "(any)" : clock) << " | " << name << " | " << fixed(100.0 * within, 2)
           << " | " << (is_still ? "–" : fixed(gain, 2)) << " | "
           << fixed(json_number(*r, "time_out_of_tolerance_s"), 2) << " | "
           << fixed(json_number(*r, "worst_frame_path_rmse_mm"), 2) << " | "
           << fixed(json_number(*r, "path_normal_rmse_mm"), 2) << " | "
           << fixed(json_number(*r, "path_tangential_rmse_mm"), 2) << " | "
           << fixed(json_number(*r, "drift_mm"), 2) << " | "
           << fixed(json_number(*r, "frames_registered"), 0) << " / "
           << fixed(json_number(*r, "frames_missed"), 0) << " | "
           << fixed(json_number(*r, "stride"), 0) << " | "
           << fixed(1e3 * json_number(*r, "latency_median_s"), 1) << " / "
           << fixed(1e3 * json_number(*r, "latency_p99_s"), 1) << " / "
           << fixed(1e3 * json_number(*r, "latency_max_s"), 1) << " | "
           << fixed(json_number(*r, "lag_median_s"), 3) << " / "
           << fixed(json_number(*r, "lag_max_s"), 3) << " | "
           << fixed(json_number(*r, "frames_flagged"), 0) << " / "
           << fixed(json_number(*r, "frames_path_flagged"), 0) << " | "
           << fixed(100.0 * json_number(*r, "flag_recall"), 1) << " | "
           << fixed(100.0 * json_number(*r, "false_alarm_rate"), 1) << " | " << recovery(*r)
           << " | " << json_text(*r, "status") << " |\n";
        csv << std::get<0>(g) << "," << std::get<1>(g) << ",\"" << std::get<2>(g) << "\","
            << (is_still ? "any" : clock) << "," << variant << "," << json_text(*r, "backend")
            << "," << (r->value("baseline", false) ? "true" : "false") << "," << csv_number(within)
            << "," << csv_number(gain);
        for (const char* key : {"time_out_of_tolerance_s",
                                "worst_frame_path_rmse_mm",
                                "path_normal_rmse_mm",
                                "path_tangential_rmse_mm",
                                "drift_mm",
                                "frames_scored",
                                "frames_registered",
                                "frames_missed",
                                "stride",
                                "latency_median_s",
                                "latency_p99_s",
                                "latency_max_s",
                                "lag_median_s",
                                "lag_max_s",
                                "frames_flagged",
                                "frames_path_flagged",
                                "flag_recall",
                                "false_alarm_rate",
                                "recovery_frames_max",
                                "flags_unrecovered"}) {
          csv << "," << csv_number(json_number(*r, key));
        }
        csv << ",\"" << json_text(*r, "status") << "\"\n";
      }
    }
  }
  return {md.str(), csv.str()};
}

}  // namespace bathbench::harness
