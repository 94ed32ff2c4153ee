// `nonrigid_graph` (issue 19): a rigid backend (setting `rigid`) gives T0; an embedded
// deformation graph on the T0-moved reference back (nodes every node_spacing_m) is then fitted to
// the target by point-to-plane Gauss-Newton with an as-rigid-as-possible regulariser
// (embedded_deformation.hpp). move(p) (regional.hpp's LocalMotion) moves a source point by its
// blended node transforms; align() returns the least-squares rigid fit (Umeyama, no scale) of
// that motion over the source's voxel points, so the rigid metrics see the deformation's best
// rigid summary. No outline cue (boundary, spine groove, scapulae) is used explicitly: the
// grooves and bumps only enter through the target's plane normals.
// With `reuse_reference` a call whose source is the last call's (same size and coordinate hash)
// onto a new target reuses the graph built on that reference back (nonrigid_reference.hpp) and
// starts from its last accepted deformation: a session registering every frame onto frame 0.
#include <Eigen/Geometry>
#include <algorithm>
#include <memory>
#include <stdexcept>

#include "algorithms/registration/deformation_graph.hpp"
#include "algorithms/registration/embedded_deformation.hpp"
#include "algorithms/registration/fast_track_map.hpp"
#include "algorithms/registration/nonrigid_reference.hpp"
#include "algorithms/registration/regional.hpp"
#include "algorithms/registration/registry.hpp"
#include "algorithms/registration/stopwatch.hpp"

namespace bathbench {
namespace {

struct NonrigidGraphSettings {
  std::string rigid = "fast_track";  ///< the backend whose T the deformation refines
  /// fast_track's keyframe model (issue 15 v2) for the rigid start: a track's frames continue
  /// onto its keyframe (~2 ms a frame instead of ~8). Off by default: each call alone, as
  /// reports/nonrigid measured it (the model came after that run).
  bool rigid_model = false;
  double source_voxel_m = 0.008;  ///< [m] source voxel edge of the data term
  DeformationGraphSettings graph;
  EmbeddedDeformationSettings fit;
  /// 6/12 mm plane cells of the target: a D455 back at 0.86 m has ~18 points in a 6 mm cell;
  /// measured on the track protocol (arch and tilt s1), 15 mm cells left the tracked back's
  /// normal error at 2.5-2.8 mm, 6 mm ones at 0.5-0.7 (curvature and the sensor's depth steps
  /// inside a larger cell bias its plane). Sparser clouds need larger cells (cell_m).
  VoxelPlaneMapSettings map{0.006, 2, 6, 0.3};
  /// [m] a fit moving a source point farther than this from the rigid estimate is thrown away
  /// (the local motion falls back to T0): a back bends by millimetres to centimetres per frame.
  double max_deformation_m = 0.05;
  /// a deformation fit with a smaller share of source points on a target plane is discarded
  double min_overlap = 0.5;
  /// The same source as the last call onto a new target (a session with dynamic.chain = false):
  /// reuse its graph, skinning and solver pattern, built in the source's own frame, and start
  /// from the last accepted node transforms moved by the guess. Other calls are unchanged. On by
  /// default: on arch_5s (s1, s2, p02) onto frame 0 it was as accurate as the fresh fit (README).
  bool reuse_reference = true;
  /// On such a call, run the `rigid` backend too and start from its T (else from the guess; the
  /// rigid backend runs only when there is no accepted deformation to start from).
  bool reference_rigid = false;
  /// Gauss-Newton steps of a warm-started reference call: its start is within a frame's motion
  /// (millimetres at 30 fps) of the answer, inside the 6 mm finest cells, so no coarse step.
  int reference_iterations = 2;
  int reference_coarse_iterations = 0;  ///< ... of them on the coarse plane level
};

class NonrigidGraphBackend final : public Backend, public LocalMotion {
 public:
  NonrigidGraphBackend() {
    table_.add("rigid", &s_.rigid, {"fast_track", "o3d_p2plane", "pcl_p2plane", "icp", "paper"},
               "rigid backend (default settings) whose estimate the deformation refines");
    table_.add("rigid_model", &s_.rigid_model,
               "fast_track's keyframe model for the rigid start (a track continues onto its "
               "keyframe); false: each call alone");
    table_.add("source_voxel_m", &s_.source_voxel_m, "m", {1e-3, 1.0},
               "source voxel edge of the data term");
    table_.add("node_spacing_m", &s_.graph.node_spacing_m, "m", {0.005, 1.0},
               "voxel edge of the deformation graph's node sampling");
    table_.add("node_neighbours", &s_.graph.node_neighbours, "", {1, 32},
               "regulariser edges from each node to its nearest nodes");
    table_.add("skin_nodes", &s_.graph.skin_nodes, "", {1, DeformationGraph::kMaxSkin},
               "nearest nodes that move a point");
    table_.add("iterations", &s_.fit.iterations, "", {1, 1000},
               "Gauss-Newton steps (correspondences re-found in each)");
    table_.add("coarse_iterations", &s_.fit.coarse_iterations, "", {0, 1000},
               "the first steps on the coarsest plane level");
    table_.add("smoothness", &s_.fit.smoothness, "", {0.0, 1e6},
               "weight of the as-rigid-as-possible regulariser per unit of data weight");
    table_.add("kernel_m", &s_.fit.kernel_m, "m", {1e-5, 1.0},
               "Geman-McClure scale of the point-to-plane residuals");
    table_.add("gate_m", &s_.fit.gate_m, "m", {1e-4, 1.0},
               "a point farther than this from its target plane has no partner");
    table_.add("cell_m", &s_.map.cell_m, "m", {1e-3, 1.0}, "finest target plane cell");
    table_.add("levels", &s_.map.levels, "", {1, 8}, "target plane levels (cells double)");
    table_.add("max_deformation_m", &s_.max_deformation_m, "m", {1e-4, 1.0},
               "a fit moving a point farther than this from the rigid estimate is discarded");
    table_.add("min_overlap", &s_.min_overlap, "", {0.0, 1.0},
               "a fit with a smaller share of source points within gate_m of a plane is discarded");
    table_.add("reuse_reference", &s_.reuse_reference,
               "a call with the last call's source (size and coordinate hash) onto a new target "
               "reuses that reference's graph and starts from its last accepted deformation");
    table_.add("reference_rigid", &s_.reference_rigid,
               "such a call also runs the rigid backend for its start (else the guess moves the "
               "last accepted deformation)");
    table_.add("reference_iterations", &s_.reference_iterations, "", {1, 1000},
               "Gauss-Newton steps of a warm-started reference call");
    table_.add("reference_coarse_iterations", &s_.reference_coarse_iterations, "", {0, 1000},
               "the first of those steps on the coarsest plane level");
  }
  std::string name() const override { return "nonrigid_graph"; }
  std::string label() const override { return "Deformation graph (ours, non-rigid)"; }
  std::string description() const override {
    return "the `rigid` backend's T, then an embedded deformation graph (nodes every "
           "node_spacing_m on the reference back, k-nearest-node skinning) fitted point-to-plane "
           "with an as-rigid-as-possible regulariser, Geman-McClure weights and Gauss-Newton "
           "(sparse LDLT); move(p) of regional.hpp applies the deformation, align() returns its "
           "best rigid fit.";
  }
  SettingsTable& settings() override { return table_; }

