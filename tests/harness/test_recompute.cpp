// The independent check (issue 4, "done when"): RMSE and the rigid floor recomputed from a
// record's T_target_source and its sequence regenerated from the record's own "sequence" field,
// with code that shares nothing with bench/harness/metrics.cpp (own barycentric sums, and the
// floor from Horn's quaternion eigenvalue instead of Kabsch's SVD), agree within 2 %.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "bench/harness/runner.hpp"
#include "bench/harness/sequences.hpp"
#include "datasets/sequence/synthetic_sequence.hpp"

namespace bathbench::harness {
namespace {

using nlohmann::json;

struct Recomputed {
  double rmse_mm, floor_mm;
};

Recomputed recompute(const json& record) {
  // Regenerate exactly as `bathbench generate --scenario FILE --set k=v ...` would.
  const json& sequence = record.at("sequence");
  std::vector<std::string> overrides;
  for (const auto& item : sequence.at("set").items()) {
    overrides.push_back(item.key() + "=" + item.value().get<std::string>());
  }
  const auto source = make_synthetic_sequence(sequence.at("scenario"), overrides);
  const int i = record.at("source_frame"), j = record.at("target_frame");
  const PointTable frame = source->frame(i);
  const Mesh mi = source->mesh(i), mj = source->mesh(j);
  Eigen::Matrix4d T;
  for (int k = 0; k < 16; ++k) T(k / 4, k % 4) = record.at("T_target_source")[k];

  std::vector<Eigen::Vector3d> a, b;
  for (std::size_t k = 0; k < frame.size(); ++k) {
    if (frame.label[k] != 2 || frame.face[k] < 0) continue;
    const Eigen::Vector3i tri = mi.triangles[frame.face[k]];
    const double u = frame.u[k], v = frame.v[k];
    const auto at = [&](const Mesh& m) {
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      for (int c = 0; c < 3; ++c) {
        const double w = c == 0 ? 1.0 - u - v : (c == 1 ? u : v);
        p += w * m.vertices[tri[c]].cast<double>();
      }
      return p;
    };
    a.push_back(at(mi));
    b.push_back(at(mj));
  }
  const double n = double(a.size());
  double sum = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    sum += ((T * a[k].homogeneous()).head<3>() - b[k]).squaredNorm();
  }
  // Horn (1987): the best rigid fit leaves sum|a'|^2 + sum|b'|^2 - 2 lambda_max, with a', b'
  // centred and lambda_max the largest eigenvalue of the 4x4 matrix N built from S = sum a' b'^T.
  Eigen::Vector3d ca = Eigen::Vector3d::Zero(), cb = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < a.size(); ++k) {
    ca += a[k] / n;
    cb += b[k] / n;
  }
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  double norms = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    S += (a[k] - ca) * (b[k] - cb).transpose();
    norms += (a[k] - ca).squaredNorm() + (b[k] - cb).squaredNorm();
  }
  const double xx = S(0, 0), xy = S(0, 1), xz = S(0, 2), yx = S(1, 0), yy = S(1, 1), yz = S(1, 2),
               zx = S(2, 0), zy = S(2, 1), zz = S(2, 2);
  Eigen::Matrix4d N;
  N << xx + yy + zz, yz - zy, zx - xz, xy - yx,  //
      yz - zy, xx - yy - zz, xy + yx, zx + xz,   //
      zx - xz, xy + yx, -xx + yy - zz, yz + zy,  //
      xy - yx, zx + xz, yz + zy, -xx - yy + zz;
  const double lambda = Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(N).eigenvalues().maxCoeff();
  return {1000.0 * std::sqrt(sum / n), 1000.0 * std::sqrt(std::max(0.0, norms - 2 * lambda) / n)};
}

TEST(Recompute, RmseAndFloorFromARecordMatchWithinTwoPercent) {
  const std::string dir = std::string(BATHBENCH_SOURCE_DIR) + "/scenarios/";
  const json j = json::parse(R"({"format": "bathbench.suite/1", "repeats": 1, "warmup": 0,
      "protocols": ["pair"],
      "sequence_set": {"frames": 2, "camera.width": 424, "camera.height": 240},
      "sequences": [{"scenario": "../postures/tilt.json", "subjects": ["s1", "s2"]},
                    {"scenario": "../postures/arch.json", "subjects": ["s1"]}],
      "variants": ["icp"], "baselines": []})");
  const Suite suite = parse_suite(j, dir + "suites/recompute.json", "out");
  RunOptions options;
  options.progress = false;
  const json runs = run_suite(suite, options, open_sequence).results.at("runs");
  ASSERT_EQ(runs.size(), 3u);
  for (const json& record : runs) {
    SCOPED_TRACE(record.at("sequence").dump());
    ASSERT_EQ(record.at("status"), "ok");
    const Recomputed again = recompute(record);
    const double rmse = record.at("rmse_mm"), floor_mm = record.at("floor_rmse_mm");
    EXPECT_GT(floor_mm, 0.0);  // the back is not rigid
    EXPECT_NEAR(again.rmse_mm, rmse, 0.02 * rmse);
    EXPECT_NEAR(again.floor_mm, floor_mm, 0.02 * floor_mm);
  }
}

}  // namespace
}  // namespace bathbench::harness
