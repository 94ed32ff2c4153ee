#pragma once
// The robot in the view (issue 17 item 3): the brush head on the back and a simplified arm back
// to the robot's base, as triangles of label kLabelOccluder, in the chair frame C [m]. The brush
// follows its own bow pattern over the back (below), not the pipeline's planned path: the
// generator does not run the pipeline, and the pattern only has to cover the back over time.
#include <vector>

#include "datasets/sequence/bath_scene.hpp"
#include "datasets/synthetic/body.hpp"

namespace bathbench {

/// The label of the robot's pixels (datasets/FORMAT.md), after those of point_table.hpp: not the
/// back, so every consumer that selects kLabelBack leaves it out.
constexpr int32_t kLabelOccluder = 4;

struct OccluderSettings {
  bool enabled = false;              ///< off: the frames are exactly those without a robot
  double brush_diameter_m = 0.075;   ///< [m] the brush head, a short cylinder (Section 4)
  double brush_thickness_m = 0.040;  ///< [m] along the chair's Z axis
  double gap_m = 0.005;              ///< [m] from the highest skin point under the brush
  double wrist_length_m = 0.10;      ///< [m] straight back from the brush toward the camera
  double arm_diameter_m = 0.08;      ///< [m] wrist and upper link
  /// [m] chair frame: the robot's fixed base, beside the chair and behind the back.
  Eigen::Vector3d base_m = Eigen::Vector3d(0.45, 0.35, 0.45);
  double period_s = 4.0;  ///< [s] one pass shoulder -> lumbar -> shoulder
  int strokes = 3;        ///< side-to-side strokes per pass (the bow's zig-zag)
};

/// Where the brush may go: the back's extent in X and Y at the start posture [m].
struct BackExtent {
  Eigen::Vector2d lo = Eigen::Vector2d::Zero(), hi = Eigen::Vector2d::Zero();
};
BackExtent back_extent(const BodySurface& body);

/// The brush centre in X, Y at time t: it starts at the top of the back (shoulder height) in
/// the middle, goes down to the bottom (lumbar) and up again in one period, sweeping side to side
/// `strokes` times, kept one brush radius inside the extent.
Eigen::Vector2d brush_xy(const OccluderSettings& settings, const BackExtent& extent, double t_s);

/// The brush (a capped cylinder with its axis along C's Z, its skin-side face `gap` above the
/// highest back vertex of `body` under it), the wrist along +Z from the brush, and one link from
/// the wrist to the base. `body` is the posed surface in C at this frame. The triangle count is
/// the same at every t.
SceneMesh make_occluder(const OccluderSettings& settings, const BackExtent& extent,
                        const BodySurface& body, double t_s);

}  // namespace bathbench
