#pragma once
// Section 3.3: the dynamic path. Each new frame's back P_m is registered onto from the last
// accepted frame's back (Eq. 20, P_m = T_{m-1,m} P_{m-1}), the transforms are chained (Eqs. 22-23,
// T = prod T_{i-1,i}) and the preset path is moved with them (Eq. 21). A registration that fails
// (status) or jumps further than the bounds leaves the path where it was and flags the frame; a
// moved path that the path check finds off the observed back flags it too. Camera frame, metres.
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "algorithms/cloud.hpp"
#include "algorithms/pipeline/bathing_path.hpp"
#include "algorithms/pipeline/path_check.hpp"
#include "algorithms/registration/backend.hpp"

namespace bathbench {

struct DynamicPathSettings {
  double max_step_m = 0.05;  ///< [m] largest accepted move of the back's centroid per step
  double max_step_rotation_deg = 15.0;  ///< [deg] largest accepted rotation per step
  bool warm_start = true;               ///< guess = the last accepted step (else identity)
  /// true: the paper's chain, each frame onto the last accepted one (Eqs. 20-23); false: each
  /// frame onto frame 0 (no accumulated drift; the guess is the last accepted T_total).
  bool chain = true;
  /// A backend with a local motion (algorithms/registration/regional.hpp) moves every path
  /// point by it instead of by the one rigid step (the back is not rigid); false: rigid always.
  bool local_motion = true;
  /// Issue 15: check every moved path against the frame's observed back (path_check.hpp) and
  /// flag the frame when a point is off the skin along its normal. Off by default: on arch_5s
  /// it caught 76 % of the out-of-tolerance frames at 21-34 % false alarms and costs ~2 ms a
  /// frame (scenarios/suites/path_check_session.json turns it on); false: no check, no cost.
  bool path_check = false;
  PathCheckSettings check;
};

struct FrameUpdate {
  bool moved = false;                   ///< the path followed this frame
  bool registration_failed = false;     ///< the backend's status was not ok
  bool jump_rejected = false;           ///< the step exceeded max_step_m / max_step_rotation_deg
  std::string status;                   ///< "ok", the backend's status, or the rejected jump
  double step_m = 0.0, step_deg = 0.0;  ///< size of the proposed step
  Eigen::Isometry3d T_step = Eigen::Isometry3d::Identity();   ///< T_{m,ref} proposed
  Eigen::Isometry3d T_total = Eigen::Isometry3d::Identity();  ///< T_{m,0} after this frame
  RegistrationResult registration;
  /// The path check of the moved path (path_check.hpp); empty when the path did not move or
  /// the check is off.
  PathCheckResult check;
  bool path_checked = false;  ///< the check ran on this frame
  /// The path moved (it is the best estimate there is) but the check found it off the observed
  /// back: the frame is flagged. Never true together with a refusal (the path did not move).
  bool path_flagged = false;
};

class DynamicPath {
 public:
  /// `preset_camera`: the path of frame 0 in the camera frame; `back0`: frame 0's back.
  DynamicPath(Backend& backend, const DynamicPathSettings& settings,
              std::vector<PathPoint> preset_camera, Cloud back0);
  /// Registers the new frame's back; moves the path unless the step is rejected, then checks the
  /// moved path against `back` (settings.path_check).
  FrameUpdate update(const Cloud& back);
  const std::vector<PathPoint>& path() const { return path_; }
  const Eigen::Isometry3d& T_total() const { return T_total_; }

 private:
  Backend& backend_;
  DynamicPathSettings settings_;
  std::vector<PathPoint> preset_;
  std::vector<PathPoint> path_;
  Cloud first_;      // frame 0's back
  Cloud reference_;  // the last accepted frame's back
  Eigen::Isometry3d T_total_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d last_step_ = Eigen::Isometry3d::Identity();
};

/// The path through T (positions and normals): T_target_source * path_source.
std::vector<PathPoint> transform_path(const std::vector<PathPoint>& path,
                                      const Eigen::Isometry3d& T);

}  // namespace bathbench
