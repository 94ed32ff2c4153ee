#pragma once
// An 8-bit RGB image, rows top to bottom, and its PNG encoding (libpng; no time chunk, fixed
// compression, so the same pixels give the same bytes).
#include <cstdint>
#include <string>
#include <vector>

#include "reports/render/scene.hpp"

namespace bathbench::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< width × height × 3, row 0 is the top

  Rgb at(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

/// The images side by side, top-aligned, on `background` where one is shorter than the others.
Image hstack(const std::vector<Image>& images, Rgb background);
/// The images one below the other, left-aligned, on `background` where one is narrower.
Image vstack(const std::vector<Image>& images, Rgb background);
/// A vertical rule `width` x `height` px, e.g. between panels.
Image solid(int width, int height, Rgb color);

std::string encode_png(const Image& image);
Image decode_png(const std::string& bytes);  ///< 8-bit RGB/RGBA only; throws std::runtime_error
void write_png(const std::string& path, const Image& image);  ///< atomically

}  // namespace bathbench::render
