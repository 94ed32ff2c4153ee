#pragma once
// The scene pipeline's settings by name (`--pipeline key=value` on the command line, a suite's
// "pipeline" object), e.g. "preprocess.outlier_alpha", "segmentation.lateral_share",
// "path.stroke_spacing_m", "dynamic.max_step_m", "frame_step". Unknown names are an error.
#include "algorithms/pipeline/scene_pipeline.hpp"
#include "algorithms/registration/settings.hpp"

namespace bathbench {

/// A table whose entries write into `settings` (which must outlive it).
SettingsTable pipeline_settings_table(ScenePipelineSettings& settings);

}  // namespace bathbench
