// `o3d_fgr_icp`: Open3D's Fast Global Registration (Zhou et al., 2016: FPFH matches, tuple test,
// graduated non-convexity) on 10 mm voxels, then point-to-plane ICP on 5 mm voxels (issue 8).
// While tracking, ICP alone runs from the warm start and FGR only when it fails.
#include <omp.h>

#include <open3d/geometry/PointCloud.h>
#include <open3d/pipelines/registration/FastGlobalRegistration.h>
#include <open3d/pipelines/registration/Feature.h>
#include <open3d/pipelines/registration/Registration.h>
#include <open3d/utility/Random.h>
#include <cstdlib>
#include <stdexcept>

#include "algorithms/registration/registry.hpp"
#include "algorithms/registration/stopwatch.hpp"

namespace bathbench {
namespace {

constexpr std::size_t kMinPoints = 30;
namespace o3g = open3d::geometry;
namespace o3r = open3d::pipelines::registration;

struct O3dFgrIcpSettings {
  double voxel_m = 0.010;          ///< [m] voxel edge of the coarse stage (the paper's 10 mm)
  double normal_radius_m = 0.040;  ///< [m] normals over 4 voxels, oriented toward the sensor
  int normal_max_nn = 60;
  /// [m] FPFH radius: a smooth back needs 80 mm to tell places apart (DESIGN.md).
  double feature_radius_m = 0.080;
  int feature_max_nn = 200;
  double fgr_max_correspondence_m = 0.015;  ///< [m] FGR's final robust-kernel distance
  int fgr_iterations = 64;                  ///< graduated non-convexity iterations (FGR's default)
  double fgr_tuple_scale = 0.95;            ///< tuple test: edge lengths agree to this ratio
  int fgr_max_tuples = 1000;                ///< tuples kept
  double fine_voxel_m = 0.005;              ///< [m] point-to-plane ICP does not slide at 5 mm
  double fine_normal_radius_m = 0.020;      ///< [m] normals of the fine target
  double icp_max_correspondence_m = 0.015;  ///< [m] after the coarse stage, ~1.5 voxels
  int icp_max_iterations = 50;
  double icp_relative_rmse = 1e-9;  ///< ICP stops when RMSE and fitness change by less
  double min_overlap = 0.3;         ///< share of source inliers below which it has not converged
  bool track_skip_coarse = true;    ///< from a non-identity guess try ICP alone first...
  double track_max_correspondence_m = 0.01;  ///< [m] ...with this cut-off...
  double track_min_overlap = 0.7;            ///< ...and keep it with this overlap...
  /// [m] ...and at most this inlier RMSE (Open3D measures it point to point: ~2.6 mm between
  /// two 5 mm voxel clouds of one surface)
  double track_max_fitness_m = 0.004;
  int seed = 1;     ///< seeds Open3D's global generator (utility::random::Seed)
  int threads = 1;  ///< Open3D's OpenMP threads; 1 keeps the coarse stage deterministic
};

// Open3D sizes its OpenMP loops by utility::EstimateMaxThreads(): omp_get_max_threads() when
// OMP_NUM_THREADS is set, the physical core count otherwise. Both are set for one align() and
// restored afterwards, so nothing leaks into the next backend.
class ScopedOpenMpThreads {
 public:
  explicit ScopedOpenMpThreads(int threads) : previous_max_(omp_get_max_threads()) {
    if (const char* env = std::getenv("OMP_NUM_THREADS")) {
      had_env_ = true;
      previous_env_ = env;
    }
    setenv("OMP_NUM_THREADS", std::to_string(threads).c_str(), 1);
    omp_set_num_threads(threads);
  }
  ~ScopedOpenMpThreads() {
    omp_set_num_threads(previous_max_);
    if (had_env_) {
      setenv("OMP_NUM_THREADS", previous_env_.c_str(), 1);
    } else {
      unsetenv("OMP_NUM_THREADS");
    }
  }
  ScopedOpenMpThreads(const ScopedOpenMpThreads&) = delete;
  ScopedOpenMpThreads& operator=(const ScopedOpenMpThreads&) = delete;