  Eigen::Vector3d move(const Eigen::Vector3d& p) const override { return graph_.warp(T0_ * p); }

  RegistrationResult align_impl(const Cloud& source, const Cloud& target,
                                const Eigen::Isometry3d& T_guess) override {
    if (!s_.reuse_reference) {
      reference_.reset();
      return align_fresh(source, target, T_guess);
    }
    // A repeat of the last call (the same source onto the same target: a pair's repeats, a
    // track's warm-up) is computed afresh, so that it gives the same bits as the first.
    const CloudDigest source_digest = digest_of(source), target_digest = digest_of(target);
    const ReferenceKey key = reference_key();
    const bool same_source = source_digest == last_source_ && key == last_key_;
    const bool new_target = target_digest != last_target_;
    last_source_ = source_digest;
    last_target_ = target_digest;
    last_key_ = key;
    if (!same_source) reference_.reset();
    if (same_source && new_target) {
      if (!reference_) reference_ = make_reference(source);
      if (reference_) return align_onto_reference(source, target, T_guess);
    }
    return align_fresh(source, target, T_guess);
  }

 private:
  // The settings a ReferenceGraph is built with: another value is another reference.
  struct ReferenceKey {
    double voxel_m = 0.0, spacing_m = 0.0;
    int neighbours = 0, skin = 0;
    bool operator==(const ReferenceKey& o) const {
      return voxel_m == o.voxel_m && spacing_m == o.spacing_m && neighbours == o.neighbours &&
             skin == o.skin;
    }
  };
  ReferenceKey reference_key() const {
    return {s_.source_voxel_m, s_.graph.node_spacing_m, s_.graph.node_neighbours,
            s_.graph.skin_nodes};
  }

