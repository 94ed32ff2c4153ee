#include "algorithms/registration/o3d_common.hpp"

#include <omp.h>

#include <open3d/geometry/PointCloud.h>
#include <open3d/pipelines/registration/Feature.h>
#include <open3d/pipelines/registration/Registration.h>
#include <open3d/utility/Random.h>
#include <cstdlib>
#include <stdexcept>

#include "algorithms/registration/stopwatch.hpp"

namespace bathbench::o3d {
namespace {

constexpr std::size_t kMinPoints = 30;
namespace o3g = open3d::geometry;
namespace o3r = open3d::pipelines::registration;

o3r::RegistrationResult icp(const o3g::PointCloud& src, const o3g::PointCloud& tgt,
                            const Eigen::Matrix4d& start, double max_correspondence_m,
                            const GlobalIcpSettings& s) {
  return o3r::RegistrationICP(
      src, tgt, max_correspondence_m, start, o3r::TransformationEstimationPointToPlane(),
      o3r::ICPConvergenceCriteria(s.icp_relative_rmse, s.icp_relative_rmse, s.icp_max_iterations));
}

void finish(RegistrationResult& result, const o3r::RegistrationResult& fine,
            const GlobalIcpSettings& s) {
  result.T_target_source = to_isometry(fine.transformation_);
  result.fitness_m = fine.inlier_rmse_;
  result.converged = fine.fitness_ >= s.min_overlap;
  result.status =
      result.converged ? "ok" : "overlap " + std::to_string(fine.fitness_) + " below min_overlap";
}

}  // namespace

ScopedOpenMpThreads::ScopedOpenMpThreads(int threads) : previous_max_(omp_get_max_threads()) {
  if (const char* env = std::getenv("OMP_NUM_THREADS")) {
    had_env_ = true;
    previous_env_ = env;
  }
  setenv("OMP_NUM_THREADS", std::to_string(threads).c_str(), 1);
  omp_set_num_threads(threads);
}

ScopedOpenMpThreads::~ScopedOpenMpThreads() {
  omp_set_num_threads(previous_max_);
  if (had_env_) {
    setenv("OMP_NUM_THREADS", previous_env_.c_str(), 1);
  } else {
    unsetenv("OMP_NUM_THREADS");
  }
}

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

void bind_global_features(SettingsTable& table, GlobalIcpSettings& s) {
  table.add("voxel_m", &s.voxel_m, "m", {1e-4, 1.0}, "voxel edge of the coarse stage");
  table.add("normal_radius_m", &s.normal_radius_m, "m", {1e-4, 1.0},
            "normal radius of the coarse stage, oriented toward the sensor");
  table.add("normal_max_nn", &s.normal_max_nn, "", {3, 10000}, "normal neighbour cap");
  table.add("feature_radius_m", &s.feature_radius_m, "m", {1e-4, 1.0}, "FPFH radius");
  table.add("feature_max_nn", &s.feature_max_nn, "", {3, 100000}, "FPFH neighbour cap");
}

void bind_global_fine(SettingsTable& table, GlobalIcpSettings& s) {
  table.add("fine_voxel_m", &s.fine_voxel_m, "m", {1e-4, 1.0}, "voxel edge of the ICP stage");
  table.add("fine_normal_radius_m", &s.fine_normal_radius_m, "m", {1e-4, 1.0},
            "normal radius of the ICP stage's target");
  table.add("icp_max_correspondence_m", &s.icp_max_correspondence_m, "m", {1e-4, 1.0},
            "ICP drops pairs farther apart (after the coarse stage)");
  table.add("icp_max_iterations", &s.icp_max_iterations, "", {1, 100000}, "ICP iteration cap");
  table.add("icp_relative_rmse", &s.icp_relative_rmse, "", {0.0, 1.0},
            "ICP stops when RMSE and fitness change by less than this share");
  table.add("min_overlap", &s.min_overlap, "", {0.0, 1.0},
            "share of source inliers below which the result is reported not converged");
  table.add("track_skip_coarse", &s.track_skip_coarse,
            "from a non-identity guess run ICP alone first and skip the coarse stage when "
            "that fit is good");
  table.add("track_max_correspondence_m", &s.track_max_correspondence_m, "m", {1e-4, 1.0},
            "ICP cut-off of that first try");
  table.add("track_min_overlap", &s.track_min_overlap, "", {0.0, 1.0},
            "the skip needs at least this share of source inliers");
  table.add("track_max_fitness_m", &s.track_max_fitness_m, "m", {0.0, 1.0},
            "the skip needs an inlier RMSE of at most this");
  table.add("seed", &s.seed, "", {0, 2147483647}, "seed of Open3D's global random generator");
  table.add("threads", &s.threads, "", {1, 256},
            "Open3D OpenMP threads (set and restored per call)");
}

RegistrationResult align_global_icp(const Cloud& source, const Cloud& target,
                                    const Eigen::Isometry3d& T_guess, const GlobalIcpSettings& s,
                                    const std::string& name, const CoarseStage& coarse) {
  Stopwatch total;
  Stopwatch watch;
  RegistrationResult result;
  const auto src_all = to_open3d(source, "source");
  const auto tgt_all = to_open3d(target, "target");
  if (s.threads < 1) throw std::invalid_argument(name + ": threads must be >= 1");
  const ScopedOpenMpThreads threads(s.threads);
  const auto src_fine = src_all->VoxelDownSample(s.fine_voxel_m);
  const auto tgt_fine = tgt_all->VoxelDownSample(s.fine_voxel_m);
  result.stages.downsample_s = watch.lap();
  oriented_normals(*tgt_fine, s.fine_normal_radius_m, 30, target.sensor_origin);
  result.stages.normals_s = watch.lap();
  result.n_source = static_cast<int>(src_fine->points_.size());
  result.n_target = static_cast<int>(tgt_fine->points_.size());

  if (s.track_skip_coarse && !T_guess.isApprox(Eigen::Isometry3d::Identity())) {
    const auto quick = icp(*src_fine, *tgt_fine, T_guess.matrix(), s.track_max_correspondence_m, s);
    result.stages.fine_s = watch.lap();
    if (quick.fitness_ >= s.track_min_overlap && quick.inlier_rmse_ <= s.track_max_fitness_m) {
      finish(result, quick, s);
      result.stages.total_s = total.seconds();
      return result;
    }
  }

  const auto src = src_all->VoxelDownSample(s.voxel_m);
  const auto tgt = tgt_all->VoxelDownSample(s.voxel_m);
  result.stages.downsample_s += watch.lap();
  oriented_normals(*src, s.normal_radius_m, s.normal_max_nn, source.sensor_origin);
  oriented_normals(*tgt, s.normal_radius_m, s.normal_max_nn, target.sensor_origin);
  result.stages.normals_s += watch.lap();
  const o3g::KDTreeSearchParamHybrid feature_search(s.feature_radius_m, s.feature_max_nn);
  const auto src_f = o3r::ComputeFPFHFeature(*src, feature_search);
  const auto tgt_f = o3r::ComputeFPFHFeature(*tgt, feature_search);
  result.stages.features_s = watch.lap();
  open3d::utility::random::Seed(s.seed);
  std::srand(static_cast<unsigned>(s.seed));
  const Eigen::Matrix4d T_coarse = coarse(*src, *tgt, *src_f, *tgt_f);
  result.stages.coarse_s = watch.lap();
  const auto fine = icp(*src_fine, *tgt_fine, T_coarse, s.icp_max_correspondence_m, s);
  result.stages.fine_s += watch.lap();
  finish(result, fine, s);
  result.stages.total_s = total.seconds();
  return result;
}

}  // namespace bathbench::o3d
