#include "algorithms/pipeline/dynamic_path.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "algorithms/registration/regional.hpp"

namespace bathbench {
namespace {

// Each point moved by the local motion; its normal by the motion of a point 5 mm along it.
std::vector<PathPoint> move_path(const std::vector<PathPoint>& path, const LocalMotion& motion) {
  constexpr double kNormalStep = 0.005;  // [m]
  std::vector<PathPoint> out = path;
  for (PathPoint& p : out) {
    const Eigen::Vector3d moved = motion.move(p.position);
    const Eigen::Vector3d tip = motion.move(p.position + kNormalStep * p.normal);
    p.position = moved;
    p.normal = (tip - moved).normalized();
  }
  return out;
}

}  // namespace

std::vector<PathPoint> transform_path(const std::vector<PathPoint>& path,
                                      const Eigen::Isometry3d& T) {
  std::vector<PathPoint> out = path;
  for (PathPoint& p : out) {
    p.position = T * p.position;
    p.normal = (T.linear() * p.normal).normalized();
  }
  return out;
}

DynamicPath::DynamicPath(Backend& backend, const DynamicPathSettings& settings,
                         std::vector<PathPoint> preset_camera, Cloud back0)
    : backend_(backend),
      settings_(settings),
      preset_(std::move(preset_camera)),
      path_(preset_),
      first_(back0),
      reference_(std::move(back0)) {
  if (reference_.points.empty()) throw std::invalid_argument("DynamicPath: frame 0 has no back");
  if (settings_.path_check) validate_path_check(settings_.check);  // before any frame
}

FrameUpdate DynamicPath::update(const Cloud& back) {
  FrameUpdate u;
  const Cloud& source = settings_.chain ? reference_ : first_;
  Eigen::Isometry3d guess = Eigen::Isometry3d::Identity();
  if (settings_.warm_start) guess = settings_.chain ? last_step_ : last_step_ * T_total_;
  // Eq. (20): the reference back (source) onto the new one (target): T_{m,ref}.
  u.registration = backend_.align(source, back, guess);
  // The step relative to the last accepted frame, whichever the source was.
  u.T_step = settings_.chain ? u.registration.T_target_source
                             : u.registration.T_target_source * T_total_.inverse();

  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : reference_.points) centroid += p.cast<double>();
  centroid /= static_cast<double>(reference_.points.size());
  u.step_m = (u.T_step * centroid - centroid).norm();
  u.step_deg = Eigen::AngleAxisd(u.T_step.linear()).angle() * 57.29577951308232;

  if (!u.registration.converged) {
    u.registration_failed = true;
    u.status = u.registration.status.empty() ? "not converged" : u.registration.status;
  } else if (u.step_m > settings_.max_step_m || u.step_deg > settings_.max_step_rotation_deg) {
    u.jump_rejected = true;
    std::ostringstream msg;
    msg << "jump rejected: " << u.step_m * 1000.0 << " mm, " << u.step_deg << " deg";
    u.status = msg.str();
  } else {
    // Eqs. (21)-(23): chain and move the preset path.
    T_total_ = u.T_step * T_total_;  // (chain = false: = the registration's T_{m,0})
    // Back onto SO(3): a step computed as X * T_total^-1 (the rigid oracle's, an inverse taken
    // as a transpose) doubles R's departure from orthonormal every frame; over a session's
    // thousands of frames that grew from 1e-16 past the guards' 1e-4 within 40 frames.
    T_total_.linear() = Eigen::Quaterniond(T_total_.linear()).normalized().toRotationMatrix();
    last_step_ = u.T_step;
    const LocalMotion* local = settings_.local_motion ? local_motion_of(backend_) : nullptr;
    if (local == nullptr) {
      path_ = transform_path(preset_, T_total_);
    } else {  // the local motion maps the registration's source frame onto the new one
      path_ = move_path(settings_.chain ? path_ : preset_, *local);
    }
    reference_ = back;
    u.moved = true;
    u.status = "ok";
    if (settings_.path_check) {  // the robot's own check: inside the timed update
      u.check = check_path(path_, back, settings_.check);
      u.path_checked = true;
      u.path_flagged = u.check.flagged;
    }
  }
  u.T_total = T_total_;
  return u;
}

}  // namespace bathbench