 private:
  int previous_max_;
  bool had_env_ = false;
  std::string previous_env_;
};

std::shared_ptr<o3g::PointCloud> to_open3d(const Cloud& cloud, const char* role) {
  auto out = std::make_shared<o3g::PointCloud>();
  out->points_.reserve(cloud.points.size());
  for (const auto& p : cloud.points) {
    if (p.allFinite()) out->points_.push_back(p.cast<double>());
  }
  if (out->points_.size() < kMinPoints) {
    throw std::invalid_argument(std::string(role) + " cloud has " +
                                std::to_string(out->points_.size()) + " finite points; at least " +
                                std::to_string(kMinPoints) + " are needed");
  }
  return out;
}

void oriented_normals(o3g::PointCloud& cloud, double radius_m, int max_nn,
                      const Eigen::Vector3f& sensor) {
  cloud.EstimateNormals(o3g::KDTreeSearchParamHybrid(radius_m, max_nn), false);
  cloud.OrientNormalsTowardsCameraLocation(sensor.cast<double>());
}

Eigen::Isometry3d to_isometry(const Eigen::Matrix4d& T) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.matrix() = T;
  out.linear() = Eigen::Quaterniond(out.linear()).normalized().toRotationMatrix();
  return out;
}

class O3dFgrIcpBackend final : public Backend {
 public:
  O3dFgrIcpBackend() {
    table_.add("voxel_m", &s_.voxel_m, "m", "voxel edge of the coarse stage");
    table_.add("normal_radius_m", &s_.normal_radius_m, "m",
               "normal radius of the coarse stage, oriented toward the sensor");
    table_.add("normal_max_nn", &s_.normal_max_nn, "", "normal neighbour cap");
    table_.add("feature_radius_m", &s_.feature_radius_m, "m", "FPFH radius");
    table_.add("feature_max_nn", &s_.feature_max_nn, "", "FPFH neighbour cap");
    table_.add("fgr_max_correspondence_m", &s_.fgr_max_correspondence_m, "m",
               "FGR's final robust-kernel distance");
    table_.add("fgr_iterations", &s_.fgr_iterations, "", "FGR graduated non-convexity iterations");
    table_.add("fgr_tuple_scale", &s_.fgr_tuple_scale, "",
               "FGR tuple test: the edge lengths agree to this ratio");
    table_.add("fgr_max_tuples", &s_.fgr_max_tuples, "", "FGR tuples kept");
    table_.add("fine_voxel_m", &s_.fine_voxel_m, "m", "voxel edge of the ICP stage");
    table_.add("fine_normal_radius_m", &s_.fine_normal_radius_m, "m",
               "normal radius of the ICP stage's target");
    table_.add("icp_max_correspondence_m", &s_.icp_max_correspondence_m, "m",
               "ICP drops pairs farther apart (after the coarse stage)");
    table_.add("icp_max_iterations", &s_.icp_max_iterations, "", "ICP iteration cap");
    table_.add("icp_relative_rmse", &s_.icp_relative_rmse, "",
               "ICP stops when RMSE and fitness change by less than this share");
    table_.add("min_overlap", &s_.min_overlap, "",
               "share of source inliers below which the result is reported not converged");
    table_.add("track_skip_coarse", &s_.track_skip_coarse,
               "from a non-identity guess run ICP alone first and skip the coarse stage when "
               "that fit is good");
    table_.add("track_max_correspondence_m", &s_.track_max_correspondence_m, "m",
               "ICP cut-off of that first try");
    table_.add("track_min_overlap", &s_.track_min_overlap, "",
               "the skip needs at least this share of source inliers");
    table_.add("track_max_fitness_m", &s_.track_max_fitness_m, "m",
               "the skip needs an inlier RMSE of at most this");
    table_.add("seed", &s_.seed, "", "seed of Open3D's global random generator");
    table_.add("threads", &s_.threads, "", "Open3D OpenMP threads (set and restored per call)");
  }
  std::string name() const override { return "o3d_fgr_icp"; }
  std::string label() const override { return "Open3D FGR + ICP"; }
  std::string description() const override {
    return "Open3D: FPFH (80 mm) on 10 mm voxels, FastGlobalRegistrationBasedOnFeatureMatching, "
           "then point-to-plane ICP on 5 mm voxels; from a warm start ICP alone when its fit is "
           "good (track_skip_coarse). Its tuple sampling is seeded; deterministic with threads=1.";
  }
  SettingsTable& settings() override { return table_; }

