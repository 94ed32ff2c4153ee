#pragma once
// Seeded draws that are the same on every standard library: std::mt19937_64's output is fixed
// by the C++ standard, its <random> distributions are not, so uniforms and normals are made
// here from its bits (the sensor noise, the population sampler, the perturbation protocol).
#include <cmath>
#include <random>

namespace bathbench {

/// Uniform in [0, 1): the top 53 bits of one draw.
inline double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// A standard normal by Box-Muller, two draws per value.
inline double standard_normal(std::mt19937_64& rng) {
  const double u1 = 1.0 - uniform01(rng);  // (0, 1]
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace bathbench
