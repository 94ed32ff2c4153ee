// `o3d_ransac_icp`: Open3D's global registration (FPFH on 10 mm voxels, RANSAC over feature
// matches, RegistrationRANSACBasedOnFeatureMatching) then point-to-plane ICP on 5 mm voxels
// (issue 8). While tracking, ICP alone runs from the warm start and RANSAC only when it fails.
#include <open3d/geometry/PointCloud.h>
#include <open3d/pipelines/registration/Feature.h>
#include <open3d/pipelines/registration/Registration.h>

#include "algorithms/registration/o3d_common.hpp"
#include "algorithms/registration/registry.hpp"

namespace bathbench {
namespace {

namespace o3g = open3d::geometry;
namespace o3r = open3d::pipelines::registration;

struct O3dRansacIcpSettings {
  o3d::GlobalIcpSettings flow;                 ///< voxel grid, FPFH, ICP, track skip, seed
  double ransac_max_correspondence_m = 0.015;  ///< [m] inlier distance of a hypothesis
  bool ransac_mutual_filter = true;            ///< keep only mutual nearest feature matches
  double ransac_edge_similarity = 0.9;  ///< edge-length checker: sampled triangles' similarity
  int ransac_max_iterations = 100000;   ///< hypotheses at most (Open3D's default)
  double ransac_confidence = 0.999;     ///< stop once this confident of the best hypothesis
};

class O3dRansacIcpBackend final : public Backend {
 public:
  O3dRansacIcpBackend() {
    o3d::bind_global_features(table_, s_.flow);
    table_.add("ransac_max_correspondence_m", &s_.ransac_max_correspondence_m, "m", {1e-4, 1.0},
               "RANSAC inlier distance (and distance checker)");
    table_.add("ransac_mutual_filter", &s_.ransac_mutual_filter,
               "RANSAC keeps only mutual nearest feature matches");
    table_.add("ransac_edge_similarity", &s_.ransac_edge_similarity, "", {0.0, 1.0},
               "edge-length checker: the sampled triangles' edges agree to this ratio");
    table_.add("ransac_max_iterations", &s_.ransac_max_iterations, "", {1, 100000000},
               "RANSAC hypotheses at most");
    table_.add("ransac_confidence", &s_.ransac_confidence, "", {0.0, 1.0},
               "RANSAC stops once this confident of its best hypothesis");
    o3d::bind_global_fine(table_, s_.flow);
  }
  std::string name() const override { return "o3d_ransac_icp"; }
  std::string label() const override { return "Open3D FPFH + RANSAC + ICP"; }
  std::string description() const override {
    return "Open3D: FPFH (80 mm) on 10 mm voxels, RANSAC over feature matches with edge-length and "
           "distance checkers, then point-to-plane ICP on 5 mm voxels; from a warm start ICP alone "
           "when its fit is good (track_skip_coarse). Open3D's generator is seeded; deterministic "
           "with threads=1 only (its RANSAC draws from one generator across threads).";
  }
  SettingsTable& settings() override { return table_; }

  RegistrationResult align_impl(const Cloud& source, const Cloud& target,
                                const Eigen::Isometry3d& T_guess) override {
    const auto ransac = [this](const o3g::PointCloud& src, const o3g::PointCloud& tgt,
                               const o3r::Feature& src_f, const o3r::Feature& tgt_f) {
      const o3r::CorrespondenceCheckerBasedOnEdgeLength edge(s_.ransac_edge_similarity);
      const o3r::CorrespondenceCheckerBasedOnDistance distance(s_.ransac_max_correspondence_m);
      return o3r::RegistrationRANSACBasedOnFeatureMatching(
                 src, tgt, src_f, tgt_f, s_.ransac_mutual_filter, s_.ransac_max_correspondence_m,
                 o3r::TransformationEstimationPointToPoint(false), 3, {edge, distance},
                 o3r::RANSACConvergenceCriteria(s_.ransac_max_iterations, s_.ransac_confidence))
          .transformation_;
    };
    return o3d::align_global_icp(source, target, T_guess, s_.flow, name(), ransac);
  }

 private:
  O3dRansacIcpSettings s_;
  SettingsTable table_;
};

}  // namespace

std::unique_ptr<Backend> make_o3d_ransac_icp_backend() {
  return std::make_unique<O3dRansacIcpBackend>();
}

}  // namespace bathbench
