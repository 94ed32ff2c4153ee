#pragma once
// How a whole-trunk angle is spread over the intervertebral levels T1-T2 .. L5-S1, in proportion
// to each level's range of motion (White & Panjabi, see spine_motion.cpp).
#include <Eigen/Geometry>
#include <string>

#include "datasets/synthetic/body.hpp"

namespace bathbench {

constexpr int kSpineLevels = 17;  ///< T1-T2 (index 0) .. L5-S1 (index 16)

/// Index of a level by name ("T1-T2" .. "L5-S1"); throws std::invalid_argument.
int spine_level(const std::string& name);

/// Share of the whole-trunk flexion (x), lateral bend (y) and axial twist (z) carried by the
/// levels first..last inclusive; the shares of all 17 levels sum to 1 for each motion.
Eigen::Vector3d spine_share(int first, int last);

/// The rotation of a joint carrying `share` of the posture's trunk angles (chair axes, the signs
/// of body.hpp): Rx(-flexion) * Rz(-bend) * Ry(twist), each angle times its share.
Eigen::Matrix3d spine_rotation(const Posture& posture, const Eigen::Vector3d& share);

}  // namespace bathbench
