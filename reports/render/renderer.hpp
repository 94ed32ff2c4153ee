#pragma once
// Off-screen rendering with OSMesa (Mesa's software rasteriser: no display, no GPU), legacy
// fixed-function GL 1.x. A context is made per call, so calls are independent and may run on any
// thread one at a time; the pixels depend only on the scene and the options.
#include <string>
#include <vector>

#include "reports/render/camera.hpp"
#include "reports/render/image.hpp"
#include "reports/render/scene.hpp"

namespace bathbench::render {

struct RenderOptions {
  int width_px = 800;
  int height_px = 600;
  View view = View::back;
  DataFrame frame = DataFrame::camera;
  float margin = 0.06f;         ///< share of the content's extent left free on every side
  int scale_bar_width_px = 24;  ///< [px] bar width; its strip (scale_bar.hpp) is beside the content
  Rgb background{255, 255, 255};
  /// Frame on these points instead of the scene's own, so panels of one figure share a scale.
  std::vector<Eigen::Vector3f> frame_on;
};

/// Renders the scene, framed on the bounding box of all its points and polyline vertices (or of
/// options.frame_on). Layers with normals are lit discs: one white directional light from the
/// viewer's upper left, Lambert diffuse plus a weak Phong highlight, both sides lit (normals are
/// unoriented). An empty scene gives a background-only image. Throws std::runtime_error if
/// OSMesa fails.
Image render(const Scene& scene, const RenderOptions& options);

/// render() then write_png().
void render_to_png(const std::string& path, const Scene& scene, const RenderOptions& options);

}  // namespace bathbench::render
