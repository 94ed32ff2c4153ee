#pragma once
// The `regional` backend's extra face (issue 8): after align(), a point of the source frame is
// moved by the local motion (one rigid transform per back region, blended smoothly across the
// region boundaries) rather than by the single rigid T that align() returns.
#include <Eigen/Geometry>

#include "algorithms/registration/backend.hpp"

namespace bathbench {

class LocalMotion {
 public:
  virtual ~LocalMotion() = default;
  /// Where the source-frame point p [m] of the last align() lands in its target frame under the
  /// local motion: the identity before any align(), the rigid estimate when its fit failed.
  virtual Eigen::Vector3d move(const Eigen::Vector3d& p_source) const = 0;
};

/// The backend's LocalMotion, or nullptr when it moves points rigidly only.
inline const LocalMotion* local_motion_of(const Backend& backend) {
  return dynamic_cast<const LocalMotion*>(&backend);
}

}  // namespace bathbench
