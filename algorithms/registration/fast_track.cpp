// `fast_track`: bathbench's real-time tracker (issue 8). The source is reduced to voxel centroids
// (6 mm), the target goes into a voxel hash of local planes (10/20/40 mm cells, one pass, no
// kd-tree), and point-to-plane Gauss-Newton with a Geman-McClure kernel runs coarse to fine.
// While tracking, the fine levels alone run from the warm start, and the coarse stage (the
// coarse levels from several starts: the guess, the guess moved onto the target's centroid, and
// a principal-axes alignment) runs only when that fit is poor. Single-threaded, deterministic.
#include <Eigen/Eigenvalues>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "algorithms/registration/fast_track_icp.hpp"
#include "algorithms/registration/fast_track_model.hpp"
#include "algorithms/registration/registry.hpp"
#include "algorithms/registration/stopwatch.hpp"

namespace bathbench {
namespace {

constexpr std::size_t kMinPoints = 30;
constexpr double kLeverArm_m = 0.2;  ///< [m] half a back: turns a rotation into a distance

struct FastTrackSettings {
  /// [m] source voxel edge. 6 mm keeps ~5k of a 40 x 50 cm back and averages its noise.
  double source_voxel_m = 0.006;
  /// Every k-th finite target point goes into the plane map: a D455 back has ~40k points, and
  /// a 30 mm plane block still holds hundreds at k = 2.
  int target_stride = 1;
  VoxelPlaneMapSettings map;  ///< 10 mm finest cells: ~60 D455 points per plane at 0.86 m
  PlaneIcpSettings icp;
  int coarse_points = 800;         ///< source points the coarse levels use (a regular stride)
  double inlier_m = 0.003;         ///< [m] a point within this of its plane counts for the fitness
  double min_overlap = 0.3;        ///< below this share of inliers the result is not converged
  bool global_step = true;         ///< coarse stage: also try centroid and principal-axes starts
  bool track_skip_coarse = true;   ///< from a non-identity guess try the fine levels first
  int track_levels = 2;            ///< levels that skip path runs (finest first)
  double track_min_overlap = 0.7;  ///< the skip is taken when the overlap reaches this...
  double track_max_fitness_m = 0.002;  ///< [m] ...and the fitness is at most this
  /// [m] a non-rigid back leaves Gauss-Newton stepping back and forth between cells; steps
  /// shorter than this (and turns shorter than this / 0.1 m) at the iteration cap count as
  /// converged.
  double settled_step_m = 1e-4;
  /// Keep a keyframe model across calls (fast_track_model.hpp): a call whose source was the
  /// last target registers onto the keyframe, so a track does not drift.
  bool model = true;
  int track_points = 2000;  ///< voxels the warm fine levels use onto the keyframe (0 = all)
  double keyframe_min_overlap = 0.6;      ///< a frame with less overlap becomes the keyframe...
  double keyframe_max_rotation_deg = 15;  ///< [deg] ...or one turned more from it...
  double keyframe_max_move_m = 0.05;      ///< [m] ...or one whose keyframe centroid moved more
  /// Onto the keyframe from the model's guess: the finest level alone (the guess is within a
  /// few mm), a wide kernel (2 x the cell: a deforming back's residuals are signal, not
  /// outliers, for the best rigid fit) and a 0.05 mm stop (a tenth of the accuracy target).
  int keyframe_levels = 1;
  double keyframe_kernel_fraction = 2.0;
  double keyframe_epsilon_m = 5e-5;
};

Points finite_points(const Cloud& cloud, const char* role, int stride = 1) {
  Points out;
  out.reserve(cloud.points.size() / static_cast<std::size_t>(stride) + 1);
  int k = 0;
  for (const auto& p : cloud.points) {
    if (p.allFinite() && k++ % stride == 0) out.push_back(p);
  }
  if (out.size() < kMinPoints) {
    throw std::invalid_argument(std::string(role) + " cloud has " + std::to_string(out.size()) +
                                " finite points; at least " + std::to_string(kMinPoints) +
                                " are needed");
  }
  return out;
}

Points strided(const Points& points, int wanted) {
  const std::size_t stride =
      std::max<std::size_t>(1, points.size() / static_cast<std::size_t>(std::max(wanted, 1)));
  Points out;
  for (std::size_t i = 0; i < points.size(); i += stride) out.push_back(points[i]);
  return out;
}

void centroid_covariance(const Points& points, Eigen::Vector3d& c, Eigen::Matrix3d& cov) {
  const Eigen::Vector3d ref = points.front().cast<double>();
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  Eigen::Matrix3d ss = Eigen::Matrix3d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector3d d = p.cast<double>() - ref;
    s += d;
    ss.noalias() += d * d.transpose();
  }
  const double n = static_cast<double>(points.size());
  c = ref + s / n;
  cov = ss / n - (s / n) * (s / n).transpose();
}

// Principal axes of source onto those of the target; of the four proper sign choices the one
// nearest the guess's rotation (a back does not turn over between frames).
Eigen::Isometry3d principal_axes_start(const Points& source, const VoxelPlaneMap& map,
                                       const Eigen::Isometry3d& guess) {
  Eigen::Vector3d cs;
  Eigen::Matrix3d covs;
  centroid_covariance(source, cs, covs);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(covs), et(map.covariance());
  const Eigen::Matrix3d Vs = es.eigenvectors(), Vt = et.eigenvectors();
  Eigen::Matrix3d best = guess.linear();
  double best_trace = -10.0;
  for (int flips = 0; flips < 8; ++flips) {
    const Eigen::Vector3d d((flips & 1) ? -1.0 : 1.0, (flips & 2) ? -1.0 : 1.0,
                            (flips & 4) ? -1.0 : 1.0);
    const Eigen::Matrix3d R = Vt * d.asDiagonal() * Vs.transpose();
    if (R.determinant() < 0.0) continue;
    const double trace = (guess.linear().transpose() * R).trace();
    if (trace > best_trace) {
      best_trace = trace;
      best = R;
    }
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = best;
  T.translation() = map.centroid() - best * cs;
  return T;
}

// Back onto SO(3): a guess made of the protocol's steps and the model's poses is a product of
// inverses taken as transposes, whose departure from orthonormal doubles every frame.
Eigen::Isometry3d rigid(Eigen::Isometry3d T) {
  T.linear() = Eigen::Quaterniond(T.linear()).normalized().toRotationMatrix();
  return T;
}

Eigen::Isometry3d centroid_start(const Points& source, const VoxelPlaneMap& map,
                                 const Eigen::Isometry3d& guess) {
  Eigen::Vector3d cs;
  Eigen::Matrix3d covs;
  centroid_covariance(source, cs, covs);
  Eigen::Isometry3d T = guess;
  T.translation() += map.centroid() - guess * cs;
  return T;
}

// A truncated quadratic: rewards both overlap and precision, so a start that slid along the
// back scores below one that locked on.
double score_of(const Points& source, const VoxelPlaneMap& map, const Eigen::Isometry3d& T,
                double inlier_m) {
  const PlaneFit fit = evaluate_fit(source, map, 0, T, inlier_m);
  const double ratio = fit.rmse_m / inlier_m;
  return fit.inliers * (1.0 - ratio * ratio);
}

class FastTrackBackend final : public Backend {
 public:
  FastTrackBackend() {
    table_.add("source_voxel_m", &s_.source_voxel_m, "m", {1e-3, 1.0},
               "source voxel edge (centroids); 6 mm keeps ~5k points of a back");
    table_.add("target_stride", &s_.target_stride, "", {1, 1000},
               "every k-th finite target point builds the plane map (1 = all)");
    table_.add("cell_m", &s_.map.cell_m, "m", {1e-3, 1.0},
               "edge of the finest target plane cells; 10 mm holds ~60 D455 points at 0.86 m");
    table_.add("levels", &s_.map.levels, "", {1, 8},
               "plane levels, cells of cell_m * 2^k; 3 (10/20/40 mm) reach ~2 cm");
    table_.add("min_points_per_cell", &s_.map.min_points, "", {3, 100000},
               "a cell with fewer has no plane");
    table_.add("planarity", &s_.map.planarity, "", {0.0, 1.0},
               "a cell's plane needs lambda_min <= planarity * lambda_mid");
    table_.add("cell_mean", &s_.map.cell_mean,
               "finest planes through the cell's own mean (else its 3x3x3 block's, which lies "
               "off a curved back by the block's sag)");
    table_.add("max_iterations", &s_.icp.max_iterations, "", {1, 10000},
               "Gauss-Newton steps per level");
    table_.add("kernel_fraction", &s_.icp.kernel_fraction, "", {1e-3, 10.0},
               "Geman-McClure scale as a fraction of the level's cell edge");
    table_.add("min_kernel_m", &s_.icp.min_kernel_m, "m", {1e-5, 1.0},
               "smallest Geman-McClure scale (about twice the sensor noise)");
    table_.add("translation_epsilon_m", &s_.icp.translation_epsilon_m, "m", {0.0, 0.1},
               "a level stops when a step moves less than this and turns less than the next");
    table_.add("rotation_epsilon_rad", &s_.icp.rotation_epsilon_rad, "rad", {0.0, 0.1},
               "a level stops when a step turns less than this and moves less than the last");
    table_.add("coarse_points", &s_.coarse_points, "", {6, 10000000},
               "source points of the coarse levels");
    table_.add("inlier_m", &s_.inlier_m, "m", {1e-5, 1.0},
               "point-to-plane distance within which a point counts for fitness and overlap");
    table_.add("min_overlap", &s_.min_overlap, "", {0.0, 1.0},
               "share of source inliers below which the result is reported not converged");
    table_.add("global_step", &s_.global_step,
               "coarse stage also starts from the centroids and the principal axes");
    table_.add("settled_step_m", &s_.settled_step_m, "m", {0.0, 0.1},
               "at the iteration cap, a last step shorter than this (and a turn shorter than "
               "this / 0.1 m) still counts as converged (a non-rigid back never stops exactly)");
    table_.add("track_skip_coarse", &s_.track_skip_coarse,
               "from a non-identity guess run track_levels alone first and skip the coarse "
               "stage when that fit is good");
    table_.add("track_levels", &s_.track_levels, "", {1, 8},
               "levels (finest first) of the skip path");
    table_.add("track_min_overlap", &s_.track_min_overlap, "", {0.0, 1.0},
               "the skip needs at least this share of source inliers");
    table_.add("track_max_fitness_m", &s_.track_max_fitness_m, "m", {0.0, 1.0},
               "the skip needs a fitness of at most this");
    table_.add("model", &s_.model,
               "keep a keyframe model: a call whose source is a target given before registers "
               "the new target onto the keyframe (no drift along a track); false: every call "
               "alone, as a pair");
    table_.add("track_points", &s_.track_points, "", {0, 10000000},
               "target voxels (a regular stride) the warm fine levels fit onto the keyframe; "
               "0 = all");
    table_.add("keyframe_min_overlap", &s_.keyframe_min_overlap, "", {0.0, 1.0},
               "a converged frame whose inlier share on the keyframe is below this becomes the "
               "keyframe");
    table_.add("keyframe_max_rotation_deg", &s_.keyframe_max_rotation_deg, "deg", {0.0, 180.0},
               "a converged frame turned more than this from the keyframe becomes the keyframe");
    table_.add("keyframe_max_move_m", &s_.keyframe_max_move_m, "m", {0.0, 5.0},
               "a converged frame that moved the keyframe's centroid more than this becomes the "
               "keyframe");
    table_.add("keyframe_levels", &s_.keyframe_levels, "", {1, 8},
               "levels (finest first) of the warm fit onto the keyframe");
    table_.add("keyframe_kernel_fraction", &s_.keyframe_kernel_fraction, "", {1e-3, 10.0},
               "Geman-McClure scale of the warm fit onto the keyframe, a fraction of the cell");
    table_.add("keyframe_epsilon_m", &s_.keyframe_epsilon_m, "m", {0.0, 0.1},
               "the warm fit onto the keyframe stops when a step moves less than this (and "
               "turns less than this / 0.2 m)");
  }
  std::string name() const override { return "fast_track"; }
  std::string label() const override { return "fast_track (ours)"; }
  std::string description() const override {
    return "bathbench's real-time tracker: 6 mm source voxels, a voxel hash of target planes "
           "(10/20/40 mm), point-to-plane Gauss-Newton with a Geman-McClure kernel; from a warm "
           "start only the fine levels run, the coarse stage (guess, centroid and principal-axes "
           "starts) only when that fit is poor. One thread, deterministic.";
  }
  SettingsTable& settings() override { return table_; }

  RegistrationResult align_impl(const Cloud& source, const Cloud& target,
                                const Eigen::Isometry3d& T_guess) override {
    if (s_.track_levels < 1 || s_.target_stride < 1) {
      throw std::invalid_argument("fast_track: track_levels and target_stride must be >= 1");
    }
    const Eigen::Isometry3d* known = s_.model ? model_.pose_of(source) : nullptr;
    if (known != nullptr) return continue_track(*known, target, T_guess);
    model_.clear();  // a fresh pair: nothing of an earlier sequence may leak into it
    Stopwatch total;
    Stopwatch watch;
    RegistrationResult result;
    const Points src_all = finite_points(source, "source");
    const Points tgt = finite_points(target, "target", s_.target_stride);
    const Points src = voxel_centroids(src_all, s_.source_voxel_m);
    result.stages.downsample_s = watch.lap();
    auto map = std::make_unique<VoxelPlaneMap>(tgt, target.sensor_origin, s_.map);
    result.stages.normals_s = watch.lap();
    result.n_source = static_cast<int>(src.size());
    result.n_target = static_cast<int>(tgt.size());
    const bool warm = s_.track_skip_coarse && !T_guess.isApprox(Eigen::Isometry3d::Identity());
    PlaneFit fit;
    const PlaneIcpResult icp =
        solve(src, src, *map, T_guess, warm, s_.track_levels, s_.icp, result, watch, fit);
    finish(result, icp, fit);
    if (s_.model) {  // the target becomes the keyframe of a sequence that may follow
      model_.restart(std::move(map));
      model_.remember(target, Eigen::Isometry3d::Identity());
    }
    result.stages.total_s = total.seconds();
    return result;
  }

 private:
  // Registers `points` onto `map` from `guess`. With `warm` the fine levels alone run first, on
  // `quick_points`, and their result stands when it fits well; otherwise the coarse stage
  // (several starts, the coarse levels on a stride of `points`) and then every level's fine
  // end on all `points`. `fit` is the returned pose's fit at the finest level.
  PlaneIcpResult solve(const Points& quick_points, const Points& points, const VoxelPlaneMap& map,
                       const Eigen::Isometry3d& guess, bool warm, int quick_levels,
                       const PlaneIcpSettings& quick_icp, RegistrationResult& result,
                       Stopwatch& watch, PlaneFit& fit, bool* coarse_ran = nullptr) const {
    if (warm) {
      const int top = std::min(quick_levels, map.levels()) - 1;
      const auto quick = plane_icp(quick_points, map, top, 0, guess, quick_icp);
      fit = evaluate_fit(quick_points, map, 0, quick.T_target_source, s_.inlier_m);
      result.stages.fine_s = watch.lap();
      if (settled(quick) && fit.overlap >= s_.track_min_overlap &&
          fit.rmse_m <= s_.track_max_fitness_m) {
        return quick;
      }
    }
    if (coarse_ran != nullptr) *coarse_ran = true;
    const int finest_coarse = map.levels() > 1 ? 1 : 0;
    const Points coarse_points = strided(points, s_.coarse_points);
    std::vector<Eigen::Isometry3d> starts = {guess};
    if (s_.global_step) {
      starts.push_back(centroid_start(points, map, guess));
      starts.push_back(principal_axes_start(points, map, guess));
    }
    Eigen::Isometry3d start = guess;
    double best_score = -1e300;
    for (const auto& candidate : starts) {
      const auto coarse =
          plane_icp(coarse_points, map, map.levels() - 1, finest_coarse, candidate, s_.icp);
      const double score = score_of(coarse_points, map, coarse.T_target_source, s_.inlier_m);
      if (score > best_score) {
        best_score = score;
        start = coarse.T_target_source;
      }
    }
    result.stages.coarse_s = watch.lap();
    const auto fine = plane_icp(points, map, 0, 0, start, s_.icp);
    fit = evaluate_fit(points, map, 0, fine.T_target_source, s_.inlier_m);
    result.stages.fine_s += watch.lap();
    return fine;
  }

  // A call whose source the model remembers (pose A_s = T_source_keyframe): the target's voxels
  // are registered onto the keyframe's planes (T_keyframe_target, guess (T_guess A_s)^-1), and
  // the step returned is A_t A_s^-1, so the protocol's chain of steps lands on A_t: each frame
  // carries only its own error against the keyframe. The target becomes the keyframe when the
  // coarse stage was needed, or its overlap with it or its motion from it passes the keyframe_*
  // settings.
  RegistrationResult continue_track(const Eigen::Isometry3d& A_s, const Cloud& target,
                                    const Eigen::Isometry3d& T_guess) {
    Stopwatch total;
    Stopwatch watch;
    RegistrationResult result;
    const Eigen::Isometry3d T_source_keyframe = A_s;  // the model's entry may go below
    const Points tgt = finite_points(target, "target");
    const Points moving = voxel_centroids(tgt, s_.source_voxel_m);
    const Points quick = s_.track_points > 0 ? strided(moving, s_.track_points) : moving;
    result.stages.downsample_s = watch.lap();
    result.n_source = static_cast<int>(quick.size());
    result.n_target = static_cast<int>(tgt.size());
    const VoxelPlaneMap& keyframe = *model_.keyframe();
    const Eigen::Isometry3d guess = rigid((T_guess * T_source_keyframe).inverse());
    PlaneFit fit;
    PlaneIcpSettings quick_icp = s_.icp;
    quick_icp.kernel_fraction = s_.keyframe_kernel_fraction;
    quick_icp.translation_epsilon_m = s_.keyframe_epsilon_m;
    quick_icp.rotation_epsilon_rad = s_.keyframe_epsilon_m / kLeverArm_m;
    bool coarse_ran = false;
    const PlaneIcpResult icp =
        solve(quick, moving, keyframe, guess, s_.track_skip_coarse, s_.keyframe_levels, quick_icp,
              result, watch, fit, &coarse_ran);
    finish(result, icp, fit);
    Eigen::Isometry3d A_t = rigid(icp.T_target_source.inverse());
    result.T_target_source = rigid(A_t * T_source_keyframe.inverse());
    const Eigen::Vector3d c = keyframe.centroid();
    const double turned_deg = Eigen::AngleAxisd(A_t.linear()).angle() * 180.0 / M_PI;
    const double moved_m = (A_t * c - c).norm();
    // A frame the warm fit could not place alone (the back has changed shape too much since the
    // keyframe) becomes the keyframe too: the next frames then take the warm path again.
    if (result.converged &&
        (coarse_ran || fit.overlap < s_.keyframe_min_overlap ||
         turned_deg > s_.keyframe_max_rotation_deg || moved_m > s_.keyframe_max_move_m)) {
      const Points map_points =
          s_.target_stride > 1 ? finite_points(target, "target", s_.target_stride) : tgt;
      model_.rekey(std::make_unique<VoxelPlaneMap>(map_points, target.sensor_origin, s_.map), A_t);
      A_t = Eigen::Isometry3d::Identity();
      result.stages.normals_s = watch.lap();
    }
    model_.remember(target, A_t);
    result.stages.total_s = total.seconds();
    return result;
  }

  bool settled(const PlaneIcpResult& icp) const {
    return icp.converged ||
           (icp.last_step_m < s_.settled_step_m && icp.last_step_rad < 10.0 * s_.settled_step_m);
  }
  void finish(RegistrationResult& result, const PlaneIcpResult& icp, const PlaneFit& fit) const {
    result.T_target_source = icp.T_target_source;
    result.iterations += icp.iterations;
    result.fitness_m = fit.rmse_m;
    result.converged = settled(icp) && fit.overlap >= s_.min_overlap;
    result.status = result.converged ? "ok"
                    : settled(icp) ? "overlap " + std::to_string(fit.overlap) + " below min_overlap"
                                   : "Gauss-Newton hit max_iterations";
  }

  FastTrackSettings s_;
  SettingsTable table_;
  TrackModel model_;
};

}  // namespace

std::unique_ptr<Backend> make_fast_track_backend() {
  return std::make_unique<FastTrackBackend>();
}

}  // namespace bathbench
