#include "algorithms/registration/nonrigid_reference.hpp"

#include <cstring>

namespace bathbench {

CloudDigest digest_of(const Cloud& cloud) {
  // 64-bit words of the float bits, each mixed in by a multiply and a shift (an FNV-style chain
  // that takes ~0.05 ms for 35k points; a byte-wise FNV-1a took ten times that).
  CloudDigest d;
  d.size = cloud.points.size();
  std::uint64_t h = 1469598103934665603ull ^ d.size;
  const auto mix = [&h](std::uint64_t w) {
    h = (h ^ w) * 1099511628211ull;
    h ^= h >> 29;
  };
  const auto* bytes = reinterpret_cast<const unsigned char*>(cloud.points.data());
  const std::size_t n = cloud.points.size() * sizeof(Eigen::Vector3f);
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    std::uint64_t w;
    std::memcpy(&w, bytes + i, 8);
    mix(w);
  }
  std::uint64_t tail = 0;
  std::memcpy(&tail, bytes + i, n - i);
  mix(tail);
  std::uint64_t origin[2] = {0, 0};
  std::memcpy(origin, cloud.sensor_origin.data(), sizeof(Eigen::Vector3f));
  mix(origin[0]);
  mix(origin[1]);
  d.hash = h;
  return d;
}

ReferenceGraph::ReferenceGraph(std::vector<Eigen::Vector3d> points,
                               const DeformationGraphSettings& settings)
    : points_(std::move(points)), graph_(points_, settings) {
  skins_.reserve(points_.size());
  for (const auto& x : points_) skins_.push_back(graph_.skin(x));
  solver_ = std::make_unique<EmbeddedDeformationSolver>(graph_, skins_);
}

void ReferenceGraph::start_rigid(const Eigen::Isometry3d& T) {
  const auto& g = graph_.nodes();
  for (int j = 0; j < graph_.size(); ++j) {
    graph_.rotation[j] = T.linear();
    graph_.translation[j] = T * g[j] - g[j];
  }
}

void ReferenceGraph::start_warm(const Eigen::Isometry3d& D) {
  // D (R_j (x - g_j) + g_j + t_j) = D.R R_j (x - g_j) + g_j + [D (g_j + t_j) - g_j]
  const auto& g = graph_.nodes();
  for (int j = 0; j < graph_.size(); ++j) {
    // Back onto SO(3): the products of a session's guesses would leave it slowly otherwise.
    graph_.rotation[j] =
        Eigen::Quaterniond(D.linear() * rotation_[j]).normalized().toRotationMatrix();
    graph_.translation[j] = D * (g[j] + translation_[j]) - g[j];
  }
}

void ReferenceGraph::accept(const Eigen::Isometry3d& T) {
  rotation_ = graph_.rotation;
  translation_ = graph_.translation;
  T_accepted_ = T;
  warm_ = true;
}

}  // namespace bathbench
