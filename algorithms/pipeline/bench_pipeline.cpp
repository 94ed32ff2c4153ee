// Google Benchmark of the per-frame pipeline stages on one synthetic D455 frame (848 x 480,
// scenarios/postures/tilt.json, s1, frame 0): preprocessing (Section 2.1), back segmentation
// (Section 3.1), the preset path (Section 3.2) and the path check of a moved path (issue 15; here
// the preset path against the frame it was planned on). The camera delivers a frame every 33 ms.
#include <benchmark/benchmark.h>

#include "algorithms/pipeline/back_segmentation.hpp"
#include "algorithms/pipeline/bathing_path.hpp"
#include "algorithms/pipeline/path_check.hpp"
#include "algorithms/pipeline/preprocess.hpp"
#include "datasets/sequence/synthetic_sequence.hpp"

namespace bathbench {
namespace {

struct Scene {
  PointTable frame;
  PointTable background;
  Eigen::Isometry3d T_chair_camera;
  std::vector<Eigen::Vector3f> body_chair;
  BackSegmentation segmentation;
  std::vector<Eigen::Vector3f> back_chair;
  std::vector<int8_t> quadrant;
};

const Scene& scene() {
  static const Scene s = [] {
    Scene out;
    const auto seq = make_synthetic_sequence(std::string(BATHBENCH_SOURCE_DIR) +
                                             "/scenarios/postures/tilt.json");
    out.frame = seq->frame(0);
    out.background = *seq->background();
    out.T_chair_camera = seq->info().T_chair_camera;
    const PreprocessResult pre =
        preprocess(out.frame, &out.background, out.T_chair_camera, PreprocessSettings{});
    for (int i : pre.indices)
      out.body_chair.push_back(out.T_chair_camera.cast<float>() * out.frame.xyz[i]);
    out.segmentation = segment_back(out.body_chair, SegmentationSettings{});
    for (std::size_t k = 0; k < out.body_chair.size(); ++k)
      if (out.segmentation.back[k]) {
        out.back_chair.push_back(out.body_chair[k]);
        out.quadrant.push_back(out.segmentation.quadrant[k]);
      }
    return out;
  }();
  return s;
}

void BM_Preprocess(benchmark::State& state) {
  const Scene& s = scene();
  PreprocessResult r;
  for (auto _ : state) {
    r = preprocess(s.frame, &s.background, s.T_chair_camera, PreprocessSettings{});
    benchmark::DoNotOptimize(r.indices.data());
  }
  state.counters["points_in"] = r.n_valid;
  state.counters["body_points"] = r.n_body;
  state.counters["pass_s"] = r.pass_s;
  state.counters["outlier_s"] = r.outlier_s;
  state.counters["seat_s"] = r.seat_s;
}
BENCHMARK(BM_Preprocess)->Unit(benchmark::kMillisecond);

void BM_SegmentBack(benchmark::State& state) {
  const Scene& s = scene();
  for (auto _ : state) {
    BackSegmentation seg = segment_back(s.body_chair, SegmentationSettings{});
    benchmark::DoNotOptimize(seg.back.data());
  }
  state.counters["body_points"] = static_cast<double>(s.body_chair.size());
  state.counters["back_points"] = s.segmentation.n_back;
}
BENCHMARK(BM_SegmentBack)->Unit(benchmark::kMillisecond);

void BM_PlanBowPath(benchmark::State& state) {
  const Scene& s = scene();
  PathSettings ps;
  std::size_t n = 0;
  for (auto _ : state) {
    BathingPath p = plan_bathing_path(s.back_chair, s.quadrant, s.T_chair_camera.translation(), ps);
    n = p.points.size();
    benchmark::DoNotOptimize(p.points.data());
  }
  state.counters["path_points"] = static_cast<double>(n);
}
BENCHMARK(BM_PlanBowPath)->Unit(benchmark::kMillisecond);

// The check DynamicPath::update runs on every moved path: a grid over the frame's back and a plane
// fit per path point.
void BM_PathCheck(benchmark::State& state) {
  const Scene& s = scene();
  const BathingPath path =
      plan_bathing_path(s.back_chair, s.quadrant, s.T_chair_camera.translation(), PathSettings{});
  Cloud back;
  back.points = s.back_chair;
  PathCheckResult r;
  for (auto _ : state) {
    r = check_path(path.points, back, PathCheckSettings{});
    benchmark::DoNotOptimize(r.distance_m.data());
  }
  state.counters["path_points"] = static_cast<double>(path.points.size());
  state.counters["back_points"] = static_cast<double>(back.points.size());
  state.counters["max_mm"] = r.max_m * 1e3;
  state.counters["no_skin"] = r.n_no_skin;
}
BENCHMARK(BM_PathCheck)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace bathbench

BENCHMARK_MAIN();
