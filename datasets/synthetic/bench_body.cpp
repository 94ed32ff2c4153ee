// pose() per frame (Google Benchmark): the procedural body for s1 and s2, and the MakeHuman body
// when ../shared/data/makehuman-hm08 is present beside the project.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <string>

#include "datasets/synthetic/body.hpp"

namespace {

void run(benchmark::State& state, const bathbench::Body& body) {
  bathbench::Posture p;
  int frame = 0;
  for (auto _ : state) {
    // A mixed posture so that every bone moves.
    p.lateral_bend_deg = 0.1 * (frame % 150);
    p.axial_twist_deg = 0.05 * (frame % 150);
    p.arm_swing_deg = 0.2 * (frame % 150);
    p.breathing = 0.5;
    benchmark::DoNotOptimize(body.pose(p));
    ++frame;
  }
  state.counters["vertices"] = static_cast<double>(body.rest().mesh.vertices.size());
  state.counters["triangles"] = static_cast<double>(body.rest().mesh.triangles.size());
}

void BM_ProceduralPose(benchmark::State& state) {
  const auto body =
      bathbench::make_procedural_body(bathbench::subject_preset(state.range(0) ? "s2" : "s1"));
  run(state, *body);
}
BENCHMARK(BM_ProceduralPose)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_ProceduralBuild(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(bathbench::make_procedural_body(bathbench::subject_preset("s1")));
}
BENCHMARK(BM_ProceduralBuild)->Unit(benchmark::kMillisecond);

void BM_MakeHumanPose(benchmark::State& state) {
  const std::string folder = std::string(BATHBENCH_SOURCE_DIR) + "/../shared/data/makehuman-hm08";
  if (!std::filesystem::exists(folder + "/base.obj")) {
    state.SkipWithError("no ../shared/data/makehuman-hm08");
    return;
  }
  const auto body = bathbench::make_body("makehuman:" + folder, bathbench::subject_preset("s1"));
  run(state, *body);
}
BENCHMARK(BM_MakeHumanPose)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
