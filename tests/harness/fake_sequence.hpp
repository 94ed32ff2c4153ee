#pragma once
// A small SequenceSource for the harness tests: a bumpy 20 x 16 cm sheet in front of the camera
// that moves rigidly from frame to frame and, when `bend_m` > 0, also bends (not rigid). Points
// are the sheet sampled at seeded barycentric coordinates plus seeded noise; every 10th point
// is labelled body (3), one point is NaN, so that the harness has something to filter.
#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "datasets/sequence/sequence.hpp"

namespace bathbench::test {

struct FakeMotion {
  int frames = 4;
  double total_angle_deg = 6.0;  // about the axis below, spread evenly over the frames
  Eigen::Vector3d axis = Eigen::Vector3d(0.2, 1.0, 0.1).normalized();
  Eigen::Vector3d total_translation_m = Eigen::Vector3d(0.015, -0.01, 0.02);
  double bend_m = 0.0;  // z displacement at the sheet's edge in the last frame
  double noise_m = 0.0005;
  int samples_per_triangle = 10;
  uint64_t seed = 7;
};

class FakeSequence final : public SequenceSource {
 public:
  explicit FakeSequence(FakeMotion motion) : motion_(motion) {
    info_.name = "fake";
    info_.posture = "tilt";
    info_.frame_count = motion.frames;
    info_.has_meshes = true;
    info_.generator = {{"subject", "s1"}, {"seed", std::to_string(motion.seed)}};
    // Chair frame: Y up, Z toward the camera; the camera looks along -Z_chair with y down.
    Eigen::Matrix3d R;
    R << 1, 0, 0, 0, -1, 0, 0, 0, -1;
    info_.T_chair_camera.linear() = R;
    info_.T_chair_camera.translation() = Eigen::Vector3d(0.0, 0.5, 0.86);
    for (int i = 0; i < motion.frames; ++i) info_.frame_times_s.push_back(i / 15.0);
    const int nx = 11, ny = 9;
    for (int y = 0; y < ny; ++y) {
      for (int x = 0; x < nx; ++x) {
        const double px = -0.1 + 0.2 * x / (nx - 1), py = -0.08 + 0.16 * y / (ny - 1);
        const double pz = 0.85 + 0.015 * std::sin(32.0 * px) * std::cos(26.0 * py) + 0.4 * px * px;
        base_.vertices.emplace_back(float(px), float(py), float(pz));
      }
    }
    for (int y = 0; y + 1 < ny; ++y) {
      for (int x = 0; x + 1 < nx; ++x) {
        const int a = y * nx + x;
        base_.triangles.emplace_back(a, a + 1, a + nx);
        base_.triangles.emplace_back(a + 1, a + nx + 1, a + nx);
      }
    }
  }

  const SequenceInfo& info() const override { return info_; }

  Mesh mesh(int index) const override {
    const double s = motion_.frames > 1 ? double(index) / (motion_.frames - 1) : 0.0;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    const Eigen::Vector3d centre(0.0, 0.0, 0.85);
    T.translate(centre + s * motion_.total_translation_m);
    T.rotate(Eigen::AngleAxisd(s * motion_.total_angle_deg * M_PI / 180.0, motion_.axis));
    T.translate(-centre);
    Mesh out = base_;
    for (auto& v : out.vertices) {
      Eigen::Vector3d p = v.cast<double>();
      p.z() += s * motion_.bend_m * (p.x() / 0.1) * (p.x() / 0.1);
      v = (T * p).cast<float>();
    }
    return out;
  }

  PointTable frame(int index) const override {
    const Mesh m = mesh(index);
    std::mt19937_64 rng(motion_.seed * 1000003ULL + uint64_t(index));
    std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
    std::normal_distribution<float> noise(0.0f, float(motion_.noise_m));
    PointTable t;
    for (int f = 0; f < int(m.triangles.size()); ++f) {
      for (int k = 0; k < motion_.samples_per_triangle; ++k) {
        float u = uniform(rng), v = uniform(rng);
        if (u + v > 1.0f) {
          u = 1.0f - u;
          v = 1.0f - v;
        }
        const Eigen::Vector3i& tri = m.triangles[f];
        const Eigen::Vector3f p =
            (1 - u - v) * m.vertices[tri[0]] + u * m.vertices[tri[1]] + v * m.vertices[tri[2]];
        t.xyz.push_back(p + Eigen::Vector3f(noise(rng), noise(rng), noise(rng)));
        t.label.push_back(t.xyz.size() % 10 == 0 ? kLabelBody : kLabelBack);
        t.face.push_back(f);
        t.u.push_back(u);
        t.v.push_back(v);
      }
    }
    const float nan = std::nanf("");
    t.xyz.emplace_back(nan, nan, nan);
    t.label.push_back(kLabelBack);
    t.face.push_back(-1);
    t.u.push_back(0);
    t.v.push_back(0);
    t.width = uint32_t(t.xyz.size());
    return t;
  }

  std::optional<PointTable> background() const override { return std::nullopt; }

 private:
  FakeMotion motion_;
  SequenceInfo info_;
  Mesh base_;
};

}  // namespace bathbench::test
