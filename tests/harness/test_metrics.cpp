// Golden tests of the metrics (DESIGN.md, metrics): hand-computed cases, a brute-force
// nearest-neighbour oracle, and the Kabsch floor on rigid and non-rigid correspondences.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bench/harness/metrics.hpp"

namespace bathbench::harness {
namespace {

Correspondences four_points() {
  Correspondences c;
  c.source = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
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

}  // namespace
}  // namespace bathbench::harness
