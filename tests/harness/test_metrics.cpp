// Golden tests of the metrics (DESIGN.md, metrics): hand-computed cases, a brute-force
// nearest-neighbour oracle, and the Kabsch floor on rigid and non-rigid correspondences.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "bench/harness/error_histogram.hpp"
#include "bench/harness/metrics.hpp"

namespace bathbench::harness {
namespace {

Correspondences four_points() {
  Correspondences c;
  c.source = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  return c;
}

Correspondences four_points_moved() {
  Correspondences c = four_points();
  for (const auto& s : c.source) c.target.push_back(s + Eigen::Vector3d(0.001, 0, 0));
  return c;
}

Eigen::Isometry3d random_rigid(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));  // uniform on SO(3) once normalized
  q.normalize();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q.toRotationMatrix();
  T.translation() = Eigen::Vector3d(n(rng), n(rng), n(rng)) * 0.1;
  return T;
}

TEST(Metrics, SurfacePointIsBarycentric) {
  Mesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}};
  const Eigen::Vector3d p = surface_point(mesh, 0, 0.25f, 0.5f);
  EXPECT_NEAR(p.x(), 0.25, 1e-7);
  EXPECT_NEAR(p.y(), 0.5, 1e-7);
  EXPECT_NEAR(p.z(), 0.0, 1e-12);
  EXPECT_THROW(surface_point(mesh, 1, 0.f, 0.f), std::invalid_argument);
  EXPECT_THROW(surface_point(mesh, -1, 0.f, 0.f), std::invalid_argument);
}

// A pure translation of (3, 0, 4) mm: RMSE 5 mm by hand, the floor 0, all of it translation.
TEST(Metrics, HandComputedTranslation) {
  Correspondences c = four_points();
  for (const auto& s : c.source) c.target.push_back(s + Eigen::Vector3d(0.003, 0.0, 0.004));
  const auto I = Eigen::Isometry3d::Identity();
  const PairMetrics m = evaluate_pair(c, I, I, {}, {});
  EXPECT_NEAR(m.rmse_mm, 5.0, 1e-9);
  EXPECT_NEAR(m.rmse_x_mm, 3.0, 1e-9);
  EXPECT_NEAR(m.rmse_y_mm, 0.0, 1e-9);
  EXPECT_NEAR(m.rmse_z_mm, 4.0, 1e-9);
  EXPECT_NEAR(m.floor_rmse_mm, 0.0, 1e-9);
  EXPECT_NEAR(m.rot_err_deg, 0.0, 1e-6);
  EXPECT_NEAR(m.trans_err_mm, 5.0, 1e-9);
  EXPECT_EQ(m.n_points, 4);
  EXPECT_TRUE(std::isnan(m.nn_rmse_mm));  // no clouds given

  // The per-axis split is in the chair frame: a chair frame whose X is the camera's y and
  // whose Y is the camera's -x moves the 3 mm from x to y.
  Eigen::Isometry3d T_chair_camera = Eigen::Isometry3d::Identity();
  T_chair_camera.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).matrix();
  T_chair_camera.translation() = Eigen::Vector3d(5, 6, 7);  // translation plays no part
  const PairMetrics r = evaluate_pair(c, I, T_chair_camera, {}, {});
  EXPECT_NEAR(r.rmse_x_mm, 0.0, 1e-9);
  EXPECT_NEAR(r.rmse_y_mm, 3.0, 1e-9);
  EXPECT_NEAR(r.rmse_z_mm, 4.0, 1e-9);
  EXPECT_NEAR(r.rmse_mm, 5.0, 1e-9);
}

