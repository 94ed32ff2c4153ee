#include "reports/html/fronts.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "reports/html/record_fields.hpp"
#include "reports/results/statistics.hpp"

namespace bathbench::report {
namespace {

using nlohmann::json;

struct Pooled {
  FrontPoint p;
  std::vector<double> gaps, latencies;
  int within = 0;
};

// a is at least as good as b on both axes and better on one.
bool dominates(const FrontPoint& a, const FrontPoint& b) {
  const bool pair = a.protocol == "pair";
  const double ea = pair ? -a.success : a.accuracy_mm, eb = pair ? -b.success : b.accuracy_mm;
  return ea <= eb && a.latency_median_s <= b.latency_median_s &&
         (ea < eb || a.latency_median_s < b.latency_median_s);
}

}  // namespace

bool has_sweep(const json& results) {
  if (!results.contains("runs") || !results.at("runs").is_array()) return false;
  for (const json& r : results.at("runs"))
    if (r.contains("sweep")) return true;
  return false;
}

std::vector<FrontPoint> front_points(const json& results) {
  std::vector<std::string> order;
  std::map<std::string, Pooled> pooled;  // by protocol + "\n" + variant
  if (!results.contains("runs") || !results.at("runs").is_array()) return {};
  for (const json& r : results.at("runs")) {
    const std::string protocol = r.value("protocol", "");
    std::string where;
    if (protocol == "pair" || protocol == "track") {
      if (r.value("repeat", 0) != 0 && protocol == "track") continue;  // one answer per track
      where = protocol;
    } else if (protocol == "session") {
      where = "session/" + r.value("clock", "");
    } else {
      continue;
    }
    const std::string key = where + "\n" + r.value("variant", "");
    auto [it, fresh] = pooled.try_emplace(key);
    Pooled& q = it->second;
    if (fresh) {
      order.push_back(key);
      q.p.protocol = where;
      q.p.variant = r.value("variant", "");
      q.p.group = r.value("sweep", q.p.variant);
      if (r.contains("sweep_point")) q.p.point = r["sweep_point"];
      q.p.baseline = r.value("baseline", false);
    }
    ++q.p.records;
    if (protocol == "pair") {
      const double gap = record_number(r, "rmse_mm") - record_number(r, "floor_rmse_mm");
      q.gaps.push_back(gap);
      // CPU time where recorded (one thread: what a dedicated core takes, whatever else the
      // machine runs), else wall time.
      const double cpu = record_number(r, "cpu_s");
      q.latencies.push_back(std::isfinite(cpu) ? cpu : record_number(r, "runtime_s"));
      if (r.value("status", "") == "ok" && gap <= kPairSuccessMarginMm) ++q.within;
      continue;
    }
    const auto gt = record_series(r, protocol == "track" ? "frame_rmse_mm" : "frame_gt_rmse_mm");
    const auto floor = record_series(r, "frame_floor_rmse_mm");
    for (std::size_t k = 0; k < gt.size() && k < floor.size(); ++k)
      q.gaps.push_back(gt[k] - floor[k]);
    // track: CPU time per frame where recorded; session: its latency is CPU time already.
    const bool has_cpu = r.contains("frame_cpu_s");
    for (double t : record_series(r, has_cpu ? "frame_cpu_s" : "frame_latency_s"))
      if (std::isfinite(t)) q.latencies.push_back(t);
  }
  std::vector<FrontPoint> points;
  for (const std::string& key : order) {
    Pooled& q = pooled.at(key);
    q.p.frames = static_cast<int>(q.gaps.size());
    q.p.accuracy_mm = results::finite_median(q.gaps);
    q.p.accuracy_p95_mm = results::finite_percentile(q.gaps, 0.95);
    q.p.success = q.p.records > 0 ? double(q.within) / q.p.records : NAN;
    q.p.latency_median_s = results::finite_median(q.latencies);
    q.p.latency_p99_s = results::finite_percentile(q.latencies, 0.99);
    points.push_back(q.p);
  }
  for (FrontPoint& p : points) {
    if (p.baseline) continue;
    p.on_front = p.on_own_front = std::isfinite(p.latency_median_s);
    for (const FrontPoint& q : points) {
      if (&q == &p || q.baseline || q.protocol != p.protocol || !dominates(q, p)) continue;
      p.on_front = false;
      if (q.group == p.group) p.on_own_front = false;
    }
  }
  return points;
}

const FrontPoint* fastest_at(const std::vector<FrontPoint>& points, const std::string& protocol,
                             const std::string& group, double level) {
  const FrontPoint* best = nullptr;
  for (const FrontPoint& p : points) {
    if (p.baseline || p.protocol != protocol || p.group != group) continue;
    const bool reaches = protocol == "pair" ? p.success >= level : p.accuracy_mm <= level;
    if (!reaches || !std::isfinite(p.latency_median_s)) continue;
    if (best == nullptr || p.latency_median_s < best->latency_median_s) best = &p;
  }
  return best;
}

}  // namespace bathbench::report
