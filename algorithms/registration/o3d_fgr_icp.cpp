// `o3d_fgr_icp`: Open3D's Fast Global Registration (Zhou et al., 2016: FPFH matches, tuple test,
// graduated non-convexity) on 10 mm voxels, then point-to-plane ICP on 5 mm voxels (issue 8).
// While tracking, ICP alone runs from the warm start and FGR only when it fails.
#include <open3d/geometry/PointCloud.h>
#include <open3d/pipelines/registration/FastGlobalRegistration.h>
#include <open3d/pipelines/registration/Feature.h>
#include <open3d/pipelines/registration/Registration.h>

#include "algorithms/registration/o3d_common.hpp"
#include "algorithms/registration/registry.hpp"

namespace bathbench {
namespace {

namespace o3g = open3d::geometry;
namespace o3r = open3d::pipelines::registration;

struct O3dFgrIcpSettings {
  o3d::GlobalIcpSettings flow;              ///< voxel grid, FPFH, ICP, track skip, seed
  double fgr_max_correspondence_m = 0.015;  ///< [m] FGR's final robust-kernel distance
  int fgr_iterations = 64;                  ///< graduated non-convexity iterations (FGR's default)
  double fgr_tuple_scale = 0.95;            ///< tuple test: edge lengths agree to this ratio
  int fgr_max_tuples = 1000;                ///< tuples kept
};

class O3dFgrIcpBackend final : public Backend {
 public:
  O3dFgrIcpBackend() {
    o3d::bind_global_features(table_, s_.flow);
    table_.add("fgr_max_correspondence_m", &s_.fgr_max_correspondence_m, "m", {1e-4, 1.0},
               "FGR's final robust-kernel distance");
    table_.add("fgr_iterations", &s_.fgr_iterations, "", {1, 100000},
               "FGR graduated non-convexity iterations");
    table_.add("fgr_tuple_scale", &s_.fgr_tuple_scale, "", {1e-3, 1.0},
               "FGR tuple test: the edge lengths agree to this ratio");
    table_.add("fgr_max_tuples", &s_.fgr_max_tuples, "", {3, 10000000}, "FGR tuples kept");
    o3d::bind_global_fine(table_, s_.flow);
  }
  std::string name() const override { return "o3d_fgr_icp"; }
  std::string label() const override { return "Open3D FGR + ICP"; }
  std::string description() const override {
    return "Open3D: FPFH (80 mm) on 10 mm voxels, FastGlobalRegistrationBasedOnFeatureMatching, "
           "then point-to-plane ICP on 5 mm voxels; from a warm start ICP alone when its fit is "
           "good (track_skip_coarse). Its tuple sampling is seeded; deterministic with threads=1.";
  }
  SettingsTable& settings() override { return table_; }

  RegistrationResult align_impl(const Cloud& source, const Cloud& target,
                                const Eigen::Isometry3d& T_guess) override {
    const auto fgr = [this](const o3g::PointCloud& src, const o3g::PointCloud& tgt,
                            const o3r::Feature& src_f, const o3r::Feature& tgt_f) {
      const o3r::FastGlobalRegistrationOption option(1.4, true, true, s_.fgr_max_correspondence_m,
                                                     s_.fgr_iterations, s_.fgr_tuple_scale,
                                                     s_.fgr_max_tuples, true);
      return o3r::FastGlobalRegistrationBasedOnFeatureMatching(src, tgt, src_f, tgt_f, option)
          .transformation_;
    };
    return o3d::align_global_icp(source, target, T_guess, s_.flow, name(), fgr);
  }

 private:
  O3dFgrIcpSettings s_;
  SettingsTable table_;
};

}  // namespace

std::unique_ptr<Backend> make_o3d_fgr_icp_backend() {
  return std::make_unique<O3dFgrIcpBackend>();
}

}  // namespace bathbench
