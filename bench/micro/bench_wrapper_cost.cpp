// The wrapper cost (issue 15 item 3): each Open3D and PCL backend's align() against the same
// library calls written the plain way (algorithms/registration/plain_recipes.hpp) with the same
// settings, on the back (label 2) of frames 0 and 1 of the tilt posture (subject s1), one thread.
// Counters: wrapper_ms and plain_ms (thread CPU time, median over the iterations), their ratio,
// max_abs_diff (the largest entry of the difference of the two 4 x 4 transforms), fitness_diff_m,
// and the wrapper's stage times. "_vs_python_defaults" pairs o3d_p2plane with the recipe as
// Open3D's Python tutorial calls it (fast normals, 30 iterations, 1e-6); "_vs_with_fitness"
// pairs a PCL wrapper with its recipe plus getFitnessScore (the fitness the wrapper reports).
// Run (one row per pair, medians of 5 repetitions):
//   build/bin/bench_wrapper_cost --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "algorithms/registration/guards.hpp"
#include "algorithms/registration/plain_recipes.hpp"
#include "algorithms/registration/registry.hpp"
#include "reports/results/statistics.hpp"

namespace bathbench {
namespace {

using Pair = plain::FramePair;

const Pair& tilt_pair() {
  static const Pair pair =
      plain::back_pair(std::string(BATHBENCH_SOURCE_DIR) + "/scenarios/postures/tilt.json");
  return pair;
}

// The plain recipes, with the backends' default settings but for the voxel edge.
using Recipe = plain::PlainResult (*)(const Pair&);
const Eigen::Matrix4d kI = Eigen::Matrix4d::Identity();

template <int voxel_mm, bool python_defaults = false>
plain::PlainResult o3d_p2plane(const Pair& p) {
  plain::O3dP2PlaneRecipe r;
  r.voxel_m = voxel_mm * 1e-3;
  if (python_defaults) {  // estimate_normals and ICPConvergenceCriteria() as Python calls them
    r.fast_normals = true;
    r.relative_rmse = 1e-6;
    r.max_iterations = 30;
  }
  return plain::o3d_p2plane(p.source, p.target, kI, r);
}
plain::PlainResult o3d_fgr_icp(const Pair& p) {
  return plain::o3d_fgr_icp(p.source, p.target);
}
template <bool fitness>
plain::PlainResult pcl_p2plane(const Pair& p) {
  plain::PclP2PlaneRecipe r;
  r.fitness = fitness;
  return plain::pcl_p2plane(p.source, p.target, kI.cast<float>(), r);
}
template <bool fitness>
plain::PlainResult pcl_gicp(const Pair& p) {
  plain::PclGicpRecipe r;
  r.fitness = fitness;
  return plain::pcl_gicp(p.source, p.target, kI.cast<float>(), r);
}

double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Each iteration runs the wrapper and the recipe, in turn first, each timed in thread CPU time,
// so that both see the same machine load: a shared machine's drift cancels in the ratio.
// `voxel_m` <= 0 keeps the backend's default.
void BM_Paired(benchmark::State& state, const char* name, double voxel_m, Recipe recipe) {
  const Pair& p = tilt_pair();
  auto backend = make_backend(name);
  if (voxel_m > 0.0) backend->settings().set("voxel_m", std::to_string(voxel_m));
  RegistrationResult r;
  plain::PlainResult ref;
  std::vector<double> wrapper_s, plain_s;
  bool wrapper_first = true;
  const auto run_wrapper = [&] {
    const double start = thread_cpu_s();
    r = backend->align(p.source, p.target, Eigen::Isometry3d::Identity());
    wrapper_s.push_back(thread_cpu_s() - start);
  };
  const auto run_plain = [&] {
    const double start = thread_cpu_s();
    ref = recipe(p);
    plain_s.push_back(thread_cpu_s() - start);
  };
  for (auto _ : state) {
    if (wrapper_first) {
      run_wrapper();
      run_plain();
    } else {
      run_plain();
      run_wrapper();
    }
    wrapper_first = !wrapper_first;
    benchmark::DoNotOptimize(r.T_target_source.data());
    benchmark::DoNotOptimize(ref.T_target_source.data());
  }
  state.counters["wrapper_ms"] = results::finite_median(wrapper_s) * 1e3;
  state.counters["plain_ms"] = results::finite_median(plain_s) * 1e3;
  state.counters["ratio"] = results::finite_median(wrapper_s) / results::finite_median(plain_s);
  state.counters["max_abs_diff"] =
      (r.T_target_source.matrix() - ref.T_target_source).cwiseAbs().maxCoeff();
  state.counters["fitness_diff_m"] = std::abs(r.fitness_m - ref.fitness_m);
  state.counters["converged"] = r.converged;
  // The wrapper's last call [ms]: its stages, and what its align_impl() spent outside them.
  const StageTimes& t = r.stages;
  state.counters["downsample_ms"] = t.downsample_s * 1e3;
  state.counters["normals_ms"] = t.normals_s * 1e3;
  state.counters["fine_ms"] = t.fine_s * 1e3;
  state.counters["inner_rest_ms"] = (t.total_s - t.downsample_s - t.normals_s - t.keypoints_s -
                                     t.features_s - t.coarse_s - t.fine_s) *
                                    1e3;
}

// Parts of the wrapper's extra work, for the profile.
void BM_InputGuard(benchmark::State& state) {
  const Pair& p = tilt_pair();
  for (auto _ : state) {
    benchmark::DoNotOptimize(check_input(p.source, "source"));
    benchmark::DoNotOptimize(check_input(p.target, "target"));
  }
}

}  // namespace
}  // namespace bathbench

