#include "bench/harness/track_figures.hpp"

#include "bench/harness/error_split.hpp"

namespace bathbench::harness {
namespace {

report::ErrorMapColumn column(const std::string& name, const Correspondences& truth,
                              const Vectors& moved) {
  ErrorSplit split = split_errors(truth, moved);
  return {name, std::move(split.normal_mm), std::move(split.tangential_mm)};
}

Vectors moved_by(const Vectors& points, const Eigen::Isometry3d& T) {
  Vectors out;
  out.reserve(points.size());
  for (const Eigen::Vector3d& p : points) out.push_back(T * p);
  return out;
}

}  // namespace

report::FigureInfo write_track_error_maps(const std::string& out_dir, const TrackErrorMaps& maps,
                                          const Eigen::Isometry3d& T_chair_camera,
                                          const report::FigureLabel& label) {
  const Correspondences& truth = maps.truth;
  if (truth.size() < 3 || truth.normal.size() != truth.size() ||
      maps.tracked.size() != truth.size()) {
    return {};
  }
  std::vector<report::ErrorMapColumn> columns;
  if (maps.with_floor) {
    const Eigen::Isometry3d T_best = best_rigid_transform(truth.source, truth.target);
    columns.push_back(column("rigid floor (best rigid transform from ground truth, rigid_oracle)",
                             truth, moved_by(truth.source, T_best)));
  }
  columns.push_back(
      column(label.backend + "'s rigid summary T", truth, moved_by(truth.source, maps.T_last_0)));
  columns.push_back(column(label.backend + "'s local motion", truth, maps.tracked));
  report::Points at;  // the true positions s*_k, in the chair frame
  at.reserve(truth.size());
  for (const Eigen::Vector3d& p : truth.target) at.push_back((T_chair_camera * p).cast<float>());
  report::FigureStyle chair;
  chair.frame = render::DataFrame::chair;
  return report::write_error_maps_figure(report::figure_path(out_dir, "error_maps", label), at,
                                         columns, label, chair);
}

}  // namespace bathbench::harness
