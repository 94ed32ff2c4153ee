// The renderer on a known scene: a red cloud on the left, a blue cloud on the right, a black
// polyline across the bottom, seen in the back view (camera frame). Checks size, background,
// colours where the content is and nowhere else, and byte-identical PNGs over two renders.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "reports/render/colormap.hpp"
#include "reports/render/point_grid.hpp"
#include "reports/render/renderer.hpp"
#include "reports/render/scale_bar.hpp"
#include "reports/render/text.hpp"

namespace bathbench::render {
namespace {

constexpr Rgb kWhite{255, 255, 255}, kRed{255, 0, 0}, kBlue{0, 0, 255}, kBlack{0, 0, 0};

// A dense square patch of side 0.2 m centred at (cx, cy) at depth z (camera frame).
std::vector<Eigen::Vector3f> patch(float cx, float cy, float z) {
  std::vector<Eigen::Vector3f> p;
  for (int i = 0; i <= 40; ++i) {
    for (int j = 0; j <= 40; ++j) {
      p.emplace_back(cx - 0.1f + 0.005f * i, cy - 0.1f + 0.005f * j, z);
    }
  }
  return p;
}

Scene known_scene() {
  Scene s;
  s.layers.push_back({patch(-0.3f, 0.0f, 1.0f), kRed, {}, 4.0f, false, {}, 0.0f, true});
  s.layers.push_back({patch(0.3f, 0.0f, 1.0f), kBlue, {}, 4.0f, false, {}, 0.0f, true});
  // Camera y is down: y = +0.3 is below the clouds in the back view.
  s.lines.push_back({{{-0.4f, 0.3f, 1.0f}, {0.4f, 0.3f, 1.0f}}, kBlack, 3.0f, false});
  return s;
}

RenderOptions options() {
  RenderOptions o;
  o.width_px = 400;
  o.height_px = 300;
  o.view = View::back;
  o.frame = DataFrame::camera;
  return o;
}

// Pixel of a data-frame point in the back view: the content spans x in [-0.4, 0.4] and y in
// [-0.1, 0.3]; we only need coarse positions, so the test uses the framing directly.
struct Pixel {
  int x, y;
};
Pixel project(const Eigen::Vector3f& p, const Scene& s, const RenderOptions& o) {
  std::vector<Eigen::Vector3f> all;
  for (const auto& l : s.layers) all.insert(all.end(), l.points.begin(), l.points.end());
  for (const auto& l : s.lines) all.insert(all.end(), l.points.begin(), l.points.end());
  const ViewAxes a = view_axes(o.view, o.frame);
  const Framing f = frame_points(all, a, static_cast<float>(o.width_px) / o.height_px, o.margin);
  const Eigen::Vector3f d = p - f.centre;
  const float u = (d.dot(a.right) - f.left) / (f.right - f.left);
  const float v = (d.dot(a.up) - f.bottom) / (f.top - f.bottom);
  return {static_cast<int>(std::floor(u * o.width_px)),
          static_cast<int>(std::floor((1.0f - v) * o.height_px))};
}

TEST(RenderScene, SizeBackgroundAndColoursWhereTheContentIs) {
  const Scene s = known_scene();
  const RenderOptions o = options();
  const Image img = render(s, o);
  ASSERT_EQ(img.width, 400);
  ASSERT_EQ(img.height, 300);
  ASSERT_EQ(img.rgb.size(), 400u * 300u * 3u);

  // The corners are outside every cloud and line: background.
  EXPECT_EQ(img.at(0, 0), kWhite);
  EXPECT_EQ(img.at(399, 0), kWhite);
  EXPECT_EQ(img.at(0, 299), kWhite);
  EXPECT_EQ(img.at(399, 299), kWhite);

  // Centres of the patches: red on the image's left, blue on its right (back view keeps camera x
  // pointing right).
  const Pixel red = project({-0.3f, 0.0f, 1.0f}, s, o);
  const Pixel blue = project({0.3f, 0.0f, 1.0f}, s, o);
  const Pixel line = project({0.0f, 0.3f, 1.0f}, s, o);
  const Pixel gap = project({0.0f, 0.0f, 1.0f}, s, o);  // between the patches
  EXPECT_LT(red.x, 200);
  EXPECT_GT(blue.x, 200);
  EXPECT_EQ(img.at(red.x, red.y), kRed);
  EXPECT_EQ(img.at(blue.x, blue.y), kBlue);
  EXPECT_EQ(img.at(gap.x, gap.y), kWhite);
  // The line is 3 px wide: one of the rows within 1 px of its projection is black.
  bool line_found = false;
  for (int dy = -1; dy <= 1; ++dy) line_found |= img.at(line.x, line.y + dy) == kBlack;
  EXPECT_TRUE(line_found);

  // Every pixel is one of the four colours (no smoothing, no lighting), and counts are plausible:
  // each patch covers about (0.2 m / 0.8 m · 400 px · 1/(1+2·margin))² pixels.
  std::size_t n_red = 0, n_blue = 0, n_black = 0, n_white = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const Rgb c = img.at(x, y);
      n_red += c == kRed;
      n_blue += c == kBlue;
      n_black += c == kBlack;
      n_white += c == kWhite;
      // Red only on the left half, blue only on the right half.
      if (c == kRed) {
        EXPECT_LT(x, 200) << "red at " << x << "," << y;
      }
      if (c == kBlue) {
        EXPECT_GT(x, 200) << "blue at " << x << "," << y;
      }
    }
  }
  EXPECT_EQ(n_red + n_blue + n_black + n_white, 400u * 300u);
  const double side_px = 0.2 / 0.8 * 400.0 / (1.0 + 2.0 * o.margin);
  EXPECT_NEAR(static_cast<double>(n_red), side_px * side_px, 0.15 * side_px * side_px);
  EXPECT_NEAR(static_cast<double>(n_blue), side_px * side_px, 0.15 * side_px * side_px);
  EXPECT_GT(n_black, 2u * 150u);  // the line spans ~350 px, 3 px wide, less where it meets nothing
}

