// The gate's own check on real runs (scripts/gate.sh runs it; not a ctest test, since it
// judges wall-clock times): a backend that does icp's work 20 times over (a slowed variant, as a
// regression in a user's code would be) must fail the speed check against the icp reference
// timed in the same run, with its accuracy rows unchanged, and the unchanged variant must pass.
// The slow-down is large (20x) against the default tolerance (4x: speed_rel 3.0, from the
// measured noise in bench/gate/README.md). Exit 0 when the gate judged both right, 1 otherwise.
// It registers its backend with register_backend(), as a user's own executable would.
#include <cstdio>
#include <iostream>

#include "algorithms/registration/registry.hpp"
#include "bench/gate/compare.hpp"
#include "bench/gate/results_file.hpp"
#include "bench/harness/runner.hpp"
#include "tests/harness/fake_sequence.hpp"

namespace bathbench {
namespace {

using nlohmann::json;

constexpr int kSlowdown = 20;

// icp, run kSlowdown times on the same input; the last result is returned (all are equal).
class SlowedIcp final : public Backend {
 public:
  SlowedIcp() : icp_(make_backend("icp")) {}
  std::string name() const override { return "icp_slowed_for_test"; }
  std::string label() const override { return "ICP slowed (test only)"; }
  std::string description() const override { return "icp, its work done 20 times over"; }
  SettingsTable& settings() override { return icp_->settings(); }
  RegistrationResult align_impl(const Cloud& source, const Cloud& target,
                                const Eigen::Isometry3d& T_guess) override {
    RegistrationResult result;
    for (int k = 0; k < kSlowdown; ++k) result = icp_->align(source, target, T_guess);
    return result;
  }

 private:
  std::unique_ptr<Backend> icp_;
};

json run_with_candidate(const std::string& candidate_backend) {
  const std::string text =
      R"({"format": "bathbench.suite/1", "name": "gate_test", "repeats": 3, "warmup": 1,
          "protocols": ["pair"], "sequences": [{"scenario": "fake"}],
          "variants": ["icp", {"variant": "candidate", "backend": ")" +
      candidate_backend + R"("}]})";
  const harness::Suite suite = harness::parse_suite(json::parse(text), "gate_test.json", "out");
  harness::RunOptions options;
  options.progress = false;
  const auto open = [](const harness::SequenceSpec&) -> std::unique_ptr<SequenceSource> {
    test::FakeMotion motion;
    motion.total_angle_deg = 3.0;
    motion.total_translation_m = Eigen::Vector3d(0.008, -0.004, 0.006);
    return std::make_unique<test::FakeSequence>(motion);
  };
  return harness::run_suite(suite, options, open).results;
}

const gate::MetricRow& row(const gate::Comparison& c, const std::string& variant,
                           const std::string& metric) {
  for (const auto& cell : c.cells) {
    if (cell.key.variant != variant) continue;
    for (const auto& r : cell.rows) {
      if (r.metric == metric) return r;
    }
  }
  throw std::runtime_error("no row " + variant + " " + metric);
}

// Prints a failed expectation; returns whether it held.
bool expect(bool held, const std::string& what) {
  if (!held) std::cerr << "gate_selfcheck: FAILED: " << what << "\n";
  return held;
}

int run_selfcheck() {
  register_backend({"icp_slowed_for_test", [] { return std::make_unique<SlowedIcp>(); }});
  const json baseline = run_with_candidate("icp");
  const json current = run_with_candidate("icp_slowed_for_test");
  gate::check_results(baseline, "baseline.json");
  gate::check_results(current, "current.json");
  bool ok = expect(current.at("meta").at("calibration").at("median_s").is_number(),
                   "the run times the calibration workload");

  const gate::Comparison c =
      gate::compare_results(baseline, current, gate::Tolerances{}, "baseline.json", "current.json");
  const gate::MetricRow& speed = row(c, "candidate", "speed_ratio");
  ok &= expect(speed.verdict == gate::Verdict::kRegressed,
               "the slowed variant's speed ratio regresses (" + speed.note + ")");
  if (speed.baseline && speed.current) {
    std::printf("gate_selfcheck: slowed %dx: speed ratio %.3g -> %.3g (limit x%.2f)\n", kSlowdown,
                *speed.baseline, *speed.current, 1.0 + gate::Tolerances{}.speed_rel);
  }
  // The same registrations: accuracy unchanged, so the speed row is the only regression.
  ok &= expect(row(c, "candidate", "rmse_mm").verdict == gate::Verdict::kPass,
               "the slowed variant's RMSE passes");
  ok &= expect(c.regressions() == 1, "exactly one regression (the speed row)");

  // Unchanged code passes: the baseline against a second run of itself.
  const gate::Comparison same = gate::compare_results(baseline, run_with_candidate("icp"),
                                                      gate::Tolerances{}, "a.json", "b.json");
  ok &= expect(same.regressions() == 0, "a second run of unchanged code passes");
  std::printf("gate_selfcheck: %s\n", ok ? "pass" : "FAIL");
  return ok ? 0 : 1;
}

}  // namespace
}  // namespace bathbench

int main() {
  try {
    return bathbench::run_selfcheck();
  } catch (const std::exception& e) {
    std::cerr << "gate_selfcheck: " << e.what() << "\n";
    return 2;
  }
}
