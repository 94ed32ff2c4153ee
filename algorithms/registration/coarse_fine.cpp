#include "algorithms/registration/coarse_fine.hpp"

#include <pcl/common/io.h>

#include "algorithms/registration/stopwatch.hpp"

namespace bathbench {
namespace {

constexpr std::size_t kMinPoints = 30;  // below this no stage gives a meaningful answer

stages::PointCloud::Ptr select(const stages::PointCloud::Ptr& cloud, const std::vector<int>& ids) {
  stages::PointCloud::Ptr out(new stages::PointCloud);
  pcl::copyPointCloud(*cloud, ids, *out);
  return out;
}

// The fine stage on clouds already converted; fills the fine fields of `result`.
// Returns the share of fine source points paired in ICP's last iteration.
double run_fine(const stages::PointCloud::Ptr& source, const stages::PointCloud::Ptr& target,
                const Eigen::Isometry3d& guess, const CoarseFineSettings& s,
                RegistrationResult& result) {
  Stopwatch watch;
  const auto fine_source = stages::voxel_downsample(source, s.fine_voxel_m);
  const auto fine_target = stages::voxel_downsample(target, s.fine_voxel_m);
  result.stages.downsample_s += watch.lap();
  const auto icp = point_to_point_icp(fine_source, fine_target, guess, s.icp);
  result.stages.fine_s = watch.lap();
  result.T_target_source = icp.T_target_source;
  result.iterations = icp.iterations;
  result.n_source = static_cast<int>(fine_source->size());
  result.n_target = static_cast<int>(fine_target->size());
  result.fitness_m = icp.rmse_m;
  result.converged = icp.converged;
  result.status = icp.converged ? "ok" : "ICP did not converge";
  return fine_source->empty() ? 0.0 : icp.pairs / static_cast<double>(fine_source->size());
}

}  // namespace

void bind_fine(SettingsTable& table, CoarseFineSettings& s, bool fine_only) {
  // Issue 12, one key per concept: a backend with one stage names its settings plainly (as
  // pcl_p2plane, o3d_p2plane and pcl_gicp do), one with two names the fine stage's apart.
  const std::string voxel = fine_only ? "voxel_m" : "fine_voxel_m";
  const std::string icp = fine_only ? "" : "icp_";
  table.add(voxel, &s.fine_voxel_m, "m", {0.0, 1.0},
            fine_only
                ? "voxel edge of both clouds (centroids; 0 = full resolution); point-to-point "
                  "ICP slides along a smooth back at 10 mm"
                : "voxel edge for ICP (0 = full resolution); finer than voxel_m because "
                  "point-to-point ICP slides along a smooth back at 10 mm");
  table.add(icp + "max_correspondence_m", &s.icp.max_correspondence_m, "m", {1e-4, 1.0},
            "ICP ignores pairs farther apart than this");
  table.add(icp + "max_iterations", &s.icp.max_iterations, "", {1, 100000},
            "ICP iteration cap (Eq. 9)");
  table.add(icp + "translation_epsilon_m", &s.icp.translation_epsilon_m, "m", {0.0, 0.1},
            "ICP stops when a step moves less than this (and turns less than the next)");
  table.add(icp + "rotation_epsilon_rad", &s.icp.rotation_epsilon_rad, "rad", {0.0, 0.1},
            "ICP stops when a step turns less than this (and moves less than the last)");
  table.add(icp + "anderson_window", &s.icp.anderson_window, "", {0, 50},
            "steps the Anderson acceleration of ICP extrapolates over (0 = plain ICP); "
            "plain point-to-point ICP creeps along a smooth back");
  if (fine_only) {  // the names before issue 12's renaming
    table.alias("fine_voxel_m", "voxel_m");
    for (const char* key : {"max_correspondence_m", "max_iterations", "translation_epsilon_m",
                            "rotation_epsilon_rad", "anderson_window"}) {
      table.alias(std::string("icp_") + key, key);
    }
  }
}

void bind_coarse_fine(SettingsTable& table, CoarseFineSettings& s, Descriptor descriptor,
                      Keypoints keypoints) {
  table.add("voxel_m", &s.voxel_m, "m", {1e-4, 1.0}, "voxel edge of the coarse stage (Eq. 3)");
  table.add("normal_radius_m", &s.normal_radius_m, "m", {1e-4, 1.0},
            "radius of the normal estimate, oriented toward the sensor");
  if (keypoints == Keypoints::kIss) {
    table.add("iss_salient_radius_m", &s.iss.salient_radius_m, "m", {1e-4, 1.0},
              "ISS radius r (Eqs. 4-5)");
    table.add("iss_non_max_radius_m", &s.iss.non_max_radius_m, "m", {1e-4, 1.0},
              "ISS non-maximum suppression radius");
    table.add("iss_delta1", &s.iss.delta1, "", {1e-6, 1.0},
              "ISS threshold: lambda2/lambda1 <= delta1 (Eq. 6)");
    table.add("iss_delta2", &s.iss.delta2, "", {1e-6, 1.0},
              "ISS threshold: lambda3/lambda2 <= delta2 (Eq. 6)");
    table.add("iss_min_neighbors", &s.iss.min_neighbors, "", {3, 100000},
              "ISS needs this many neighbours");
  }
  table.add("feature_radius_m", &s.feature_radius_m, "m", {1e-4, 1.0},
            descriptor == Descriptor::kFpfh ? "FPFH radius (Eq. 7)" : "3DSC outer radius");
  if (descriptor == Descriptor::kShapeContext) {
    table.add("sc_min_radius_m", &s.sc_min_radius_m, "m", {1e-4, 1.0},
              "3DSC innermost shell radius");
    table.add("sc_density_radius_m", &s.sc_density_radius_m, "m", {1e-4, 1.0},
              "3DSC local density radius");
  }
  table.add("sac_min_sample_distance_m", &s.sac.min_sample_distance_m, "m", {0.0, 1.0},
            "SAC-IA samples lie at least this far apart");
  table.add("sac_huber_threshold_m", &s.sac.huber_threshold_m, "m", {1e-5, 1.0},
            "t_e of the Huber error (Eq. 8)");
  table.add("sac_max_iterations", &s.sac.max_iterations, "", {1, 10000000},
            "SAC-IA hypotheses drawn");
  table.add("sac_samples", &s.sac.samples, "", {3, 1000}, "points per SAC-IA hypothesis");
  table.add("sac_k_correspondences", &s.sac.k_correspondences, "", {1, 1000},
            "a sample's match is drawn among this many nearest features");
  table.add("seed", &s.sac.seed, "", {0, 2147483647}, "seed of SAC-IA's sampling");
  bind_fine(table, s, false);
  table.add("threads", &s.threads, "", {1, 256}, "threads for normals and descriptors");
  table.add("track_skip_coarse", &s.track_skip_coarse,
            "from a non-identity guess run ICP alone first and skip the coarse stage when that "
            "fit is good (off: the paper's method runs in full on every frame)");
  table.add("track_min_overlap", &s.track_min_overlap, "", {0.0, 1.0},
            "the skip needs at least this share of the fine source points paired");
  table.add("track_max_fitness_m", &s.track_max_fitness_m, "m", {0.0, 1.0},
            "the skip needs an ICP inlier RMSE of at most this");
}

RegistrationResult align_fine_only(const Cloud& source, const Cloud& target,
                                   const Eigen::Isometry3d& T_guess, const CoarseFineSettings& s) {
  Stopwatch total;
  RegistrationResult result;
  const auto src = stages::to_pcl(source, kMinPoints, "source");
  const auto tgt = stages::to_pcl(target, kMinPoints, "target");
  run_fine(src, tgt, T_guess, s, result);
  result.stages.total_s = total.seconds();
  return result;
}

RegistrationResult align_coarse_fine(const Cloud& source, const Cloud& target,
                                     const Eigen::Isometry3d& T_guess, const CoarseFineSettings& s,
                                     Descriptor descriptor, Keypoints keypoints) {
  Stopwatch total;
  Stopwatch watch;
  RegistrationResult result;
  const auto src = stages::to_pcl(source, kMinPoints, "source");
  const auto tgt = stages::to_pcl(target, kMinPoints, "target");
  StageTimes tried;  // the fine stage's first try, when the skip was tried and failed
  if (s.track_skip_coarse && !T_guess.isApprox(Eigen::Isometry3d::Identity())) {
    const double overlap = run_fine(src, tgt, T_guess, s, result);
    if (result.converged && overlap >= s.track_min_overlap &&
        result.fitness_m <= s.track_max_fitness_m) {
      result.stages.total_s = total.seconds();
      return result;
    }
    tried = result.stages;
    result = RegistrationResult{};  // a poor fit: the whole flow, as without the skip
    watch.lap();
  }
  const auto src_down = stages::voxel_downsample(src, s.voxel_m);
  const auto tgt_down = stages::voxel_downsample(tgt, s.voxel_m);
  result.stages.downsample_s = watch.lap();

  const auto src_normals =
      stages::estimate_normals(src_down, s.normal_radius_m, source.sensor_origin, s.threads);
  const auto tgt_normals =
      stages::estimate_normals(tgt_down, s.normal_radius_m, target.sensor_origin, s.threads);
  result.stages.normals_s = watch.lap();

  stages::PointCloud::Ptr src_keys = src_down;
  stages::PointCloud::Ptr tgt_keys = tgt_down;
  if (keypoints == Keypoints::kIss) {
    src_keys = select(src_down, iss_keypoints(src_down, s.iss));
    tgt_keys = select(tgt_down, iss_keypoints(tgt_down, s.iss));
  }
  result.n_keypoints_source = static_cast<int>(src_keys->size());
  result.n_keypoints_target = static_cast<int>(tgt_keys->size());
  result.stages.keypoints_s = watch.lap();
  if (src_keys->size() < static_cast<std::size_t>(s.sac.samples) ||
      tgt_keys->size() < static_cast<std::size_t>(s.sac.samples)) {
    result.status = "too few keypoints (" + std::to_string(src_keys->size()) + " source, " +
                    std::to_string(tgt_keys->size()) + " target)";
    result.stages.total_s = total.seconds();
    return result;
  }

  stages::StageResult coarse;
  const Eigen::Matrix4f guess = T_guess.matrix().cast<float>();
  if (descriptor == Descriptor::kFpfh) {
    const auto src_f = stages::fpfh(src_keys, src_down, src_normals, s.feature_radius_m, s.threads);
    const auto tgt_f = stages::fpfh(tgt_keys, tgt_down, tgt_normals, s.feature_radius_m, s.threads);
    result.stages.features_s = watch.lap();
    coarse = stages::sac_ia<stages::FpfhCloud>(src_keys, src_f, tgt_keys, tgt_f, guess, s.sac);
  } else {
    const auto src_f = stages::shape_context(src_keys, src_down, src_normals, s.feature_radius_m,
                                             s.sc_min_radius_m, s.sc_density_radius_m);
    const auto tgt_f = stages::shape_context(tgt_keys, tgt_down, tgt_normals, s.feature_radius_m,
                                             s.sc_min_radius_m, s.sc_density_radius_m);
    result.stages.features_s = watch.lap();
    coarse =
        stages::sac_ia<stages::ShapeContextCloud>(src_keys, src_f, tgt_keys, tgt_f, guess, s.sac);
  }
  result.stages.coarse_s = watch.lap();
  // PCL's SAC-IA scores a non-identity guess first and reports "not converged" when no
  // hypothesis beats it; its result is then the guess itself, which the fine stage refines (the
  // warm-started track protocol hits this on small frame-to-frame motions).
  run_fine(src, tgt, stages::to_isometry(coarse.T_target_source), s, result);
  result.stages.downsample_s += tried.downsample_s;
  result.stages.fine_s += tried.fine_s;
  result.stages.total_s = total.seconds();
  return result;
}

}  // namespace bathbench
