#include "reports/html/figures.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <unordered_set>

#include "datasets/io/atomic_file.hpp"
#include "reports/render/colormap.hpp"
#include "reports/render/point_grid.hpp"
#include "reports/render/renderer.hpp"
#include "reports/render/scale_bar.hpp"

namespace bathbench::report {
namespace {

using render::PointLayer;
using render::Polyline;
using render::Rgb;
using render::Scene;
using render::View;

// Colours named in the captions; keep the two in step.
constexpr Rgb kGreen{0, 170, 0}, kRed{220, 30, 30}, kBlue{30, 60, 230}, kBlack{0, 0, 0},
    kGrey{175, 175, 175}, kLightGrey{205, 205, 205};
// Okabe–Ito colours for the four regions and the waist line (distinct for colour-blind readers).
constexpr Rgb kUpperLeft{0, 158, 115}, kUpperRight{213, 94, 0}, kLowerLeft{0, 114, 178},
    kLowerRight{230, 159, 0}, kWaist{204, 121, 167};

std::string view_words(View view) {
  switch (view) {
    case View::back:
      return "Back view: from behind, as the camera sees it (the person's right on the right).";
    case View::side:
      return "Side view: from the person's right (their back on the left, front on the right).";
    case View::back_and_side:
      break;
  }
  return "Left: back view, from behind as the camera sees it. Right: side view from the person's "
         "right (their back on the left of that panel).";
}

std::string who(const FigureLabel& l) {
  std::string s;
  for (const std::string* part : {&l.posture, &l.subject, &l.backend}) {
    if (part->empty()) continue;
    if (!s.empty()) s += " · ";
    s += *part;
  }
  return s;
}

render::RenderOptions options_for(View view, const FigureStyle& style, bool scale_bar) {
  render::RenderOptions o;
  o.view = view;
  o.frame = style.frame;
  const bool two = view == View::back_and_side;
  // Default sizes: at least 800 px of content across, so a back's shape reads on a page.
  o.height_px = style.height_px > 0 ? style.height_px : (two ? 540 : 640);
  const int content = two ? o.height_px * 3 / 2 : std::max(800, o.height_px);
  o.width_px = style.width_px > 0 ? style.width_px : content + (scale_bar ? 110 : 0);
  return o;
}

// Every k-th point so that at most `max_points` are drawn: above that the image no longer changes
// much and the software rasteriser's time grows with the count. Deterministic.
template <typename T>
std::vector<T> thin(const std::vector<T>& v, int max_points) {
  if (max_points <= 0 || v.size() <= static_cast<std::size_t>(max_points)) return v;
  const std::size_t step = (v.size() + max_points - 1) / static_cast<std::size_t>(max_points);
  std::vector<T> out;
  for (std::size_t k = 0; k < v.size(); k += step) out.push_back(v[k]);
  return out;
}

// Shaded: discs of 0.9 × the sample spacing (a regular grid's gaps close at 1/sqrt(2); random
// samples need a little more), normals by PCA over 3 spacings.
void shade(PointLayer& l, const FigureStyle& style) {
  if (!style.shaded || l.points.size() < 3) return;
  const float spacing = render::median_spacing(l.points);
  if (!(spacing > 0.0f)) return;
  l.normals = render::estimate_normals(l.points, 3.0f * spacing);
  l.disc_radius_m = 0.9f * spacing;
}

PointLayer layer(const Points& p, Rgb c, const FigureStyle& style) {
  PointLayer l{
      thin(p, style.max_points_per_layer), c, {}, style.point_size_px, false, {}, 0.0f, true};
  shade(l, style);
  return l;
}

PointLayer colored_layer(const Points& p, const std::vector<Rgb>& colors,
                         const FigureStyle& style) {
  PointLayer l{thin(p, style.max_points_per_layer),
               {},
               thin(colors, style.max_points_per_layer),
               style.point_size_px,
               false,
               {},
               0.0f,
               false};  // the colours are values: flat, so they match the bar
  shade(l, style);
  return l;
}

// The colour bar of an error scale 0..top mm (nice ticks); open at the top when values exceed it.
render::ScaleBar error_bar(float lo, float hi, bool open_top) {
  render::ScaleBar bar;
  bar.colors = render::viridis_ramp(128);
  bar.min_value = lo;
  bar.max_value = hi;
  bar.ticks = render::nice_ticks(hi);
  bar.unit = "mm";
  bar.open_top = open_top;
  return bar;
}

ErrorRange resolved(const ErrorRange& r, const std::vector<float>& values) {
  if (r.max_mm > r.min_mm) return r;
  return {0.0f, error_scale_top_mm(values)};
}

bool any_above(const std::vector<float>& v, float hi) {
  return std::any_of(v.begin(), v.end(), [hi](float e) { return e > hi; });
}

Points transformed(const Points& p, const Eigen::Isometry3d& T) {
  const Eigen::Isometry3f Tf = T.cast<float>();
  Points out;
  out.reserve(p.size());
  for (const auto& x : p) out.push_back(Tf * x);
  return out;
}

// Writes the PNG and its sidecar; makes the folder if needed.
FigureInfo finish_image(const std::string& png_path, const render::Image& image, View view,
                        FigureInfo info, const FigureLabel& label, nlohmann::json extra) {
  const std::filesystem::path p(png_path);
  if (p.extension() != ".png") {
    throw std::invalid_argument("figure: path must end in .png, got '" + png_path + "'");
  }
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  render::write_png(png_path, image);
  info.png_path = png_path;
  nlohmann::json j = {{"format", "bathbench.figure/1"},  {"kind", info.kind},
                      {"file", p.filename().string()},   {"title", info.title},
                      {"caption", info.caption},         {"posture", label.posture},
                      {"subject", label.subject},        {"backend", label.backend},
                      {"view", render::to_string(view)}, {"width_px", image.width},
                      {"height_px", image.height}};
  if (!extra.is_null()) j["data"] = std::move(extra);
  std::filesystem::path side = p;
  side.replace_extension(".json");
  write_file_atomically(side.string(), j.dump(2) + "\n");
  return info;
}

FigureInfo finish(const std::string& png_path, const Scene& scene, const render::RenderOptions& o,
                  FigureInfo info, const FigureLabel& label, nlohmann::json extra) {
  if (std::filesystem::path(png_path).extension() != ".png") {
    throw std::invalid_argument("figure: path must end in .png, got '" + png_path + "'");
  }
  return finish_image(png_path, render::render(scene, o), o.view, std::move(info), label,
                      std::move(extra));
}

std::string with_note(std::string caption, const FigureLabel& label) {
  if (!label.note.empty()) caption += " " + label.note;
  return caption;
}

std::string mm(double v) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(v < 10.0 ? 2 : 1);
  s << v;
  return s.str();
}

}  // namespace