  Backend& rigid_backend() {
    if (!rigid_ || rigid_name_ != s_.rigid || rigid_model_ != s_.rigid_model) {
      rigid_ = make_backend(s_.rigid);
      rigid_name_ = s_.rigid;
      rigid_model_ = s_.rigid_model;
      // By default each call alone, as reports/nonrigid measured it: fast_track's keyframe model
      // (issue 15) came after that run; with it on, the start changes between frames of a track.
      if (s_.rigid == "fast_track")
        rigid_->settings().set("model", s_.rigid_model ? "true" : "false");
    }
    return *rigid_;
  }

  // The graph on the source's own voxels, or nullptr for a patch with too few nodes (every call
  // then takes the fresh path, whose rigid answer stands).
  std::unique_ptr<ReferenceGraph> make_reference(const Cloud& source) const {
    Points finite;
    for (const auto& p : source.points) {
      if (p.allFinite()) finite.push_back(p);
    }
    std::vector<Eigen::Vector3d> points;
    for (const auto& p : voxel_centroids(finite, s_.source_voxel_m))
      points.push_back(p.cast<double>());
    if (!enough_nodes(points)) return nullptr;
    return std::make_unique<ReferenceGraph>(std::move(points), s_.graph);
  }

  // The source is the reference (its graph built): from the last accepted deformation moved by
  // guess * T_accepted^-1 (its rigid summary then equals the guess), or from the rigid backend's
  // T when there is none (or reference_rigid); a warm start whose fit is discarded is tried
  // again from the rigid backend's T, and when that fails too the rigid answer stands.
  RegistrationResult align_onto_reference(const Cloud& source, const Cloud& target,
                                          const Eigen::Isometry3d& T_guess) {
    Stopwatch total;
    Stopwatch watch;
    graph_ = DeformationGraph();
    ReferenceGraph& ref = *reference_;
    Points tgt;
    for (const auto& p : target.points) {
      if (p.allFinite()) tgt.push_back(p);
    }
    const VoxelPlaneMap map(tgt, target.sensor_origin, s_.map);
    const double map_s = watch.lap();
    bool warm = ref.warm() && !s_.reference_rigid;
    RegistrationResult result;
    std::string rigid_status;
    for (;;) {
      Eigen::Isometry3d T_start = T_guess;
      if (warm) {
        ref.start_warm(T_guess * ref.T_accepted().inverse());
        result.converged = true;
        result.iterations = 0;
      } else {
        result = rigid_backend().align(source, target, T_guess);
        rigid_status = result.status;
        T_start = result.T_target_source;
        ref.start_rigid(T_start);
      }
      watch.lap();
      EmbeddedDeformationSettings fit_s = s_.fit;
      if (warm) {
        fit_s.iterations = s_.reference_iterations;
        fit_s.coarse_iterations = s_.reference_coarse_iterations;
      }
      const auto& points = ref.points();
      const EmbeddedDeformationFit fit =
          ref.solver().fit(ref.graph(), points, ref.skins(), map, fit_s);
      double largest = 0.0;
      Eigen::Matrix3Xd from(3, points.size()), to(3, points.size());
      for (std::size_t i = 0; i < points.size(); ++i) {
        const Eigen::Vector3d x = ref.graph().warp(points[i], ref.skins()[i]);
        largest = std::max(largest, (x - T_start * points[i]).norm());
        from.col(static_cast<Eigen::Index>(i)) = points[i];
        to.col(static_cast<Eigen::Index>(i)) = x;
      }
      const double share = static_cast<double>(fit.inliers) / static_cast<double>(points.size());
      result.n_source = static_cast<int>(points.size());
      result.n_target = static_cast<int>(tgt.size());
      result.stages.normals_s += map_s;
      result.stages.fine_s += watch.lap();
      if (share >= s_.min_overlap && largest <= s_.max_deformation_m) {
        result.T_target_source = Eigen::Isometry3d(Eigen::umeyama(from, to, false));
        ref.accept(result.T_target_source);
        graph_ = ref.graph();
        T0_ = Eigen::Isometry3d::Identity();  // the node transforms carry the rigid motion
        result.fitness_m = fit.rmse_m;
        result.iterations += fit.iterations;
        result.converged = true;
        result.status = "ok";
        break;
      }
      if (warm) {  // the last deformation was no start for this frame: the rigid backend's T
        warm = false;
        continue;
      }
      ref.forget();
      T0_ = result.T_target_source;  // the rigid answer stands, as on the fresh path
      if (result.converged) {
        result.status = "ok";
      } else {
        result.status = "rigid: " + rigid_status + "; deformation: inlier share " +
                        std::to_string(share) + ", largest move " + std::to_string(largest) + " m";
      }
      break;
    }
    result.stages.total_s = total.seconds();
    return result;
  }

