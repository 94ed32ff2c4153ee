#pragma once
// fast_track's model of a sequence (issue 15 item 2): a keyframe's plane map and the poses,
// relative to that keyframe, of the last clouds it was given as targets. The Backend interface
// hands a tracker only (source, target, guess), so a call continues a sequence when its source
// is, point for point, a cloud the model remembers (the track protocol's frame k-1, the
// session's last accepted back): the new frame is then registered onto the keyframe, not onto
// the previous frame, and the error does not add up frame after frame (the chain of Eqs. 20-23
// without the drift). Any other source starts afresh, so a pair, a repeat or a new sequence
// sees no state from an earlier call.
#include <Eigen/Geometry>
#include <cstddef>
#include <deque>
#include <memory>

#include "algorithms/cloud.hpp"
#include "algorithms/registration/fast_track_map.hpp"

namespace bathbench {

class TrackModel {
 public:
  /// T_cloud_keyframe of a cloud remembered (same points, same sensor origin), or nullptr.
  const Eigen::Isometry3d* pose_of(const Cloud& cloud) const;
  /// Remembers `cloud` (a copy of its points) with its pose; the oldest beyond `capacity` go.
  void remember(const Cloud& cloud, const Eigen::Isometry3d& T_cloud_keyframe);
  /// Forgets everything and takes `map` (of the cloud whose pose is the identity) as keyframe.
  void restart(std::unique_ptr<VoxelPlaneMap> map);
  /// A new keyframe whose pose was T_new_old: every remembered pose is re-expressed against it.
  void rekey(std::unique_ptr<VoxelPlaneMap> map, const Eigen::Isometry3d& T_new_old);
  void clear();
  const VoxelPlaneMap* keyframe() const { return keyframe_.get(); }
  int keyframes_made() const { return keyframes_made_; }

  std::size_t capacity = 8;  ///< clouds remembered: the session's reference may be a few back

 private:
  struct Entry {
    Points points;
    Eigen::Vector3f origin;
    Eigen::Isometry3d T_cloud_keyframe;
  };
  std::unique_ptr<VoxelPlaneMap> keyframe_;
  std::deque<Entry> entries_;  // newest first
  int keyframes_made_ = 0;
};

}  // namespace bathbench
