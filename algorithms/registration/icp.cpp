// `icp`: point-to-point ICP (Eq. 9) from the initial guess alone, no coarse stage.
#include "algorithms/registration/coarse_fine.hpp"
#include "algorithms/registration/registry.hpp"

namespace bathbench {
namespace {

class IcpBackend final : public Backend {
 public:
  IcpBackend() {
    // From a guess only, a wider capture radius than after SAC-IA.
    settings_.icp.max_correspondence_m = 0.05;
    bind_fine(table_, settings_, true);
  }
  std::string name() const override { return "icp"; }
  std::string label() const override { return "ICP"; }
  std::string description() const override {
    return "Point-to-point ICP (Eq. 9) from the initial guess only; needs a guess within a "
           "few degrees and centimetres.";
  }
  SettingsTable& settings() override { return table_; }
  RegistrationResult align_impl(const Cloud& source, const Cloud& target,
                                const Eigen::Isometry3d& T_guess) override {
    return align_fine_only(source, target, T_guess, settings_);
  }

 private:
  CoarseFineSettings settings_;
  SettingsTable table_;
};

}  // namespace

std::unique_ptr<Backend> make_icp_backend() {
  return std::make_unique<IcpBackend>();
}

}  // namespace bathbench
