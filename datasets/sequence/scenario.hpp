#pragma once
// A posture scenario (scenarios/postures/*.json) or a bathing session (scenarios/sessions/*.json):
// the motion, subject, body, noise and camera of one synthetic sequence. Angles in degrees and
// lengths in millimetres in the file (as a person would write them); the structs below say the unit
// of every field.
#include <map>
#include <string>
#include <vector>

#include "datasets/sequence/occluder.hpp"
#include "datasets/sequence/session.hpp"
#include "datasets/synthetic/body.hpp"

namespace bathbench {

struct MotionSettings {
  Posture start;               ///< posture of the first frame
  Posture end;                 ///< posture of the last frame
  double amplitude_deg = 0.0;  ///< end[joint] - start[joint]; already applied to `end`
  std::string joint = "none";  ///< Posture angle the amplitude drives ("lateral_bend", ...)
  /// Optional rigid motion of the whole body in the chair frame C, eased like the posture
  /// (identity at the start, full at the end). Used by the rigid-motion test scenarios.
  Eigen::Vector3d rigid_axis = Eigen::Vector3d::UnitY();
  double rigid_angle_deg = 0.0;                                   ///< [deg] about rigid_axis
  Eigen::Vector3d rigid_translation_m = Eigen::Vector3d::Zero();  ///< [m]
};

struct BreathingSettings {
  double amount = 0.0;    ///< 0 off .. 1 the body's full inhale (Posture::breathing)
  double rate_hz = 0.25;  ///< [Hz] breaths per second; starts exhaled
};

struct SwaySettings {
  double amplitude_m = 0.0;  ///< [m] pelvis sway, lateral and fore-aft
  double period_s = 8.0;     ///< [s]
};

/// How depth errors are drawn: `ideal` is i.i.d. Gaussian disparity noise per pixel (the first
/// generator); `d455` adds what measured D4xx cameras show (datasets/synthetic/README.md).
enum class NoiseModel { kIdeal, kD455 };

/// The `d455` model's own parameters (noise.d455.* in a scenario). The shared DepthNoiseSettings
/// fields (sigma_d_px, baseline, depth limits, dropouts, flying pixels, 1 mm depth units) apply
/// to it too.
struct D455NoiseSettings {
  /// [px] lag at which the disparity error's autocorrelation falls to 1/e: stereo matching
  /// aggregates cost over a window, so neighbouring pixels share most of their error.
  double correlation_length_px = 3.0;
  double disparity_step_px = 1.0 / 32.0;  ///< [px] subpixel step of the reported disparity
  double bias_d_px = 0.05;  ///< [px] disparity offset; depth bias -z^2 b / (f B) to first order
  double grazing_start_deg = 60.0;  ///< [deg] incidence angle where holes begin
  double grazing_full_deg = 85.0;   ///< [deg] incidence angle beyond which no pixel has depth
  double patch_share = 0.02;        ///< share of pixels in seeded hole patches (dark, wet)
  double patch_size_px = 6.0;       ///< [px] correlation length of the patch field (as above)
};

struct DepthNoiseSettings {
  NoiseModel model = NoiseModel::kIdeal;
  D455NoiseSettings d455;  ///< used when model is kD455
  bool enabled = true;
  double sigma_d_px = 0.08;        ///< [px] disparity noise (D455)
  double baseline_m = 0.095;       ///< [m] stereo baseline
  double quantization_m = 0.001;   ///< [m] depth step (0: none)
  double min_depth_m = 0.4;        ///< [m] nearer pixels have no depth
  double max_depth_m = 6.0;        ///< [m] farther pixels have no depth
  double dropout_share = 0.003;    ///< share of valid pixels randomly without depth
  double flying_share = 0.3;       ///< share of depth-edge pixels that get a mixed depth
  double edge_threshold_m = 0.03;  ///< [m] depth jump to a 4-neighbour that makes an edge
};

struct CameraSettings {
  std::string model = "d455";
  int width = 848;                     ///< [px]
  int height = 480;                    ///< [px]
  double hfov_deg = 87.0;              ///< [deg]
  double vfov_deg = 58.0;              ///< [deg]
  double distance_to_back_m = 0.8587;  ///< [m] along Z from the back (Section 4.1)
  double height_above_seat_m = 0.476;  ///< [m] above the seat surface (Section 4.1)
  double pitch_down_deg = 10.0;        ///< [deg] optical axis below horizontal
};

struct Scenario {
  std::string file;     ///< path it was read from ("" when built in code)
  std::string name;     ///< e.g. "tilt"
  std::string posture;  ///< sit_up, tilt, twist, arch, arm_swing, or a test name
  std::string subject =
      "s1";        ///< the subject's name: a preset's, subject.name, or made from the fields
  Subject person;  ///< the subject itself (person.name == subject)
  bool custom_subject = false;  ///< set by fields (subject.height_m, ...), not a preset alone
  std::string body = "procedural";
  bool session = false;  ///< read from a bathbench.session/1 file
  uint64_t seed = 1;
  double duration_s = 3.0;  ///< [s] start to end
  double fps = 15.0;        ///< [1/s]
  int frames = 0;           ///< frame count incl. start and end; 0: round(duration*fps) + 1
  MotionSettings motion;    ///< a session uses motion.start only (its first posture)
  /// Sessions: the start posture is held for start_hold_s, then each segment follows; the
  /// duration is theirs (duration_s is computed).
  double start_hold_s = 0.0;  ///< [s]
  std::vector<SessionSegment> segments;
  DriftSettings drift;  ///< involuntary drift (off unless set; any scenario may set it)
  BreathingSettings breathing;
  SwaySettings sway;
  DepthNoiseSettings noise;
  CameraSettings camera;
  OccluderSettings occluder;  ///< the robot's brush and arm in the view (off unless set)
  std::map<std::string, std::string> set;  ///< the overrides applied, key -> value text
  std::string effective_json;              ///< the whole scenario after overrides (JSON text)

  int frame_count() const;
  double frame_time_s(int index) const;  ///< evenly spaced from 0 to duration_s
};

/// Reads a scenario or session file and applies `key=value` overrides (dotted keys for nested
/// fields, e.g. motion.amplitude_deg=10). Unknown keys, wrong types and out-of-range values throw
/// std::invalid_argument naming the file and the key.
Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides = {});
/// The same from JSON text; `origin` names it in messages.
Scenario parse_scenario(const std::string& json_text, const std::string& origin,
                        const std::vector<std::string>& overrides = {});

/// Posture at time t [s]: smooth easing from start to end (a session: through its segments), its
/// trunk angles limited by the subject's age (aging.hpp), plus breathing, sway and drift.
Posture posture_at(const Scenario& scenario, double t_s);
/// The rigid part of the motion at t (identity unless the scenario sets motion.rigid).
Eigen::Isometry3d rigid_motion_at(const Scenario& scenario, double t_s);
/// 0 at t <= 0, 1 at t >= duration, smooth (zero velocity) at both ends.
double motion_progress(const Scenario& scenario, double t_s);

}  // namespace bathbench
