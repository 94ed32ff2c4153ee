#pragma once
// Section 2.1 preprocessing: scene P1 -> pass-through P2 (Eq. 1) -> statistical outlier removal
// P3 (Eq. 2) -> seat removal against the empty-chair capture -> body P_body. Works on organized
// frames with NaN pixels (fast path) and on unorganized clouds. Metres, seconds.
#include <Eigen/Geometry>
#include <limits>
#include <vector>

#include "datasets/io/point_table.hpp"

namespace bathbench {

struct PreprocessSettings {
  // Eq. (1), applied in the chair frame C (X lateral, Y up, Z from the back toward the camera),
  // so that the box stays put when the camera is moved; the paper gives no numbers.
  double x_min_m = -0.45;                                     ///< [m] keep x1 < x < x2
  double x_max_m = 0.45;                                      ///< [m]
  double z_min_m = -0.40;                                     ///< [m] keep z1 < z < z2
  double z_max_m = 0.60;                                      ///< [m]
  double y_min_m = -std::numeric_limits<double>::infinity();  ///< [m] optional, not in the paper
  double y_max_m = std::numeric_limits<double>::infinity();   ///< [m]
  // Eq. (2): d_i = mean distance to the k nearest neighbours; keep d_i <= mu + alpha*sigma.
  bool outlier_removal = true;
  int outlier_k = 8;               ///< neighbours per point
  double outlier_alpha = 1.0;      ///< standard deviations
  bool outlier_two_sided = false;  ///< also drop d_i < mu - alpha*sigma (Eq. 2 read literally)
  int outlier_min_neighbors = 3;   ///< fewer neighbours found than this: an outlier
  int outlier_window_px = 2;       ///< organized frames: neighbours from a (2w+1)^2 pixel window
  double outlier_radius_m = 0.03;  ///< [m] unorganized clouds: k-NN search radius
  // Seat removal: a point overlapping the empty-chair capture is background.
  bool seat_removal = true;
  double background_tolerance_m = 0.02;  ///< [m] depth margin (organized) / distance (unorganized)
  /// Remove the seat before Eq. (2) (false: the paper's order). The filter then sees body points
  /// only, so its mu and sigma describe the body, and it has about a third less work.
  bool seat_removal_first = true;
};

struct PreprocessResult {
  std::vector<int> indices;  ///< indices into frame.xyz of P_body, ascending
  int n_valid = 0;           ///< finite points of P1
  int n_pass = 0;            ///< |P2|
  int n_inliers = 0;         ///< points after Eq. (2)
  int n_body = 0;            ///< |P_body|
  double pass_s = 0.0, outlier_s = 0.0, seat_s = 0.0, total_s = 0.0;  ///< [s]
};

/// `frame` and `background` (may be null) in the camera frame; T_chair_camera maps camera
/// points into C. Per-pixel seat removal when both are organized with the same size.
PreprocessResult preprocess(const PointTable& frame, const PointTable* background,
                            const Eigen::Isometry3d& T_chair_camera,
                            const PreprocessSettings& settings);

}  // namespace bathbench
