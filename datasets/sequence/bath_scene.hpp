#pragma once
// The room around the person: a bath chair (seat and four legs, no high backrest), the floor
// and two walls, in the chair frame C [m]. Labels: the chair is kLabelSeat, the room kLabelNone.
#include <cstdint>
#include <vector>

#include "datasets/io/point_table.hpp"

namespace bathbench {

struct BathSceneSettings {
  double seat_width_m = 0.46;      ///< [m] along X
  double seat_depth_m = 0.40;      ///< [m] along Z
  double seat_thickness_m = 0.03;  ///< [m]
  double seat_height_m = 0.45;     ///< [m] floor to seat top
  double leg_width_m = 0.03;       ///< [m] square legs
  double front_wall_z_m = -0.95;   ///< [m] the wall the person faces
  double side_wall_x_m = -1.10;    ///< [m] the wall on the camera's left
  double room_half_width_m = 2.0;  ///< [m] floor and front wall extent along X
  double room_back_z_m = 2.5;      ///< [m] floor and side wall reach behind the camera
  double wall_height_m = 2.2;      ///< [m] above the floor
};

struct SceneMesh {
  Mesh mesh;                            ///< chair frame C [m]
  std::vector<int32_t> triangle_label;  ///< kLabelSeat or kLabelNone per triangle
};

SceneMesh make_bath_scene(const BathSceneSettings& settings = {});

}  // namespace bathbench
