#pragma once
// What the Open3D backends share (issue 8): thread scoping, conversion, oriented normals, and the
// global-then-ICP flow of o3d_ransac_icp and o3d_fgr_icp, which differ only in their coarse
// stage. Internal to algorithms/registration; Open3D's headers stay in the .cpp files.
#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <string>

#include "algorithms/registration/backend.hpp"

namespace open3d::geometry {
class PointCloud;
}
namespace open3d::pipelines::registration {
class Feature;
}

namespace bathbench::o3d {

/// Open3D sizes its OpenMP loops by utility::EstimateMaxThreads(): omp_get_max_threads() when
/// OMP_NUM_THREADS is set, the physical core count otherwise. Both are set for one align() and
/// restored afterwards, so nothing leaks into the next backend.
class ScopedOpenMpThreads {
 public:
  explicit ScopedOpenMpThreads(int threads);
  ~ScopedOpenMpThreads();
  ScopedOpenMpThreads(const ScopedOpenMpThreads&) = delete;
  ScopedOpenMpThreads& operator=(const ScopedOpenMpThreads&) = delete;

 private:
  int previous_max_;
  bool had_env_ = false;
  std::string previous_env_;
};

/// Finite points only; throws std::invalid_argument (naming `role`) below 30 points.
std::shared_ptr<open3d::geometry::PointCloud> to_open3d(const Cloud& cloud, const char* role);

/// Hybrid-search PCA normals, oriented toward the sensor.
void oriented_normals(open3d::geometry::PointCloud& cloud, double radius_m, int max_nn,
                      const Eigen::Vector3f& sensor);

/// A rigid transform with its rotation re-orthonormalised.
Eigen::Isometry3d to_isometry(const Eigen::Matrix4d& T);

struct GlobalIcpSettings {
  double voxel_m = 0.010;          ///< [m] voxel edge of the coarse stage (the paper's 10 mm)
  double normal_radius_m = 0.040;  ///< [m] normals over 4 voxels, oriented toward the sensor
  int normal_max_nn = 60;
  /// [m] FPFH radius: a smooth back needs 80 mm to tell places apart (DESIGN.md).
  double feature_radius_m = 0.080;
  int feature_max_nn = 200;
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

/// The settings before the coarse stage's own (voxel grid, normals, FPFH)...
void bind_global_features(SettingsTable& table, GlobalIcpSettings& s);
/// ...and after them (fine stage, track skip, seed, threads).
void bind_global_fine(SettingsTable& table, GlobalIcpSettings& s);

/// The coarse stage: T_target_source from the 10 mm clouds (with normals) and their FPFH.
using CoarseStage = std::function<Eigen::Matrix4d(
    const open3d::geometry::PointCloud& source, const open3d::geometry::PointCloud& target,
    const open3d::pipelines::registration::Feature& source_features,
    const open3d::pipelines::registration::Feature& target_features)>;

/// FPFH on `voxel_m` clouds, `coarse` (seeded by `s.seed`), then point-to-plane ICP on
/// `fine_voxel_m` clouds; from a non-identity guess ICP alone first when track_skip_coarse is on
/// and its fit is good. `name` prefixes the bad-settings message.
RegistrationResult align_global_icp(const Cloud& source, const Cloud& target,
                                    const Eigen::Isometry3d& T_guess, const GlobalIcpSettings& s,
                                    const std::string& name, const CoarseStage& coarse);

}  // namespace bathbench::o3d