// Per-point errors of 1, 2 and 2 mm along x: RMSE sqrt((1 + 4 + 4) / 3) = sqrt(3) mm.
TEST(Metrics, HandComputedUnevenErrors) {
  Correspondences c;
  c.source = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  c.target = {{0.001, 0, 0}, {1.002, 0, 0}, {0.002, 1, 0}};
  const auto I = Eigen::Isometry3d::Identity();
  const PairMetrics m = evaluate_pair(c, I, I, {}, {});
  EXPECT_NEAR(m.rmse_mm, std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(m.rmse_x_mm, std::sqrt(3.0), 1e-9);
  // The estimate T = translation by the mean error (5/3 mm) along x does better.
  Eigen::Isometry3d T = I;
  T.translation() = Eigen::Vector3d(0.005 / 3.0, 0, 0);
  const double expected = std::sqrt((std::pow(1 - 5.0 / 3, 2) + 2 * std::pow(2 - 5.0 / 3, 2)) / 3);
  EXPECT_NEAR(evaluate_pair(c, T, I, {}, {}).rmse_mm, expected, 1e-9);
}

TEST(Metrics, KabschRecoversARigidTransformAndTheFloorIsZero) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Isometry3d T = random_rigid(rng);
    Correspondences c;
    for (int k = 0; k < 200; ++k) {
      c.source.emplace_back(u(rng), u(rng), 0.8 + u(rng));
      c.target.push_back(T * c.source.back());
    }
    const Eigen::Isometry3d best = best_rigid_transform(c.source, c.target);
    EXPECT_LT((best.matrix() - T.matrix()).cwiseAbs().maxCoeff(), 1e-9);
    const PairMetrics m = evaluate_pair(c, T, Eigen::Isometry3d::Identity(), {}, {});
    EXPECT_LT(m.floor_rmse_mm, 1e-6);
    EXPECT_LT(m.rmse_mm, 1e-6);
    EXPECT_LT(m.rot_err_deg, 1e-5);
    EXPECT_LT(m.trans_err_mm, 1e-6);
  }
}

TEST(Metrics, KabschNeverReturnsAReflection) {
  // Mirror-symmetric data, whose best orthogonal map would be a reflection.
  Correspondences c;
  c.source = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, -1, -1}};
  for (const auto& s : c.source) c.target.emplace_back(-s.x(), s.y(), s.z());
  const Eigen::Isometry3d best = best_rigid_transform(c.source, c.target);
  EXPECT_NEAR(best.linear().determinant(), 1.0, 1e-9);
}

// A uniform 1 % growth about the centroid of points 1 m from it: by symmetry the best rigid
// transform is the identity, so the floor is exactly 0.01 m = 10 mm: the non-rigid case.
TEST(Metrics, NonRigidFloorIsPositiveAndHandComputed) {
  Correspondences c;
  c.source = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const auto& s : c.source) c.target.push_back(1.01 * s);
  const auto I = Eigen::Isometry3d::Identity();
  const PairMetrics m = evaluate_pair(c, I, I, {}, {});
  EXPECT_NEAR(m.floor_rmse_mm, 10.0, 1e-9);
  EXPECT_NEAR(m.rmse_mm, 10.0, 1e-9);
  EXPECT_NEAR(m.rot_err_deg, 0.0, 1e-6);
  EXPECT_NEAR(m.trans_err_mm, 0.0, 1e-9);
}

// Errors against the best rigid transform: 2 degrees about an axis through the centroid is
// pure rotation error; a (1, 2, 2) mm shift is a 3 mm translation error.
TEST(Metrics, RotationAndTranslationErrorAgainstTheBestRigidTransform) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  const Eigen::Isometry3d T_true = random_rigid(rng);
  Correspondences c;
  for (int k = 0; k < 100; ++k) {
    c.source.emplace_back(u(rng), u(rng), 0.9 + u(rng));
    c.target.push_back(T_true * c.source.back());
  }
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& s : c.source) centroid += s / 100.0;
  const Eigen::Vector3d at = T_true * centroid;
  Eigen::Isometry3d spin = Eigen::Isometry3d::Identity();
  spin.translate(at);
  spin.rotate(Eigen::AngleAxisd(2.0 * M_PI / 180.0, Eigen::Vector3d(1, 2, 3).normalized()));
  spin.translate(-at);
  const auto I = Eigen::Isometry3d::Identity();
  const PairMetrics rotated = evaluate_pair(c, spin * T_true, I, {}, {});
  EXPECT_NEAR(rotated.rot_err_deg, 2.0, 1e-9);
  EXPECT_NEAR(rotated.trans_err_mm, 0.0, 1e-9);
  Eigen::Isometry3d shift = Eigen::Isometry3d::Identity();
  shift.translation() = Eigen::Vector3d(0.001, 0.002, 0.002);
  const PairMetrics shifted = evaluate_pair(c, shift * T_true, I, {}, {});
  EXPECT_NEAR(shifted.trans_err_mm, 3.0, 1e-9);
  EXPECT_NEAR(shifted.rot_err_deg, 0.0, 1e-6);
  EXPECT_NEAR(shifted.rmse_mm, 3.0, 1e-9);
}

