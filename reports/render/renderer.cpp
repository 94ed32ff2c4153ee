#include "reports/render/renderer.hpp"

#include <GL/osmesa.h>
#include <Eigen/Geometry>  // cross()
// OSMesa exports the GL 1.x entry points itself; GL/gl.h comes with it.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "reports/render/scale_bar.hpp"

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

// Each point as a disc of kDiscSides triangles around it, in the plane normal to its normal; a
// zero normal faces the viewer (`toward_viewer`). Drawn lit, so the surface's shape shows.
constexpr int kDiscSides = 8;

void draw_discs(const PointLayer& layer, const Eigen::Vector3f& toward_viewer) {
  if (layer.normals.size() != layer.points.size()) {
    throw std::invalid_argument("render: a point layer has " +
                                std::to_string(layer.normals.size()) + " normals for " +
                                std::to_string(layer.points.size()) + " points");
  }
  std::vector<Eigen::Vector3f> v, n;
  std::vector<Rgb> c;
  v.reserve(layer.points.size() * kDiscSides * 3);
  n.reserve(v.capacity());
  c.reserve(v.capacity());
  std::array<float, kDiscSides + 1> co{}, si{};
  for (int i = 0; i <= kDiscSides; ++i) {
    const double a = 2.0 * 3.14159265358979323846 * i / kDiscSides;
    co[i] = static_cast<float>(std::cos(a));
    si[i] = static_cast<float>(std::sin(a));
  }
  const float r = layer.disc_radius_m;
  for (std::size_t k = 0; k < layer.points.size(); ++k) {
    const Eigen::Vector3f& p = layer.points[k];
    if (!p.allFinite()) continue;
    Eigen::Vector3f nk = layer.normals[k];
    if (!(nk.squaredNorm() > 0.5f)) nk = toward_viewer;
    // Any two unit vectors spanning the disc's plane.
    const Eigen::Vector3f helper =
        std::abs(nk.x()) < 0.9f ? Eigen::Vector3f::UnitX() : Eigen::Vector3f::UnitY();
    const Eigen::Vector3f u = nk.cross(helper).normalized() * r, w = nk.cross(u);
    const Rgb col = layer.colors.empty() ? layer.color : layer.colors[k];
    for (int i = 0; i < kDiscSides; ++i) {
      v.push_back(p);
      v.push_back(p + co[i] * u + si[i] * w);
      v.push_back(p + co[i + 1] * u + si[i + 1] * w);
      for (int j = 0; j < 3; ++j) {
        n.push_back(nk);
        c.push_back(col);
      }
    }
  }
  if (v.empty()) return;
  if (layer.draw_on_top) glDisable(GL_DEPTH_TEST);
  if (layer.lit) glEnable(GL_LIGHTING);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, v.data());
  glNormalPointer(GL_FLOAT, 0, n.data());
  glColorPointer(3, GL_UNSIGNED_BYTE, 0, c.data());
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size()));
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisable(GL_LIGHTING);
  glEnable(GL_DEPTH_TEST);
}

// Fixed-function lighting for the discs: colour per vertex as ambient and diffuse material, a
// directional light fixed to the eye (set while the model-view is the identity).
void set_up_lighting() {
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  const GLfloat dir[4] = {-0.35f, 0.55f, 0.76f, 0.0f};  // from the upper left, toward the viewer
  const GLfloat ambient[4] = {0.35f, 0.35f, 0.35f, 1.f}, diffuse[4] = {0.7f, 0.7f, 0.7f, 1.f},
                specular[4] = {0.25f, 0.25f, 0.25f, 1.f}, none[4] = {0.f, 0.f, 0.f, 1.f};
  glLightfv(GL_LIGHT0, GL_POSITION, dir);
  glLightfv(GL_LIGHT0, GL_AMBIENT, none);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, specular);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24.0f);
  glShadeModel(GL_SMOOTH);
}

void draw_layer(const PointLayer& layer, const Eigen::Vector3f& toward_viewer) {
  if (layer.points.empty()) return;
  if (!layer.colors.empty() && layer.colors.size() != layer.points.size()) {
    throw std::invalid_argument("render: a point layer has " + std::to_string(layer.colors.size()) +
                                " colours for " + std::to_string(layer.points.size()) + " points");
  }
  if (!layer.normals.empty()) {
    draw_discs(layer, toward_viewer);
    return;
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
  // The content gets the image less the scale bar's strip; with two views, each gets a share.
  const int bar_cols =
      scene.has_scale_bar ? scale_bar_strip_width(scene.scale_bar, options.scale_bar_width_px) : 0;
  if (w - bar_cols < 16) {
    throw std::invalid_argument("render: " + std::to_string(w) + " px leave no room beside the " +
                                std::to_string(bar_cols) + " px scale bar");
  }
  const int content_w = w - bar_cols;
  ContextPtr ctx(OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr));
  if (!ctx) throw std::runtime_error("render: OSMesaCreateContextExt failed");
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(content_w) * h * 4);
  if (!OSMesaMakeCurrent(ctx.get(), rgba.data(), GL_UNSIGNED_BYTE, content_w, h)) {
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
  set_up_lighting();
  glDisable(GL_LIGHTING);

  std::vector<View> panels{options.view};
  if (options.view == View::back_and_side) panels = {View::back, View::side};
  // Two views: the back panel gets 60 % of the width, the side panel (a thin profile) the rest.
  std::vector<int> panel_x{0}, panel_w{content_w};
  if (panels.size() == 2) {
    panel_w = {content_w * 3 / 5, content_w - content_w * 3 / 5};
    panel_x = {0, panel_w[0]};
  }
  const std::vector<Eigen::Vector3f> vertices =
      options.frame_on.empty() ? all_vertices(scene) : options.frame_on;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    glViewport(panel_x[i], 0, panel_w[i], h);
    const ViewAxes axes = view_axes(panels[i], options.frame);
    const Framing f = frame_points(
        vertices, axes, static_cast<float>(panel_w[i]) / static_cast<float>(h), options.margin);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(f.left, f.right, f.bottom, f.top, f.near_m, f.far_m);
    load_view_matrix(axes, f.centre);
    for (const auto& layer : scene.layers) draw_layer(layer, -axes.forward);
    for (const auto& line : scene.lines) draw_line(line);
  }
  if (panels.size() > 1) {
    glViewport(0, 0, content_w, h);
    draw_separator(panel_x[1], content_w, h);
  }
  glFinish();

  // OSMesa's buffer has row 0 at the bottom; the image's row 0 is the top.
  Image image;
  image.width = content_w;
  image.height = h;
  image.rgb.resize(static_cast<std::size_t>(content_w) * h * 3);
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* src = rgba.data() + static_cast<std::size_t>(h - 1 - y) * content_w * 4;
    std::uint8_t* dst = image.rgb.data() + static_cast<std::size_t>(y) * content_w * 3;
    for (int x = 0; x < content_w; ++x) {
      std::memcpy(dst + 3 * x, src + 4 * x, 3);
    }
  }
  if (!scene.has_scale_bar) return image;
  return hstack({image, scale_bar_strip(scene.scale_bar, options.scale_bar_width_px, h, bg)}, bg);
}

void render_to_png(const std::string& path, const Scene& scene, const RenderOptions& options) {
  write_png(path, render(scene, options));
}

}  // namespace bathbench::render
