#pragma once
// What the off-screen renderer draws: point layers, polylines and an optional colour scale bar,
// all in one data frame (metres). Plain Eigen, no GL types, so callers never include GL headers.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace bathbench::render {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
};

struct PointLayer {
  std::vector<Eigen::Vector3f> points;  ///< [m] in the scene's data frame
  Rgb color;                            ///< used when colors is empty
  std::vector<Rgb> colors;              ///< one per point, or empty for the layer colour
  float point_size_px = 3.0f;           ///< [px] side of the square drawn per point
  bool draw_on_top = false;             ///< ignore depth (markers that nothing may hide)
};

struct Polyline {
  std::vector<Eigen::Vector3f> points;  ///< [m] vertices joined in order
  Rgb color;
  float width_px = 2.0f;     ///< [px]
  bool draw_on_top = false;  ///< ignore depth, so a path on the skin is never hidden by it
};

/// A vertical colour bar at the right edge of the image: colours[0] at the bottom (minimum),
/// colours.back() at the top (maximum). Its numbers go in the caption, not in the PNG.
struct ScaleBar {
  std::vector<Rgb> colors;
};

struct Scene {
  std::vector<PointLayer> layers;  ///< drawn in order; depth decides what is in front
  std::vector<Polyline> lines;
  bool has_scale_bar = false;
  ScaleBar scale_bar;
};

}  // namespace bathbench::render
