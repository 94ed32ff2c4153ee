#pragma once
// 16-bit grayscale PNG images (TUM RGB-D depth maps), through libpng.
#include <cstdint>
#include <string>
#include <vector>

namespace bathbench {

struct DepthImage {
  int width = 0;
  int height = 0;
  std::vector<uint16_t> pixels;  ///< row-major, width * height raw depth units
  uint16_t at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

/// Throws std::runtime_error "<path>: ..." unless the file is a 16-bit grayscale PNG.
DepthImage read_png16(const std::string& path);
/// Atomic (temporary file, then rename).
void write_png16(const std::string& path, const DepthImage& image);

}  // namespace bathbench
