// What one figure costs: the OSMesa render alone, the PNG encoding alone, and a whole
// write_pair_figure (render + PNG + sidecar on disk) at back-cloud sizes seen in runs.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "reports/html/figures.hpp"
#include "reports/render/renderer.hpp"

namespace {

using bathbench::report::Points;

Points sheet(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> ux(-0.2f, 0.2f), uy(-0.28f, 0.26f);
  Points p;
  for (int i = 0; i < n; ++i) {
    const float x = ux(rng), y = uy(rng);
    p.emplace_back(x, y, 1.0f + 1.2f * x * x);
  }
  return p;
}

Eigen::Isometry3d motion() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.rotate(Eigen::AngleAxisd(0.14, Eigen::Vector3d::UnitY()))
      .pretranslate(Eigen::Vector3d(0.01, 0, 0.02));
  return T;
}

bathbench::render::Scene pair_scene(int n, float size = 2.0f) {
  bathbench::render::Scene s;
  s.layers.push_back({sheet(n, 1), {30, 60, 230}, {}, size, false, {}, 0.0f, true});
  s.layers.push_back({sheet(n, 2), {220, 30, 30}, {}, size, false, {}, 0.0f, true});
  s.layers.push_back({sheet(n, 3), {0, 170, 0}, {}, size, false, {}, 0.0f, true});
  return s;
}

void BM_RenderPointSize(benchmark::State& state) {
  const auto scene = pair_scene(20000, static_cast<float>(state.range(0)));
  bathbench::render::RenderOptions o;
  o.width_px = 420;
  o.height_px = 280;
  o.view = bathbench::render::View::back_and_side;
  for (auto _ : state) benchmark::DoNotOptimize(bathbench::render::render(scene, o));
  state.SetLabel("3 clouds x 20000 points, point size [px]");
}
BENCHMARK(BM_RenderPointSize)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond);

void BM_Render(benchmark::State& state) {
  const auto scene = pair_scene(static_cast<int>(state.range(0)));
  bathbench::render::RenderOptions o;
  o.width_px = 420;
  o.height_px = 280;
  o.view = bathbench::render::View::back_and_side;
  for (auto _ : state) benchmark::DoNotOptimize(bathbench::render::render(scene, o));
  state.SetLabel("3 clouds x points, 420x280, two views");
}
BENCHMARK(BM_Render)->Arg(0)->Arg(5000)->Arg(20000)->Arg(100000)->Unit(benchmark::kMillisecond);

void BM_EncodePng(benchmark::State& state) {
  bathbench::render::RenderOptions o;
  o.width_px = static_cast<int>(state.range(0));
  o.height_px = o.width_px * 2 / 3;
  const auto img = bathbench::render::render(pair_scene(20000), o);
  for (auto _ : state) benchmark::DoNotOptimize(bathbench::render::encode_png(img));
}
BENCHMARK(BM_EncodePng)->Arg(420)->Arg(960)->Unit(benchmark::kMillisecond);

void BM_WritePairFigure(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Points source = sheet(n, 1), target = sheet(n, 2);
  const auto dir = std::filesystem::temp_directory_path() / "bathbench_bench_render";
  std::filesystem::create_directories(dir);
  const std::string png = (dir / "pair.png").string();
  for (auto _ : state) {
    bathbench::report::write_pair_figure(png, source, target, motion(),
                                         bathbench::render::View::back_and_side);
  }
  state.SetLabel("per figure, as the harness calls it");
}
BENCHMARK(BM_WritePairFigure)->Arg(5000)->Arg(20000)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
