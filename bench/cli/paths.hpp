#pragma once
// Where the project's data folders are: $BATHBENCH_ROOT, else the current directory when it
// holds scenarios/, else the source tree the binary was built from.
#include <filesystem>

namespace bathbench::cli {

std::filesystem::path project_root();

}  // namespace bathbench::cli