std::string figure_path(const std::string& out_dir, const std::string& kind,
                        const FigureLabel& label) {
  std::string name = kind;
  for (const std::string* part : {&label.posture, &label.subject, &label.backend}) {
    if (part->empty()) continue;
    std::string clean;
    for (char c : *part) {
      const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.';
      clean += ok ? c : '-';
    }
    name += "_" + clean;
  }
  return (std::filesystem::path(out_dir) / "images" / (name + ".png")).string();
}

std::vector<float> alignment_residuals_mm(const Points& source, const Points& target,
                                          const Eigen::Isometry3d& T_target_source) {
  std::vector<float> d = render::nearest_distances(transformed(source, T_target_source), target,
                                                   kResidualCapMm / 1e3f);
  for (float& v : d) v *= 1000.0f;
  return d;
}

float error_scale_top_mm(const std::vector<float>& values_mm) {
  std::vector<float> v;
  for (float e : values_mm) {
    if (std::isfinite(e)) v.push_back(e);
  }
  if (v.empty()) return render::nice_max(0.0f);
  const std::size_t k =
      static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(v.size()))) - 1;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return render::nice_max(v[k]);
}

FigureInfo write_pair_figure(const std::string& png_path, const Points& source,
                             const Points& target, const Eigen::Isometry3d& T_target_source,
                             View view, const FigureLabel& label, const FigureStyle& style,
                             const ErrorRange& residual_range) {
  const Points aligned = transformed(source, T_target_source);
  const std::vector<float> residual = alignment_residuals_mm(source, target, T_target_source);
  const ErrorRange r = resolved(residual_range, residual);
  // All panels framed on both clouds, so positions compare across them.
  Points both = aligned;
  both.insert(both.end(), target.begin(), target.end());
  render::RenderOptions o = options_for(View::back, style, false);
  const int h = style.height_px > 0 ? style.height_px : 480;
  o.height_px = h;
  o.width_px = h * 3 / 4;
  o.frame_on = both;
  Scene t, a, c;
  t.layers.push_back(layer(target, kRed, style));
  a.layers.push_back(layer(aligned, kBlue, style));
  c.layers.push_back(colored_layer(aligned, render::colorize(residual, r.min_mm, r.max_mm), style));
  c.has_scale_bar = true;
  c.scale_bar = error_bar(r.min_mm, r.max_mm, any_above(residual, r.max_mm));
  render::RenderOptions oc = o;
  oc.view = view;
  oc.width_px = (view == View::back_and_side ? h * 9 / 8 : h * 3 / 4) +
                render::scale_bar_strip_width(c.scale_bar, oc.scale_bar_width_px);
  const render::Image rule = render::solid(1, h, Rgb{200, 200, 200});
  const render::Image image = render::hstack(
      {render::render(t, o), rule, render::render(a, o), rule, render::render(c, oc)},
      o.background);
  double sum2 = 0.0;
  for (float e : residual) sum2 += static_cast<double>(e) * e;
  const double rms =
      residual.empty() ? 0.0 : std::sqrt(sum2 / static_cast<double>(residual.size()));
  FigureInfo info;
  info.kind = "pair";
  info.title = "Alignment: " + who(label);
  info.caption = with_note(
      "Left: the target back (after motion), red. Middle: the source back moved by the estimated "
      "T_target_source, blue; the same scale and framing, so the two should look alike. Right: "
      "that aligned source coloured by each point's distance to the nearest target point, " +
          mm(r.min_mm) + " mm (dark blue) to " + mm(r.max_mm) +
          " mm (yellow, also for more); RMS " + mm(rms) + " mm. Left and middle: back view. " +
          (view == View::back_and_side ? "Right: back view, then side view from the person's right."
                                       : view_words(view)),
      label);
  return finish_image(png_path, image, view, info, label,
                      {{"n_source", source.size()},
                       {"n_target", target.size()},
                       {"residual_min_mm", r.min_mm},
                       {"residual_max_mm", r.max_mm},
                       {"residual_rms_mm", rms}});
}

