#include "reports/render/renderer.hpp"

#include <GL/osmesa.h>
// OSMesa exports the GL 1.x entry points itself; GL/gl.h comes with it.

#include <algorithm>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace bathbench::render {
namespace {

struct ContextDeleter {
  void operator()(osmesa_context* c) const { OSMesaDestroyContext(c); }
};
using ContextPtr = std::unique_ptr<osmesa_context, ContextDeleter>;

// Column-major model-view for an orthographic camera: eye x = right, y = up, looking along −z.
void load_view_matrix(const ViewAxes& a, const Eigen::Vector3f& centre) {
  const GLfloat m[16] = {a.right.x(),          a.up.x(),          -a.forward.x(),        0.f,
                         a.right.y(),          a.up.y(),          -a.forward.y(),        0.f,
                         a.right.z(),          a.up.z(),          -a.forward.z(),        0.f,
                         -a.right.dot(centre), -a.up.dot(centre), a.forward.dot(centre), 1.f};
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixf(m);
}

std::vector<Eigen::Vector3f> all_vertices(const Scene& scene) {
  std::vector<Eigen::Vector3f> v;
  for (const auto& l : scene.layers) v.insert(v.end(), l.points.begin(), l.points.end());
  for (const auto& l : scene.lines) v.insert(v.end(), l.points.begin(), l.points.end());
  return v;
}

void draw_layer(const PointLayer& layer) {
  if (layer.points.empty()) return;
  if (!layer.colors.empty() && layer.colors.size() != layer.points.size()) {
    throw std::invalid_argument("render: a point layer has " + std::to_string(layer.colors.size()) +
                                " colours for " + std::to_string(layer.points.size()) + " points");
  }
  static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float), "packed points");
  static_assert(sizeof(Rgb) == 3, "packed colours");
  if (layer.draw_on_top) glDisable(GL_DEPTH_TEST);
  glPointSize(layer.point_size_px);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, layer.points.data());
  if (layer.colors.empty()) {
    glColor3ub(layer.color.r, layer.color.g, layer.color.b);
  } else {
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(3, GL_UNSIGNED_BYTE, 0, layer.colors.data());
  }
  glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(layer.points.size()));
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glEnable(GL_DEPTH_TEST);
}

void draw_line(const Polyline& line) {
  if (line.points.size() < 2) return;
  if (line.draw_on_top) glDisable(GL_DEPTH_TEST);
  glLineWidth(line.width_px);
  glColor3ub(line.color.r, line.color.g, line.color.b);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, line.points.data());
  glDrawArrays(GL_LINE_STRIP, 0, static_cast<GLsizei>(line.points.size()));
  glDisableClientState(GL_VERTEX_ARRAY);
  glEnable(GL_DEPTH_TEST);
}

// The bar in pixel coordinates, inside the column [x0, x0 + w), from 10 % to 90 % of the height.
void draw_scale_bar(const ScaleBar& bar, int x0, int w, int width, int height) {
  if (bar.colors.empty()) return;
  glDisable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, width, 0, height, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  const float y0 = 0.1f * static_cast<float>(height), y1 = 0.9f * static_cast<float>(height);
  const float step = (y1 - y0) / static_cast<float>(bar.colors.size());
  const float xa = static_cast<float>(x0), xb = static_cast<float>(x0 + w);
  glBegin(GL_QUADS);
  for (std::size_t i = 0; i < bar.colors.size(); ++i) {
    const auto& c = bar.colors[i];
    glColor3ub(c.r, c.g, c.b);
    const float ya = y0 + step * static_cast<float>(i), yb = ya + step;
    glVertex2f(xa, ya);
    glVertex2f(xb, ya);
    glVertex2f(xb, yb);
    glVertex2f(xa, yb);
  }
  glEnd();
  // A thin black frame so the bar's ends read against the white background.
  glColor3ub(0, 0, 0);
  glLineWidth(1.0f);
  glBegin(GL_LINE_LOOP);
  glVertex2f(xa + 0.5f, y0 - 0.5f);
  glVertex2f(xb - 0.5f, y0 - 0.5f);
  glVertex2f(xb - 0.5f, y1 + 0.5f);
  glVertex2f(xa + 0.5f, y1 + 0.5f);
  glEnd();
  glEnable(GL_DEPTH_TEST);
}