  RegistrationResult align(const Cloud& source, const Cloud& target,
                           const Eigen::Isometry3d& T_guess) override {
    Stopwatch total;
    Stopwatch watch;
    RegistrationResult result;
    const auto src_all = to_open3d(source, "source");
    const auto tgt_all = to_open3d(target, "target");
    if (s_.threads < 1) throw std::invalid_argument("o3d_fgr_icp: threads must be >= 1");
    const ScopedOpenMpThreads threads(s_.threads);
    const auto src_fine = src_all->VoxelDownSample(s_.fine_voxel_m);
    const auto tgt_fine = tgt_all->VoxelDownSample(s_.fine_voxel_m);
    result.stages.downsample_s = watch.lap();
    oriented_normals(*tgt_fine, s_.fine_normal_radius_m, 30, target.sensor_origin);
    result.stages.normals_s = watch.lap();
    result.n_source = static_cast<int>(src_fine->points_.size());
    result.n_target = static_cast<int>(tgt_fine->points_.size());

    if (s_.track_skip_coarse && !T_guess.isApprox(Eigen::Isometry3d::Identity())) {
      const auto quick = icp(*src_fine, *tgt_fine, T_guess.matrix(), s_.track_max_correspondence_m);
      result.stages.fine_s = watch.lap();
      if (quick.fitness_ >= s_.track_min_overlap && quick.inlier_rmse_ <= s_.track_max_fitness_m) {
        finish(result, quick);
        result.stages.total_s = total.seconds();
        return result;
      }
    }

    const auto src = src_all->VoxelDownSample(s_.voxel_m);
    const auto tgt = tgt_all->VoxelDownSample(s_.voxel_m);
    result.stages.downsample_s += watch.lap();
    oriented_normals(*src, s_.normal_radius_m, s_.normal_max_nn, source.sensor_origin);
    oriented_normals(*tgt, s_.normal_radius_m, s_.normal_max_nn, target.sensor_origin);
    result.stages.normals_s += watch.lap();
    const o3g::KDTreeSearchParamHybrid feature_search(s_.feature_radius_m, s_.feature_max_nn);
    const auto src_f = o3r::ComputeFPFHFeature(*src, feature_search);
    const auto tgt_f = o3r::ComputeFPFHFeature(*tgt, feature_search);
    result.stages.features_s = watch.lap();
    open3d::utility::random::Seed(s_.seed);
    std::srand(static_cast<unsigned>(s_.seed));
    o3r::FastGlobalRegistrationOption option(1.4, true, true, s_.fgr_max_correspondence_m,
                                             s_.fgr_iterations, s_.fgr_tuple_scale,
                                             s_.fgr_max_tuples, true);
    const auto coarse =
        o3r::FastGlobalRegistrationBasedOnFeatureMatching(*src, *tgt, *src_f, *tgt_f, option);
    result.stages.coarse_s = watch.lap();
    const auto fine =
        icp(*src_fine, *tgt_fine, coarse.transformation_, s_.icp_max_correspondence_m);
    result.stages.fine_s += watch.lap();
    finish(result, fine);
    result.stages.total_s = total.seconds();
    return result;
  }

 private:
  o3r::RegistrationResult icp(const o3g::PointCloud& src, const o3g::PointCloud& tgt,
                              const Eigen::Matrix4d& start, double max_correspondence_m) const {
    return o3r::RegistrationICP(
        src, tgt, max_correspondence_m, start, o3r::TransformationEstimationPointToPlane(),
        o3r::ICPConvergenceCriteria(s_.icp_relative_rmse, s_.icp_relative_rmse,
                                    s_.icp_max_iterations));
  }
  void finish(RegistrationResult& result, const o3r::RegistrationResult& fine) const {
    result.T_target_source = to_isometry(fine.transformation_);
    result.fitness_m = fine.inlier_rmse_;
    result.converged = fine.fitness_ >= s_.min_overlap;
    result.status =
        result.converged ? "ok" : "overlap " + std::to_string(fine.fitness_) + " below min_overlap";
  }

  O3dFgrIcpSettings s_;
  SettingsTable table_;
};

}  // namespace

std::unique_ptr<Backend> make_o3d_fgr_icp_backend() {
  return std::make_unique<O3dFgrIcpBackend>();
}

}  // namespace bathbench
