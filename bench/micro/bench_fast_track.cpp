// fast_track per stage (issue 15 item 2): where a tracking frame's time goes, on the back
// (label 2) of full-resolution 848 x 480 synthetic frames of the tilt posture, subject s1
// (frames 1 and 2; ~27k back points each). Each stage is timed alone on the inputs the tracker
// gives it: the finite-point copy, the 6 mm source voxels, the plane map of the target, the
// warm-started fine solve (guess = the frame 0 -> 1 increment, the track protocol's
// constant-velocity guess) and the fitness check; then whole align() calls, v1's way (a pair)
// and v2's (BM_TrackFrame: a track continuing onto the keyframe model). CPU time, one
// thread; not run by ctest:
//   build/bin/bench_fast_track --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// FT_SET=key=value,key=value sets fast_track settings for BM_TrackFrame (e.g. keyframe_levels=2).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include "algorithms/registration/fast_track_icp.hpp"
#include "algorithms/registration/registry.hpp"
#include "datasets/sequence/synthetic_sequence.hpp"

namespace bathbench {
namespace {

struct Fixture {
  std::vector<Cloud> back;  // frames 0..11
  Points source_down;       // frame 1, 6 mm centroids
  Eigen::Isometry3d guess;  // frame 0 -> 1 increment

  Fixture() {
    const auto seq = make_synthetic_sequence(
        std::string(BATHBENCH_SOURCE_DIR) + "/scenarios/postures/tilt.json", {"subject=s1"});
    for (int i = 0; i < 12; ++i) {
      const PointTable t = seq->frame(i);
      Cloud c;
      c.sensor_origin = t.sensor_origin;
      for (std::size_t k = 0; k < t.size(); ++k) {
        if (t.label[k] == kLabelBack && t.xyz[k].allFinite()) c.points.push_back(t.xyz[k]);
      }
      back.push_back(std::move(c));
    }
    source_down = voxel_centroids(back[1].points, 0.006);
    guess = make_backend("fast_track")
                ->align(back[0], back[1], Eigen::Isometry3d::Identity())
                .T_target_source;
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void counters(benchmark::State& state) {
  const auto& f = fixture();
  state.counters["points_in"] = static_cast<double>(f.back[2].points.size());
  state.counters["source_down"] = static_cast<double>(f.source_down.size());
}

void BM_CopyFinite(benchmark::State& state) {
  const auto& f = fixture();
  for (auto _ : state) {
    Points out;
    out.reserve(f.back[2].points.size());
    for (const auto& p : f.back[2].points) {
      if (p.allFinite()) out.push_back(p);
    }
    benchmark::DoNotOptimize(out.data());
  }
  counters(state);
}
void BM_Downsample6mm(benchmark::State& state) {
  const auto& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(voxel_centroids(f.back[1].points, 0.006));
  counters(state);
}
void BM_MapBuild(benchmark::State& state) {
  const auto& f = fixture();
  for (auto _ : state) {
    const VoxelPlaneMap map(f.back[2].points, f.back[2].sensor_origin, VoxelPlaneMapSettings{});
    benchmark::DoNotOptimize(map.planes(0));
  }
  counters(state);
}
// The fine levels (20 and 10 mm) from the warm guess: fast_track's track path.
void BM_SolveWarm(benchmark::State& state) {
  const auto& f = fixture();
  const VoxelPlaneMap map(f.back[2].points, f.back[2].sensor_origin, VoxelPlaneMapSettings{});
  PlaneIcpResult r;
  for (auto _ : state) {
    r = plane_icp(f.source_down, map, 1, 0, f.guess, PlaneIcpSettings{});
    benchmark::DoNotOptimize(r.T_target_source.data());
  }
  state.counters["iterations"] = r.iterations;
  counters(state);
}
void BM_Check(benchmark::State& state) {
  const auto& f = fixture();
  const VoxelPlaneMap map(f.back[2].points, f.back[2].sensor_origin, VoxelPlaneMapSettings{});
  for (auto _ : state) {
    benchmark::DoNotOptimize(evaluate_fit(f.source_down, map, 0, f.guess, 0.003).inliers);
  }
  counters(state);
}
// Whole calls, guards included: frame 1 onto 2 from the warm guess, and from the identity (the
// coarse stage).
void BM_AlignWarm(benchmark::State& state) {
  const auto& f = fixture();
  auto backend = make_backend("fast_track");
  for (auto _ : state) {
    benchmark::DoNotOptimize(backend->align(f.back[1], f.back[2], f.guess).T_target_source.data());
  }
  counters(state);
}
void BM_AlignCold(benchmark::State& state) {
  const auto& f = fixture();
  auto backend = make_backend("fast_track");
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        backend->align(f.back[1], f.back[2], Eigen::Isometry3d::Identity()).T_target_source.data());
  }
  counters(state);
}

// v2's tracking frame: frame k-1 onto k for k = 2..11 from the last step, the keyframe model
// continuing (the fresh frame 0 -> 1 call that starts each pass is not timed). The counters are
// the mean wall ms of the backend's own stages per frame.
void BM_TrackFrame(benchmark::State& state) {
  const auto& f = fixture();
  auto backend = make_backend("fast_track");
  if (const char* e = std::getenv("FT_SET")) {
    std::string all = e;
    for (std::size_t a = 0, b; a < all.size(); a = b + 1) {
      b = all.find(',', a);
      if (b == std::string::npos) b = all.size();
      backend->settings().set_assignment(all.substr(a, b - a));
    }
  }
  Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
  int iterations = 0;
  std::size_t k = f.back.size();
  StageTimes sum;
  int keyframes = 0;
  for (auto _ : state) {
    if (k == f.back.size()) {
      state.PauseTiming();
      step = backend->align(f.back[0], f.back[1], Eigen::Isometry3d::Identity()).T_target_source;
      k = 2;
      state.ResumeTiming();
    }
    const RegistrationResult r = backend->align(f.back[k - 1], f.back[k], step);
    step = r.T_target_source;
    sum.downsample_s += r.stages.downsample_s;
    sum.normals_s += r.stages.normals_s;
    sum.coarse_s += r.stages.coarse_s;
    sum.fine_s += r.stages.fine_s;
    sum.total_s += r.stages.total_s;
    keyframes += r.stages.normals_s > 0.0;
    iterations += r.iterations;
    ++k;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["downsample_ms"] = 1e3 * sum.downsample_s / n;
  state.counters["keyframe_map_ms"] = 1e3 * sum.normals_s / n;
  state.counters["coarse_ms"] = 1e3 * sum.coarse_s / n;
  state.counters["solve_check_ms"] = 1e3 * sum.fine_s / n;
  state.counters["align_impl_ms"] = 1e3 * sum.total_s / n;
  state.counters["keyframe_share"] = keyframes / n;
  state.counters["iterations"] = iterations / n;
}

}  // namespace
}  // namespace bathbench

BENCHMARK(bathbench::BM_CopyFinite)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK(bathbench::BM_Downsample6mm)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK(bathbench::BM_MapBuild)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK(bathbench::BM_SolveWarm)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK(bathbench::BM_Check)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK(bathbench::BM_AlignWarm)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK(bathbench::BM_AlignCold)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

BENCHMARK(bathbench::BM_TrackFrame)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

BENCHMARK_MAIN();
