// Frames per second of the synthetic generator at 848 x 480 (issue 3: speed is a benchmark).
// Run: build/bin/bench_generate [--benchmark_format=json]
#include <benchmark/benchmark.h>

#include "datasets/sequence/synthetic_sequence.hpp"

namespace {

std::string posture_file(const char* name) {
  return std::string(BATHBENCH_SOURCE_DIR) + "/scenarios/postures/" + name + ".json";
}

// One whole frame: pose the body, rasterize body and scene, apply the D455 noise.
void BM_GenerateFrame(benchmark::State& state, const char* posture, const char* subject) {
  const auto seq = bathbench::make_synthetic_sequence(posture_file(posture),
                                                      {std::string("subject=") + subject});
  const int n = seq->info().frame_count;
  int i = 0;
  for (auto _ : state) {
    bathbench::PointTable cloud = seq->frame(i);
    benchmark::DoNotOptimize(cloud.xyz.data());
    i = (i + 1) % n;
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["pixels"] = seq->info().camera.width * seq->info().camera.height;
}

}  // namespace

BENCHMARK_CAPTURE(BM_GenerateFrame, tilt_s1, "tilt", "s1")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_GenerateFrame, arm_swing_s2, "arm_swing", "s2")->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
