#pragma once
// Colour maps for per-point values (error maps). Viridis: dark blue (low) through green to yellow
// (high), readable in grey scale and by colour-blind readers.
#include <vector>

#include "reports/render/scene.hpp"

namespace bathbench::render {

Rgb viridis(float t);  ///< t in [0, 1], clamped

/// Maps values to colours on [min_value, max_value]; a zero-width range maps everything to the
/// low end.
std::vector<Rgb> colorize(const std::vector<float>& values, float min_value, float max_value);

std::vector<Rgb> viridis_ramp(int steps);  ///< bottom-to-top colours for a ScaleBar

}  // namespace bathbench::render
