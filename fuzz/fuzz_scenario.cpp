// libFuzzer target: the posture scenario reader (scenarios/postures/*.json) on arbitrary text.
#include "datasets/sequence/scenario.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string path = bathbench::fuzz::scratch_dir() + "/scenario.json";
  bathbench::fuzz::write_input(path, data, size);
  bathbench::fuzz::expect_clear_error(path, [&] {
    const bathbench::Scenario s = bathbench::load_scenario(path);
    // A scenario that reads must say how many frames it has and when they are.
    const int n = s.frame_count();
    if (n < 1) std::abort();
    s.frame_time_s(n - 1);
  });
  return 0;
}