// A light grey vertical rule between two panels, at pixel column x.
void draw_separator(int x, int width, int height) {
  glDisable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, width, 0, height, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glColor3ub(200, 200, 200);
  glLineWidth(1.0f);
  glBegin(GL_LINES);
  glVertex2f(static_cast<float>(x) + 0.5f, 0.0f);
  glVertex2f(static_cast<float>(x) + 0.5f, static_cast<float>(height));
  glEnd();
  glEnable(GL_DEPTH_TEST);
}

}  // namespace

Image render(const Scene& scene, const RenderOptions& options) {
  const int w = options.width_px, h = options.height_px;
  if (w < 16 || h < 16 || w > 8192 || h > 8192) {
    throw std::invalid_argument("render: image size must be 16..8192 px, got " + std::to_string(w) +
                                "x" + std::to_string(h));
  }
  ContextPtr ctx(OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr));
  if (!ctx) throw std::runtime_error("render: OSMesaCreateContextExt failed");
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(w) * h * 4);
  if (!OSMesaMakeCurrent(ctx.get(), rgba.data(), GL_UNSIGNED_BYTE, w, h)) {
    throw std::runtime_error("render: OSMesaMakeCurrent failed");
  }

  const auto& bg = options.background;
  glClearColor(bg.r / 255.f, bg.g / 255.f, bg.b / 255.f, 1.f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_LIGHTING);
  glDisable(GL_DITHER);
  glDisable(GL_POINT_SMOOTH);
  glDisable(GL_LINE_SMOOTH);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);

  // The content gets the image less the scale bar's column (bar plus a gap either side); with
  // two views, each gets half of it.
  const int bar_cols = scene.has_scale_bar ? options.scale_bar_width_px * 2 + 12 : 0;
  const int content_w = std::max(2, w - bar_cols);
  std::vector<View> panels{options.view};
  if (options.view == View::back_and_side) panels = {View::back, View::side};
  // Two views: the back panel gets 60 % of the width, the side panel (a thin profile) the rest.
  std::vector<int> panel_x{0}, panel_w{content_w};
  if (panels.size() == 2) {
    panel_w = {content_w * 3 / 5, content_w - content_w * 3 / 5};
    panel_x = {0, panel_w[0]};
  }
  const std::vector<Eigen::Vector3f> vertices = all_vertices(scene);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    glViewport(panel_x[i], 0, panel_w[i], h);
    const ViewAxes axes = view_axes(panels[i], options.frame);
    const Framing f = frame_points(
        vertices, axes, static_cast<float>(panel_w[i]) / static_cast<float>(h), options.margin);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(f.left, f.right, f.bottom, f.top, f.near_m, f.far_m);
    load_view_matrix(axes, f.centre);
    for (const auto& layer : scene.layers) draw_layer(layer);
    for (const auto& line : scene.lines) draw_line(line);
  }
  if (panels.size() > 1) {
    glViewport(0, 0, w, h);
    draw_separator(panel_x[1], w, h);
  }

  if (scene.has_scale_bar) {
    glViewport(0, 0, w, h);
    draw_scale_bar(scene.scale_bar, content_w + options.scale_bar_width_px / 2 + 6,
                   options.scale_bar_width_px, w, h);
  }
  glFinish();

  // OSMesa's buffer has row 0 at the bottom; the image's row 0 is the top.
  Image image;
  image.width = w;
  image.height = h;
  image.rgb.resize(static_cast<std::size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* src = rgba.data() + static_cast<std::size_t>(h - 1 - y) * w * 4;
    std::uint8_t* dst = image.rgb.data() + static_cast<std::size_t>(y) * w * 3;
    for (int x = 0; x < w; ++x) {
      std::memcpy(dst + 3 * x, src + 4 * x, 3);
    }
  }
  return image;
}

void render_to_png(const std::string& path, const Scene& scene, const RenderOptions& options) {
  write_png(path, render(scene, options));
}

}  // namespace bathbench::render
