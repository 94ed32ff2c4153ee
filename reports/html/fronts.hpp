#pragma once
// Accuracy-latency fronts (issue 15): every non-baseline variant of a run is a point per protocol
// — a sweep (a suite variant with a "sweep" list) gives one point per setting — placed by its
// accuracy and its latency pooled over the run's sequences, and marked when no other point is
// both at least as accurate and at least as fast. A speed ratio is only read off at one accuracy
// level, between the fastest points of two backends that reach it (`fastest_at`).
//   track, session (per clock): accuracy = GT RMSE minus the rigid floor per tracked frame
//     (track: the chained transform at each registered frame; session: the estimate in use at
//     every scored frame), median and 95th percentile over the frames of every sequence;
//     latency = per registered frame, median and 99th percentile over the same frames: process
//     CPU time (track `frame_cpu_s`; the session's latency is CPU time already), which on one
//     thread is what a dedicated core takes whatever else the shared machine runs.
//   pair: success = the share of registrations within the floor + 2 mm; accuracy = the median
//     gap to the floor; latency = the registrations' CPU time (`cpu_s`), median and 99th
//     percentile.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace bathbench::report {

struct FrontPoint {
  std::string protocol;  ///< "pair", "track", "session/ideal", "session/realtime"
  std::string variant;   ///< the point's name
  std::string group;     ///< its sweep's name, else the variant's
  nlohmann::json point = nlohmann::json::object();  ///< the sweep point's settings
  bool baseline = false;
  int records = 0, frames = 0;
  double accuracy_mm = 0.0, accuracy_p95_mm = 0.0;  ///< GT RMSE − floor [mm]
  double success = 0.0;                             ///< pair: share within floor + 2 mm
  double latency_median_s = 0.0, latency_p99_s = 0.0;
  bool on_front = false;      ///< dominated by no other non-baseline point of the protocol
  bool on_own_front = false;  ///< dominated by no other point of its group
};

constexpr double kPairSuccessMarginMm = 2.0;

/// Points of every protocol in the run (pair, track, session per clock; scene has no latency
/// per frame to put on a front), in the order the variants first appear.
std::vector<FrontPoint> front_points(const nlohmann::json& results);
/// True when any record belongs to a sweep.
bool has_sweep(const nlohmann::json& results);
/// The fastest (median latency) non-baseline point of `group` in `protocol` that reaches the
/// accuracy level (track/session: accuracy_mm <= level; pair: success >= level), or null.
const FrontPoint* fastest_at(const std::vector<FrontPoint>& points, const std::string& protocol,
                             const std::string& group, double level);

}  // namespace bathbench::report