FigureInfo write_back_figure(const std::string& png_path, const Points& body, const Points& back,
                             View view, const FigureLabel& label, const FigureStyle& style,
                             bool ground_truth) {
  Scene scene;
  // The back is usually a subset of the body at the same coordinates: the body's copies of back
  // points are left out, so that two discs at one place (tilted by their own normals) do not
  // cut through each other.
  std::unordered_set<std::string> on_back;
  const auto bits = [](const Eigen::Vector3f& p) {
    return std::string(reinterpret_cast<const char*>(p.data()), sizeof(float) * 3);
  };
  for (const auto& p : back) on_back.insert(bits(p));
  Points rest;
  for (const auto& p : body) {
    if (!on_back.count(bits(p))) rest.push_back(p);
  }
  scene.layers.push_back(layer(back, kBlue, style));
  scene.layers.push_back(layer(rest, kBlack, style));
  FigureInfo info;
  info.kind = "back";
  info.title = (ground_truth ? "Back (ground truth): " : "Back recognition: ") + who(label);
  info.caption = with_note(
      std::string(ground_truth ? "Black: the body (ground-truth labels, above the seat). Blue: the "
                                 "points labelled back skin. "
                               : "Black: the preprocessed body. Blue: the points recognised as "
                                 "the back. ") +
          view_words(view),
      label);
  return finish(png_path, scene, options_for(view, style, false), info, label,
                {{"n_body", body.size()}, {"n_back", back.size()}});
}

