#pragma once
// What only a bathing session has (scenarios/sessions/*.json, format bathbench.session/1,
// issue 14): posture segments joined smoothly, and involuntary drift of every joint. The
// scenario reader (scenario.cpp) reads both formats into one Scenario.
#include <cstdint>
#include <string>
#include <vector>

#include "datasets/synthetic/body.hpp"

namespace bathbench {

/// One step of a session: from the posture the body is in, the named posture's joint eases to
/// `amplitude_deg` over `duration_s` while every other joint eases back to 0, then it is held.
struct SessionSegment {
  std::string posture;         ///< upright, tilt, twist, arch, arm_swing
  double amplitude_deg = 0.0;  ///< [deg] the joint's angle at the end of the move (upright: 0)
  double duration_s = 1.0;     ///< [s] the move (zero velocity at both ends)
  double hold_s = 0.0;         ///< [s] the pose held after the move
};

/// Involuntary motion on top of the segments: every channel is a stationary Ornstein-Uhlenbeck
/// (mean-reverting) process with standard deviation sigma and time constant tau_s, drawn at
/// knots every kDriftKnotS seconds and interpolated smoothly (Catmull-Rom), minus its value at
/// t = 0 so that the first frame is the declared start posture.
struct DriftSettings {
  double trunk_sigma_deg = 0.0;  ///< [deg] flexion, lateral bend, axial twist, recline each
  double arm_sigma_deg = 0.0;    ///< [deg] the arm-swing angle
  double pelvis_sigma_m = 0.0;   ///< [m] the pelvis position, each axis
  double tau_s = 4.0;            ///< [s] mean-reversion time
};

inline constexpr double kDriftKnotS = 0.25;  ///< [s] knot spacing (motion below 2 Hz)

/// The posture a segment ends in; throws std::invalid_argument for an unknown posture name.
Posture segment_target(const SessionSegment& segment);
/// Start hold plus every segment's move and hold [s].
double session_duration_s(double start_hold_s, const std::vector<SessionSegment>& segments);
/// The segments' posture at t [s]: `start` until start_hold_s, then each move eased from the
/// previous segment's target (C1 at every junction), the last target after the end. Breathing
/// and sway are left at 0.
Posture session_posture_at(const Posture& start, double start_hold_s,
                           const std::vector<SessionSegment>& segments, double t_s);
/// Adds the drift at t [s] to `p` (angles and sway_m); deterministic in (settings, seed, t).
void add_drift(Posture& p, const DriftSettings& drift, uint64_t seed, double t_s);

}  // namespace bathbench
