#pragma once
// Test helpers for tests/sequence: a closed ellipsoid "body" (independent of the procedural
// body), a scenario path helper and byte-exact comparisons.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "datasets/sequence/synthetic_sequence.hpp"

namespace bathbench::test {

/// An ellipsoid sitting on the seat; its posterior half (facing the camera) is labelled back.
/// It ignores the posture, so only the scenario's rigid motion moves it.
class EllipsoidBody final : public Body {
 public:
  const BodySurface& rest() const override {
    static const BodySurface surface = pose(Posture{});
    return surface;
  }
  BodySurface pose(const Posture& /*posture*/) const override {
    constexpr int kRings = 60, kSegments = 90;
    const Eigen::Vector3d centre(0.0, 0.34, 0.0), radii(0.17, 0.30, 0.12);
    BodySurface s;
    for (int r = 0; r <= kRings; ++r) {
      const double th = M_PI * r / kRings;
      for (int k = 0; k < kSegments; ++k) {
        const double ph = 2.0 * M_PI * k / kSegments;
        const Eigen::Vector3d n(std::sin(th) * std::cos(ph), std::cos(th),
                                std::sin(th) * std::sin(ph));
        s.mesh.vertices.push_back((centre + radii.cwiseProduct(n)).cast<float>());
      }
    }
    for (int r = 0; r < kRings; ++r) {
      for (int k = 0; k < kSegments; ++k) {
        const int a = r * kSegments + k, b = r * kSegments + (k + 1) % kSegments;
        const int c = a + kSegments, d = b + kSegments;
        for (const Eigen::Vector3i& t : {Eigen::Vector3i(a, c, b), Eigen::Vector3i(b, c, d)}) {
          const Eigen::Vector3f mid =
              (s.mesh.vertices[t[0]] + s.mesh.vertices[t[1]] + s.mesh.vertices[t[2]]) / 3.0f;
          s.mesh.triangles.push_back(t);
          s.triangle_label.push_back(mid.z() > 0.03f && mid.y() > 0.1f ? kLabelBack : kLabelBody);
        }
      }
    }
    return s;
  }
};

inline std::string source_path(const std::string& relative) {
  return std::string(BATHBENCH_SOURCE_DIR) + "/" + relative;
}

/// A synthetic sequence of a scenario file with the ellipsoid body.
inline std::unique_ptr<SyntheticSequence> ellipsoid_sequence(
    const std::string& scenario_path, const std::vector<std::string>& set = {}) {
  return std::make_unique<SyntheticSequence>(load_scenario(scenario_path, set),
                                             std::make_unique<EllipsoidBody>());
}

template <typename T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

inline bool same_cloud(const PointTable& a, const PointTable& b) {
  return a.width == b.width && a.height == b.height && same_bytes(a.xyz, b.xyz) &&
         same_bytes(a.label, b.label) && same_bytes(a.face, b.face) && same_bytes(a.u, b.u) &&
         same_bytes(a.v, b.v);
}

inline std::string file_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

/// A fresh empty folder under the build tree.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const std::filesystem::path p =
      std::filesystem::path(BATHBENCH_BINARY_DIR) / "test_scratch" / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

/// The point (1-u-v)A + uB + vC of a mesh triangle.
inline Eigen::Vector3d surface_point(const Mesh& m, int face, float u, float v) {
  const Eigen::Vector3i& t = m.triangles.at(static_cast<std::size_t>(face));
  return (1.0 - u - v) * m.vertices[t[0]].cast<double>() +
         double(u) * m.vertices[t[1]].cast<double>() + double(v) * m.vertices[t[2]].cast<double>();
}

}  // namespace bathbench::test