RegionFigureInput regions_from_quadrants(const Points& points, const std::vector<std::int8_t>& q,
                                         double x_centre, double y_waist, double y_hip,
                                         double y_shoulder,
                                         const std::vector<Eigen::Vector2f>& key_points_xy) {
  if (q.size() != points.size()) {
    throw std::invalid_argument("regions_from_quadrants: " + std::to_string(q.size()) +
                                " quadrants for " + std::to_string(points.size()) + " points");
  }
  RegionFigureInput r;
  Points back;
  for (std::size_t k = 0; k < points.size(); ++k) {
    switch (q[k]) {
      case 0:
        r.upper_left.push_back(points[k]);
        break;
      case 1:
        r.upper_right.push_back(points[k]);
        break;
      case 2:
        r.lower_left.push_back(points[k]);
        break;
      case 3:
        r.lower_right.push_back(points[k]);
        break;
      default:
        r.other.push_back(points[k]);
        continue;
    }
    back.push_back(points[k]);
  }
  if (back.empty()) return r;
  // A point of a line at (x, y) gets the Z of the back point nearest in (x, y): on the skin.
  const auto on_skin = [&](float x, float y) {
    float best = std::numeric_limits<float>::infinity(), z = back.front().z();
    for (const auto& p : back) {
      const float d = (p.x() - x) * (p.x() - x) + (p.y() - y) * (p.y() - y);
      if (d < best) best = d, z = p.z();
    }
    return Eigen::Vector3f(x, y, z);
  };
  float x_lo = std::numeric_limits<float>::infinity(), x_hi = -x_lo;
  for (const auto& p : back) {
    if (std::abs(p.y() - y_waist) < 0.02)
      x_lo = std::min(x_lo, p.x()), x_hi = std::max(x_hi, p.x());
  }
  constexpr int kSteps = 40;
  for (int i = 0; i <= kSteps; ++i) {
    const double t = static_cast<double>(i) / kSteps;
    r.spine_line.push_back(on_skin(static_cast<float>(x_centre),
                                   static_cast<float>(y_hip + t * (y_shoulder - y_hip))));
    if (x_hi > x_lo) {
      r.waist_line.push_back(
          on_skin(static_cast<float>(x_lo + t * (x_hi - x_lo)), static_cast<float>(y_waist)));
    }
  }
  for (const auto& k : key_points_xy) r.key_points.push_back(on_skin(k.x(), k.y()));
  return r;
}

FigureInfo write_regions_figure(const std::string& png_path, const RegionFigureInput& r, View view,
                                const FigureLabel& label, const FigureStyle& style) {
  const float s = style.point_size_px;
  Scene scene;
  scene.layers.push_back(layer(r.upper_left, kUpperLeft, style));
  scene.layers.push_back(layer(r.upper_right, kUpperRight, style));
  scene.layers.push_back(layer(r.lower_left, kLowerLeft, style));
  scene.layers.push_back(layer(r.lower_right, kLowerRight, style));
  scene.layers.push_back(layer(r.other, kLightGrey, style));
  scene.lines.push_back({r.spine_line, kBlack, 3.0f, true});
  scene.lines.push_back({r.waist_line, kWaist, 3.0f, true});
  // Key points as big black squares that nothing hides.
  scene.layers.push_back({r.key_points, kBlack, {}, 4.0f * s + 3.0f, true, {}, 0.0f, true});
  FigureInfo info;
  info.kind = "regions";
  info.title = "Back regions: " + who(label);
  info.caption = with_note(
      "Left and right are the person's. Bluish green: upper left. Vermillion: upper right. Blue: "
      "lower left. Orange: lower right. Black line: the spine line x_centre (Eq. 14). Pink line: "
      "the waist line y_w. Black squares: hip and shoulder points. Light grey: body outside the "
      "back. " +
          view_words(view),
      label);
  return finish(png_path, scene, options_for(view, style, false), info, label,
                {{"n_upper_left", r.upper_left.size()},
                 {"n_upper_right", r.upper_right.size()},
                 {"n_lower_left", r.lower_left.size()},
                 {"n_lower_right", r.lower_right.size()}});
}

namespace {

// Two paths over the back they lie on, as lines with their points marked: the black one wider
// and under the red one, so that where they coincide it shows as a black border around the red.
FigureInfo two_path_figure(const std::string& png_path, const Points& back, const Points& black,
                           const Points& red, const std::string& kind, const std::string& words,
                           View view, const FigureLabel& label, const FigureStyle& style,
                           const char* n_black, const char* n_red) {
  Scene scene;
  scene.layers.push_back(layer(back, kGrey, style));
  scene.lines.push_back({black, kBlack, 5.0f, true});
  scene.lines.push_back({red, kRed, 2.0f, true});
  FigureInfo info;
  info.kind = kind;
  info.title = "Bathing path: " + who(label);
  info.caption = with_note(words + view_words(view), label);
  return finish(png_path, scene, options_for(view, style, false), info, label,
                {{n_black, black.size()}, {n_red, red.size()}});
}

}  // namespace