  // Today's call (issue 19 before the reuse): the rigid start, the graph on the T0-moved
  // source, the fit from zero deformation.
  RegistrationResult align_fresh(const Cloud& source, const Cloud& target,
                                 const Eigen::Isometry3d& T_guess) {
    graph_ = DeformationGraph();
    T0_ = T_guess;
    Stopwatch total;
    RegistrationResult result = rigid_backend().align(source, target, T_guess);
    // A rigid fit that stopped at its iteration cap on a bending back is still a start; only a
    // non-finite or non-rigid one is not (the output guard returned the guess for it then).
    const std::string rigid_status = result.status;
    T0_ = result.T_target_source;
    Stopwatch watch;
    Points src_all, tgt;
    for (const auto& p : source.points) {
      if (p.allFinite()) src_all.push_back(p);
    }
    for (const auto& p : target.points) {
      if (p.allFinite()) tgt.push_back(p);
    }
    const Points src = voxel_centroids(src_all, s_.source_voxel_m);
    std::vector<Eigen::Vector3d> moved;
    moved.reserve(src.size());
    for (const auto& p : src) moved.push_back(T0_ * p.cast<double>());
    result.stages.downsample_s += watch.lap();
    if (!enough_nodes(moved)) {  // a patch smaller than the node spacing: the rigid answer
      result.stages.total_s = total.seconds();
      return result;
    }
    DeformationGraph graph(moved, s_.graph);
    std::vector<DeformationGraph::Skin> skins;
    skins.reserve(moved.size());
    for (const auto& x : moved) skins.push_back(graph.skin(x));
    const VoxelPlaneMap map(tgt, target.sensor_origin, s_.map);
    const EmbeddedDeformationFit fit = fit_embedded_deformation(graph, moved, skins, map, s_.fit);
    double largest = 0.0;
    Eigen::Matrix3Xd from(3, moved.size()), to(3, moved.size());
    for (std::size_t i = 0; i < moved.size(); ++i) {
      const Eigen::Vector3d x = graph.warp(moved[i], skins[i]);
      largest = std::max(largest, (x - moved[i]).norm());
      from.col(static_cast<Eigen::Index>(i)) = src[i].cast<double>();
      to.col(static_cast<Eigen::Index>(i)) = x;
    }
    const double share = static_cast<double>(fit.inliers) / static_cast<double>(moved.size());
    if (share >= s_.min_overlap && largest <= s_.max_deformation_m) {
      graph_ = std::move(graph);
      result.T_target_source = Eigen::Isometry3d(Eigen::umeyama(from, to, false));
      result.fitness_m = fit.rmse_m;
      result.iterations += fit.iterations;
      result.n_source = static_cast<int>(moved.size());
      result.converged = true;
      result.status = "ok";
    } else if (result.converged) {  // the rigid answer stands
      result.status = "ok";
    } else {
      result.status = "rigid: " + rigid_status + "; deformation: inlier share " +
                      std::to_string(share) + ", largest move " + std::to_string(largest) + " m";
    }
    result.stages.fine_s += watch.lap();
    result.stages.total_s = total.seconds();
    return result;
  }

  bool enough_nodes(const std::vector<Eigen::Vector3d>& points) const {
    Points as_float;
    for (const auto& p : points) as_float.push_back(p.cast<float>());
    return static_cast<int>(voxel_centroids(as_float, s_.graph.node_spacing_m).size()) >
           s_.graph.skin_nodes;
  }

  NonrigidGraphSettings s_;
  SettingsTable table_;
  std::unique_ptr<Backend> rigid_;
  std::string rigid_name_;
  bool rigid_model_ = false;
  Eigen::Isometry3d T0_ = Eigen::Isometry3d::Identity();
  DeformationGraph graph_;
  // The last call's source and target and the graph settings then (reuse_reference only).
  CloudDigest last_source_, last_target_;
  ReferenceKey last_key_;
  std::unique_ptr<ReferenceGraph> reference_;  // on last_source_, once it came twice
};

}  // namespace

std::unique_ptr<Backend> make_nonrigid_graph_backend() {
  return std::make_unique<NonrigidGraphBackend>();
}

}  // namespace bathbench
