// `standard_cf`: the paper's "Algorithm 2, standard coarse–fine alignment": FPFH at every
// downsampled point (no keypoints), SAC-IA, point-to-point ICP.
#include "algorithms/registration/coarse_fine.hpp"
#include "algorithms/registration/registry.hpp"

namespace bathbench {
namespace {

class StandardCoarseFineBackend final : public Backend {
 public:
  StandardCoarseFineBackend() {
    bind_coarse_fine(table_, settings_, Descriptor::kFpfh, Keypoints::kAll);
  }
  std::string name() const override { return "standard_cf"; }
  std::string label() const override { return "Standard coarse-fine"; }
  std::string description() const override {
    return "Standard coarse-fine alignment: FPFH at every downsampled point (no keypoints), "
           "SAC-IA (Eq. 8), point-to-point ICP (Eq. 9).";
  }
  SettingsTable& settings() override { return table_; }
  RegistrationResult align_impl(const Cloud& source, const Cloud& target,
                                const Eigen::Isometry3d& T_guess) override {
    return align_coarse_fine(source, target, T_guess, settings_, Descriptor::kFpfh,
                             Keypoints::kAll);
  }

 private:
  CoarseFineSettings settings_;
  SettingsTable table_;
};

}  // namespace

std::unique_ptr<Backend> make_standard_cf_backend() {
  return std::make_unique<StandardCoarseFineBackend>();
}

}  // namespace bathbench
