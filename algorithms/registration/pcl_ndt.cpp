// `pcl_ndt`: PCL's Normal Distributions Transform (Magnusson, 2009: the target as Gaussians per
// voxel, Newton steps with a More-Thuente line search) from the initial guess (issue 8).
#include <pcl/registration/ndt.h>

#include "algorithms/registration/pcl_stages.hpp"
#include "algorithms/registration/pcl_variant.hpp"
#include "algorithms/registration/registry.hpp"
#include "algorithms/registration/stopwatch.hpp"

namespace bathbench {
namespace {

constexpr std::size_t kMinPoints = 30;

struct PclNdtSettings {
  double source_voxel_m = 0.005;  ///< [m] source voxel edge; the target stays full resolution
  /// [m] NDT cell edge. 20 mm holds ~40 points of the 20k-point patch and hundreds of a D455
  /// back: enough for a covariance, small enough to follow the back's curvature.
  double resolution_m = 0.020;
  double step_size_m = 0.01;    ///< [m] More-Thuente line search: longest step
  double outlier_ratio = 0.55;  ///< PCL's default share of outliers in the score
  int max_iterations = 60;
  double transformation_epsilon = 1e-6;  ///< stop when a step's 6-vector (m, rad) is shorter
};

using Ndt = stages::WithIterations<pcl::NormalDistributionsTransform<pcl::PointXYZ, pcl::PointXYZ>>;

class PclNdtBackend final : public Backend {
 public:
  PclNdtBackend() {
    table_.add("source_voxel_m", &s_.source_voxel_m, "m", {0.0, 1.0},
               "voxel edge of the source cloud");
    table_.add("resolution_m", &s_.resolution_m, "m", {1e-3, 1.0}, "NDT cell edge of the target");
    table_.add("step_size_m", &s_.step_size_m, "m", {1e-5, 1.0}, "longest step of the line search");
    table_.add("outlier_ratio", &s_.outlier_ratio, "", {0.0, 0.99},
               "share of outliers in NDT's score");
    table_.add("max_iterations", &s_.max_iterations, "", {1, 100000}, "NDT iteration cap");
    table_.add("transformation_epsilon", &s_.transformation_epsilon, "m", {0.0, 0.1},
               "NDT stops when a step (metres and radians in one vector) is shorter");
  }
  std::string name() const override { return "pcl_ndt"; }
  std::string label() const override { return "PCL NDT"; }
  std::string description() const override {
    return "PCL NormalDistributionsTransform from the initial guess: 5 mm source voxels "
           "against 20 mm NDT cells of the full target; needs a near guess. Single-threaded, "
           "deterministic.";
  }
  SettingsTable& settings() override { return table_; }

  RegistrationResult align_impl(const Cloud& source, const Cloud& target,
                                const Eigen::Isometry3d& T_guess) override {
    Stopwatch total;
    Stopwatch watch;
    RegistrationResult result;
    const auto src =
        stages::voxel_downsample(stages::to_pcl(source, kMinPoints, "source"), s_.source_voxel_m);
    const auto tgt = stages::to_pcl(target, kMinPoints, "target");
    result.stages.downsample_s = watch.lap();
    Ndt ndt;
    ndt.setResolution(static_cast<float>(s_.resolution_m));
    ndt.setStepSize(s_.step_size_m);
    ndt.setOulierRatio(s_.outlier_ratio);
    ndt.setMaximumIterations(s_.max_iterations);
    ndt.setTransformationEpsilon(s_.transformation_epsilon);
    ndt.setInputSource(src);
    ndt.setInputTarget(tgt);
    result.stages.normals_s = watch.lap();  // the target's cell Gaussians
    stages::PointCloud aligned;
    ndt.align(aligned, T_guess.matrix().cast<float>());
    result.stages.fine_s = watch.lap();
    stages::finish_fine(ndt, 0.01, "NDT", result);
    result.n_source = static_cast<int>(src->size());
    result.n_target = static_cast<int>(tgt->size());
    result.stages.total_s = total.seconds();
    return result;
  }

 private:
  PclNdtSettings s_;
  SettingsTable table_;
};

}  // namespace

std::unique_ptr<Backend> make_pcl_ndt_backend() {
  return std::make_unique<PclNdtBackend>();
}

}  // namespace bathbench
