#pragma once
// Section 3.1 region division: the spine line x = x_centre splits left/right, the waist line
// y = y_w splits upper/lower (chair frame C; the camera looks at the back, so the person's
// left is -X as it is the camera's).
#include <string>
#include <vector>

namespace bathbench {

enum class Region {
  kWhole,
  kUpper,
  kLower,
  kLeft,
  kRight,
  kUpperLeft,
  kUpperRight,
  kLowerLeft,
  kLowerRight
};

/// "whole", "upper", "lower", "left", "right", "upper-left", ...; throws std::invalid_argument.
Region parse_region(const std::string& name);
std::string region_name(Region region);
std::vector<std::string> region_names();

/// Quadrant of a back point: bit 0 set = right (x >= x_centre), bit 1 set = lower (y < y_w).
int quadrant_of(double x, double y, double x_centre, double y_waist);
/// Whether a point in quadrant `quadrant` belongs to `region`.
bool region_contains(Region region, int quadrant);

}  // namespace bathbench