double brute_force_nn_rmse(const Points& query, const Points& reference) {
  double sum = 0.0;
  for (const auto& q : query) {
    double best = INFINITY;
    for (const auto& r : reference)
      best = std::min(best, (q.cast<double>() - r.cast<double>()).squaredNorm());
    sum += best;
  }
  return std::sqrt(sum / query.size());
}

TEST(Metrics, NearestNeighbourRmseMatchesBruteForce) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<float> u(-0.2f, 0.2f);
  for (int trial = 0; trial < 5; ++trial) {
    Points reference, query;
    for (int k = 0; k < 1500 + 300 * trial; ++k)
      reference.emplace_back(u(rng), u(rng), 0.9f + 0.1f * u(rng));
    for (int k = 0; k < 800; ++k) query.emplace_back(u(rng), u(rng), 0.9f + 0.1f * u(rng));
    query.emplace_back(1.5f, -2.0f, 3.0f);  // far from everything
    query.push_back(reference[17]);         // exactly on a reference point
    reference.push_back(reference[3]);      // duplicates
    EXPECT_NEAR(nn_rmse_m(query, reference), brute_force_nn_rmse(query, reference), 1e-12);
  }
  EXPECT_TRUE(std::isnan(nn_rmse_m({}, {{0, 0, 0}})));
  EXPECT_TRUE(std::isnan(nn_rmse_m({{0, 0, 0}}, {})));
  EXPECT_NEAR(nn_rmse_m({{0, 0, 0}}, {{0.003f, 0, 0.004f}}), 0.005, 1e-9);
}

// Brute force: per-axis residuals to the nearest reference point, and voxel centroids by a
// linear scan over every point for each cube.
Eigen::Vector3d brute_force_axis_rmse(const Points& query, const Points& reference) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& q : query) {
    double best = INFINITY;
    Eigen::Vector3d best_d = Eigen::Vector3d::Zero();
    for (const auto& r : reference) {
      const Eigen::Vector3d d = r.cast<double>() - q.cast<double>();
      if (d.squaredNorm() < best) {
        best = d.squaredNorm();
        best_d = d;
      }
    }
    sum += best_d.cwiseAbs2();
  }
  return (sum / double(query.size())).cwiseSqrt();
}

TEST(Metrics, PerAxisNearestNeighbourResidualMatchesBruteForce) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<float> u(-0.2f, 0.2f);
  Points reference, query;
  for (int k = 0; k < 2000; ++k) reference.emplace_back(u(rng), u(rng), 0.9f + 0.1f * u(rng));
  for (int k = 0; k < 600; ++k) query.emplace_back(u(rng), u(rng), 0.9f + 0.1f * u(rng));
  const NnResidual r = nn_residual_m(query, reference);
  const Eigen::Vector3d axes = brute_force_axis_rmse(query, reference);
  EXPECT_NEAR(r.x_m, axes.x(), 1e-12);
  EXPECT_NEAR(r.y_m, axes.y(), 1e-12);
  EXPECT_NEAR(r.z_m, axes.z(), 1e-12);
  EXPECT_NEAR(r.rmse_m, brute_force_nn_rmse(query, reference), 1e-12);
  // The axes add up to the total.
  EXPECT_NEAR(r.rmse_m * r.rmse_m, r.x_m * r.x_m + r.y_m * r.y_m + r.z_m * r.z_m, 1e-15);
  // By hand: one query 3 mm off in x and 4 mm in z from its only neighbour.
  const NnResidual hand = nn_residual_m({{0, 0, 0}}, {{0.003f, 0, -0.004f}});
  EXPECT_NEAR(hand.x_m, 0.003, 1e-9);
  EXPECT_NEAR(hand.y_m, 0.0, 1e-12);
  EXPECT_NEAR(hand.z_m, 0.004, 1e-9);
  EXPECT_TRUE(std::isnan(nn_residual_m({}, reference).x_m));
}

