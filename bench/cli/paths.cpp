#include "bench/cli/paths.hpp"

#include <cstdlib>

namespace bathbench::cli {

std::filesystem::path project_root() {
  if (const char* env = std::getenv("BATHBENCH_ROOT"); env != nullptr && *env != '\0') return env;
  if (std::filesystem::is_directory("scenarios")) return std::filesystem::current_path();
  return BATHBENCH_SOURCE_DIR;
}

}  // namespace bathbench::cli
