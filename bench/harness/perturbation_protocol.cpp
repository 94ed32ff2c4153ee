#include "bench/harness/perturbation_protocol.hpp"

#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>

#include "datasets/synthetic/portable_random.hpp"

namespace bathbench::harness {
namespace {

using nlohmann::json;

Eigen::Vector3d on_sphere(std::mt19937_64& rng) {
  const double z = 2.0 * uniform01(rng) - 1.0;
  const double phi = 2.0 * M_PI * uniform01(rng);
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {r * std::cos(phi), r * std::sin(phi), z};
}

Eigen::Vector3d centroid(const Points& points) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& p : points) sum += p.cast<double>();
  return points.empty() ? sum : Eigen::Vector3d(sum / double(points.size()));
}

}  // namespace

Eigen::Isometry3d perturbed_start(const Eigen::Isometry3d& T_best, const Eigen::Vector3d& centre,
                                  double angle_deg, double offset_mm, int seed, int angle_index,
                                  int offset_index, int draw) {
  std::seed_seq key{seed, angle_index, offset_index, draw};  // its mixing is fixed by the standard
  std::mt19937_64 rng(key);
  const Eigen::Vector3d axis = on_sphere(rng);
  const Eigen::Vector3d direction = on_sphere(rng);
  Eigen::Isometry3d move = Eigen::Isometry3d::Identity();
  move.linear() = Eigen::AngleAxisd(angle_deg * M_PI / 180.0, axis).toRotationMatrix();
  move.translation() = centre - move.linear() * centre + 1e-3 * offset_mm * direction;
  return move * T_best;
}

std::vector<json> run_perturbation(const ProtocolContext& c) {
  const SequenceInfo& info = c.sequence.info();
  if (info.frame_count < 2) {
    throw std::invalid_argument("sequence '" + info.name + "' has " +
                                std::to_string(info.frame_count) +
                                " frame(s); the perturbation protocol needs 2");
  }
  const int i = 0, j = info.frame_count - 1;
  const PointTable source_frame = c.sequence.frame(i);
  const PointTable target_frame = c.sequence.frame(j);
  const Cloud source = input_cloud(source_frame), target = input_cloud(target_frame);
  const Correspondences truth = truth_between(c.sequence, source_frame, i, j);
  if (truth.size() < 3) {
    throw std::invalid_argument("sequence '" + info.name +
                                "': the perturbation protocol starts from the ground truth, which "
                                "this sequence does not have");
  }
  const Eigen::Isometry3d T_best = best_rigid_transform(truth.source, truth.target);
  const Eigen::Vector3d centre = T_best * centroid(source.points);
  give_truth(c.baseline, truth);
  const bool keeps_start = c.baseline != nullptr && !c.baseline->needs_truth();
  const PerturbationOptions& grid = c.suite.perturbation;

  std::vector<json> records;
  for (int w = 0; w < c.warmup; ++w) {
    if (c.stop_requested()) return records;
    timed_align(c.backend, source, target, T_best);
  }
  // Home: where the backend settles when started at the answer. A registration settles on its
  // own optimum of a bending back, which may lie millimetres from the rigid floor, so
  // `returned` (back within the margin of home) asks whether the start changes the answer —
  // its basin — where `success` asks for the floor itself.
  double home_mm = NAN;
  {
    TimedAlign home = timed_align(c.backend, source, target, T_best);
    if (home.ok && keeps_start) home.result.T_target_source = T_best;
    if (home.ok && home.result.status == "ok") {
      home_mm = evaluate_pair(truth, home.result.T_target_source, info.T_chair_camera,
                              source.points, target.points)
                    .rmse_mm;
    }
  }
  // The runner counts warm-up + repeats ticks per cell: spread them over the grid.
  const int ticks = c.warmup + c.repeats;
  const int total = int(grid.angles_deg.size() * grid.offsets_mm.size()) * grid.draws;
  int done = 0;
  for (std::size_t a = 0; a < grid.angles_deg.size(); ++a) {
    for (std::size_t o = 0; o < grid.offsets_mm.size(); ++o) {
      for (int d = 0; d < grid.draws; ++d) {
        if (c.stop_requested()) return records;  // a half grid is no result
        const Eigen::Isometry3d start = perturbed_start(
            T_best, centre, grid.angles_deg[a], grid.offsets_mm[o], grid.seed, int(a), int(o), d);
        TimedAlign run = timed_align(c.backend, source, target, start);
        if (run.ok && keeps_start) run.result.T_target_source = start;  // doing nothing
        json record = c.base;
        record["repeat"] = done;
        record["source_frame"] = i;
        record["target_frame"] = j;
        record["n_source_points"] = source.points.size();
        record["n_target_points"] = target.points.size();
        record["inputs"] = "back_points";
        record["perturbation_deg"] = grid.angles_deg[a];
        record["perturbation_mm"] = grid.offsets_mm[o];
        record["draw"] = d;
        record["T_start"] = transform_json(start);
        if (!run.ok) {
          put_failure(record, "error: " + run.error);
          record["n_points"] = truth.size();
          record["success"] = false;
          record["returned"] = false;
        } else {
          put_alignment(record, run);
          const PairMetrics m = evaluate_pair(truth, run.result.T_target_source,
                                              info.T_chair_camera, source.points, target.points);
          put_metrics(record, m);
          record["success"] = run.result.status == "ok" && std::isfinite(m.rmse_mm) &&
                              m.rmse_mm <= m.floor_rmse_mm + grid.success_margin_mm;
          record["returned"] = run.result.status == "ok" && std::isfinite(m.rmse_mm) &&
                               std::isfinite(home_mm) &&
                               m.rmse_mm <= home_mm + grid.success_margin_mm;
        }
        record["home_rmse_mm"] = std::isfinite(home_mm) ? json(home_mm) : json(nullptr);
        record["success_margin_mm"] = grid.success_margin_mm;
        records.push_back(record);
        ++done;
        const int due = int((long long)done * ticks / total);
        for (int t = int((long long)(done - 1) * ticks / total); t < due; ++t) {
          c.tick("draw " + std::to_string(done) + "/" + std::to_string(total));
        }
      }
    }
  }
  return records;
}

}  // namespace bathbench::harness
