#include "datasets/sequence/camera_model.hpp"

#include <cmath>

namespace bathbench {
namespace {
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
}

CameraIntrinsics intrinsics_from_fov(const CameraSettings& camera) {
  CameraIntrinsics k;
  k.width = camera.width;
  k.height = camera.height;
  k.fx = 0.5 * camera.width / std::tan(0.5 * camera.hfov_deg * kDegToRad);
  k.fy = 0.5 * camera.height / std::tan(0.5 * camera.vfov_deg * kDegToRad);
  k.cx = 0.5 * (camera.width - 1);
  k.cy = 0.5 * (camera.height - 1);
  k.model = camera.model;
  return k;
}

Eigen::Isometry3d chair_camera_pose(const CameraSettings& camera, double back_z_m) {
  const double p = camera.pitch_down_deg * kDegToRad;
  const Eigen::Vector3d x(1.0, 0.0, 0.0);
  const Eigen::Vector3d z(0.0, -std::sin(p), -std::cos(p));
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() =
      Eigen::Vector3d(0.0, camera.height_above_seat_m, back_z_m + camera.distance_to_back_m);
  return T;
}

}  // namespace bathbench
