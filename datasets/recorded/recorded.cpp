#include "datasets/recorded/recorded.hpp"

#include <filesystem>

namespace bathbench {

std::unique_ptr<SequenceSource> open_recorded(const std::string& dir, double fps) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(std::filesystem::path(dir) / "depth.txt", ec)) {
    return open_tum_depth(dir);
  }
  return open_plain_folder(dir, fps);
}

}  // namespace bathbench
