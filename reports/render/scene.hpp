#pragma once
// What the off-screen renderer draws: point layers, polylines and an optional colour scale bar,
// all in one data frame (metres). Plain Eigen, no GL types, so callers never include GL headers.
#include <Eigen/Core>
#include <cstdint>
#include <string>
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
  /// One unit normal per point, or empty. With normals each point is a lit disc of
  /// disc_radius_m facing its normal (a surface, not a splat); a zero normal faces the viewer.
  std::vector<Eigen::Vector3f> normals;
  float disc_radius_m = 0.0f;  ///< [m]
  /// Discs lit (true) or flat in their colours (false: colours that encode a value, which
  /// shading would shift off the colour bar).
  bool lit = true;
};

struct Polyline {
  std::vector<Eigen::Vector3f> points;  ///< [m] vertices joined in order
  Rgb color;
  float width_px = 2.0f;     ///< [px]
  bool draw_on_top = false;  ///< ignore depth, so a path on the skin is never hidden by it
};

/// A vertical colour bar in a strip at the right edge of the image: colours[0] at the bottom
/// (min_value), colours.back() at the top (max_value), with tick marks and numbers at `ticks` and
/// the unit above it.
struct ScaleBar {
  std::vector<Rgb> colors;
  float min_value = 0.0f, max_value = 1.0f;
  std::vector<float> ticks;  ///< values to label, within min_value..max_value
  std::string unit;          ///< e.g. "mm"
  bool open_top = false;     ///< the top tick reads ">X": larger values get the top colour
};

struct Scene {
  std::vector<PointLayer> layers;  ///< drawn in order; depth decides what is in front
  std::vector<Polyline> lines;
  bool has_scale_bar = false;
  ScaleBar scale_bar;
};

}  // namespace bathbench::render
