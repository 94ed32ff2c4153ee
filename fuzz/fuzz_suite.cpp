// libFuzzer target: the suite reader (scenarios/suites/*.json) on arbitrary text, then the
// "variants": "all" expansion the run does next.
#include "bench/harness/suite.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string path = bathbench::fuzz::scratch_dir() + "/suite.json";
  bathbench::fuzz::write_input(path, data, size);
  bathbench::fuzz::expect_clear_error(path, [&] {
    bathbench::harness::Suite suite = bathbench::harness::load_suite(path, "/nonexistent-out");
    bathbench::harness::expand_all_variants(suite, {"paper", "icp"});
    if (suite.protocols.empty() || suite.variants.empty()) std::abort();
  });
  return 0;
}
