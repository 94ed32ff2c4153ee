#pragma once
// The path check (issue 15): after the path is moved for a frame (Section 3.3, Eq. 21), how far
// is each path point from the back the camera sees in that frame, along its skin normal? A plane
// is fitted to the observed back points in a thin cylinder around the point's normal; the
// point's distance to it is the normal part of the path error (the 12 mm bristles), up to the
// sensor's noise, from the data alone. A rigid estimate that fits the back as a whole can still
// miss a bending region by more than that: the check sees it, the registration's residual does
// not. Tangential misses (along the skin) are invisible to it. Camera frame, metres.
#include <vector>

#include "algorithms/cloud.hpp"
#include "algorithms/pipeline/bathing_path.hpp"

namespace bathbench {

struct PathCheckSettings {
  /// [m] bristle length, the normal tolerance the brush has (Section 4.1).
  double normal_tolerance_m = 0.012;
  /// [m] taken off the tolerance for the plane fit's own error, so that a point truly at the
  /// tolerance is flagged 95 % of the time. The D455's depth noise at the back's far side
  /// (z = 1.0 m; the paper's camera is 0.86 m from the back): sigma_z = z^2 sigma_d / (f B) =
  /// 1 * 0.08 px / (447 px * 0.095 m) = 1.9 mm. Stereo matching correlates it over ~3 px, so a
  /// 10 mm disc (~4.5 px radius at 1 m) holds about 4 independent samples: the plane's offset
  /// error is 1.9 / sqrt(4) = 0.95 mm, and one-sided 95 % is 1.645 * 0.95 = 1.6 mm; rounded to
  /// 1.5 mm (the back's curvature adds at most r^2 / (4 R) = 0.17 mm for R = 150 mm).
  /// Threshold: 12 - 1.5 = 10.5 mm. Derived from the sensor, not fitted to any session's score.
  double noise_margin_m = 0.0015;
  /// [m] radius of the cylinder (around the point's normal) whose points the plane is fitted to:
  /// small against the back's curvature, large enough for ~20 points at quarter resolution.
  double radius_m = 0.010;
  /// [m] how far along the normal (either side) skin is looked for: 2.5 times the tolerance. A
  /// point with no skin that close counts as without skin, not as a distance.
  double reach_m = 0.030;
  int min_points = 6;  ///< fewer observed points in the cylinder: no skin under the point
  /// Flag when more than this share of the path has no skin under it (the path has left the
  /// observed back, or most of it is hidden): the robot must not brush blind. A few points
  /// without skin (an arm over the back, a hole in the depth) are not a miss of the path.
  double max_no_skin_share = 0.5;

  double threshold_m() const { return normal_tolerance_m - noise_margin_m; }
};

struct PathCheckResult {
  std::vector<double> distance_m;  ///< [m] per path point to the fitted plane; NaN: no skin
  double max_m = 0.0;              ///< [m] largest distance over the points with skin (0: none)
  int n_over = 0;                  ///< points with a distance above the threshold
  int n_no_skin = 0;               ///< points without observed skin under them
  double no_skin_share = 0.0;      ///< n_no_skin / path points (0..1; 0 for an empty path)
  bool flagged = false;            ///< n_over > 0, or no_skin_share > max_no_skin_share
};

/// Throws std::invalid_argument naming the setting that is out of its range.
void validate_path_check(const PathCheckSettings& settings);

/// Checks `path` (moved into the frame of `back`) against the frame's observed back (validates
/// the settings first).
PathCheckResult check_path(const std::vector<PathPoint>& path, const Cloud& back,
                           const PathCheckSettings& settings);

}  // namespace bathbench
