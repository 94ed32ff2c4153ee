#pragma once
// The report step of `bathbench run` and `merge`: figures for the runs of a results.json, then
// report.html. Frames are not in results.json, so the caller (the harness, which can regenerate
// a record's sequence) hands them over through a callback; this file decides which records get
// figures, names the files, and draws them.
#include <Eigen/Geometry>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "reports/html/figures.hpp"
#include "reports/html/report_html.hpp"

namespace bathbench::report {

/// The clouds of one pair-protocol record, camera frame, metres.
struct PairFrames {
  Points source, target;  ///< the registration's inputs (source frame i, target frame j)
  /// Optional ground truth (same size): s_k on frame i and s*_k, where that surface point went in
  /// frame j. Empty: no error map.
  Points truth_source, truth_target;
  /// Optional: the body in the source frame (labels back and other body, above the seat: the
  /// figure is framed on everything it is given). With it, each posture and subject also gets a
  /// Figure 9 analogue of the ground-truth labels: body black, source (the labelled back) blue.
  /// The pipeline's recognised back is the scene protocol's to draw.
  Points body;
  /// Optional: draw in the chair frame (Y up), so the side view stays level when the camera is
  /// pitched. Without it the camera frame is used.
  std::optional<Eigen::Isometry3d> T_chair_camera;
};

/// Returns the frames of a record (a pair-protocol record of results["runs"]), or nullopt to skip
/// it. Called once per distinct (sequence, source_frame, target_frame); the result is reused for
/// every variant of that sequence.
using PairFramesFn = std::function<std::optional<PairFrames>(const nlohmann::json& record)>;

/// For every pair-protocol posture × subject × variant with status ok, the repeat with the median
/// runtime gets a Figure 10 analogue (target, aligned source, aligned source by residual) and,
/// with ground truth, an error map. The residual and the error colour ranges are each shared by
/// the variants of that posture and subject (so colours compare): 0 to the largest of the
/// variants' 95th percentiles, rounded up to a nice step (error_scale_top_mm()).
/// Then write_report_html(). An exception from `frames` skips that sequence's figures and is
/// named on the page; exceptions from drawing or writing propagate. Returns the figures written.
std::vector<FigureInfo> write_run_report(const std::string& out_dir, const nlohmann::json& results,
                                         const PairFramesFn& frames,
                                         const ReportOptions& options = {});

/// 16 row-major numbers (results.json) to a transform; throws std::invalid_argument otherwise.
Eigen::Isometry3d transform_from_json(const nlohmann::json& m);

}  // namespace bathbench::report
