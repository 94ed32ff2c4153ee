// Where nonrigid_graph's time goes (issue 19), on the back patch of datasets/patch (20k points a
// cloud, a frame of motion apart): the whole align() and each of its stages on their own, with
// the default settings (8 mm source voxels, 40 mm nodes, 5 Gauss-Newton steps) but 15 mm target
// cells (the patch is sparser than a D455 back). CPU time: wall
// time is not trustworthy on a shared machine.
// BM_TrackStep: the registrations of the track protocol of reports/nonrigid (the backs of frames
// 0, 3, ..., 15, each onto the next from the previous step) of arch and twist for s1 and s2, at
// full D455 resolution with the default settings (6 mm target cells); NR_SET=key=value,...
// changes settings. NR_DUMP=FILE writes each of those registrations' result bits (T, fitness,
// iterations, a digest of move(p) over the source points) to FILE, to check that a speed-up
// leaves the output unchanged.
// BM_ReferenceStep: the session with dynamic.chain = false (issue 19): the back of frame 0 of
// scenarios/sessions/arch_5s.json (30 fps; 0.5 s still, then the arch) registered onto frames
// 1..40 in turn, the guess that of DynamicPath (the last step times the last T), one pass of the
// 40 frames per repetition on a fresh backend; NR_SET as above (e.g. reuse_reference=true).
// Run: build/bin/bench_nonrigid [--benchmark_filter=...] [--benchmark_format=json]
#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>

#include "algorithms/registration/deformation_graph.hpp"
#include "algorithms/registration/embedded_deformation.hpp"
#include "algorithms/registration/fast_track_map.hpp"
#include "algorithms/registration/regional.hpp"
#include "algorithms/registration/registry.hpp"
#include "datasets/patch/back_patch.hpp"
#ifdef BATHBENCH_SOURCE_DIR
#include "datasets/sequence/synthetic_sequence.hpp"
#endif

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

#ifdef BATHBENCH_SOURCE_DIR
void apply_env_settings(Backend& backend) {
  if (const char* e = std::getenv("NR_SET")) {
    const std::string all = e;
    for (std::size_t a = 0, b; a < all.size(); a = b + 1) {
      b = all.find(',', a);
      if (b == std::string::npos) b = all.size();
      backend.settings().set_assignment(all.substr(a, b - a));
    }
  }
}

// The track protocol's inputs (bench/harness/protocols.cpp run_track): the backs (label 2,
// finite points) of frames 0, 3, ..., 15 and the guess of each step, the previous step's result
// (the identity for the first), from one chained pass of the backend.
struct Track {
  std::vector<Cloud> back;
  std::vector<Eigen::Isometry3d> guess;  // guess[k] for back[k] onto back[k + 1]
};

const Track& track(const std::string& posture, const std::string& subject) {
  static std::map<std::string, Track> cache;
  const std::string key = posture + "/" + subject;
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  Track t;
  const auto seq = make_synthetic_sequence(
      std::string(BATHBENCH_SOURCE_DIR) + "/scenarios/postures/" + posture + ".json",
      {"subject=" + subject});
  for (int f = 0; f < 16; f += 3) {
    const PointTable frame = seq->frame(f);
    Cloud c;
    for (std::size_t k = 0; k < frame.size(); ++k) {
      if (frame.label[k] == kLabelBack && frame.xyz[k].allFinite())
        c.points.push_back(frame.xyz[k]);
    }
    t.back.push_back(std::move(c));
  }
  auto backend = make_backend("nonrigid_graph");
  apply_env_settings(*backend);
  Eigen::Isometry3d guess = Eigen::Isometry3d::Identity();
  for (std::size_t k = 0; k + 1 < t.back.size(); ++k) {
    t.guess.push_back(guess);
    guess = backend->align(t.back[k], t.back[k + 1], guess).T_target_source;
  }
  return cache.emplace(key, std::move(t)).first->second;
}

