// `3dcs_icp`: the paper's "Algorithm 1, 3Dcs-ICP", which it never defines. bathbench reads it
// as 3D Shape Context (3DSC) descriptors + SAC-IA + ICP: the paper's flow with FPFH swapped for
// 3DSC, at the same ISS keypoints.
#include "algorithms/registration/coarse_fine.hpp"
#include "algorithms/registration/registry.hpp"

namespace bathbench {
namespace {

class ThreeDscIcpBackend final : public Backend {
 public:
  ThreeDscIcpBackend() {
    bind_coarse_fine(table_, settings_, Descriptor::kShapeContext, Keypoints::kIss);
  }
  std::string name() const override { return "3dcs_icp"; }
  std::string label() const override { return "3Dcs-ICP"; }
  std::string description() const override {
    return "bathbench's reading of the paper's undefined '3Dcs-ICP': 3D Shape Context "
           "descriptors (1980 bins) at ISS keypoints, SAC-IA (Eq. 8), point-to-point ICP.";
  }
  SettingsTable& settings() override { return table_; }
  RegistrationResult align_impl(const Cloud& source, const Cloud& target,
                                const Eigen::Isometry3d& T_guess) override {
    return align_coarse_fine(source, target, T_guess, settings_, Descriptor::kShapeContext,
                             Keypoints::kIss);
  }

 private:
  CoarseFineSettings settings_;
  SettingsTable table_;
};

}  // namespace

std::unique_ptr<Backend> make_3dcs_icp_backend() {
  return std::make_unique<ThreeDscIcpBackend>();
}

}  // namespace bathbench
