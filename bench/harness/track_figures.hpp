#pragma once
// The track protocol's error maps (issue 19) for a backend with a local motion: the tracked
// back at the last frame, coloured by each point's error along the true skin normal and along
// the skin, for the rigid floor (the best rigid transform of frame 0 onto the last frame: where
// rigid_oracle's chain lands), the backend's rigid summary T and its local motion, side by side
// on one colour scale. The values are error_split.hpp's, the ones the records' RMSE come from.
// Written under DIR/images/ with its sidecar.
#include <Eigen/Geometry>
#include <string>

#include "bench/harness/metrics.hpp"
#include "reports/html/figures.hpp"

namespace bathbench::harness {

struct TrackErrorMaps {
  const Correspondences& truth;  ///< frame 0 onto the last frame (with normals)
  const Vectors& tracked;        ///< the truth's s_k moved through every step's local motion
  Eigen::Isometry3d T_last_0;    ///< the chained rigid summary
  bool with_floor = true;        ///< draw the rigid floor's column (rigid_oracle is in the run)
};

/// Nothing is written (an empty kind) without normals or when the sizes differ.
report::FigureInfo write_track_error_maps(const std::string& out_dir, const TrackErrorMaps& maps,
                                          const Eigen::Isometry3d& T_chair_camera,
                                          const report::FigureLabel& label);

}  // namespace bathbench::harness
