#include "datasets/sequence/session.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "datasets/sequence/depth_sensor.hpp"

namespace bathbench {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr uint64_t kDriftSalt = 0xD81F7A5E55104ull;  // keeps drift streams apart from noise
constexpr int kChannels = 8;  // flexion, lateral bend, twist, recline, arm, pelvis x, y, z

double ease(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return 0.5 - 0.5 * std::cos(kPi * s);  // zero velocity at both ends
}

// The angles of a eased toward b (breathing and sway stay 0).
Posture lerp(const Posture& a, const Posture& b, double w) {
  Posture p;
  p.flexion_deg = a.flexion_deg + w * (b.flexion_deg - a.flexion_deg);
  p.lateral_bend_deg = a.lateral_bend_deg + w * (b.lateral_bend_deg - a.lateral_bend_deg);
  p.axial_twist_deg = a.axial_twist_deg + w * (b.axial_twist_deg - a.axial_twist_deg);
  p.trunk_recline_deg = a.trunk_recline_deg + w * (b.trunk_recline_deg - a.trunk_recline_deg);
  p.arm_swing_deg = a.arm_swing_deg + w * (b.arm_swing_deg - a.arm_swing_deg);
  return p;
}

// A standard normal that depends only on (seed, channel, knot): random access in time.
double knot_normal(uint64_t seed, int channel, int64_t knot) {
  const uint64_t stream = stream_seed(seed ^ kDriftSalt, static_cast<uint64_t>(channel));
  const uint64_t h1 = stream_seed(stream, static_cast<uint64_t>(knot) * 2u);
  const uint64_t h2 = stream_seed(stream, static_cast<uint64_t>(knot) * 2u + 1u);
  const double u1 = (static_cast<double>(h1 >> 11) + 0.5) * 0x1.0p-53;  // (0, 1)
  const double u2 = static_cast<double>(h2 >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);  // Box-Muller
}

// The stationary AR(1) value at a knot, x_k = sqrt(1 - a^2) sum_j a^j n_{k-j} (unit variance),
// truncated where a^j < 1e-3 (the dropped tail holds 1e-6 of the variance).
double knot_value(uint64_t seed, int channel, int64_t knot, double a, int terms) {
  double sum = 0.0;
  double w = 1.0;
  for (int j = 0; j < terms; ++j, w *= a) sum += w * knot_normal(seed, channel, knot - j);
  return std::sqrt(1.0 - a * a) * sum;
}

// Unit-variance drift of one channel at t, interpolated through the four nearest knots.
double unit_drift(uint64_t seed, int channel, double t_s, double a, int terms) {
  const double u = t_s / kDriftKnotS;
  const double k0 = std::floor(u);
  const double s = u - k0;
  const auto k = static_cast<int64_t>(k0);
  std::array<double, 4> x{};
  for (int i = 0; i < 4; ++i) x[i] = knot_value(seed, channel, k - 1 + i, a, terms);
  // Catmull-Rom: C1, passes through the knots.
  return 0.5 * ((2.0 * x[1]) + (-x[0] + x[2]) * s +
                (2.0 * x[0] - 5.0 * x[1] + 4.0 * x[2] - x[3]) * s * s +
                (-x[0] + 3.0 * x[1] - 3.0 * x[2] + x[3]) * s * s * s);
}

}  // namespace

Posture segment_target(const SessionSegment& segment) {
  Posture p;
  const std::string& name = segment.posture;
  if (name == "upright") {
    if (segment.amplitude_deg != 0.0) {
      throw std::invalid_argument("posture \"upright\" takes no amplitude_deg");
    }
  } else if (name == "tilt") {
    p.lateral_bend_deg = segment.amplitude_deg;
  } else if (name == "twist") {
    p.axial_twist_deg = segment.amplitude_deg;
  } else if (name == "arch") {
    p.flexion_deg = segment.amplitude_deg;
  } else if (name == "arm_swing") {
    p.arm_swing_deg = segment.amplitude_deg;
  } else {
    throw std::invalid_argument("expected upright, tilt, twist, arch or arm_swing, got \"" + name +
                                "\"");
  }
  return p;
}

double session_duration_s(double start_hold_s, const std::vector<SessionSegment>& segments) {
  double total = start_hold_s;
  for (const SessionSegment& s : segments) total += s.duration_s + s.hold_s;
  return total;
}

Posture session_posture_at(const Posture& start, double start_hold_s,
                           const std::vector<SessionSegment>& segments, double t_s) {
  Posture from = start;
  double t0 = start_hold_s;
  for (const SessionSegment& s : segments) {
    const Posture to = segment_target(s);
    if (t_s < t0 + s.duration_s) return lerp(from, to, ease((t_s - t0) / s.duration_s));
    t0 += s.duration_s + s.hold_s;
    from = to;
    if (t_s < t0) return from;
  }
  return from;
}

void add_drift(Posture& p, const DriftSettings& drift, uint64_t seed, double t_s) {
  const double sigma[kChannels] = {
      drift.trunk_sigma_deg, drift.trunk_sigma_deg, drift.trunk_sigma_deg, drift.trunk_sigma_deg,
      drift.arm_sigma_deg,   drift.pelvis_sigma_m,  drift.pelvis_sigma_m,  drift.pelvis_sigma_m};
  const double a = std::exp(-kDriftKnotS / drift.tau_s);
  const int terms = std::max(1, static_cast<int>(std::ceil(std::log(1e-3) / std::log(a))));
  double* field[kChannels] = {&p.flexion_deg,       &p.lateral_bend_deg, &p.axial_twist_deg,
                              &p.trunk_recline_deg, &p.arm_swing_deg,    &p.sway_m.x(),
                              &p.sway_m.y(),        &p.sway_m.z()};
  for (int c = 0; c < kChannels; ++c) {
    if (sigma[c] == 0.0) continue;  // an unused channel leaves its field's bits alone
    *field[c] +=
        sigma[c] * (unit_drift(seed, c, t_s, a, terms) - unit_drift(seed, c, 0.0, a, terms));
  }
}

}  // namespace bathbench
