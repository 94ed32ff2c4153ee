#include "reports/render/scale_bar.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "reports/render/text.hpp"

namespace bathbench::render {
namespace {

constexpr int kPad = 10, kTick = 5, kGap = 4;
constexpr Rgb kInk{0, 0, 0};

float nice_step(float max_value, int count) {
  const float raw = std::max(max_value, 0.01f) / static_cast<float>(std::max(count - 1, 1));
  const float p = std::pow(10.0f, std::floor(std::log10(raw)));
  for (float m : {1.0f, 2.0f, 2.5f, 5.0f, 10.0f}) {
    if (m * p >= raw * 0.999f) return m * p;
  }
  return 10.0f * p;
}

std::string label_of(const ScaleBar& bar, float v, bool top) {
  return (top && bar.open_top ? ">" : "") + tick_label(v);
}

void fill(Image& img, int x0, int y0, int x1, int y1, Rgb c) {
  for (int y = std::max(y0, 0); y < std::min(y1, img.height); ++y) {
    for (int x = std::max(x0, 0); x < std::min(x1, img.width); ++x) {
      const std::size_t k = (static_cast<std::size_t>(y) * img.width + x) * 3;
      img.rgb[k] = c.r;
      img.rgb[k + 1] = c.g;
      img.rgb[k + 2] = c.b;
    }
  }
}

}  // namespace

std::string tick_label(float value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", static_cast<double>(value));
  std::string s = buf;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

float nice_max(float max_value, int count) {
  const float step = nice_step(max_value, count);
  return std::max(step, std::ceil(max_value / step - 1e-4f) * step);
}

std::vector<float> nice_ticks(float max_value, int count) {
  const float step = nice_step(max_value, count), top = nice_max(max_value, count);
  std::vector<float> t;
  for (int i = 0; static_cast<float>(i) * step <= top * 1.0001f; ++i) {
    t.push_back(static_cast<float>(i) * step);
  }
  return t;
}

int scale_bar_strip_width(const ScaleBar& bar, int bar_width_px) {
  int label = text_width_px(bar.unit, kScaleBarTextScale);
  for (std::size_t i = 0; i < bar.ticks.size(); ++i) {
    label = std::max(label, text_width_px(label_of(bar, bar.ticks[i], i + 1 == bar.ticks.size()),
                                          kScaleBarTextScale));
  }
  return kPad + bar_width_px + kTick + kGap + label + kPad;
}

Image scale_bar_strip(const ScaleBar& bar, int bar_width_px, int height_px, Rgb background) {
  Image img;
  img.width = scale_bar_strip_width(bar, bar_width_px);
  img.height = height_px;
  img.rgb.assign(static_cast<std::size_t>(img.width) * img.height * 3, 0);
  fill(img, 0, 0, img.width, img.height, background);
  if (bar.colors.empty()) return img;
  const int y0 = static_cast<int>(std::lround(0.1 * height_px));  // top row of the bar
  const int y1 = static_cast<int>(std::lround(0.9 * height_px));  // one past its bottom row
  const int xa = kPad, xb = kPad + bar_width_px;
  const int n = static_cast<int>(bar.colors.size());
  for (int y = y0; y < y1; ++y) {
    // Row y shows the colour of the value at its centre; colours[0] at the bottom.
    const double t = (y1 - 0.5 - y) / static_cast<double>(y1 - y0);
    const int i = std::clamp(static_cast<int>(t * n), 0, n - 1);
    fill(img, xa, y, xb, y + 1, bar.colors[static_cast<std::size_t>(i)]);
  }
  // A thin frame so the bar's ends read against the background.
  fill(img, xa - 1, y0 - 1, xb + 1, y0, kInk);
  fill(img, xa - 1, y1, xb + 1, y1 + 1, kInk);
  fill(img, xa - 1, y0, xa, y1, kInk);
  fill(img, xb, y0, xb + 1, y1, kInk);
  const float range = bar.max_value - bar.min_value;
  const int glyph_h = kGlyphHeight * kScaleBarTextScale;
  for (std::size_t i = 0; i < bar.ticks.size(); ++i) {
    const float v = bar.ticks[i];
    const double t = range > 0.0f ? (v - bar.min_value) / range : 0.0;
    if (t < -1e-6 || t > 1.0 + 1e-6) continue;
    const int y = static_cast<int>(std::lround(y1 - t * (y1 - y0)));
    fill(img, xb, y - 1, xb + kTick, y + 1, kInk);
    draw_text(img, xb + kTick + kGap, y - glyph_h / 2, label_of(bar, v, i + 1 == bar.ticks.size()),
              kScaleBarTextScale, kInk);
  }
  draw_text(img, xa, y0 - glyph_h - 8, bar.unit, kScaleBarTextScale, kInk);
  return img;
}

}  // namespace bathbench::render
