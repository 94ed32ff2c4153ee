// pose() per frame for both bodies (Google Benchmark).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include "datasets/synthetic/body.hpp"

namespace {

void BM_ProceduralPose(benchmark::State& state) {
  const auto body =
      bathbench::make_procedural_body(bathbench::subject_preset(state.range(0) ? "s2" : "s1"));
  bathbench::Posture p;
  int frame = 0;
  for (auto _ : state) {
    p.lateral_bend_deg = 0.1 * (frame % 150);
    p.breathing = 0.5;
    benchmark::DoNotOptimize(body->pose(p));
    ++frame;
  }
  state.counters["triangles"] = static_cast<double>(body->rest().mesh.triangles.size());
}
BENCHMARK(BM_ProceduralPose)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
