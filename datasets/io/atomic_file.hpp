#pragma once
// Nothing is written half (DESIGN.md, failure): bytes go to a temporary file beside the target,
// which is renamed over it only when complete.
#include <string>

namespace bathbench {

void write_file_atomically(const std::string& path, const std::string& bytes);
std::string read_file(const std::string& path);  ///< throws std::runtime_error naming the path

}  // namespace bathbench