TEST(Metrics, VoxelCentroidsMatchBruteForce) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<float> u(-0.05f, 0.05f);
  Points points;
  for (int k = 0; k < 3000; ++k) points.emplace_back(u(rng), u(rng), 0.9f + u(rng));
  const double voxel = 0.01;
  const Points centroids = voxel_centroids(points, voxel);
  // Every cube of the 10 x 10 x 10 grid over the points holds some of 3000 points.
  std::size_t occupied = 0;
  for (int i = -5; i < 5; ++i) {
    for (int j = -5; j < 5; ++j) {
      for (int k = 85; k < 95; ++k) {
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        int n = 0;
        for (const auto& p : points) {
          if (std::floor(p.x() / voxel) == i && std::floor(p.y() / voxel) == j &&
              std::floor(p.z() / voxel) == k) {
            sum += p.cast<double>();
            ++n;
          }
        }
        if (n == 0) continue;
        ++occupied;
        const Eigen::Vector3f expected = (sum / n).cast<float>();
        const bool found = std::any_of(centroids.begin(), centroids.end(), [&](const auto& c) {
          return (c - expected).norm() < 1e-6f;
        });
        EXPECT_TRUE(found) << "cube " << i << " " << j << " " << k;
      }
    }
  }
  EXPECT_EQ(centroids.size(), occupied);
  EXPECT_GT(occupied, 900u);
  EXPECT_THROW(voxel_centroids(points, 0.0), std::invalid_argument);
}

// The voxel residual is measured between the 10 mm centroids of both clouds, the source's
// moved by T: the same cloud moved by exactly T gives 0, the unmoved one the offset.
TEST(Metrics, EvaluatePairVoxelResidualAndAxes) {
  Points source;
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 20; ++j) source.emplace_back(0.0025f * i, 0.0025f * j, 1.0f);
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.0, 0.0, 0.002);
  Points target;
  for (const auto& p : source) target.push_back((T * p.cast<double>()).cast<float>());
  const auto I = Eigen::Isometry3d::Identity();
  const PairMetrics moved = evaluate_pair({}, T, I, source, target);
  EXPECT_NEAR(moved.nn_voxel_rmse_mm, 0.0, 1e-3);
  const PairMetrics still = evaluate_pair({}, I, I, source, target);
  EXPECT_NEAR(still.nn_voxel_rmse_mm, 2.0, 1e-3);  // a 2 mm depth offset, all of it z
  EXPECT_NEAR(still.nn_voxel_rmse_z_mm, 2.0, 1e-3);
  EXPECT_NEAR(still.nn_voxel_rmse_x_mm, 0.0, 1e-3);
  EXPECT_NEAR(still.nn_rmse_z_mm, 2.0, 1e-3);
  EXPECT_NEAR(still.nn_rmse_y_mm, 0.0, 1e-3);
}