// One registration per benchmark iteration, cycling through the track's 5 steps (the iteration
// count is a multiple of 5, so the time is the mean over the steps).
void BM_TrackStep(benchmark::State& state, const char* posture, const char* subject) {
  const Track& t = track(posture, subject);
  auto backend = make_backend("nonrigid_graph");
  apply_env_settings(*backend);
  std::size_t k = 0;
  StageTimes sum;
  for (auto _ : state) {
    const RegistrationResult r = backend->align(t.back[k], t.back[k + 1], t.guess[k]);
    benchmark::DoNotOptimize(r.T_target_source.data());
    sum.downsample_s += r.stages.downsample_s;
    sum.fine_s += r.stages.fine_s;
    sum.total_s += r.stages.total_s;
    k = (k + 1) % t.guess.size();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["points"] = static_cast<double>(t.back[1].points.size());
  // Wall ms of align_impl's stages per registration (downsample: the rigid backend's and the
  // source voxels; fine: the rigid fine stage and the whole deformation fit).
  state.counters["downsample_ms"] = 1e3 * sum.downsample_s / n;
  state.counters["fine_ms"] = 1e3 * sum.fine_s / n;
  state.counters["align_impl_ms"] = 1e3 * sum.total_s / n;
}

// Frames 1..kReferenceFrames of the arch_5s session's backs, and frame 0's.
constexpr int kReferenceFrames = 40;

const std::vector<Cloud>& session_backs(const std::string& subject) {
  static std::map<std::string, std::vector<Cloud>> cache;
  if (auto it = cache.find(subject); it != cache.end()) return it->second;
  std::vector<Cloud> backs;
  const auto seq = make_synthetic_sequence(
      std::string(BATHBENCH_SOURCE_DIR) + "/scenarios/sessions/arch_5s.json",
      {"subject=" + subject});
  for (int f = 0; f <= kReferenceFrames; ++f) {
    const PointTable frame = seq->frame(f);
    Cloud c;
    for (std::size_t k = 0; k < frame.size(); ++k) {
      if (frame.label[k] == kLabelBack && frame.xyz[k].allFinite())
        c.points.push_back(frame.xyz[k]);
    }
    backs.push_back(std::move(c));
  }
  return cache.emplace(subject, std::move(backs)).first->second;
}

void BM_ReferenceStep(benchmark::State& state, const char* subject) {
  const std::vector<Cloud>& backs = session_backs(subject);
  auto backend = make_backend("nonrigid_graph");
  apply_env_settings(*backend);
  Eigen::Isometry3d T_total = Eigen::Isometry3d::Identity(), step = T_total;
  int k = 1;
  StageTimes sum;
  double iterations = 0.0;
  for (auto _ : state) {
    // DynamicPath::update with chain = false: guess = last step * T_total, the step T T_total^-1.
    const RegistrationResult r = backend->align(backs[0], backs[k], step * T_total);
    benchmark::DoNotOptimize(r.T_target_source.data());
    step = r.T_target_source * T_total.inverse();
    T_total = r.T_target_source;
    T_total.linear() = Eigen::Quaterniond(T_total.linear()).normalized().toRotationMatrix();
    sum.downsample_s += r.stages.downsample_s;
    sum.normals_s += r.stages.normals_s;
    sum.coarse_s += r.stages.coarse_s;
    sum.fine_s += r.stages.fine_s;
    sum.total_s += r.stages.total_s;
    iterations += r.iterations;
    k = k % kReferenceFrames + 1;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["points"] = static_cast<double>(backs[0].points.size());
  state.counters["iterations"] = iterations / n;
  state.counters["downsample_ms"] = 1e3 * sum.downsample_s / n;
  state.counters["normals_ms"] = 1e3 * sum.normals_s / n;
  state.counters["coarse_ms"] = 1e3 * sum.coarse_s / n;
  state.counters["fine_ms"] = 1e3 * sum.fine_s / n;
  state.counters["align_impl_ms"] = 1e3 * sum.total_s / n;
}

// FNV-1a over the bytes of doubles: a digest of the per-point motion.
std::uint64_t fnv(std::uint64_t h, const double* v, std::size_t n) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(v);
  for (std::size_t i = 0; i < n * sizeof(double); ++i) h = (h ^ bytes[i]) * 1099511628211ull;
  return h;
}

void dump_track_results(const char* path) {
  std::FILE* out = std::fopen(path, "w");
  if (out == nullptr) {
    std::fprintf(stderr, "NR_DUMP: cannot write %s\n", path);
    std::exit(2);
  }
  for (const char* posture : {"arch", "twist"}) {
    for (const char* subject : {"s1", "s2"}) {
      const Track& t = track(posture, subject);
      auto backend = make_backend("nonrigid_graph");
      apply_env_settings(*backend);
      for (std::size_t k = 0; k < t.guess.size(); ++k) {
        const RegistrationResult r = backend->align(t.back[k], t.back[k + 1], t.guess[k]);
        std::uint64_t h = 1469598103934665603ull;
        for (const auto& p : t.back[k].points) {
          const Eigen::Vector3d x = local_motion_of(*backend)->move(p.cast<double>());
          h = fnv(h, x.data(), 3);
        }
        std::fprintf(out, "%s %s step %zu: %s it %d n %d fitness %a motion %016llx\n  T", posture,
                     subject, k + 1, r.status.c_str(), r.iterations, r.n_source, r.fitness_m,
                     static_cast<unsigned long long>(h));
        for (int i = 0; i < 16; ++i) std::fprintf(out, " %a", r.T_target_source.matrix().data()[i]);
        std::fprintf(out, "\n");
      }
    }
  }
  std::fclose(out);
}
#endif

BENCHMARK_CAPTURE(BM_Align, fast_track, "fast_track")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Align, nonrigid_graph, "nonrigid_graph")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SourceVoxels)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GraphAndSkins)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TargetPlanes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GaussNewton)->Arg(1)->Arg(5)->Unit(benchmark::kMillisecond);
#ifdef BATHBENCH_SOURCE_DIR
BENCHMARK_CAPTURE(BM_TrackStep, arch_s1, "arch", "s1")
    ->Iterations(10)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(BM_TrackStep, arch_s2, "arch", "s2")
    ->Iterations(10)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(BM_TrackStep, twist_s1, "twist", "s1")
    ->Iterations(10)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(BM_TrackStep, twist_s2, "twist", "s2")
    ->Iterations(10)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(BM_ReferenceStep, arch5s_s1, "s1")
    ->Iterations(kReferenceFrames)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(BM_ReferenceStep, arch5s_s2, "s2")
    ->Iterations(kReferenceFrames)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
#endif

}  // namespace
}  // namespace bathbench

int main(int argc, char** argv) {
#ifdef BATHBENCH_SOURCE_DIR
  if (const char* path = std::getenv("NR_DUMP")) {
    bathbench::dump_track_results(path);
    return 0;
  }
#endif
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