TEST(RenderScene, SameSceneGivesSameBytes) {
  const Scene s = known_scene();
  const RenderOptions o = options();
  const std::string a = encode_png(render(s, o));
  const std::string b = encode_png(render(s, o));
  EXPECT_EQ(a, b);
  // And the PNG decodes back to the rendered pixels.
  const Image back = decode_png(a);
  EXPECT_EQ(back.width, 400);
  EXPECT_EQ(back.height, 300);
  EXPECT_EQ(back.rgb, render(s, o).rgb);
}

TEST(RenderScene, SideViewLooksFromThePersonsRight) {
  // Camera frame: a red point near the camera (z = 0.9) and a blue one far (z = 1.1). From the
  // person's right, the camera side (their back) is on the image's left.
  Scene s;
  s.layers.push_back({{{0.f, 0.f, 0.9f}}, kRed, {}, 9.0f, false, {}, 0.0f, true});
  s.layers.push_back({{{0.f, 0.f, 1.1f}}, kBlue, {}, 9.0f, false, {}, 0.0f, true});
  RenderOptions o = options();
  o.view = View::side;
  const Pixel red = project({0.f, 0.f, 0.9f}, s, o);
  const Pixel blue = project({0.f, 0.f, 1.1f}, s, o);
  EXPECT_LT(red.x, blue.x);
  const Image img = render(s, o);
  EXPECT_EQ(img.at(red.x, red.y), kRed);
  EXPECT_EQ(img.at(blue.x, blue.y), kBlue);
}

TEST(RenderScene, ChairAndCameraFrameViewsAgree) {
  // A camera looking horizontally at the back: chair = (x, −y, −z) + an offset. The same scene
  // given in either frame must give the same pixels in both views.
  Eigen::Isometry3f T_chair_camera = Eigen::Isometry3f::Identity();
  T_chair_camera.linear() = Eigen::Vector3f(1.f, -1.f, -1.f).asDiagonal();
  T_chair_camera.translation() = Eigen::Vector3f(0.05f, 0.4f, 1.2f);
  Scene cam = known_scene();
  cam.layers.push_back(
      {{{0.f, 0.1f, 0.8f}}, kBlack, {}, 7.0f, false, {}, 0.0f, true});  // nearer the camera
  Scene chair = cam;
  for (auto& l : chair.layers) {
    for (auto& p : l.points) p = T_chair_camera * p;
  }
  for (auto& l : chair.lines) {
    for (auto& p : l.points) p = T_chair_camera * p;
  }
  for (View v : {View::back, View::side, View::back_and_side}) {
    RenderOptions a = options(), b = options();
    a.view = b.view = v;
    b.frame = DataFrame::chair;
    EXPECT_EQ(render(cam, a).rgb, render(chair, b).rgb) << to_string(v);
  }
}

