// CPU time of the variant backends (issue 8) on the back patch of datasets/patch (20k points per
// cloud, 8°/30 mm motion), and fast_track's per-frame time in the track protocol on the patch and
// on synthetic D455 frames (ground-truth back points, label 2). Report CPU time: wall time is not
// trustworthy on a shared machine.
// Run: build/bin/bench_variants [--benchmark_filter=...] [--benchmark_format=json]
#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>

#include "algorithms/registration/registry.hpp"
#include "datasets/patch/back_patch.hpp"
#include "datasets/sequence/synthetic_sequence.hpp"

namespace bathbench {
namespace {

Eigen::Isometry3d patch_motion(double rotation_deg, double translation_m) {
  const Eigen::Vector3d centre = back_patch_centre(BackPatchSettings{});
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, 1.0, 0.2).normalized();
  const Eigen::Vector3d shift = Eigen::Vector3d(1.0, -0.5, 0.3).normalized() * translation_m;
  return Eigen::Translation3d(centre + shift) *
         Eigen::AngleAxisd(rotation_deg * M_PI / 180.0, axis) * Eigen::Translation3d(-centre);
}

Eigen::Isometry3d near_guess(const Eigen::Isometry3d& truth, double deg, double mm) {
  const Eigen::Vector3d centre = back_patch_centre(BackPatchSettings{});
  return truth * Eigen::Translation3d(centre + Eigen::Vector3d(mm * 1e-3, 0.0, 0.0)) *
         Eigen::AngleAxisd(deg * M_PI / 180.0, Eigen::Vector3d::UnitX()) *
         Eigen::Translation3d(-centre);
}

Cloud patch(std::uint64_t seed, const Eigen::Isometry3d& T) {
  Cloud c;
  c.points = sample_back_patch(BackPatchSettings{}, seed, T);
  return c;
}

double centre_error_mm(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  const Eigen::Vector3d c = back_patch_centre(BackPatchSettings{});
  return (a * c - b * c).norm() * 1e3;
}

// One registration of the 8°/30 mm patch pair: from the identity (global methods) or from a
// guess 2°/5 mm off (local methods).
void BM_PatchPair(benchmark::State& state, const char* name, bool from_identity) {
  const Eigen::Isometry3d truth = patch_motion(8.0, 0.030);
  const Cloud source = patch(11, Eigen::Isometry3d::Identity());
  const Cloud target = patch(22, truth);
  const Eigen::Isometry3d guess =
      from_identity ? Eigen::Isometry3d::Identity() : near_guess(truth, 2.0, 5.0);
  auto backend = make_backend(name);
  RegistrationResult r;
  for (auto _ : state) {
    r = backend->align(source, target, guess);
    benchmark::DoNotOptimize(r.T_target_source.data());
  }
  state.counters["centre_err_mm"] = centre_error_mm(r.T_target_source, truth);
  state.counters["converged"] = r.converged;
}

// Track on the patch: consecutive frames 0.5°/2 mm apart, warm start = the last increment with
// a 0.2°/0.5 mm error (what a constant-velocity guess leaves), so the coarse stage is skipped.
void BM_PatchTrack(benchmark::State& state, const char* name) {
  const Eigen::Isometry3d truth = patch_motion(0.5, 0.002);
  const Cloud source = patch(11, Eigen::Isometry3d::Identity());
  const Cloud target = patch(22, truth);
  const Eigen::Isometry3d guess = near_guess(truth, 0.2, 0.5);
  auto backend = make_backend(name);
  RegistrationResult r;
  for (auto _ : state) {
    r = backend->align(source, target, guess);
    benchmark::DoNotOptimize(r.T_target_source.data());
  }
  state.counters["centre_err_mm"] = centre_error_mm(r.T_target_source, truth);
  state.counters["coarse_skipped"] = r.stages.coarse_s == 0.0;
}

// Track on synthetic D455 frames (the tilt posture, subject s1): frame i onto frame i + 1, warm
// started from the previous increment, cycling over the first frames.
struct Frames {
  std::vector<Cloud> back;
};

const Frames& synthetic_frames(const char* posture) {
  static std::map<std::string, Frames> cache;
  auto& f = cache[posture];
  if (f.back.empty()) {
    const auto seq = make_synthetic_sequence(std::string(BATHBENCH_SOURCE_DIR) +
                                             "/scenarios/postures/" + posture + ".json");
    const int n = std::min(seq->info().frame_count, 12);
    for (int i = 0; i < n; ++i) {
      const PointTable t = seq->frame(i);
      Cloud c;
      c.sensor_origin = t.sensor_origin;
      for (std::size_t k = 0; k < t.size(); ++k) {
        if (t.label[k] == kLabelBack && t.xyz[k].allFinite()) c.points.push_back(t.xyz[k]);
      }
      f.back.push_back(std::move(c));
    }
  }
  return f;
}

void BM_SyntheticTrack(benchmark::State& state, const char* name, const char* posture) {
  const Frames& frames = synthetic_frames(posture);
  auto backend = make_backend(name);
  const int n = static_cast<int>(frames.back.size());
  Eigen::Isometry3d increment = Eigen::Isometry3d::Identity();
  int i = 0;
  int skipped = 0;
  double points = 0;
  for (auto _ : state) {
    const auto r = backend->align(frames.back[i], frames.back[i + 1], increment);
    increment = r.T_target_source;
    skipped += r.stages.coarse_s == 0.0;
    points += frames.back[i].points.size();
    i = (i + 1) % (n - 1);
    if (i == 0) increment = Eigen::Isometry3d::Identity();
  }
  state.counters["coarse_skipped_share"] = static_cast<double>(skipped) / state.iterations();
  state.counters["source_points"] = points / state.iterations();
}

}  // namespace
}  // namespace bathbench

using bathbench::BM_PatchPair;
using bathbench::BM_PatchTrack;
using bathbench::BM_SyntheticTrack;

BENCHMARK_CAPTURE(BM_PatchPair, fast_track_identity, "fast_track", true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PatchPair, fast_track_near, "fast_track", false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PatchPair, regional_near, "regional", false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PatchPair, pcl_p2plane_near, "pcl_p2plane", false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PatchPair, pcl_gicp_near, "pcl_gicp", false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PatchPair, pcl_ndt_near, "pcl_ndt", false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PatchPair, o3d_p2plane_near, "o3d_p2plane", false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PatchPair, o3d_ransac_icp_identity, "o3d_ransac_icp", true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PatchPair, o3d_fgr_icp_identity, "o3d_fgr_icp", true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PatchPair, paper_identity, "paper", true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PatchTrack, fast_track, "fast_track")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PatchTrack, o3d_ransac_icp, "o3d_ransac_icp")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PatchTrack, o3d_fgr_icp, "o3d_fgr_icp")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SyntheticTrack, fast_track_tilt, "fast_track", "tilt")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SyntheticTrack, fast_track_twist, "fast_track", "twist")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SyntheticTrack, o3d_p2plane_tilt, "o3d_p2plane", "tilt")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SyntheticTrack, pcl_p2plane_tilt, "pcl_p2plane", "tilt")
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