FigureInfo write_path_figure(const std::string& png_path, const Points& back,
                             const Points& preset_path, const Points& dynamic_path, View view,
                             const FigureLabel& label, const FigureStyle& style) {
  return two_path_figure(png_path, back, preset_path, dynamic_path, "path",
                         "Black (wide): the preset path. Red (narrow, on top): the dynamic path, "
                         "moved with the tracked back. Grey: the back the dynamic path belongs "
                         "to. ",
                         view, label, style, "n_preset", "n_dynamic");
}

FigureInfo write_true_path_figure(const std::string& png_path, const Points& back,
                                  const Points& true_path, const Points& used_path, View view,
                                  const FigureLabel& label, const FigureStyle& style) {
  return two_path_figure(png_path, back, true_path, used_path, "session_path",
                         "Black (wide): where the path's skin points truly are in this frame "
                         "(ground truth). Red (narrow, on top): the path the robot uses at this "
                         "frame's time. Grey: the true back in this frame. ",
                         view, label, style, "n_true", "n_used");
}

FigureInfo write_error_figure(const std::string& png_path, const Points& points,
                              const std::vector<float>& errors_mm, View view,
                              const FigureLabel& label, const FigureStyle& style,
                              const ErrorRange& range) {
  if (errors_mm.size() != points.size()) {
    throw std::invalid_argument("write_error_figure: " + std::to_string(errors_mm.size()) +
                                " errors for " + std::to_string(points.size()) + " points");
  }
  const ErrorRange r = resolved(range, errors_mm);
  const float lo = r.min_mm, hi = r.max_mm;
  double sum = 0.0, sum2 = 0.0;
  for (float e : errors_mm) {
    sum += e;
    sum2 += static_cast<double>(e) * e;
  }
  const double n = static_cast<double>(std::max<std::size_t>(errors_mm.size(), 1));
  Scene scene;
  scene.layers.push_back(colored_layer(points, render::colorize(errors_mm, lo, hi), style));
  scene.has_scale_bar = true;
  scene.scale_bar = error_bar(lo, hi, any_above(errors_mm, hi));
  FigureInfo info;
  info.kind = "error";
  info.title = "Per-point error: " + who(label);
  info.caption =
      with_note("Colour: the error of each back point, from " + mm(lo) +
                    " mm (dark blue, bottom of the bar) to " + mm(hi) +
                    " mm (yellow, top of the bar, also for larger errors); mean " + mm(sum / n) +
                    " mm, RMSE " + mm(std::sqrt(sum2 / n)) + " mm. " + view_words(view),
                label);
  return finish(png_path, scene, options_for(view, style, true), info, label,
                {{"min_mm", lo},
                 {"max_mm", hi},
                 {"mean_mm", sum / n},
                 {"rmse_mm", std::sqrt(sum2 / n)},
                 {"n_points", points.size()}});
}

namespace {

double rms(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values) sum += v * v;
  return values.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(values.size()));
}

std::vector<float> as_float(const std::vector<double>& v) {
  return {v.begin(), v.end()};
}

// Which third of the points' height in the view each point lies in (0 lowest), so the sidecar
// can say where on the back an error sits (waist, mid back, shoulders).
std::vector<int> thirds(const Points& points, const Eigen::Vector3f& up) {
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (const auto& p : points) lo = std::min(lo, p.dot(up)), hi = std::max(hi, p.dot(up));
  std::vector<int> out;
  out.reserve(points.size());
  for (const auto& p : points) {
    const float t = hi > lo ? (p.dot(up) - lo) / (hi - lo) : 0.0f;
    out.push_back(std::min(2, static_cast<int>(3.0f * t)));
  }
  return out;
}

nlohmann::json rms_by_third(const std::vector<double>& values, const std::vector<int>& third) {
  nlohmann::json out = nlohmann::json::array();
  for (int t = 0; t < 3; ++t) {
    std::vector<double> part;
    for (std::size_t k = 0; k < values.size(); ++k) {
      if (third[k] == t) part.push_back(values[k]);
    }
    out.push_back(rms(part));
  }
  return out;
}

}  // namespace

