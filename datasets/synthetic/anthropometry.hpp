#pragma once
// Body dimensions of a seated adult as functions of stature, mass and sex [m]. Sources and the
// form of the model are in anthropometry.cpp.
#include "datasets/synthetic/body.hpp"

namespace bathbench {

struct Anthropometry {
  double stature = 0;  ///< standing height
  double bmi = 0;      ///< mass / stature^2 [kg/m^2]
  // Breadths and depths.
  double biacromial = 0;     ///< acromion to acromion
  double chest_breadth = 0;  ///< at the nipple / scye level
  double chest_depth = 0;
  double waist_breadth = 0;
  double waist_depth = 0;
  double hip_breadth_sitting = 0;
  double buttock_depth = 0;  ///< antero-posterior depth of the pelvis region, seated
  double neck_circumference = 0;
  double head_breadth = 0, head_length = 0, head_height = 0;
  double upper_arm_circumference = 0, forearm_circumference = 0;
  double thigh_circumference = 0, calf_circumference = 0;
  // Heights above the seat surface, seated upright.
  double sitting_height = 0;     ///< vertex of the head
  double cervicale_sitting = 0;  ///< C7 spinous process
  double acromion_sitting = 0;
  double waist_sitting = 0;        ///< natural waist at the back
  double buttock_top_sitting = 0;  ///< top of the gluteal region (lower edge of the back skin)
  double back_length = 0;          ///< cervicale to waist (= cervicale_sitting - waist_sitting)
  // Segment lengths.
  double upper_arm = 0, forearm = 0, hand = 0, thigh = 0, shank = 0, foot = 0;
  double buttock_knee = 0, popliteal_height = 0;
};

Anthropometry anthropometry_for(const Subject& subject);  ///< throws std::invalid_argument

}  // namespace bathbench