TEST(RenderScene, ScaleBarRunsFromLowAtTheBottomToHighAtTheTop) {
  Scene s = known_scene();
  s.has_scale_bar = true;
  s.scale_bar.colors = viridis_ramp(64);
  const RenderOptions o = options();
  const Image img = render(s, o);
  // The bar sits 10 px into its strip at the right edge; x is the middle of the bar.
  const int bar_cols = scale_bar_strip_width(s.scale_bar, o.scale_bar_width_px);
  const int x = o.width_px - bar_cols + 10 + o.scale_bar_width_px / 2;
  // The bar spans rows 30..270 (10 %..90 % of 300), 64 steps of 3.75 px: row 268 is in the lowest
  // step, row 32 in the highest.
  EXPECT_EQ(img.at(x, 268), viridis(0.0f));
  EXPECT_EQ(img.at(x, 32), viridis(1.0f));
  EXPECT_EQ(img.at(x, 5), kWhite);  // above the bar
  // The content moved left of the bar: no red or blue in the bar's column.
  for (int y = 0; y < img.height; ++y) {
    for (int xx = o.width_px - bar_cols; xx < o.width_px; ++xx) {
      EXPECT_FALSE(img.at(xx, y) == kRed || img.at(xx, y) == kBlue);
    }
  }
}

TEST(RenderScene, ScaleBarTicksCarryTheirNumbersAndTheUnit) {
  Scene s = known_scene();
  s.has_scale_bar = true;
  s.scale_bar = {viridis_ramp(64), 0.0f, 10.0f, {0.0f, 5.0f, 10.0f}, "mm", false};
  const RenderOptions o = options();
  const Image img = render(s, o);
  const int x0 = o.width_px - scale_bar_strip_width(s.scale_bar, o.scale_bar_width_px);
  // Black ink right of the bar at a tick's height (y = 150 for 5 of 0..10, rows 30..270) and
  // none between ticks (y = 90); the unit above the bar.
  const auto ink = [&](int y0, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y) {
      for (int x = x0 + 10 + o.scale_bar_width_px + 2; x < img.width; ++x)
        n += img.at(x, y) == kBlack;
    }
    return n;
  };
  EXPECT_GT(ink(145, 156), 10);
  EXPECT_EQ(ink(85, 96), 0);
  int unit = 0;
  for (int y = 0; y < 28; ++y) {
    for (int x = x0; x < img.width; ++x) unit += img.at(x, y) == kBlack;
  }
  EXPECT_GT(unit, 10);
  // Different digits draw differently; the labels are what tick_label says.
  Image a = solid(20, 20, kWhite), b = a;
  draw_text(a, 2, 2, "5", 2, kBlack);
  draw_text(b, 2, 2, "6", 2, kBlack);
  EXPECT_NE(a.rgb, b.rgb);
  EXPECT_EQ(tick_label(2.5f), "2.5");
  EXPECT_EQ(tick_label(15.0f), "15");
  EXPECT_EQ(nice_ticks(13.0f), (std::vector<float>{0.f, 5.f, 10.f, 15.f}));
  EXPECT_FLOAT_EQ(nice_max(5.8f), 6.0f);
}

