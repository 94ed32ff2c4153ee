#include "algorithms/registration/deformation_graph.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "algorithms/registration/fast_track_map.hpp"

namespace bathbench {
namespace {

// The `count` nodes nearest to x (fewer when there are fewer nodes), nearest first, ties by
// index (deterministic): index[i], d2[i] its squared distance; returns how many. One pass with
// an insertion into the short sorted list: the order of sorting every node by (d2, index),
// without sorting (or allocating for) them all, as skin() runs for every source point.
int nearest_nodes(const std::vector<Eigen::Vector3d>& nodes, const Eigen::Vector3d& x, int count,
                  int* index, double* d2) {
  int k = 0;
  for (int j = 0; j < static_cast<int>(nodes.size()); ++j) {
    const double d = (nodes[j] - x).squaredNorm();
    if (k == count && !(d < d2[k - 1])) continue;  // a tie keeps the lower index, kept first
    int pos = k < count ? k++ : count - 1;
    for (; pos > 0 && d < d2[pos - 1]; --pos) {
      d2[pos] = d2[pos - 1];
      index[pos] = index[pos - 1];
    }
    d2[pos] = d;
    index[pos] = j;
  }
  return k;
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
  std::vector<int> near(static_cast<std::size_t>(settings.node_neighbours) + 1);
  std::vector<double> d2(near.size());
  for (int j = 0; j < size(); ++j) {
    const int found =
        nearest_nodes(nodes_, nodes_[j], settings.node_neighbours + 1, near.data(), d2.data());
    for (int i = 0; i < found; ++i) {
      if (near[i] != j) pairs.insert({std::min(j, near[i]), std::max(j, near[i])});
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
  std::array<int, kMaxSkin + 1> near;
  std::array<double, kMaxSkin + 1> d2;
  const int found = nearest_nodes(nodes_, x, skin_nodes_ + 1, near.data(), d2.data());
  s.n = std::min(skin_nodes_, found);
  const double d_max = std::sqrt(d2[found - 1]);
  double sum = 0.0;
  for (int i = 0; i < s.n; ++i) {
    s.node[i] = near[i];
    const double r = d_max > 0.0 ? 1.0 - std::sqrt(d2[i]) / d_max : 0.0;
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
