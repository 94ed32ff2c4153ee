#include "algorithms/pipeline/pipeline_settings.hpp"

namespace bathbench {

SettingsTable pipeline_settings_table(ScenePipelineSettings& s) {
  SettingsTable t;
  PreprocessSettings& p = s.preprocess;
  t.add("preprocess.x_min_m", &p.x_min_m, "m", {-10.0, 10.0},
        "Eq. (1) pass-through, chair frame: x > x1");
  t.add("preprocess.x_max_m", &p.x_max_m, "m", {-10.0, 10.0}, "Eq. (1): x < x2");
  t.add("preprocess.z_min_m", &p.z_min_m, "m", {-10.0, 10.0}, "Eq. (1): z > z1");
  t.add("preprocess.z_max_m", &p.z_max_m, "m", {-10.0, 10.0}, "Eq. (1): z < z2");
  t.add("preprocess.outlier_removal", &p.outlier_removal, "Eq. (2) statistical filter on/off");
  t.add("preprocess.outlier_k", &p.outlier_k, "", {1, 1000}, "Eq. (2): neighbours per point");
  t.add("preprocess.outlier_alpha", &p.outlier_alpha, "", {0.0, 100.0},
        "Eq. (2): standard deviations");
  t.add("preprocess.outlier_two_sided", &p.outlier_two_sided, "Eq. (2): also drop d < mu - a s");
  t.add("preprocess.outlier_window_px", &p.outlier_window_px, "", {1, 50},
        "organized k-NN window half-size");
  t.add("preprocess.outlier_min_neighbors", &p.outlier_min_neighbors, "", {1, 1000},
        "Eq. (2): fewer neighbours found than this: an outlier");
  t.add("preprocess.outlier_radius_m", &p.outlier_radius_m, "m", {1e-4, 1.0},
        "unorganized clouds: k-NN search radius");
  // preprocess.y_min_m / y_max_m are not here: their default is "no bound" (infinite), which a
  // range of finite numbers cannot hold; they are not in the paper.
  t.add("preprocess.seat_removal", &p.seat_removal, "delete what the empty-chair capture has");
  t.add("preprocess.seat_removal_first", &p.seat_removal_first,
        "seat removal before Eq. (2) (false: the paper's order)");
  t.add("preprocess.background_tolerance_m", &p.background_tolerance_m, "m", {0.0, 1.0},
        "seat removal depth margin");
  SegmentationSettings& g = s.segmentation;
  t.add("segmentation.seat_level_m", &g.seat_level_m, "m", {-2.0, 2.0},
        "body points below this (legs) do not set y_hip");
  t.add("segmentation.hip_percentile", &g.hip_percentile, "", {0.0, 1.0},
        "y_hip = this quantile of the body's y (a robust minimum)");
  t.add("segmentation.hip_offset_m", &g.hip_offset_m, "m", {-1.0, 1.0}, "added to that quantile");
  t.add("segmentation.min_torso_height_m", &g.min_torso_height_m, "m", {0.0, 2.0},
        "the shoulder line is at least this above y_hip");
  t.add("segmentation.centre_reach_m", &g.centre_reach_m, "m", {0.0, 2.0},
        "the torso component's mean x is this near the centre");
  t.add("segmentation.profile_bin_m", &g.profile_bin_m, "m", {1e-4, 0.5},
        "x bins of a slice's depth profile");
  t.add("segmentation.hip_band_m", &g.hip_band_m, "m", {1e-3, 2.0}, "hip points: band above y_hip");
  t.add("segmentation.slice_m", &g.slice_m, "m", {1e-3, 0.5}, "horizontal slice height");
  t.add("segmentation.gap_m", &g.gap_m, "m", {1e-3, 1.0},
        "(x, z) cell: parts further apart are separate");
  t.add("segmentation.neck_ratio", &g.neck_ratio, "", {0.0, 1.0},
        "neck: width < ratio * waist width");
  t.add("segmentation.shoulder_ratio", &g.shoulder_ratio, "", {0.0, 1.0},
        "shoulder line width ratio");
  t.add("segmentation.waist_low_m", &g.waist_low_m, "m", {0.0, 2.0},
        "waist band start above y_hip");
  t.add("segmentation.waist_high_m", &g.waist_high_m, "m", {0.0, 2.0},
        "waist band end above y_hip");
  t.add("segmentation.hull_inset_m", &g.hull_inset_m, "m", {0.0, 1.0}, "hull shrunk sideways");
  t.add("segmentation.valley_rise_m", &g.valley_rise_m, "m", {0.0, 1.0},
        "arm cut: rise past the valley");
  t.add("segmentation.flank_drop_m", &g.flank_drop_m, "m", {0.0, 1.0},
        "arm cut: valley below the peak");
  t.add("segmentation.back_start_above_hip_m", &g.back_start_above_hip_m, "m", {0.0, 2.0},
        "back starts this far above y_hip (0: the paper's region)");
  t.add("segmentation.min_facing", &g.min_facing, "", {0.0, 1.0},
        "back points' profile n_z >= this (0: off)");
  t.add("segmentation.lateral_share", &g.lateral_share, "", {0.0, 1.0},
        "share of the torso half-width kept (1: the paper's hull alone)");
  PathSettings& h = s.path;
  t.add_choice(
      "path.pattern", {"right-left", "up-down", "bow"},
      [&h] { return path_pattern_name(h.pattern); },
      [&h](const std::string& v) { h.pattern = parse_path_pattern(v); },
      "Section 3.2 stroke pattern");
  t.add_choice(
      "path.region", region_names(), [&h] { return region_name(h.region); },
      [&h](const std::string& v) { h.region = parse_region(v); },
      "Section 3.1 region the path covers");
  t.add("path.min_slice_points", &h.min_slice_points, "", {1, 1000000},
        "fewer points in a slab: the stroke is skipped");
  t.add("path.zeta_m", &h.zeta_m, "m", {1e-4, 1.0}, "distance between the planes F1 and F2");
  t.add("path.stroke_spacing_m", &h.stroke_spacing_m, "m", {1e-3, 1.0},
        "between neighbouring strokes");
  t.add("path.point_step_m", &h.point_step_m, "m", {1e-4, 1.0},
        "between path points along a stroke");
  t.add("path.edge_margin_m", &h.edge_margin_m, "m", {0.0, 1.0},
        "brush centre inside the region's edge");
  t.add("path.degree", &h.degree, "", {1, 12}, "Eq. (15) polynomial degree");
  t.add("path.brush_speed_m_s", &h.brush_speed_m_s, "m/s", {1e-3, 10.0},
        "brush speed for the time stamps");
  t.add("path.normal_radius_m", &h.normal_radius_m, "m", {1e-3, 1.0}, "skin normal neighbourhood");
  DynamicPathSettings& d = s.dynamic;
  t.add("dynamic.max_step_m", &d.max_step_m, "m", {0.0, 10.0}, "largest accepted move per step");
  t.add("dynamic.max_step_rotation_deg", &d.max_step_rotation_deg, "deg", {0.0, 180.0},
        "largest accepted rotation per step");
  t.add("dynamic.warm_start", &d.warm_start, "guess = the last accepted step");
  t.add("dynamic.chain", &d.chain, "register onto the last frame (paper) or onto frame 0 (false)");
  t.add("dynamic.local_motion", &d.local_motion,
        "backends with a local motion (regional) move path points by it, not rigidly");
  PathCheckSettings& k = d.check;
  t.add("dynamic.path_check", &d.path_check,
        "flag a frame whose moved path is off the observed back along the normal");
  t.add("dynamic.check.normal_tolerance_m", &k.normal_tolerance_m, "m", {1e-4, 1.0},
        "path check: the brush's normal tolerance");
  t.add("dynamic.check.noise_margin_m", &k.noise_margin_m, "m", {0.0, 1.0},
        "path check: taken off the tolerance for the plane fit's noise");
  t.add("dynamic.check.radius_m", &k.radius_m, "m", {1e-4, 1.0},
        "path check: plane fit cylinder radius");
  t.add("dynamic.check.reach_m", &k.reach_m, "m", {1e-4, 1.0},
        "path check: skin looked for this far along the normal");
  t.add("dynamic.check.min_points", &k.min_points, "", {3, 100000},
        "path check: fewer points in the cylinder is no skin");
  t.add("dynamic.check.max_no_skin_share", &k.max_no_skin_share, "", {0.0, 1.0},
        "path check: flag when more of the path has no skin under it");
  t.add("error.normal_tolerance_m", &s.error.normal_tolerance_m, "m", {1e-4, 1.0},
        "bristle length");
  t.add("error.tangential_tolerance_m", &s.error.tangential_tolerance_m, "m", {1e-4, 1.0},
        "brush radius");
  t.add("frame_step", &s.frame_step, "", {1, 1000000}, "use every n-th frame (the last always)");
  t.add("max_frames", &s.max_frames, "", {0, 10000000}, "0: all frames");
  t.add("anchor_max_distance_m", &s.anchor_max_distance_m, "m", {0.0, 10.0},
        "path points further from mesh 0 are not scored");
  return t;
}

}  // namespace bathbench
