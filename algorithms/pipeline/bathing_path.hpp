#pragma once
// Section 3.2: bathing paths from cutting planes. A plane F (y = y_m for a transverse stroke L_x,
// x = x_m for a longitudinal stroke L_y) collects the back points between two planes zeta/2
// either side, projects them onto F and fits z = f(.) by least squares (Eqs. 15-16); strokes are
// joined in time (Eqs. 17-19) into the three preset paths of Figure 7. Chair frame C [m], [s].
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "algorithms/pipeline/back_segmentation.hpp"
#include "algorithms/pipeline/regions.hpp"

namespace bathbench {

/// Figure 7: (a) right-left strokes, (b) up-down strokes, (c) the bow-shaped (boustrophedon) path.
enum class PathPattern { kRightLeft, kUpDown, kBow };
PathPattern parse_path_pattern(const std::string& name);  ///< "right-left", "up-down", "bow"
std::string path_pattern_name(PathPattern pattern);

struct PathSettings {
  PathPattern pattern = PathPattern::kBow;
  Region region = Region::kWhole;
  double zeta_m = 0.01;            ///< [m] distance between the planes F1 and F2 (2 x zeta/2)
  double stroke_spacing_m = 0.06;  ///< [m] between neighbouring strokes (brush head is 75 mm)
  double point_step_m = 0.01;      ///< [m] between path points along a stroke
  double edge_margin_m = 0.03;     ///< [m] brush centre kept this far inside the region's edge
  int degree = 5;                  ///< Eq. (15)
  int min_slice_points = 30;       ///< fewer points in a slab: the stroke is skipped
  double brush_speed_m_s = 0.05;   ///< [m/s] Eq. (17): time along the path at this speed
  double normal_radius_m = 0.03;   ///< [m] skin normal: PCA of the back points this close
};

struct PathPoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< [m]
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   ///< unit skin normal, toward the camera
  double t = 0.0;                                      ///< [s] since the path's start
  int segment = 0;                                     ///< stroke index (Eq. 19's L_i)
  bool transverse = true;                              ///< L_x (true) or L_y
};

struct BathingPath {
  bool ok = false;
  std::string status;
  std::vector<PathPoint> points;
  int n_segments = 0;
  double duration_s = 0.0;
};

/// `back_chair` with `quadrant` (segment_back's, per point) selects the region's points;
/// `viewpoint_chair` is the camera origin in C (the normals face it).
BathingPath plan_bathing_path(const std::vector<Eigen::Vector3f>& back_chair,
                              const std::vector<int8_t>& quadrant,
                              const Eigen::Vector3d& viewpoint_chair, const PathSettings& settings);

}  // namespace bathbench
