#include "bench/harness/scene_figures.hpp"

#include "reports/html/viewer.hpp"

namespace bathbench::harness {
namespace {

report::Points to_chair(const std::vector<PathPoint>& path, const Eigen::Isometry3d& T) {
  report::Points out;
  out.reserve(path.size());
  for (const PathPoint& p : path) out.push_back((T * p.position).cast<float>());
  return out;
}

}  // namespace

std::vector<report::FigureInfo> write_scene_figures(const std::string& out_dir, const SceneRun& run,
                                                    const Eigen::Isometry3d& T_chair_camera,
                                                    const report::FigureLabel& label) {
  std::vector<report::FigureInfo> written;
  const SceneSnapshot& s = run.snapshot;
  if (!run.preset.ok || s.back0.empty() || run.frames.empty()) return written;
  report::FigureStyle chair;
  chair.frame = render::DataFrame::chair;

  // Figure 9: what the pipeline recognised as the back (not the generator's labels).
  written.push_back(report::write_back_figure(report::figure_path(out_dir, "scene_back", label),
                                              s.body0, s.back0, render::View::back, label, chair));

  // Figure 5: regions of frame 0 with the landmarks of Section 3.1.
  const BackLandmarks& m = run.frames.front().landmarks;
  std::vector<Eigen::Vector2f> key_points;
  for (const Eigen::Vector2d& k : {m.hip_left, m.hip_right, m.shoulder_left, m.shoulder_right}) {
    key_points.push_back(k.cast<float>());
  }
  const report::RegionFigureInput regions = report::regions_from_quadrants(
      s.back0, s.quadrant0, m.x_centre, m.y_waist, m.y_hip, m.y_shoulder, key_points);
  written.push_back(report::write_regions_figure(report::figure_path(out_dir, "regions", label),
                                                 regions, render::View::back, label, chair));

  // Figure 13: the preset path (frame 0) and where the dynamic path put it on the last frame.
  report::FigureLabel last = label;
  last.note = "frame " + std::to_string(run.frames.front().index) + " → " +
              std::to_string(run.frames.back().index);
  written.push_back(
      report::write_path_figure(report::figure_path(out_dir, "path", label), s.back_last,
                                to_chair(run.frames.front().path_camera, T_chair_camera),
                                to_chair(run.frames.back().path_camera, T_chair_camera),
                                render::View::back_and_side, last, chair));

  // The 3D view of the same: the last visited frame's back with both paths.
  report::ViewerScene v;
  v.title = "Bathing path: " + label.posture + " · " + label.subject + " · " + label.backend;
  v.caption = "Grey: the back recognised on frame " + std::to_string(run.frames.back().index) +
              ". Black: the preset path (frame " + std::to_string(run.frames.front().index) +
              "). Red: the dynamic path on that last frame. Chair frame.";
  v.frame = render::DataFrame::chair;
  v.clouds.push_back({"back (last frame)", {150, 150, 150}, s.back_last});
  v.lines.push_back(
      {"preset path", {0, 0, 0}, to_chair(run.frames.front().path_camera, T_chair_camera)});
  v.lines.push_back(
      {"dynamic path", {220, 30, 30}, to_chair(run.frames.back().path_camera, T_chair_camera)});
  report::write_viewer_scene(report::viewer_path(out_dir, "path", label), v);
  return written;
}

}  // namespace bathbench::harness
