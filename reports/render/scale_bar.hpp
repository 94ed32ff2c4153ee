#pragma once
// The colour bar's strip: the bar, tick marks, the numbers (text.hpp's bitmap digits) and the
// unit, drawn into pixels beside the rendered content, so a PNG read alone still says what its
// colours mean.
#include <string>
#include <vector>

#include "reports/render/image.hpp"
#include "reports/render/scene.hpp"

namespace bathbench::render {

constexpr int kScaleBarTextScale = 2;  ///< digits 10 x 14 px

/// A tick's label: up to two decimals, trailing zeros dropped ("0", "2.5", "15").
std::string tick_label(float value);

/// "Nice" ticks 0..max: steps of 1, 2, 2.5 or 5 × 10^k, about `count` of them; the last tick is
/// max itself rounded up to a step (see nice_max()).
std::vector<float> nice_ticks(float max_value, int count = 5);
/// max_value rounded up to the next multiple of a nice step (at least 0.01).
float nice_max(float max_value, int count = 5);

/// Width of the strip for this bar [px].
int scale_bar_strip_width(const ScaleBar& bar, int bar_width_px);

/// The strip: bar from 10 % to 90 % of the height, ticks on its right, the unit above.
Image scale_bar_strip(const ScaleBar& bar, int bar_width_px, int height_px, Rgb background);

}  // namespace bathbench::render
