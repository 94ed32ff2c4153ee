#pragma once
// The Intel RealSense D455 as placed in the paper (Section 4.1): behind the seated person,
// 858.7 mm from the back and 476.0 mm above the seat surface, looking at the back.
//
// T_chair_camera maps camera optical-frame points (x right, y down, z forward) into the chair
// frame C (X to the camera's right, Y up, Z from the back toward the camera):
//   camera x = C's +X;  camera z = (0, -sin p, -cos p), i.e. toward -Z tilted down by the pitch p;
//   camera y = z × x;   camera centre = (0, height_above_seat, back_z + distance_to_back).
#include <Eigen/Geometry>

#include "datasets/sequence/scenario.hpp"
#include "datasets/sequence/sequence.hpp"

namespace bathbench {

/// Pinhole intrinsics from the field of view: fx = (width/2) / tan(hfov/2), likewise fy;
/// the principal point is the image centre, pixel (i, j) has its centre at (i, j).
CameraIntrinsics intrinsics_from_fov(const CameraSettings& camera);

/// `back_z_m`: the Z of the most posterior point of the back in the start posture [m].
Eigen::Isometry3d chair_camera_pose(const CameraSettings& camera, double back_z_m);

}  // namespace bathbench
