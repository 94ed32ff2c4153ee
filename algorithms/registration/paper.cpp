// `paper`: the paper's coarse-to-fine alignment (Section 2.2): 10 mm voxel grid (Eq. 3), ISS
// keypoints with distance weights (Eqs. 4–6), FPFH at the keypoints over the whole downsampled
// cloud (Eq. 7), SAC-IA with the Huber error (Eq. 8), point-to-point ICP (Eq. 9).
#include "algorithms/registration/coarse_fine.hpp"
#include "algorithms/registration/registry.hpp"

namespace bathbench {
namespace {

class PaperBackend final : public Backend {
 public:
  PaperBackend() { bind_coarse_fine(table_, settings_, Descriptor::kFpfh, Keypoints::kIss); }
  std::string name() const override { return "paper"; }
  std::string label() const override { return "This paper's algorithm"; }
  std::string description() const override {
    return "The paper's method: 10 mm voxel grid, ISS keypoints (Eqs. 4-6), FPFH at the "
           "keypoints, SAC-IA with the Huber error (Eq. 8), point-to-point ICP (Eq. 9) at "
           "fine_voxel_m.";
  }
  SettingsTable& settings() override { return table_; }
  RegistrationResult align_impl(const Cloud& source, const Cloud& target,
                                const Eigen::Isometry3d& T_guess) override {
    return align_coarse_fine(source, target, T_guess, settings_, Descriptor::kFpfh,
                             Keypoints::kIss);
  }

 private:
  CoarseFineSettings settings_;
  SettingsTable table_;
};

}  // namespace

std::unique_ptr<Backend> make_paper_backend() {
  return std::make_unique<PaperBackend>();
}

}  // namespace bathbench
