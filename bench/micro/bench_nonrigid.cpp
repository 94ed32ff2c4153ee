// Where nonrigid_graph's time goes (issue 19), on the back patch of datasets/patch (20k points a
// cloud, a frame of motion apart): the whole align() and each of its stages on their own, with
// the default settings (8 mm source voxels, 40 mm nodes, 5 Gauss-Newton steps) but 15 mm target
// cells (the patch is sparser than a D455 back). CPU time: wall
// time is not trustworthy on a shared machine.
// Run: build/bin/bench_nonrigid [--benchmark_filter=...] [--benchmark_format=json]
#include <benchmark/benchmark.h>

#include <string>

#include "algorithms/registration/deformation_graph.hpp"
#include "algorithms/registration/embedded_deformation.hpp"
#include "algorithms/registration/fast_track_map.hpp"
#include "algorithms/registration/registry.hpp"
#include "datasets/patch/back_patch.hpp"

namespace bathbench {
namespace {

struct Pair {
  Cloud source, target;
  Eigen::Isometry3d truth;
};

const Pair& patch_pair() {
  static const Pair pair = [] {
    const Eigen::Vector3d centre = back_patch_centre(BackPatchSettings{});
    Pair p;
    p.truth = Eigen::Translation3d(centre + Eigen::Vector3d(0.002, 0.0, 0.001)) *
              Eigen::AngleAxisd(0.5 * M_PI / 180.0, Eigen::Vector3d::UnitY()) *
              Eigen::Translation3d(-centre);
    p.source.points = sample_back_patch(BackPatchSettings{}, 11);
    p.target.points = sample_back_patch(BackPatchSettings{}, 22, p.truth);
    return p;
  }();
  return pair;
}

std::vector<Eigen::Vector3d> source_voxels() {
  std::vector<Eigen::Vector3d> out;
  for (const auto& p : voxel_centroids(patch_pair().source.points, 0.008))
    out.push_back(patch_pair().truth * p.cast<double>());
  return out;
}

void BM_Align(benchmark::State& state, const char* backend_name) {
  auto backend = make_backend(backend_name);
  // The patch is sparser than a D455 back: its planes take 15 mm cells (test_nonrigid.cpp).
  if (std::string(backend_name) == "nonrigid_graph") backend->settings().set("cell_m", "0.015");
  for (auto _ : state) {
    const auto r = backend->align(patch_pair().source, patch_pair().target, patch_pair().truth);
    benchmark::DoNotOptimize(r.T_target_source.data());
  }
}

void BM_SourceVoxels(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(source_voxels().data());
}

void BM_GraphAndSkins(benchmark::State& state) {
  const auto points = source_voxels();
  for (auto _ : state) {
    DeformationGraph graph(points, DeformationGraphSettings{});
    std::vector<DeformationGraph::Skin> skins;
    for (const auto& x : points) skins.push_back(graph.skin(x));
    benchmark::DoNotOptimize(skins.data());
  }
  state.counters["points"] = static_cast<double>(points.size());
  state.counters["nodes"] = DeformationGraph(points, DeformationGraphSettings{}).size();
}

void BM_TargetPlanes(benchmark::State& state) {
  for (auto _ : state) {
    const VoxelPlaneMap map(patch_pair().target.points, Eigen::Vector3f::Zero(),
                            VoxelPlaneMapSettings{0.015, 2, 6, 0.3});
    benchmark::DoNotOptimize(map.planes(0));
  }
}

void BM_GaussNewton(benchmark::State& state) {
  const auto points = source_voxels();
  const VoxelPlaneMap map(patch_pair().target.points, Eigen::Vector3f::Zero(),
                          VoxelPlaneMapSettings{0.015, 2, 6, 0.3});
  const DeformationGraph start(points, DeformationGraphSettings{});
  std::vector<DeformationGraph::Skin> skins;
  for (const auto& x : points) skins.push_back(start.skin(x));
  EmbeddedDeformationSettings settings;
  settings.iterations = static_cast<int>(state.range(0));
  settings.step_epsilon_m = 0.0;  // exactly this many steps
  for (auto _ : state) {
    DeformationGraph graph = start;
    benchmark::DoNotOptimize(fit_embedded_deformation(graph, points, skins, map, settings).rmse_m);
  }
}

BENCHMARK_CAPTURE(BM_Align, fast_track, "fast_track")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Align, nonrigid_graph, "nonrigid_graph")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SourceVoxels)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GraphAndSkins)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TargetPlanes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GaussNewton)->Arg(1)->Arg(5)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace bathbench

BENCHMARK_MAIN();
