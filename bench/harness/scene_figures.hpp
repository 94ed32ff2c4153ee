#pragma once
// The scene protocol's figures (issue 6): a Figure 9 analogue (the preprocessed body black, the
// recognised back blue), a Figure 5 analogue (the four regions, spine and waist lines, hip and
// shoulder points) on the first frame, and a Figure 13 analogue (preset path black, dynamic path
// red, over the last frame's back), all in the chair frame C. Written by `run` (scene protocol)
// and `plan` under DIR/images/ with their sidecars.
#include <string>
#include <vector>

#include "algorithms/pipeline/scene_pipeline.hpp"
#include "reports/html/figures.hpp"

namespace bathbench::harness {

/// Nothing is drawn for a run without a preset path (run.preset.ok false).
std::vector<report::FigureInfo> write_scene_figures(const std::string& out_dir, const SceneRun& run,
                                                    const Eigen::Isometry3d& T_chair_camera,
                                                    const report::FigureLabel& label);

}  // namespace bathbench::harness
