#pragma once
// The coarse-to-fine flow that the paper's method and its two baselines share (Section 2.2,
// Figure 2): voxel grid → normals → keypoints → descriptors → SAC-IA → point-to-point ICP.
// The backends differ in the keypoints and the descriptor, and in their defaults.
#include "algorithms/registration/backend.hpp"
#include "algorithms/registration/iss_keypoints.hpp"
#include "algorithms/registration/pcl_stages.hpp"
#include "algorithms/registration/point_to_point_icp.hpp"

namespace bathbench {

enum class Descriptor { kFpfh, kShapeContext };
enum class Keypoints { kIss, kAll };

struct CoarseFineSettings {
  double voxel_m = 0.010;          ///< [m] voxel edge for the coarse stage (the paper's 10 mm)
  double normal_radius_m = 0.040;  ///< [m] normal PCA radius; 4 voxels is smooth enough on skin
  IssSettings iss;
  /// [m] descriptor radius. A back is smooth: FPFH needs 80 mm to tell places apart (60 mm
  /// flipped 180° once in 30 trials, DESIGN.md).
  double feature_radius_m = 0.080;
  double sc_min_radius_m = 0.008;      ///< [m] 3DSC: innermost shell radius
  double sc_density_radius_m = 0.020;  ///< [m] 3DSC: radius for the local point density
  stages::SacIaSettings sac;
  /// [m] voxel edge for ICP. Point-to-point ICP slides along a smooth back by 5–11 mm on 10 mm
  /// voxels and lands within 1–3 mm at 3–5 mm (issue 2), so the fine stage runs finer.
  double fine_voxel_m = 0.004;
  PointToPointIcpSettings icp;
  int threads = 1;  ///< OpenMP threads for normals and descriptors (outputs do not depend on it)
  /// Track protocol (issue 8): from a non-identity guess run the fine stage alone first and keep
  /// it when its fit is good, else run the whole flow. Off by default: Tables 1-2 measure the
  /// paper's method, coarse stage included, on every frame.
  bool track_skip_coarse = false;
  double track_min_overlap = 0.7;  ///< the skip needs this share of source points paired...
  /// [m] ...and an inlier RMSE of at most this: point-to-point pairs of two independent 4 mm
  /// voxel clouds of one surface sit ~2.4 mm apart (patch, 1 mm noise); 3.5 mm leaves room for
  /// a bending back and fails a guess off by about a voxel or more.
  double track_max_fitness_m = 0.0035;
};

/// Adds the settings that the flow with these stages reads.
void bind_coarse_fine(SettingsTable& table, CoarseFineSettings& s, Descriptor descriptor,
                      Keypoints keypoints);

RegistrationResult align_coarse_fine(const Cloud& source, const Cloud& target,
                                     const Eigen::Isometry3d& T_guess, const CoarseFineSettings& s,
                                     Descriptor descriptor, Keypoints keypoints);

/// The fine stage alone (the `icp` backend, and the end of the coarse-to-fine flow). Its keys:
/// `voxel_m`, `max_iterations`, ... for the backend that has this stage only (`fine_only`, the
/// old `fine_voxel_m`, `icp_*` names kept as aliases), `fine_voxel_m`, `icp_*` otherwise.
void bind_fine(SettingsTable& table, CoarseFineSettings& s, bool fine_only);
RegistrationResult align_fine_only(const Cloud& source, const Cloud& target,
                                   const Eigen::Isometry3d& T_guess, const CoarseFineSettings& s);

}  // namespace bathbench