using bathbench::BM_Paired;
namespace b = bathbench;
constexpr auto ms = benchmark::kMillisecond;
BENCHMARK_CAPTURE(BM_Paired, o3d_p2plane_10mm, "o3d_p2plane", 0.010, b::o3d_p2plane<10>)->Unit(ms);
BENCHMARK_CAPTURE(BM_Paired, o3d_p2plane_10mm_vs_python_defaults, "o3d_p2plane", 0.010,
                  b::o3d_p2plane<10, true>)
    ->Unit(ms);
BENCHMARK_CAPTURE(BM_Paired, o3d_p2plane_5mm, "o3d_p2plane", 0.005, b::o3d_p2plane<5>)->Unit(ms);
BENCHMARK_CAPTURE(BM_Paired, pcl_p2plane_5mm, "pcl_p2plane", 0.0, b::pcl_p2plane<false>)->Unit(ms);
BENCHMARK_CAPTURE(BM_Paired, pcl_p2plane_5mm_vs_with_fitness, "pcl_p2plane", 0.0,
                  b::pcl_p2plane<true>)
    ->Unit(ms);
BENCHMARK_CAPTURE(BM_Paired, pcl_gicp_5mm, "pcl_gicp", 0.0, b::pcl_gicp<false>)->Unit(ms);
BENCHMARK_CAPTURE(BM_Paired, pcl_gicp_5mm_vs_with_fitness, "pcl_gicp", 0.0, b::pcl_gicp<true>)
    ->Unit(ms);
BENCHMARK_CAPTURE(BM_Paired, o3d_fgr_icp, "o3d_fgr_icp", 0.0, b::o3d_fgr_icp)->Unit(ms);
BENCHMARK(bathbench::BM_InputGuard)->Unit(benchmark::kMillisecond);

// One thread for Open3D and PCL alike: the wrappers set it per call, the plain recipes inherit
// it from here (Open3D reads OMP_NUM_THREADS).
int main(int argc, char** argv) {
  setenv("OMP_NUM_THREADS", "1", 1);
  omp_set_num_threads(1);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
