#include "algorithms/registration/deformation_graph.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <stdexcept>
#include <string>

#include "algorithms/registration/fast_track_map.hpp"

namespace bathbench {
namespace {

// The indices of the `count` nodes nearest to x, nearest first (ties by index: deterministic).
std::vector<int> nearest_nodes(const std::vector<Eigen::Vector3d>& nodes, const Eigen::Vector3d& x,
                               int count, std::vector<double>& d2) {
  d2.resize(nodes.size());
  for (std::size_t j = 0; j < nodes.size(); ++j) d2[j] = (nodes[j] - x).squaredNorm();
  std::vector<int> order(nodes.size());
  std::iota(order.begin(), order.end(), 0);
  const auto closer = [&](int a, int b) { return d2[a] < d2[b] || (d2[a] == d2[b] && a < b); };
  const int k = std::min<int>(count, static_cast<int>(nodes.size()));
  std::partial_sort(order.begin(), order.begin() + k, order.end(), closer);
  order.resize(k);
  return order;
}

}  // namespace

DeformationGraph::DeformationGraph(const std::vector<Eigen::Vector3d>& points,
                                   const DeformationGraphSettings& settings)
    : skin_nodes_(settings.skin_nodes) {
  if (!(settings.node_spacing_m > 0.0))
    throw std::invalid_argument("deformation graph: node_spacing_m must be > 0");
  if (settings.skin_nodes < 1 || settings.skin_nodes > kMaxSkin)
    throw std::invalid_argument("deformation graph: skin_nodes must be 1.." +
                                std::to_string(kMaxSkin));
  Points as_float;
  as_float.reserve(points.size());
  for (const auto& p : points) as_float.push_back(p.cast<float>());
  for (const auto& g : voxel_centroids(as_float, settings.node_spacing_m))
    nodes_.push_back(g.cast<double>());
  if (static_cast<int>(nodes_.size()) < settings.skin_nodes + 1) {
    throw std::invalid_argument("deformation graph: " + std::to_string(nodes_.size()) +
                                " nodes at a spacing of " +
                                std::to_string(settings.node_spacing_m) + " m; at least " +
                                std::to_string(settings.skin_nodes + 1) + " are needed");
  }
  std::set<std::pair<int, int>> pairs;  // ordered: the edge list does not depend on hashing
  std::vector<double> d2;
  for (int j = 0; j < size(); ++j) {
    const auto near = nearest_nodes(nodes_, nodes_[j], settings.node_neighbours + 1, d2);
    for (int k : near) {
      if (k != j) pairs.insert({std::min(j, k), std::max(j, k)});
    }
  }
  for (const auto& [a, b] : pairs) {
    edges_.push_back({a, b});
    edges_.push_back({b, a});
  }
  rotation.assign(nodes_.size(), Eigen::Matrix3d::Identity());
  translation.assign(nodes_.size(), Eigen::Vector3d::Zero());
}

DeformationGraph::Skin DeformationGraph::skin(const Eigen::Vector3d& x) const {
  Skin s;
  if (empty()) return s;
  std::vector<double> d2;
  const auto near = nearest_nodes(nodes_, x, skin_nodes_ + 1, d2);
  s.n = std::min<int>(skin_nodes_, static_cast<int>(near.size()));
  const double d_max = std::sqrt(d2[near.back()]);
  double sum = 0.0;
  for (int i = 0; i < s.n; ++i) {
    s.node[i] = near[i];
    const double r = d_max > 0.0 ? 1.0 - std::sqrt(d2[near[i]]) / d_max : 0.0;
    s.weight[i] = r * r;
    sum += s.weight[i];
  }
  for (int i = 0; i < s.n; ++i) s.weight[i] = sum > 0.0 ? s.weight[i] / sum : 1.0 / s.n;
  return s;
}

Eigen::Vector3d DeformationGraph::warp(const Eigen::Vector3d& x, const Skin& s) const {
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (int i = 0; i < s.n; ++i) {
    const int j = s.node[i];
    out += s.weight[i] * (rotation[j] * (x - nodes_[j]) + nodes_[j] + translation[j]);
  }
  return s.n > 0 ? out : x;
}

Eigen::Vector3d DeformationGraph::warp(const Eigen::Vector3d& x) const {
  return empty() ? x : warp(x, skin(x));
}

}  // namespace bathbench
