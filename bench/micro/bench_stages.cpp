// Micro-benchmarks of each registration stage on a fixed back-like patch (20k points, 1 mm
// noise, 8° / 30 mm apart). Not run by ctest:
//   build/bin/bench_stages --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "algorithms/registration/iss_keypoints.hpp"
#include "algorithms/registration/pcl_stages.hpp"
#include "algorithms/registration/point_to_point_icp.hpp"
#include "datasets/patch/back_patch.hpp"

namespace bathbench {
namespace {

// The fixed inputs, computed once.
struct Fixture {
  Eigen::Isometry3d truth;
  stages::PointCloud::Ptr source, target, source_down, target_down, source_fine, target_fine;
  stages::NormalCloud::Ptr source_normals, target_normals;
  stages::PointCloud::Ptr source_keys, target_keys;
  stages::FpfhCloud::Ptr source_fpfh, target_fpfh;

  Fixture() {
    const BackPatchSettings patch;
    const Eigen::Vector3d c = back_patch_centre(patch);
    truth = Eigen::Translation3d(c + Eigen::Vector3d(0.02, -0.015, 0.015)) *
            Eigen::AngleAxisd(8.0 * M_PI / 180.0, Eigen::Vector3d(0.3, 1.0, 0.2).normalized()) *
            Eigen::Translation3d(-c);
    Cloud s, t;
    s.points = sample_back_patch(patch, 1);
    t.points = sample_back_patch(patch, 2, truth);
    source = stages::to_pcl(s, 1, "source");
    target = stages::to_pcl(t, 1, "target");
    source_down = stages::voxel_downsample(source, 0.010);
    target_down = stages::voxel_downsample(target, 0.010);
    source_fine = stages::voxel_downsample(source, 0.004);
    target_fine = stages::voxel_downsample(target, 0.004);
    source_normals = stages::estimate_normals(source_down, 0.04, Eigen::Vector3f::Zero(), 1);
    target_normals = stages::estimate_normals(target_down, 0.04, Eigen::Vector3f::Zero(), 1);
    source_keys = keys(source_down);
    target_keys = keys(target_down);
    source_fpfh = stages::fpfh(source_keys, source_down, source_normals, 0.08, 1);
    target_fpfh = stages::fpfh(target_keys, target_down, target_normals, 0.08, 1);
  }

  static stages::PointCloud::Ptr keys(const stages::PointCloud::Ptr& cloud) {
    stages::PointCloud::Ptr out(new stages::PointCloud);
    for (const int i : iss_keypoints(cloud, IssSettings{})) out->push_back((*cloud)[i]);
    return out;
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void BM_VoxelGrid10mm(benchmark::State& state) {
  const auto& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(stages::voxel_downsample(f.source, 0.010));
}
void BM_Normals(benchmark::State& state) {
  const auto& f = fixture();
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        stages::estimate_normals(f.source_down, 0.04, Eigen::Vector3f::Zero(), 1));
  }
}
void BM_Iss(benchmark::State& state) {
  const auto& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(iss_keypoints(f.source_down, IssSettings{}));
}
void BM_FpfhAtKeypoints(benchmark::State& state) {
  const auto& f = fixture();
  for (auto _ : state) {
    benchmark::DoNotOptimize(stages::fpfh(f.source_keys, f.source_down, f.source_normals, 0.08, 1));
  }
}
void BM_FpfhAllPoints(benchmark::State& state) {
  const auto& f = fixture();
  for (auto _ : state) {
    benchmark::DoNotOptimize(stages::fpfh(f.source_down, f.source_down, f.source_normals, 0.08, 1));
  }
}
void BM_ShapeContextAtKeypoints(benchmark::State& state) {
  const auto& f = fixture();
  for (auto _ : state) {
    benchmark::DoNotOptimize(stages::shape_context(f.source_keys, f.source_down, f.source_normals,
                                                   0.08, 0.008, 0.02));
  }
}
void BM_SacIa1000(benchmark::State& state) {
  const auto& f = fixture();
  stages::SacIaSettings s;
  for (auto _ : state) {
    benchmark::DoNotOptimize(stages::sac_ia<stages::FpfhCloud>(
        f.source_keys, f.source_fpfh, f.target_keys, f.target_fpfh, Eigen::Matrix4f::Identity(), s));
  }
}
void BM_IcpPointToPoint4mm(benchmark::State& state) {
  const auto& f = fixture();
  PointToPointIcpSettings s;
  s.anderson_window = static_cast<int>(state.range(0));
  // From 1° / 5 mm off the truth, as after SAC-IA.
  const Eigen::Isometry3d guess =
      f.truth * Eigen::Translation3d(0.005, 0.0, 0.0) *
      Eigen::AngleAxisd(M_PI / 180.0, Eigen::Vector3d::UnitX());
  int iterations = 0;
  for (auto _ : state) {
    const auto r = point_to_point_icp(f.source_fine, f.target_fine, guess, s);
    iterations = r.iterations;
    benchmark::DoNotOptimize(r);
  }
  state.counters["iterations"] = iterations;
}

BENCHMARK(BM_VoxelGrid10mm)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Normals)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Iss)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FpfhAtKeypoints)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FpfhAllPoints)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ShapeContextAtKeypoints)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SacIa1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IcpPointToPoint4mm)->Arg(0)->Arg(5)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace bathbench

BENCHMARK_MAIN();