FigureInfo write_error_maps_figure(const std::string& png_path, const Points& points,
                                   const std::vector<ErrorMapColumn>& columns,
                                   const FigureLabel& label, const FigureStyle& style,
                                   const ErrorRange& range) {
  if (columns.empty()) throw std::invalid_argument("write_error_maps_figure: no columns");
  // Panels row by row: every column's normal error, then every column's tangential error.
  std::vector<std::vector<float>> panels(2 * columns.size());
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const ErrorMapColumn& col = columns[c];
    if (col.normal_mm.size() != points.size() || col.tangential_mm.size() != points.size()) {
      throw std::invalid_argument("write_error_maps_figure: column '" + col.name + "' has " +
                                  std::to_string(col.normal_mm.size()) + " normal and " +
                                  std::to_string(col.tangential_mm.size()) +
                                  " tangential errors for " + std::to_string(points.size()) +
                                  " points");
    }
    panels[c] = as_float(col.normal_mm);
    panels[columns.size() + c] = as_float(col.tangential_mm);
  }
  ErrorRange r = range;
  if (!(r.max_mm > r.min_mm)) {
    r = {0.0f, 0.0f};
    for (const auto& p : panels) r.max_mm = std::max(r.max_mm, error_scale_top_mm(p));
  }
  bool open_top = false;
  for (const auto& p : panels) open_top = open_top || any_above(p, r.max_mm);
  const render::ScaleBar bar = error_bar(r.min_mm, r.max_mm, open_top);

  // The discs (thinning, normals) are the same in every panel: made once, recoloured per panel.
  const PointLayer discs = colored_layer(points, std::vector<Rgb>(points.size()), style);
  render::RenderOptions o = options_for(View::back, style, false);
  const int h = style.height_px > 0 ? style.height_px : 400;
  const int n = static_cast<int>(columns.size());
  const int strip = render::scale_bar_strip_width(bar, o.scale_bar_width_px);
  o.height_px = h;
  o.width_px = std::max(h * 3 / 4, (800 - strip - (n - 1)) / n + 1);  // >= 800 px in all
  o.frame_on = points;
  const Rgb kRule{200, 200, 200};
  std::vector<render::Image> rows;
  for (int row = 0; row < 2; ++row) {
    std::vector<render::Image> cells;
    for (int c = 0; c < n; ++c) {
      if (c > 0) cells.push_back(render::solid(1, h, kRule));
      Scene scene;
      scene.layers.push_back(discs);
      scene.layers.back().colors = thin(render::colorize(panels[row * n + c], r.min_mm, r.max_mm),
                                        style.max_points_per_layer);
      cells.push_back(render::render(scene, o));
    }
    if (row > 0) rows.push_back(render::solid(n * o.width_px + n - 1, 1, kRule));
    rows.push_back(render::hstack(cells, o.background));
  }
  const render::Image grid = render::vstack(rows, o.background);
  const render::Image image = render::hstack(
      {grid, render::scale_bar_strip(bar, o.scale_bar_width_px, grid.height, o.background)},
      o.background);

  const std::vector<int> third = thirds(points, render::view_axes(View::back, style.frame).up);
  std::string cols;
  nlohmann::json data = {{"min_mm", r.min_mm}, {"max_mm", r.max_mm}, {"n_points", points.size()}};
  data["columns"] = nlohmann::json::array();
  for (const ErrorMapColumn& col : columns) {
    const double rn = rms(col.normal_mm), rt = rms(col.tangential_mm);
    cols += (cols.empty() ? "" : "; ") + col.name + " (RMS normal " + mm(rn) + " mm, tangential " +
            mm(rt) + " mm)";
    data["columns"].push_back(
        {{"name", col.name},
         {"normal_rms_mm", rn},
         {"tangential_rms_mm", rt},
         {"normal_rms_by_third_mm", rms_by_third(col.normal_mm, third)},
         {"tangential_rms_by_third_mm", rms_by_third(col.tangential_mm, third)}});
  }
  FigureInfo info;
  info.kind = "error_maps";
  info.title = "Error maps, normal and tangential: " + who(label);
  info.caption = with_note(
      "Top row: each point's error along the true skin normal, |e·n| (across the skin: what "
      "the brush's bristles take up). Bottom row: its error along the skin, |e − (e·n) n|. "
      "Columns, left to right: " +
          cols + ". Every panel shows the same points at their true positions. " +
          view_words(View::back) + " One colour scale for all panels: " + mm(r.min_mm) +
          " mm (dark blue) to " + mm(r.max_mm) + " mm (yellow, also for more).",
      label);
  return finish_image(png_path, image, View::back, info, label, std::move(data));
}

}  // namespace bathbench::report