// The error split along the true skin normal: a plane z = 1 (normal z) moved by (3, 0, 4) mm
// leaves 4 mm along the normal and 3 mm across it.
TEST(Metrics, NormalAndTangentialSplitByHand) {
  Mesh a;
  a.vertices = {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
  a.triangles = {{0, 1, 2}};
  Mesh b = a;
  for (auto& v : b.vertices) v += Eigen::Vector3f(0.003f, 0, 0.004f);
  PointTable frame;
  frame.xyz = {{0.1f, 0.1f, 1}, {0.3f, 0.1f, 1}, {0.1f, 0.3f, 1}};
  frame.label = {kLabelBack, kLabelBack, kLabelBack};
  frame.face = {0, 0, 0};
  frame.u = {0.1f, 0.3f, 0.1f};
  frame.v = {0.1f, 0.1f, 0.3f};
  frame.width = 3;
  const Correspondences c = ground_truth_correspondences(frame, a, b);
  ASSERT_EQ(c.normal.size(), 3u);
  EXPECT_NEAR(std::abs(c.normal[0].z()), 1.0, 1e-9);
  const auto I = Eigen::Isometry3d::Identity();
  const PairMetrics m = evaluate_pair(c, I, I, {}, {});
  EXPECT_NEAR(m.rmse_mm, 5.0, 1e-4);
  EXPECT_NEAR(m.rmse_normal_mm, 4.0, 1e-4);
  EXPECT_NEAR(m.rmse_tangential_mm, 3.0, 1e-4);
  // A tilted face: normal (0, -1, 1)/sqrt(2); an error of (0, 0, 2) mm is sqrt(2) mm each way.
  Mesh t;
  t.vertices = {{0, 0, 1}, {1, 0, 1}, {0, 1, 2}};
  t.triangles = {{0, 1, 2}};
  Mesh t2 = t;
  for (auto& v : t2.vertices) v += Eigen::Vector3f(0, 0, 0.002f);
  const PairMetrics tilted =
      evaluate_pair(ground_truth_correspondences(frame, t, t2), I, I, {}, {});
  EXPECT_NEAR(tilted.rmse_normal_mm, std::sqrt(2.0), 1e-4);
  EXPECT_NEAR(tilted.rmse_tangential_mm, std::sqrt(2.0), 1e-4);
  // Hand-built correspondences without normals have no split.
  EXPECT_TRUE(std::isnan(evaluate_pair(four_points_moved(), I, I, {}, {}).rmse_normal_mm));
}

TEST(Metrics, EvaluatePairAlignsTheSourceBeforeTheNearestNeighbours) {
  const Points source = {{0, 0, 1}, {0.1f, 0, 1}};
  Points target;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.05, 0, 0);
  for (const auto& p : source) target.push_back((T * p.cast<double>()).cast<float>());
  const auto I = Eigen::Isometry3d::Identity();
  EXPECT_NEAR(evaluate_pair({}, T, I, source, target).nn_rmse_mm, 0.0, 1e-4);
  EXPECT_NEAR(evaluate_pair({}, I, I, source, target).nn_rmse_mm, 50.0, 1e-4);
  const PairMetrics none = evaluate_pair({}, T, I, source, target);
  EXPECT_TRUE(std::isnan(none.rmse_mm));  // fewer than 3 correspondences
  EXPECT_TRUE(std::isnan(none.floor_rmse_mm));
}

