// `regional`: a non-rigid-aware variant (issue 8). fast_track gives the global rigid estimate;
// the source is then split at its centroid into four regions by the camera's rows and columns
// (upper/lower x left/right, as the paper's Section 2.4 divides the back), each region is refined
// by point-to-plane Gauss-Newton from the global estimate with a prior that holds it near that
// estimate, and move() blends the four transforms with smoothstep weights across the boundaries.
// align() returns the global rigid T, so the rigid metrics see what fast_track sees.
#include "algorithms/registration/regional.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "algorithms/registration/fast_track_icp.hpp"
#include "algorithms/registration/registry.hpp"
#include "algorithms/registration/stopwatch.hpp"

namespace bathbench {

std::unique_ptr<Backend> make_fast_track_backend();

namespace {

struct RegionalSettings {
  double source_voxel_m = 0.006;  ///< [m] source voxel edge of the regional refinement
  VoxelPlaneMapSettings map{0.010, 2, 6, 0.3};  ///< 10/20 mm plane cells of the target
  PlaneIcpSettings icp;
  /// [m] half-width of the blend across a region boundary; a region is refined on its own
  /// points and on those within this distance beyond its boundaries.
  double blend_m = 0.05;
  int min_region_points = 150;      ///< a region with fewer points keeps the global transform
  double min_region_overlap = 0.5;  ///< a region fit with fewer inliers keeps the global one
  double inlier_m = 0.003;          ///< [m] inlier distance of that check
};

double smoothstep(double x) {  // 0 below -1, 1 above 1, C1 in between
  const double t = std::clamp(0.5 * (x + 1.0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

class RegionalBackend final : public Backend, public LocalMotion {
 public:
  RegionalBackend() : global_(make_fast_track_backend()) {
    // Each call alone, as before fast_track had its keyframe model (issue 15): regional's
    // global estimate stays the frame-to-frame one it was measured with.
    global_->settings().set("model", "false");
    s_.icp.prior_weight = 0.01;  // measured: 0.1 holds the quadrants too close to the global fit
    table_.add("source_voxel_m", &s_.source_voxel_m, "m", {1e-3, 1.0},
               "source voxel edge of the regions");
    table_.add("cell_m", &s_.map.cell_m, "m", {1e-3, 1.0},
               "finest target plane cell of the regions");
    table_.add("levels", &s_.map.levels, "", {1, 8}, "plane levels of the regional refinement");
    table_.add("prior_weight", &s_.icp.prior_weight, "", {0.0, 1e6},
               "stiffness holding each region near the global estimate, per unit of data weight");
    table_.add("prior_length_m", &s_.icp.prior_length_m, "m", {1e-3, 5.0},
               "lever arm that turns the rotation prior into metres");
    table_.add("blend_m", &s_.blend_m, "m", {1e-3, 1.0},
               "half-width of the smooth blend across region boundaries (and region overlap)");
    table_.add("min_region_points", &s_.min_region_points, "", {6, 10000000},
               "a region with fewer source voxels keeps the global transform");
    table_.add("min_region_overlap", &s_.min_region_overlap, "", {0.0, 1.0},
               "a region fit with a smaller inlier share keeps the global transform");
    table_.add("inlier_m", &s_.inlier_m, "m", {1e-5, 1.0}, "inlier distance of the region check");
  }
  std::string name() const override { return "regional"; }
  std::string label() const override { return "Regional (ours, non-rigid)"; }
  std::string description() const override {
    return "fast_track for the global rigid T (returned by align), then one rigid transform per "
           "back quadrant (camera rows/columns split at the centroid) refined with a prior "
           "toward the global one and blended smoothly; move(p) of regional.hpp applies that "
           "local motion. The global stage runs with fast_track's defaults.";
  }
  SettingsTable& settings() override { return table_; }

  Eigen::Vector3d move(const Eigen::Vector3d& p) const override {
    const Eigen::Vector3d d = p - centre_;
    const double lower = smoothstep(d.y() / s_.blend_m);  // camera y points down
    const double right = smoothstep(d.x() / s_.blend_m);
    const std::array<double, 4> w = {(1 - lower) * (1 - right), (1 - lower) * right,
                                     lower * (1 - right), lower * right};
    Eigen::Vector3d out = Eigen::Vector3d::Zero();
    for (int k = 0; k < 4; ++k) out += w[k] * (regions_[k] * p);
    return out;
  }

  RegistrationResult align_impl(const Cloud& source, const Cloud& target,
                                const Eigen::Isometry3d& T_guess) override {
    if (!(s_.blend_m > 0.0)) throw std::invalid_argument("regional: blend_m must be > 0");
    regions_.fill(Eigen::Isometry3d::Identity());
    Stopwatch total;
    RegistrationResult result = global_->align(source, target, T_guess);
    Stopwatch watch;
    regions_.fill(result.T_target_source);
    if (!result.converged) {
      result.stages.total_s = total.seconds();
      return result;
    }
    Points src_all;
    for (const auto& p : source.points) {
      if (p.allFinite()) src_all.push_back(p);
    }
    Points tgt;
    for (const auto& p : target.points) {
      if (p.allFinite()) tgt.push_back(p);
    }
    const Points src = voxel_centroids(src_all, s_.source_voxel_m);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const auto& p : src) sum += p.cast<double>();
    centre_ = sum / static_cast<double>(src.size());
    const VoxelPlaneMap map(tgt, target.sensor_origin, s_.map);
    std::array<Points, 4> parts;
    for (const auto& p : src) {
      const Eigen::Vector3d d = p.cast<double>() - centre_;
      for (int k = 0; k < 4; ++k) {
        const double sy = (k & 2) ? d.y() : -d.y();  // distance inside region k's rows...
        const double sx = (k & 1) ? d.x() : -d.x();  // ...and columns (negative beyond them)
        if (sy > -s_.blend_m && sx > -s_.blend_m) parts[k].push_back(p);
      }
    }
    for (int k = 0; k < 4; ++k) {
      if (parts[k].size() < static_cast<std::size_t>(s_.min_region_points)) continue;
      const auto fit =
          plane_icp(parts[k], map, map.levels() - 1, 0, result.T_target_source, s_.icp);
      const PlaneFit check = evaluate_fit(parts[k], map, 0, fit.T_target_source, s_.inlier_m);
      if (check.overlap >= s_.min_region_overlap) regions_[k] = fit.T_target_source;
    }
    result.stages.fine_s += watch.lap();
    result.stages.total_s = total.seconds();
    return result;
  }

 private:
  std::unique_ptr<Backend> global_;
  RegionalSettings s_;
  SettingsTable table_;
  Eigen::Vector3d centre_ = Eigen::Vector3d::Zero();
  std::array<Eigen::Isometry3d, 4> regions_ = {
      Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity(),
      Eigen::Isometry3d::Identity()};
};

}  // namespace

std::unique_ptr<Backend> make_regional_backend() {
  return std::make_unique<RegionalBackend>();
}

}  // namespace bathbench
