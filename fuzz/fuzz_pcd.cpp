// libFuzzer target: the PCD reader (ascii, binary, binary_compressed) on arbitrary bytes.
#include "datasets/io/cloud_io.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string path = bathbench::fuzz::scratch_dir() + "/input.pcd";
  bathbench::fuzz::write_input(path, data, size);
  bathbench::fuzz::expect_clear_error(path, [&] {
    const bathbench::PointTable t = bathbench::read_pcd(path);
    // What the reader promises about a table it returns.
    const bool truth_ok = t.label.empty() || (t.label.size() == t.size() &&
                                              t.face.size() == t.size() && t.u.size() == t.size());
    if (!truth_ok || uint64_t{t.width} * t.height != t.size()) std::abort();
  });
  return 0;
}