// Issue 19: a non-rigid estimate is scored by where it moves each point.
TEST(Metrics, EvaluateMovedEqualsEvaluatePairForARigidMotionBitForBit) {
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  Correspondences truth;
  Points source_back, target_back;
  const Eigen::Isometry3d T_true = random_rigid(rng), T_est = random_rigid(rng) * T_true;
  for (int k = 0; k < 300; ++k) {
    const Eigen::Vector3d p(u(rng), u(rng), 0.9 + 0.1 * u(rng));
    truth.source.push_back(p);
    truth.target.push_back(T_true * p + Eigen::Vector3d(0.0, 0.0, 0.002 * u(rng)));
    truth.normal.push_back(Eigen::Vector3d::UnitZ());
    source_back.push_back(p.cast<float>());
    target_back.push_back((T_true * p).cast<float>());
  }
  const Eigen::Isometry3d T_chair_camera(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
  const PairMetrics a = evaluate_pair(truth, T_est, T_chair_camera, source_back, target_back);
  const MovedSource moved = move_source(unmoved_source(truth, source_back),
                                        [&](const Eigen::Vector3d& p) { return T_est * p; });
  const PairMetrics b = evaluate_moved(truth, moved, T_est, T_chair_camera, target_back);
  for (double PairMetrics::*f :
       {&PairMetrics::rmse_mm, &PairMetrics::rmse_x_mm, &PairMetrics::rmse_normal_mm,
        &PairMetrics::rmse_tangential_mm, &PairMetrics::floor_rmse_mm, &PairMetrics::rot_err_deg,
        &PairMetrics::trans_err_mm, &PairMetrics::nn_rmse_mm, &PairMetrics::nn_voxel_rmse_mm}) {
    EXPECT_EQ(a.*f, b.*f);
  }
  EXPECT_GT(a.rmse_mm, 1.0);
}

TEST(Metrics, EvaluateMovedScoresTheMovedPointsNotTheRigidSummary) {
  Correspondences truth = four_points();
  // A non-rigid truth: each point lifted by 1 mm times its index along z (the normal).
  for (std::size_t k = 0; k < truth.source.size(); ++k) {
    truth.target.push_back(truth.source[k] + Eigen::Vector3d(0, 0, 0.001 * double(k)));
    truth.normal.push_back(Eigen::Vector3d::UnitZ());
  }
  MovedSource exact;
  exact.truth = truth.target;  // a motion that follows the truth exactly
  const PairMetrics m = evaluate_moved(truth, exact, Eigen::Isometry3d::Identity(),
                                       Eigen::Isometry3d::Identity(), {});
  EXPECT_EQ(m.rmse_mm, 0.0);
  EXPECT_GT(m.floor_rmse_mm, 0.1);  // below the rigid floor, which no rigid T reaches
  // Off by 2 mm along z at one point of four: sqrt(4 / 4) = 1 mm, all of it normal.
  exact.truth[1].z() += 0.002;
  const PairMetrics off = evaluate_moved(truth, exact, Eigen::Isometry3d::Identity(),
                                         Eigen::Isometry3d::Identity(), {});
  EXPECT_NEAR(off.rmse_mm, 1.0, 1e-9);
  EXPECT_NEAR(off.rmse_normal_mm, 1.0, 1e-9);
  EXPECT_NEAR(off.rmse_tangential_mm, 0.0, 1e-6);
  exact.truth.pop_back();
  EXPECT_THROW(evaluate_moved(truth, exact, Eigen::Isometry3d::Identity(),
                              Eigen::Isometry3d::Identity(), {}),
               std::invalid_argument);
}

TEST(Metrics, GroundTruthCorrespondencesUseBackPointsWithAFace) {
  Mesh a;
  a.vertices = {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
  a.triangles = {{0, 1, 2}};
  Mesh b = a;
  for (auto& v : b.vertices) v += Eigen::Vector3f(0, 0, 0.01f);
  PointTable frame;
  frame.xyz = {{0.2f, 0.2f, 1.001f}, {0.1f, 0.1f, 1}, {0.3f, 0.1f, 1}, {0.1f, 0.3f, 1}};
  frame.label = {kLabelBack, kLabelBody, kLabelBack, kLabelBack};
  frame.face = {0, 0, -1, 0};
  frame.u = {0.2f, 0.1f, 0.3f, 0.1f};
  frame.v = {0.2f, 0.1f, 0.1f, 0.3f};
  frame.width = 4;
  const Correspondences c = ground_truth_correspondences(frame, a, b);
  ASSERT_EQ(c.size(), 2u);  // the body point and the point without a face are left out
  EXPECT_NEAR(c.source[0].z(), 1.0, 1e-7);  // the noiseless point, not the measured 1.001
  EXPECT_NEAR(c.target[0].z(), 1.01, 1e-6);
  EXPECT_NEAR(c.source[1].x(), 0.1, 1e-7);
  EXPECT_NEAR(c.source[1].y(), 0.3, 1e-7);
  Mesh other = b;
  other.triangles = {{0, 2, 1}};
  EXPECT_THROW(ground_truth_correspondences(frame, a, other), std::invalid_argument);
  frame.face[0] = 5;
  EXPECT_THROW(ground_truth_correspondences(frame, a, b), std::invalid_argument);
}

// Path point errors in 0.5 mm bins: the length of the normal and tangential parts, NaN left out,
// everything past 200 mm in the last bin, the counts cut after the last non-empty bin.
TEST(ErrorHistogram, BinsTheLengthOfEachPointsErrorAndKeepsTheTail) {
  ErrorHistogram h;
  PathError e;
  e.normal_m = {0.0003, 0.003, NAN, 0.0};
  e.tangential_m = {0.0004, 0.004, 0.001, 1.0};  // 0.5 mm, 5 mm, (no error), 1000 mm
  h.add(e);
  h.add_mm(0.49);
  EXPECT_EQ(h.total(), 4);
  const nlohmann::json j = h.to_json();
  EXPECT_EQ(j.at("bin_mm"), 0.5);
  const auto counts = j.at("counts").get<std::vector<long long>>();
  ASSERT_EQ(counts.size(), std::size_t(ErrorHistogram::kBins));  // the 1 m error is in the last
  EXPECT_EQ(counts[0], 1);                                       // 0.49 mm
  EXPECT_EQ(counts[1], 1);                                       // 0.5 mm: [0.5, 1.0)
  EXPECT_EQ(counts[10], 1);                                      // 5 mm
  EXPECT_EQ(counts.back(), 1);
  ErrorHistogram small;
  small.add_mm(1.2);
  EXPECT_EQ(small.to_json().at("counts").size(), 3u);  // bins 0, 1 empty, bin 2 holds 1.2 mm
}

}  // namespace
}  // namespace bathbench::harness
