#pragma once
// What the fuzz targets share: a scratch folder per process, and the readers' contract as the
// oracle. Bad input must end in a std::runtime_error or std::invalid_argument whose message
// starts with the file's path; any other exception escapes and libFuzzer reports it, and
// ASan/UBSan report a bad access or undefined behaviour.
#include <stdlib.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

namespace bathbench::fuzz {

/// A folder under $TMPDIR made once per process (removed by scripts/fuzz.sh, not here: libFuzzer
/// leaves through exit() on a finding, and the reproducer is what matters then).
inline const std::string& scratch_dir() {
  static const std::string dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp != nullptr ? tmp : "/tmp") + "/bathbench-fuzz.XXXXXX";
    if (::mkdtemp(pattern.data()) == nullptr) {
      std::perror("mkdtemp");
      std::abort();
    }
    return pattern;
  }();
  return dir;
}

inline void write_input(const std::string& path, const uint8_t* data, std::size_t size) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!f) {
    std::perror(path.c_str());
    std::abort();
  }
}

/// Runs read(); a rejection must name `path` first, as every reader promises.
template <typename Read>
void expect_clear_error(const std::string& path, Read read) {
  std::string message;
  try {
    read();
    return;
  } catch (const std::runtime_error& e) {
    message = e.what();
  } catch (const std::invalid_argument& e) {
    message = e.what();
  }
  if (message.rfind(path + ": ", 0) != 0) {
    std::fprintf(stderr, "error does not start with the file's path %s:\n  %s\n", path.c_str(),
                 message.c_str());
    std::abort();
  }
}

}  // namespace bathbench::fuzz