// A sheet facing the viewer as lit discs: closed (no background inside it), brighter than one
// turned away from the light, and the same bytes twice.
TEST(RenderScene, LitDiscsCloseTheSurfaceAndShadeByTheNormal) {
  const auto lit_patch = [](const Eigen::Vector3f& n) {
    PointLayer l{patch(0.0f, 0.0f, 1.0f), {200, 200, 200}, {}, 1.0f, false, {}, 0.0f, true};
    l.normals.assign(l.points.size(), n.normalized());
    l.disc_radius_m = 0.9f * median_spacing(l.points);
    Scene s;
    s.layers.push_back(l);
    return s;
  };
  RenderOptions o = options();
  o.margin = 0.0f;
  // Camera frame: the viewer is at -z; the light comes from the upper left (-x, -y in camera).
  const Image facing = render(lit_patch({0.f, 0.f, -1.f}), o);
  const Image away = render(lit_patch({1.f, 1.f, -0.3f}), o);
  int holes = 0;
  for (int y = 40; y < 260; ++y) {
    for (int x = 100; x < 300; ++x) holes += facing.at(x, y) == kWhite;
  }
  EXPECT_EQ(holes, 0);
  EXPECT_GT(facing.at(200, 150).r, away.at(200, 150).r + 20);
  EXPECT_EQ(render(lit_patch({0.f, 0.f, -1.f}), o).rgb, facing.rgb);
  // The flat colour is not what a lit disc shows; an unlit one shows it exactly.
  Scene flat = lit_patch({0.f, 0.f, -1.f});
  flat.layers[0].lit = false;
  EXPECT_EQ(render(flat, o).at(200, 150), (Rgb{200, 200, 200}));
  EXPECT_FALSE(facing.at(200, 150) == (Rgb{200, 200, 200}));
}

TEST(PointGrid, NearestDistancesSpacingAndNormals) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-0.2f, 0.2f);
  std::vector<Eigen::Vector3f> a, b;
  for (int k = 0; k < 800; ++k) a.emplace_back(u(rng), u(rng), u(rng));
  for (int k = 0; k < 300; ++k) b.emplace_back(u(rng), u(rng), u(rng) + 0.05f);
  const std::vector<float> d = nearest_distances(b, a, 0.05f);
  for (std::size_t k = 0; k < b.size(); ++k) {
    float best = 1e9f;
    for (const auto& p : a) best = std::min(best, (p - b[k]).norm());
    EXPECT_NEAR(d[k], std::min(best, 0.05f), 1e-6f) << k;
  }
  // A 5 mm grid: spacing 5 mm; its normals are the grid's normal (either sign).
  const std::vector<Eigen::Vector3f> g = patch(0.f, 0.f, 1.f);
  EXPECT_NEAR(median_spacing(g), 0.005f, 0.0005f);
  for (const auto& n : estimate_normals(g, 0.015f)) EXPECT_NEAR(std::abs(n.z()), 1.0f, 1e-4f);
}

TEST(RenderScene, EmptySceneIsBackgroundAndBadSizesThrow) {
  const Image img = render(Scene{}, options());
  for (std::size_t i = 0; i < img.rgb.size(); ++i) ASSERT_EQ(img.rgb[i], 255);
  RenderOptions bad = options();
  bad.width_px = 0;
  EXPECT_THROW(render(Scene{}, bad), std::invalid_argument);
  Scene mismatched;
  mismatched.layers.push_back(
      {{{0.f, 0.f, 1.f}}, kRed, {kRed, kBlue}, 3.0f, false, {}, 0.0f, true});
  EXPECT_THROW(render(mismatched, options()), std::invalid_argument);
}

TEST(Colormap, ViridisEndsAndClamping) {
  EXPECT_EQ(viridis(0.0f), (Rgb{68, 1, 84}));
  EXPECT_EQ(viridis(1.0f), (Rgb{253, 231, 37}));
  EXPECT_EQ(viridis(-3.0f), viridis(0.0f));
  EXPECT_EQ(viridis(7.0f), viridis(1.0f));
  EXPECT_EQ(viridis(std::nanf("")), viridis(0.0f));
  const auto c = colorize({0.f, 5.f, 10.f}, 0.f, 10.f);
  EXPECT_EQ(c[0], viridis(0.0f));
  EXPECT_EQ(c[1], viridis(0.5f));
  EXPECT_EQ(c[2], viridis(1.0f));
}

}  // namespace
}  // namespace bathbench::render
