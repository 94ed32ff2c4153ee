#pragma once
// The paper's figures, drawn from plain points (metres, one data frame, the camera frame unless
// FigureStyle says otherwise). Each call writes PNG_PATH and, beside it, PNG_PATH with ".json"
// for ".png": a sidecar (format bathbench.figure/1) with the title, the caption that says what
// every colour means, and the labels, which write_report_html() collects from DIR/images/.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "reports/render/camera.hpp"

namespace bathbench::report {

using Points = std::vector<Eigen::Vector3f>;

/// Who and what a figure shows; used in titles, captions, ordering and file names.
struct FigureLabel {
  std::string posture;  ///< e.g. "tilt"
  std::string subject;  ///< e.g. "s1"
  std::string backend;  ///< backend name or variant, e.g. "paper"
  std::string note;     ///< optional extra words for the caption (e.g. "frame 0 → 29")
};

struct FigureStyle {
  render::DataFrame frame = render::DataFrame::camera;  ///< frame of every point passed in
  int width_px = 0;   ///< [px] 0: from the height (1.5 × for two views) plus the scale bar
  int height_px = 0;  ///< [px] 0: 540 for two views, 640 for one (>= 800 px wide either way)
  float point_size_px = 2.0f;        ///< [px] flat points (shaded = false) and markers
  int max_points_per_layer = 30000;  ///< more are thinned to every k-th point (0: draw all)
  /// Clouds as lit discs (PCA normals, radius 0.9 × the sample spacing; value colours unlit)
  /// instead of flat squares.
  bool shaded = true;
};

/// Per-point error colours: [min_mm, max_mm]; larger values get the top colour. max <= min:
/// chosen from the figure's own values (0 to the 95th percentile, rounded up to a nice step).
struct ErrorRange {
  float min_mm = 0.0f, max_mm = 0.0f;
};

/// What was written, as the sidecar holds it.
struct FigureInfo {
  std::string kind;  ///< pair | back | regions | path | error | error_maps
  std::string png_path;
  std::string title;
  std::string caption;
};

/// DIR/images/<kind>_<posture>_<subject>_<backend>.png with empty parts left out: the name the
/// harness should use so that shards and merges do not collide.
std::string figure_path(const std::string& out_dir, const std::string& kind,
                        const FigureLabel& label);

/// Figure 10 analogue, as panels that do not overlap, all framed alike: the target (after motion)
/// red, the source moved by T_target_source blue, and that aligned source coloured by each
/// point's distance to the nearest target point (residual_range, default as ErrorRange says)
/// with a colour bar in mm. The two first panels use the back view; the residual panel `view`
/// (back_and_side: back and side).
FigureInfo write_pair_figure(const std::string& png_path, const Points& source,
                             const Points& target, const Eigen::Isometry3d& T_target_source,
                             render::View view = render::View::back_and_side,
                             const FigureLabel& label = {}, const FigureStyle& style = {},
                             const ErrorRange& residual_range = {});

/// Distance from every point of the source moved by T to the nearest target point [mm], capped
/// at kResidualCapMm (a failed alignment must not cost a full search).
constexpr float kResidualCapMm = 50.0f;
std::vector<float> alignment_residuals_mm(const Points& source, const Points& target,
                                          const Eigen::Isometry3d& T_target_source);

/// The automatic top of an error scale: the 95th percentile (nearest rank) of the values, rounded
/// up to a nice step (1, 2, 2.5, 5 × 10^k); at least 0.01.
float error_scale_top_mm(const std::vector<float>& values_mm);

/// Figure 9 analogue: the preprocessed body black, the recognised back blue. With
/// `ground_truth`, the caption says the blue is the generator's back label instead.
FigureInfo write_back_figure(const std::string& png_path, const Points& body, const Points& back,
                             render::View view = render::View::back, const FigureLabel& label = {},
                             const FigureStyle& style = {}, bool ground_truth = false);

/// Figure 5 analogue. Left and right are the person's (the image's, in the back view).
struct RegionFigureInput {
  Points upper_left, upper_right, lower_left, lower_right;  ///< back points of each region
  Points spine_line;  ///< polyline along x_centre (Eq. 14), e.g. hip to shoulder height
  Points waist_line;  ///< optional polyline at y_w
  Points key_points;  ///< optional: hip and shoulder points (Section 3.1)
  Points other;       ///< optional: body points outside the back
};
/// The pipeline's region division as figure input, in the chair frame (Y up): quadrant per point
/// as algorithms/pipeline/regions.hpp numbers it (bit 0 right, bit 1 lower, −1 not back). The
/// spine line runs at x_centre from y_hip to y_shoulder and the waist line at y_waist across the
/// back, each laid on the skin (the depth of the nearest back points); so are the key points
/// given as (x, y), e.g. the hip and shoulder points of Section 3.1.
RegionFigureInput regions_from_quadrants(const Points& points_chair,
                                         const std::vector<std::int8_t>& quadrant, double x_centre,
                                         double y_waist, double y_hip, double y_shoulder,
                                         const std::vector<Eigen::Vector2f>& key_points_xy = {});

FigureInfo write_regions_figure(const std::string& png_path, const RegionFigureInput& regions,
                                render::View view = render::View::back,
                                const FigureLabel& label = {}, const FigureStyle& style = {});

/// Figure 13 analogue: the preset path black, the dynamic (moved) path red, over the back grey.
FigureInfo write_path_figure(const std::string& png_path, const Points& back,
                             const Points& preset_path, const Points& dynamic_path,
                             render::View view = render::View::back_and_side,
                             const FigureLabel& label = {}, const FigureStyle& style = {});

/// A session keyframe (issue 14): the true path black, the path in use at that time red, over
/// the true back grey.
FigureInfo write_true_path_figure(const std::string& png_path, const Points& back,
                                  const Points& true_path, const Points& used_path,
                                  render::View view = render::View::back_and_side,
                                  const FigureLabel& label = {}, const FigureStyle& style = {});

/// Per-point error on the back, viridis from the range's min (dark blue) to its max (yellow,
/// also for larger errors), with a colour bar labelled in mm.
FigureInfo write_error_figure(const std::string& png_path, const Points& points,
                              const std::vector<float>& errors_mm,
                              render::View view = render::View::back, const FigureLabel& label = {},
                              const FigureStyle& style = {}, const ErrorRange& range = {});

/// One estimate's column of an error-map figure (issue 19): each point's error along the true
/// skin normal and along the skin [mm], one value per point of the figure.
struct ErrorMapColumn {
  std::string name;  ///< what the estimate is, for the caption, e.g. "rigid floor"
  std::vector<double> normal_mm, tangential_mm;
};

/// Per-point error maps side by side (issue 19): one column per estimate, the top row coloured by
/// |normal error|, the bottom row by |tangential error|, every panel over the same `points` (e.g.
/// the true positions s*_k) in the back view and framed alike, viridis on one scale for all
/// panels (`range`, or 0 to the largest of the panels' 95th percentiles, rounded up) with its
/// bar in mm. The caption and the sidecar give each panel's RMS over all its values; the
/// sidecar also over the lower, middle and upper third of the points' height in the view.
FigureInfo write_error_maps_figure(const std::string& png_path, const Points& points,
                                   const std::vector<ErrorMapColumn>& columns,
                                   const FigureLabel& label = {}, const FigureStyle& style = {},
                                   const ErrorRange& range = {});

}  // namespace bathbench::report
