// `pcl_p2plane`: PCL's point-to-plane ICP (IterativeClosestPointWithNormals, linearised least
// squares on the target's normals) from the initial guess, on voxel-grid clouds (issue 8).
#include <pcl/common/io.h>
#include <pcl/registration/icp.h>

#include "algorithms/registration/pcl_stages.hpp"
#include "algorithms/registration/pcl_variant.hpp"
#include "algorithms/registration/registry.hpp"
#include "algorithms/registration/stopwatch.hpp"

namespace bathbench {
namespace {

constexpr std::size_t kMinPoints = 30;
using NormalPointCloud = pcl::PointCloud<pcl::PointNormal>;

struct PclPointToPlaneSettings {
  double voxel_m = 0.005;              ///< [m] both clouds; point-to-plane does not slide at 5 mm
  double normal_radius_m = 0.020;      ///< [m] ~50 neighbours at 5 mm, flat enough on skin
  double max_correspondence_m = 0.02;  ///< [m] pairs farther apart are dropped
  int max_iterations = 50;
  double translation_epsilon_m = 1e-5;  ///< [m] stop when a step moves less (PCL squares it)
  int threads = 1;                      ///< OpenMP threads of the normal estimate
};

using Icp = stages::WithIterations<
    pcl::IterativeClosestPointWithNormals<pcl::PointNormal, pcl::PointNormal>>;

NormalPointCloud::Ptr with_normals(const stages::PointCloud::Ptr& cloud, double radius_m,
                                   const Eigen::Vector3f& viewpoint, int threads) {
  const auto normals = stages::estimate_normals(cloud, radius_m, viewpoint, threads);
  NormalPointCloud::Ptr out(new NormalPointCloud);
  pcl::concatenateFields(*cloud, *normals, *out);
  NormalPointCloud::Ptr finite(new NormalPointCloud);
  for (const auto& p : *out) {
    if (std::isfinite(p.normal_x)) finite->push_back(p);
  }
  return finite;
}

class PclPointToPlaneBackend final : public Backend {
 public:
  PclPointToPlaneBackend() {
    table_.add("voxel_m", &s_.voxel_m, "m", {0.0, 1.0}, "voxel edge of both clouds (centroids)");
    table_.add("normal_radius_m", &s_.normal_radius_m, "m", {1e-4, 1.0},
               "normal PCA radius, oriented toward the sensor");
    table_.add("max_correspondence_m", &s_.max_correspondence_m, "m", {1e-4, 1.0},
               "ICP drops pairs farther apart; 20 mm covers a near guess");
    table_.add("max_iterations", &s_.max_iterations, "", {1, 100000}, "ICP iteration cap");
    table_.add("translation_epsilon_m", &s_.translation_epsilon_m, "m", {0.0, 0.1},
               "ICP stops when a step moves less than this (and turns less than as many rad)");
    table_.add("threads", &s_.threads, "", {1, 256}, "OpenMP threads of the normal estimate");
  }
  std::string name() const override { return "pcl_p2plane"; }
  std::string label() const override { return "PCL point-to-plane ICP"; }
  std::string description() const override {
    return "PCL IterativeClosestPointWithNormals (point-to-plane, linearised least squares) "
           "from the initial guess on 5 mm voxels; needs a guess within a few degrees and "
           "about a centimetre. Deterministic.";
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
    const auto src_n = with_normals(src, s_.normal_radius_m, source.sensor_origin, s_.threads);
    const auto tgt_n = with_normals(tgt, s_.normal_radius_m, target.sensor_origin, s_.threads);
    result.stages.normals_s = watch.lap();
    if (src_n->size() < kMinPoints || tgt_n->size() < kMinPoints) {
      throw std::invalid_argument("pcl_p2plane: too few points with normals (source " +
                                  std::to_string(src_n->size()) + ", target " +
                                  std::to_string(tgt_n->size()) + ")");
    }
    Icp icp;
    icp.setInputSource(src_n);
    icp.setInputTarget(tgt_n);
    icp.setMaxCorrespondenceDistance(s_.max_correspondence_m);
    icp.setMaximumIterations(s_.max_iterations);
    icp.setTransformationEpsilon(s_.translation_epsilon_m * s_.translation_epsilon_m);
    icp.setTransformationRotationEpsilon(1.0 -
                                         0.5 * s_.translation_epsilon_m * s_.translation_epsilon_m);
    icp.setEuclideanFitnessEpsilon(0.0);
    NormalPointCloud aligned;
    icp.align(aligned, T_guess.matrix().cast<float>());
    result.stages.fine_s = watch.lap();
    stages::finish_fine(icp, s_.max_correspondence_m, "ICP", result);
    result.n_source = static_cast<int>(src_n->size());
    result.n_target = static_cast<int>(tgt_n->size());
    result.stages.total_s = total.seconds();
    return result;
  }

 private:
  PclPointToPlaneSettings s_;
  SettingsTable table_;
};

}  // namespace

std::unique_ptr<Backend> make_pcl_p2plane_backend() {
  return std::make_unique<PclPointToPlaneBackend>();
}

}  // namespace bathbench
