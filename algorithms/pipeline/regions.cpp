#include "algorithms/pipeline/regions.hpp"

#include <stdexcept>

namespace bathbench {

namespace {
struct Named {
  Region region;
  const char* name;
};
const Named kNames[] = {{Region::kWhole, "whole"},
                        {Region::kUpper, "upper"},
                        {Region::kLower, "lower"},
                        {Region::kLeft, "left"},
                        {Region::kRight, "right"},
                        {Region::kUpperLeft, "upper-left"},
                        {Region::kUpperRight, "upper-right"},
                        {Region::kLowerLeft, "lower-left"},
                        {Region::kLowerRight, "lower-right"}};
}  // namespace

Region parse_region(const std::string& name) {
  for (const Named& n : kNames)
    if (name == n.name) return n.region;
  std::string all;
  for (const Named& n : kNames) all += std::string(all.empty() ? "" : ", ") + n.name;
  throw std::invalid_argument("region: unknown name '" + name + "' (one of " + all + ")");
}

std::string region_name(Region region) {
  for (const Named& n : kNames)
    if (n.region == region) return n.name;
  return "whole";
}

std::vector<std::string> region_names() {
  std::vector<std::string> out;
  for (const Named& n : kNames) out.push_back(n.name);
  return out;
}

int quadrant_of(double x, double y, double x_centre, double y_waist) {
  return (x >= x_centre ? 1 : 0) | (y < y_waist ? 2 : 0);
}

bool region_contains(Region region, int quadrant) {
  const bool right = (quadrant & 1) != 0, lower = (quadrant & 2) != 0;
  switch (region) {
    case Region::kWhole:
      return true;
    case Region::kUpper:
      return !lower;
    case Region::kLower:
      return lower;
    case Region::kLeft:
      return !right;
    case Region::kRight:
      return right;
    case Region::kUpperLeft:
      return !lower && !right;
    case Region::kUpperRight:
      return !lower && right;
    case Region::kLowerLeft:
      return lower && !right;
    case Region::kLowerRight:
      return lower && right;
  }
  return false;
}

}  // namespace bathbench
