#pragma once
// Section 3.1 (and Figure 5): back segmentation of the body cloud by its geometric landmarks,
// all in the chair frame C [m]: the hip baseline y_hip, the hip points (extreme x in the band
// above y_hip), the shoulder line and points, their convex hull, the waist line and the spine
// line x_centre (Eq. 14). Arms and head are cut off first, slice by slice: in each horizontal
// slice the torso is the connected (x, z) component at the body's centre, so an arm separated
// from the torso by a gap (or by depth, when it swings behind the back) is dropped; an arm that
// touches the torso is cut at the valley between the flank and the arm in the slice's depth
// profile; the head is what lies above the shoulder line.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace bathbench {

struct SegmentationSettings {
  double seat_level_m = -0.02;       ///< [m] body points below this (legs) do not set y_hip
  double hip_percentile = 0.005;     ///< y_hip = this quantile of the body's y (robust minimum)
  double hip_offset_m = 0.0;         ///< [m] added to that quantile
  double hip_band_m = 0.20;          ///< [m] hip points: extreme x in [y_hip, y_hip + band]
  double slice_m = 0.01;             ///< [m] height of the horizontal slices
  double gap_m = 0.012;              ///< [m] (x, z) grid cell: parts further apart are separate
  double min_torso_height_m = 0.30;  ///< [m] the shoulder line is at least this above y_hip
  double neck_ratio = 0.55;          ///< the neck starts where the width < ratio * waist width
  double shoulder_ratio = 0.90;      ///< shoulder line: highest slice below the neck whose width
                                     ///< >= ratio * the widest upper-trunk slice
  double waist_low_m = 0.20;         ///< [m] waist search band above y_hip (paper: 200..400 mm)
  double waist_high_m = 0.40;        ///< [m]
  double hull_inset_m = 0.0;         ///< [m] shrink the hull sideways (keeps the flanks out)
  double centre_reach_m = 0.12;      ///< [m] the torso component's mean x is this near the centre
  double profile_bin_m = 0.005;      ///< [m] x bins of a slice's depth profile (upper envelope)
  double valley_rise_m = 0.004;      ///< [m] the profile rising this much past a valley is an arm
  double flank_drop_m = 0.025;       ///< [m] ... if the valley is this far below the slice's peak
  /// Not in the paper: the buttocks (seat contact up to the top of the gluteal region) are not
  /// back skin, so the back starts this far above y_hip (0 for the paper's region).
  double back_start_above_hip_m = 0.10;
  /// Not in the paper: back points must face the camera's side, profile n_z >= this (0: off).
  double min_facing = 0.45;
  /// Not in the paper: the back ends at the posterior axillary lines, this share of each slice's
  /// torso half-width either side of its centre (1: the hull alone, as the paper has it).
  double lateral_share = 0.85;
};

struct BackLandmarks {
  double y_hip = 0.0, y_shoulder = 0.0, y_waist = 0.0;  ///< [m]
  Eigen::Vector2d hip_left{0, 0}, hip_right{0, 0};      ///< (x, y) [m]
  Eigen::Vector2d shoulder_left{0, 0}, shoulder_right{0, 0};
  double x_centre_hip = 0.0, x_centre_shoulder = 0.0, x_centre = 0.0;  ///< [m] Eq. (14)
  double waist_width_m = 0.0;
  double y_neck = 0.0;  ///< [m] where the head/neck starts
};

struct BackSegmentation {
  bool ok = false;
  std::string status;  ///< "ok" or what failed
  BackLandmarks landmarks;
  std::vector<uint8_t> torso;    ///< per input point: kept after arm and head removal
  std::vector<uint8_t> back;     ///< per input point: inside the back region
  std::vector<int8_t> quadrant;  ///< per input point: regions.hpp quadrant, -1 when not back
  int n_back = 0;
};

/// `points_chair`: the body cloud P_body in the chair frame.
BackSegmentation segment_back(const std::vector<Eigen::Vector3f>& points_chair,
                              const SegmentationSettings& settings);

}  // namespace bathbench
