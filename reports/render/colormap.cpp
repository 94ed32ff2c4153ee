#include "reports/render/colormap.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace bathbench::render {
namespace {

// Viridis sampled at 9 even stops (matplotlib's table), interpolated linearly in between.
constexpr std::array<std::array<float, 3>, 9> kViridis = {{{0.267f, 0.005f, 0.329f},
                                                           {0.282f, 0.156f, 0.470f},
                                                           {0.244f, 0.289f, 0.538f},
                                                           {0.190f, 0.407f, 0.556f},
                                                           {0.149f, 0.511f, 0.558f},
                                                           {0.122f, 0.616f, 0.537f},
                                                           {0.208f, 0.718f, 0.473f},
                                                           {0.478f, 0.821f, 0.318f},
                                                           {0.993f, 0.906f, 0.144f}}};

std::uint8_t to_byte(float v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

}  // namespace

Rgb viridis(float t) {
  if (!(t >= 0.0f)) t = 0.0f;  // also maps NaN to the low end
  t = std::min(t, 1.0f);
  const float s = t * static_cast<float>(kViridis.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(s), kViridis.size() - 2);
  const float w = s - static_cast<float>(i);
  const auto& a = kViridis[i];
  const auto& b = kViridis[i + 1];
  return {to_byte(a[0] + w * (b[0] - a[0])), to_byte(a[1] + w * (b[1] - a[1])),
          to_byte(a[2] + w * (b[2] - a[2]))};
}

std::vector<Rgb> colorize(const std::vector<float>& values, float min_value, float max_value) {
  std::vector<Rgb> out;
  out.reserve(values.size());
  const float range = max_value - min_value;
  for (float v : values) out.push_back(viridis(range > 0.0f ? (v - min_value) / range : 0.0f));
  return out;
}

std::vector<Rgb> viridis_ramp(int steps) {
  std::vector<Rgb> out;
  for (int i = 0; i < steps; ++i) {
    out.push_back(viridis(steps > 1 ? static_cast<float>(i) / static_cast<float>(steps - 1) : 0.f));
  }
  return out;
}

}  // namespace bathbench::render
