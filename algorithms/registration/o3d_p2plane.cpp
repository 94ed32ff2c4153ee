// `o3d_p2plane`: Open3D's point-to-plane ICP (RegistrationICP with
// TransformationEstimationPointToPlane) from the initial guess, on voxel-grid clouds (issue 8).
#include <open3d/geometry/PointCloud.h>
#include <open3d/pipelines/registration/Registration.h>
#include <stdexcept>

#include "algorithms/registration/o3d_common.hpp"
#include "algorithms/registration/registry.hpp"
#include "algorithms/registration/stopwatch.hpp"

namespace bathbench {
namespace {

namespace o3r = open3d::pipelines::registration;

struct O3dPointToPlaneSettings {
  double voxel_m = 0.005;              ///< [m] both clouds; point-to-plane does not slide at 5 mm
  double normal_radius_m = 0.020;      ///< [m] hybrid search radius of the normals...
  int normal_max_nn = 30;              ///< ...and its neighbour cap
  double max_correspondence_m = 0.02;  ///< [m] pairs farther apart are dropped
  int max_iterations = 50;
  double relative_rmse = 1e-9;  ///< stop when the RMSE changes by less than this share
  double min_overlap = 0.3;     ///< share of source inliers below which it has not converged
  int threads = 1;              ///< Open3D's OpenMP threads; 1 keeps the sums in one order
};

class O3dPointToPlaneBackend final : public Backend {
 public:
  O3dPointToPlaneBackend() {
    table_.add("voxel_m", &s_.voxel_m, "m", {1e-4, 1.0},
               "voxel edge of both clouds (Open3D VoxelDownSample)");
    table_.add("normal_radius_m", &s_.normal_radius_m, "m", {1e-4, 1.0},
               "normal search radius, normals oriented toward the sensor");
    table_.add("normal_max_nn", &s_.normal_max_nn, "", {3, 10000}, "normal search neighbour cap");
    table_.add("max_correspondence_m", &s_.max_correspondence_m, "m", {1e-4, 1.0},
               "ICP drops pairs farther apart; 20 mm covers a near guess");
    table_.add("max_iterations", &s_.max_iterations, "", {1, 100000}, "ICP iteration cap");
    table_.add("relative_rmse", &s_.relative_rmse, "", {0.0, 1.0},
               "ICP stops when its RMSE (and fitness) change by less than this share");
    table_.add("min_overlap", &s_.min_overlap, "", {0.0, 1.0},
               "share of source inliers below which the result is reported not converged");
    table_.add("threads", &s_.threads, "", {1, 256},
               "Open3D OpenMP threads (set and restored per call)");
  }
  std::string name() const override { return "o3d_p2plane"; }
  std::string label() const override { return "Open3D point-to-plane ICP"; }
  std::string description() const override {
    return "Open3D RegistrationICP, point-to-plane, from the initial guess on 5 mm voxels; "
           "needs a near guess. Deterministic with threads=1 (Open3D's parallel correspondence "
           "search merges in thread order otherwise).";
  }
  SettingsTable& settings() override { return table_; }

  RegistrationResult align_impl(const Cloud& source, const Cloud& target,
                                const Eigen::Isometry3d& T_guess) override {
    Stopwatch total;
    Stopwatch watch;
    RegistrationResult result;
    const auto src_all = o3d::to_open3d(source, "source");
    const auto tgt_all = o3d::to_open3d(target, "target");
    if (s_.threads < 1) throw std::invalid_argument("o3d_p2plane: threads must be >= 1");
    const o3d::ScopedOpenMpThreads threads(s_.threads);
    const auto src = src_all->VoxelDownSample(s_.voxel_m);
    const auto tgt = tgt_all->VoxelDownSample(s_.voxel_m);
    result.stages.downsample_s = watch.lap();
    o3d::oriented_normals(*tgt, s_.normal_radius_m, s_.normal_max_nn, target.sensor_origin);
    result.stages.normals_s = watch.lap();
    const auto icp = o3r::RegistrationICP(
        *src, *tgt, s_.max_correspondence_m, T_guess.matrix(),
        o3r::TransformationEstimationPointToPlane(),
        o3r::ICPConvergenceCriteria(s_.relative_rmse, s_.relative_rmse, s_.max_iterations));
    result.stages.fine_s = watch.lap();
    result.T_target_source = o3d::to_isometry(icp.transformation_);
    result.converged = icp.fitness_ >= s_.min_overlap;
    result.status =
        result.converged ? "ok" : "overlap " + std::to_string(icp.fitness_) + " below min_overlap";
    result.fitness_m = icp.inlier_rmse_;
    result.n_source = static_cast<int>(src->points_.size());
    result.n_target = static_cast<int>(tgt->points_.size());
    result.stages.total_s = total.seconds();
    return result;
  }

 private:
  O3dPointToPlaneSettings s_;
  SettingsTable table_;
};

}  // namespace

std::unique_ptr<Backend> make_o3d_p2plane_backend() {
  return std::make_unique<O3dPointToPlaneBackend>();
}

}  // namespace bathbench
