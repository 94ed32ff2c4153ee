#pragma once
// Path error against ground truth (DESIGN.md metrics, scene protocol). Each path point of frame 0
// is anchored to the body surface: its closest point on frame 0's mesh, as (face, u, v). Its truth
// in frame j is the same (face, u, v) on mesh j (every frame's mesh has the same triangles). The
// error splits into the component along the true skin normal (the 12 mm bristles) and the
// tangential rest (the 37.5 mm brush radius). Camera frame, metres inside; reports say mm.
#include <Eigen/Core>
#include <vector>

#include "datasets/io/point_table.hpp"

namespace bathbench {

struct SurfaceAnchor {
  int face = -1;            ///< triangle of the mesh, -1 when no surface was within reach
  double u = 0.0, v = 0.0;  ///< p = (1-u-v) A + u B + v C
  double distance_m = 0.0;  ///< [m] from the query to the surface
};

/// Closest surface point for each query, searching up to `max_distance_m` away.
std::vector<SurfaceAnchor> anchor_on_mesh(const Mesh& mesh,
                                          const std::vector<Eigen::Vector3d>& points,
                                          double max_distance_m = 0.05);
Eigen::Vector3d surface_point(const Mesh& mesh, const SurfaceAnchor& anchor);
Eigen::Vector3d face_normal(const Mesh& mesh, int face);  ///< unit

struct PathErrorSettings {
  double normal_tolerance_m = 0.012;       ///< [m] bristle length (Section 4.1)
  double tangential_tolerance_m = 0.0375;  ///< [m] brush head radius (75 mm diameter)
};

struct PathError {
  int n_points = 0;  ///< path points with an anchor (the others are left out)
  int n_unanchored = 0;
  double rmse_m = 0.0, max_m = 0.0;
  double normal_rmse_m = 0.0, normal_max_m = 0.0;
  double tangential_rmse_m = 0.0, tangential_max_m = 0.0;
  int n_within = 0;                            ///< inside both tolerances
  double within_share = 0.0;                   ///< n_within / n_points (0..1)
  std::vector<double> normal_m, tangential_m;  ///< per path point (NaN when unanchored)
};

/// `positions`: the path in frame j (camera frame), one per anchor of frame 0.
PathError path_error(const std::vector<Eigen::Vector3d>& positions,
                     const std::vector<SurfaceAnchor>& anchors, const Mesh& mesh_j,
                     const PathErrorSettings& settings);

/// Pools several frames' errors into one (RMSE over all points, max of maxima).
PathError pool_path_errors(const std::vector<PathError>& errors);

}  // namespace bathbench
