// libFuzzer target: a sequence folder's manifest. The input is written as sequence.json into a
// folder that holds one small valid frame (frames/000000.pcd), so a manifest that names it gets
// past the file checks. Frames are not read here (fuzz_pcd covers the reader), which also keeps
// a mutated path from reading files outside the folder.
#include <filesystem>

#include "datasets/io/cloud_io.hpp"
#include "datasets/sequence/sequence_folder.hpp"
#include "fuzz/fuzz_support.hpp"

namespace {

const std::string& sequence_dir() {
  static const std::string dir = [] {
    const std::string d = bathbench::fuzz::scratch_dir() + "/sequence";
    std::filesystem::create_directories(d + "/frames");
    bathbench::PointTable frame;
    frame.width = 2;
    frame.height = 2;
    frame.xyz.assign(4, Eigen::Vector3f(0.1f, 0.2f, 0.9f));
    bathbench::write_pcd(d + "/frames/000000.pcd", frame);
    bathbench::write_pcd(d + "/background.pcd", frame);
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string path = sequence_dir() + "/sequence.json";
  bathbench::fuzz::write_input(path, data, size);
  bathbench::fuzz::expect_clear_error(path, [&] {
    const auto source = bathbench::open_sequence_folder(sequence_dir());
    const bathbench::SequenceInfo& info = source->info();
    if (info.frame_count < 1 ||
        info.frame_times_s.size() != static_cast<std::size_t>(info.frame_count)) {
      std::abort();
    }
  });
  return 0;
}
