// Google Benchmark: writing and reading one 848 x 480 frame with ground truth (a smooth surface
// with a NaN border, as the synthetic camera makes) in every encoding. Not run by ctest.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "datasets/io/cloud_io.hpp"
#include "datasets/io/lzf.hpp"

namespace {

using namespace bathbench;

PointTable d455_frame() {
  PointTable t;
  t.width = 848;
  t.height = 480;
  const float nan = std::nanf("");
  for (uint32_t y = 0; y < t.height; ++y) {
    for (uint32_t x = 0; x < t.width; ++x) {
      const bool seen = x > 150 && x < 700 && y > 40;
      const float z = 0.86f + 0.05f * std::sin(0.01f * static_cast<float>(x));
      t.xyz.push_back(seen
                          ? Eigen::Vector3f((x - 424.0f) * z / 430.0f, (y - 240.0f) * z / 430.0f, z)
                          : Eigen::Vector3f(nan, nan, nan));
      t.label.push_back(seen ? kLabelBack : kLabelNone);
      t.face.push_back(seen ? static_cast<int32_t>((y / 3) * 300 + x / 3) : -1);
      t.u.push_back(seen ? 0.001f * static_cast<float>(x % 300) : 0.0f);
      t.v.push_back(seen ? 0.001f * static_cast<float>(y % 300) : 0.0f);
    }
  }
  return t;
}

std::string temp_path(const char* ext) {
  return (std::filesystem::temp_directory_path() / (std::string("bathbench_bench_io") + ext))
      .string();
}

void BM_WritePcd(benchmark::State& state) {
  const PointTable t = d455_frame();
  const auto enc = static_cast<PcdEncoding>(state.range(0));
  const std::string path = temp_path(".pcd");
  for (auto _ : state) write_pcd(path, t, enc);
  state.counters["MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  std::remove(path.c_str());
}

void BM_ReadPcd(benchmark::State& state) {
  const auto enc = static_cast<PcdEncoding>(state.range(0));
  const std::string path = temp_path(".pcd");
  write_pcd(path, d455_frame(), enc);
  for (auto _ : state) benchmark::DoNotOptimize(read_pcd(path));
  std::remove(path.c_str());
}

void BM_WritePly(benchmark::State& state) {
  const PointTable t = d455_frame();
  const auto enc = static_cast<PlyEncoding>(state.range(0));
  const std::string path = temp_path(".ply");
  for (auto _ : state) write_ply(path, t, enc);
  std::remove(path.c_str());
}

void BM_ReadPly(benchmark::State& state) {
  const auto enc = static_cast<PlyEncoding>(state.range(0));
  const std::string path = temp_path(".ply");
  write_ply(path, d455_frame(), enc);
  for (auto _ : state) benchmark::DoNotOptimize(read_ply(path));
  std::remove(path.c_str());
}

// 0 ascii, 1 binary, 2 binary_compressed (PcdEncoding order); PLY 0 ascii, 1 binary.
BENCHMARK(BM_WritePcd)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadPcd)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WritePly)->DenseRange(0, 1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadPly)->DenseRange(0, 1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
