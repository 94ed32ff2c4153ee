#pragma once
// A tiny bitmap font for the numbers on a colour bar: digits, '.', '-', '>', 'm' and space, 5 x 7
// cells of our own drawing, scaled by whole pixels. Enough for "0", "2.5", "15", "mm"; other
// characters are drawn as blanks so a label never throws.
#include <string>

#include "reports/render/image.hpp"

namespace bathbench::render {

constexpr int kGlyphWidth = 5, kGlyphHeight = 7;

/// Width in pixels of `text` at `scale` (one blank column between characters).
int text_width_px(const std::string& text, int scale);

/// Draws `text` with its top-left corner at (x, y); pixels outside the image are skipped.
void draw_text(Image& image, int x, int y, const std::string& text, int scale, Rgb color);

}  // namespace bathbench::render
