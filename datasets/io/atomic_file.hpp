#pragma once
// Nothing is written half (DESIGN.md, failure): bytes go to a temporary file beside the target,
// which is renamed over it only when complete.
#include <string>

namespace bathbench {

void write_file_atomically(const std::string& path, const std::string& bytes);
std::string read_file(const std::string& path);  ///< throws std::runtime_error naming the path

/// Removes what a killed writer left in `folder`: every entry named `prefix` + PID (optionally
/// followed by '.' and more) whose process no longer exists (SIGKILL cannot be caught, so the
/// next writer sweeps). Entries of live processes are kept. Returns how many were removed.
int remove_stale_temporaries(const std::string& folder, const std::string& prefix);

}  // namespace bathbench
