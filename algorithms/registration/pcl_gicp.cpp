// `pcl_gicp`: PCL's Generalized-ICP (Segal et al., 2009: plane-to-plane, each point's covariance
// from its k neighbours) from the initial guess, on voxel-grid clouds (issue 8).
#include <pcl/registration/gicp.h>

#include "algorithms/registration/pcl_stages.hpp"
#include "algorithms/registration/pcl_variant.hpp"
#include "algorithms/registration/registry.hpp"
#include "algorithms/registration/stopwatch.hpp"

namespace bathbench {
namespace {

constexpr std::size_t kMinPoints = 30;

struct PclGicpSettings {
  double voxel_m = 0.005;              ///< [m] both clouds; ~8k points of a 40 x 50 cm back
  int k_covariance = 20;               ///< neighbours per covariance (PCL's default)
  double max_correspondence_m = 0.02;  ///< [m] pairs farther apart are dropped
  int max_iterations = 50;
  double translation_epsilon_m = 1e-6;  ///< [m] stop when a step moves less than this...
  double rotation_epsilon_rad = 1e-6;   ///< [rad] ...and turns less than this
  int max_optimizer_iterations = 20;    ///< BFGS steps inside each iteration
};

using Gicp =
    stages::WithIterations<pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ>>;

class PclGicpBackend final : public Backend {
 public:
  PclGicpBackend() {
    table_.add("voxel_m", &s_.voxel_m, "m", {0.0, 1.0}, "voxel edge of both clouds (centroids)");
    table_.add("k_covariance", &s_.k_covariance, "", {3, 1000},
               "neighbours of each point's covariance");
    table_.add("max_correspondence_m", &s_.max_correspondence_m, "m", {1e-4, 1.0},
               "GICP drops pairs farther apart; 20 mm covers a near guess");
    table_.add("max_iterations", &s_.max_iterations, "", {1, 100000}, "GICP iteration cap");
    table_.add("translation_epsilon_m", &s_.translation_epsilon_m, "m", {0.0, 0.1},
               "GICP stops when a step moves less than this and turns less than the next");
    table_.add("rotation_epsilon_rad", &s_.rotation_epsilon_rad, "rad", {0.0, 0.1},
               "GICP stops when a step turns less than this and moves less than the last");
    table_.add("max_optimizer_iterations", &s_.max_optimizer_iterations, "", {1, 100000},
               "BFGS iterations inside each GICP iteration");
  }
  std::string name() const override { return "pcl_gicp"; }
  std::string label() const override { return "PCL GICP"; }
  std::string description() const override {
    return "PCL GeneralizedIterativeClosestPoint (plane-to-plane from k-neighbour covariances) "
           "from the initial guess on 5 mm voxels; needs a near guess. Single-threaded, "
           "deterministic.";
  }
  SettingsTable& settings() override { return table_; }

  RegistrationResult align_impl(const Cloud& source, const Cloud& target,
                                const Eigen::Isometry3d& T_guess) override {
    Stopwatch total;
    Stopwatch watch;
    RegistrationResult result;
    const auto src =
        stages::voxel_downsample(stages::to_pcl(source, kMinPoints, "source"), s_.voxel_m);
    const auto tgt =
        stages::voxel_downsample(stages::to_pcl(target, kMinPoints, "target"), s_.voxel_m);
    result.stages.downsample_s = watch.lap();
    if (src->size() <= static_cast<std::size_t>(s_.k_covariance) ||
        tgt->size() <= static_cast<std::size_t>(s_.k_covariance)) {
      throw std::invalid_argument(
          "pcl_gicp: the source or target cloud has fewer voxels than "
          "k_covariance");
    }
    Gicp gicp;
    gicp.setInputSource(src);
    gicp.setInputTarget(tgt);
    gicp.setCorrespondenceRandomness(s_.k_covariance);
    gicp.setMaxCorrespondenceDistance(s_.max_correspondence_m);
    gicp.setMaximumIterations(s_.max_iterations);
    gicp.setTransformationEpsilon(s_.translation_epsilon_m);
    gicp.setRotationEpsilon(s_.rotation_epsilon_rad);
    gicp.setMaximumOptimizerIterations(s_.max_optimizer_iterations);
    stages::PointCloud aligned;
    gicp.align(aligned, T_guess.matrix().cast<float>());
    result.stages.fine_s = watch.lap();  // GICP's covariances are part of its align()
    stages::finish_fine(gicp, s_.max_correspondence_m, "GICP", result);
    result.n_source = static_cast<int>(src->size());
    result.n_target = static_cast<int>(tgt->size());
    result.stages.total_s = total.seconds();
    return result;
  }

 private:
  PclGicpSettings s_;
  SettingsTable table_;
};

}  // namespace

std::unique_ptr<Backend> make_pcl_gicp_backend() {
  return std::make_unique<PclGicpBackend>();
}

}  // namespace bathbench
