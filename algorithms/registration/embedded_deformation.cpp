#include "algorithms/registration/embedded_deformation.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace bathbench {
namespace {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

// The upper-triangle 6x6 blocks of J^T W J that the data and the edges touch, found once: the
// sparsity pattern does not change between iterations, so the LDLT's ordering is computed once.
// Block ids in first-use order; node j's diagonal block is added first, so its id is j.
class BlockPattern {
 public:
  explicit BlockPattern(int nodes) : rows_(static_cast<std::size_t>(nodes)) {}
  int index(int a, int b) {  // a <= b; a node's row holds tens of partners: a short scan
    auto& row = rows_[static_cast<std::size_t>(a)];
    for (const auto& [partner, id] : row) {
      if (partner == b) return id;
    }
    row.push_back({b, size()});
    pairs_.push_back({a, b});
    return size() - 1;
  }
  int size() const { return static_cast<int>(pairs_.size()); }
  const std::pair<int, int>& pair(int k) const { return pairs_[k]; }

 private:
  std::vector<std::vector<std::pair<int, int>>> rows_;  // (b, id) of the blocks (a, b)
  std::vector<std::pair<int, int>> pairs_;
};

// H's upper triangle from the blocks, in the entry order of the blocks: built from triplets on
// the first step; later steps write the values into the same places (the pattern is fixed), so
// H is the same matrix, value for value, without sorting the triplets again.
class BlockMatrix {
 public:
  void assemble(const BlockPattern& pattern, const std::vector<Matrix6d>& blocks, double mu,
                int n) {
    std::size_t t = 0;
    const bool first = H_.rows() == 0;
    std::vector<Eigen::Triplet<double>> triplets;
    if (first) triplets.reserve(static_cast<std::size_t>(pattern.size()) * 36);
    for (int id = 0; id < pattern.size(); ++id) {
      const auto [a, b] = pattern.pair(id);
      for (int r = 0; r < 6; ++r) {
        for (int c = 0; c < 6; ++c) {
          if (a == b && c < r) continue;  // the upper triangle only
          const double v = blocks[id](r, c) + (a == b && r == c ? mu : 0.0);
          if (first) {
            triplets.emplace_back(6 * a + r, 6 * b + c, v);
          } else {
            H_.valuePtr()[slot_[t++]] = v;
          }
        }
      }
    }
    if (!first) return;
    H_.resize(6 * n, 6 * n);
    H_.setFromTriplets(triplets.begin(), triplets.end());  // compressed, no duplicates
    slot_.reserve(triplets.size());
    for (const auto& e : triplets) {
      const int* begin = H_.innerIndexPtr() + H_.outerIndexPtr()[e.col()];
      const int* end = H_.innerIndexPtr() + H_.outerIndexPtr()[e.col() + 1];
      slot_.push_back(std::lower_bound(begin, end, e.row()) - H_.innerIndexPtr());
    }
  }
  const Eigen::SparseMatrix<double>& H() const { return H_; }

 private:
  Eigen::SparseMatrix<double> H_;
  std::vector<std::ptrdiff_t> slot_;  // the place in H's values of each block entry
};

}  // namespace

// What depends on the graph and the skinning only: the blocks each point and edge touch, H's
// slots and the LDLT's symbolic analysis (its fill-reducing ordering).
struct EmbeddedDeformationSolver::Cache {
  explicit Cache(int nodes) : pattern(nodes) {}
  BlockPattern pattern;
  std::vector<std::array<int, DeformationGraph::kMaxSkin * DeformationGraph::kMaxSkin>>
      point_blocks;
  std::vector<int> edge_block;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper> ldlt;
  BlockMatrix H;
  bool analysed = false;
};

EmbeddedDeformationSolver::EmbeddedDeformationSolver(
    const DeformationGraph& graph, const std::vector<DeformationGraph::Skin>& skins)
    : nodes_(graph.size()), cache_(std::make_unique<Cache>(graph.size())) {
  const auto& edges = graph.edges();
  BlockPattern& pattern = cache_->pattern;
  auto& point_blocks = cache_->point_blocks;
  auto& edge_block = cache_->edge_block;
  for (int j = 0; j < nodes_; ++j) pattern.index(j, j);  // ids 0..n-1: the diagonal blocks
  point_blocks.resize(skins.size());
  for (std::size_t i = 0; i < skins.size(); ++i) {
    const auto& sk = skins[i];
    for (int a = 0; a < sk.n; ++a) {
      for (int b = 0; b < sk.n; ++b) {
        const int ja = sk.node[a], jb = sk.node[b];
        point_blocks[i][a * sk.n + b] = ja <= jb ? pattern.index(ja, jb) : -1;
      }
    }
  }
  edge_block.resize(edges.size());
  for (std::size_t e = 0; e < edges.size(); ++e)
    edge_block[e] =
        pattern.index(std::min(edges[e].from, edges[e].to), std::max(edges[e].from, edges[e].to));
}

EmbeddedDeformationSolver::~EmbeddedDeformationSolver() = default;

EmbeddedDeformationFit EmbeddedDeformationSolver::fit(
    DeformationGraph& graph, const std::vector<Eigen::Vector3d>& points,
    const std::vector<DeformationGraph::Skin>& skins, const VoxelPlaneMap& map,
    const EmbeddedDeformationSettings& s) {
  if (points.size() != skins.size() || points.size() != cache_->point_blocks.size() ||
      graph.size() != nodes_ || graph.edges().size() != cache_->edge_block.size())
    throw std::invalid_argument(
        "embedded deformation: points, skins or graph differ from the "
        "solver's");
  EmbeddedDeformationFit fit;
  const int n = graph.size();
  if (n == 0 || points.empty()) return fit;
  const auto& g = graph.nodes();
  const auto& edges = graph.edges();
  const BlockPattern& pattern = cache_->pattern;
  const auto& point_blocks = cache_->point_blocks;
  const auto& edge_block = cache_->edge_block;
  const double lambda =
      s.smoothness * static_cast<double>(points.size()) / static_cast<double>(edges.size());

  auto& ldlt = cache_->ldlt;
  BlockMatrix& H = cache_->H;
  std::vector<Matrix6d> blocks(pattern.size());
  Eigen::VectorXd rhs(6 * n);
  std::vector<Vector6d> jac(DeformationGraph::kMaxSkin);
  for (int it = 0; it < s.iterations; ++it) {
    const int level = it < s.coarse_iterations ? map.levels() - 1 : 0;
    for (auto& b : blocks) b.setZero();
    rhs.setZero();
    double sq = 0.0;
    int inliers = 0;
    // Data term: r = n . (x' - c), dr/d(dtheta_j) = w_j (R_j (x - g_j)) x n, dr/d(dt_j) = w_j n.
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto& sk = skins[i];
      const Eigen::Vector3d x = graph.warp(points[i], sk);
      const PlaneCell* cell = map.find(x, level);
      if (cell == nullptr) continue;
      const double r = cell->normal.dot(x - cell->mean);
      if (std::abs(r) > s.gate_m) continue;
      const double k2 = s.kernel_m * s.kernel_m, q = k2 / (k2 + r * r);
      const double w = q * q;  // Geman-McClure IRLS weight
      ++inliers;
      sq += r * r;
      for (int a = 0; a < sk.n; ++a) {
        const int j = sk.node[a];
        const Eigen::Vector3d arm = graph.rotation[j] * (points[i] - g[j]);
        jac[a].head<3>() = sk.weight[a] * arm.cross(cell->normal);
        jac[a].tail<3>() = sk.weight[a] * cell->normal;
        rhs.segment<6>(6 * j) -= w * r * jac[a];
      }
      for (int a = 0; a < sk.n; ++a) {
        for (int b = 0; b < sk.n; ++b) {
          const int id = point_blocks[i][a * sk.n + b];
          if (id >= 0) blocks[id].noalias() += w * jac[a] * jac[b].transpose();
        }
      }
    }
    fit.inliers = inliers;
    fit.rmse_m = inliers > 0 ? std::sqrt(sq / inliers) : 0.0;
    if (inliers == 0) break;
    // E_reg: e = R_j d + g_j + t_j - g_k - t_k, d = g_k - g_j; de/d(dtheta_j) = -[R_j d]x,
    // de/d(dt_j) = I, de/d(dt_k) = -I.
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const int j = edges[e].from, k = edges[e].to;
      const Eigen::Vector3d rd = graph.rotation[j] * (g[k] - g[j]);
      const Eigen::Vector3d res = rd + g[j] + graph.translation[j] - g[k] - graph.translation[k];
      Eigen::Matrix<double, 3, 6> Jj, Jk = Eigen::Matrix<double, 3, 6>::Zero();
      Jj << -skew(rd), Eigen::Matrix3d::Identity();
      Jk.rightCols<3>() = -Eigen::Matrix3d::Identity();
      rhs.segment<6>(6 * j) -= lambda * Jj.transpose() * res;
      rhs.segment<6>(6 * k) -= lambda * Jk.transpose() * res;
      blocks[j].noalias() += lambda * Jj.transpose() * Jj;
      blocks[k].noalias() += lambda * Jk.transpose() * Jk;
      const Matrix6d cross = lambda * (j < k ? Jj.transpose() * Jk : Jk.transpose() * Jj);
      blocks[edge_block[e]] += cross;
    }
    double diag = 0.0;
    for (int j = 0; j < n; ++j) diag += blocks[j].trace();
    const double mu = s.damping * diag / (6.0 * n) + 1e-12;
    H.assemble(pattern, blocks, mu, n);
    if (!cache_->analysed) {
      ldlt.analyzePattern(H.H());
      cache_->analysed = true;
    }
    ldlt.factorize(H.H());
    if (ldlt.info() != Eigen::Success) break;
    const Eigen::VectorXd delta = ldlt.solve(rhs);
    if (!delta.allFinite()) break;
    double largest = 0.0;
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector3d dtheta = delta.segment<3>(6 * j), dt = delta.segment<3>(6 * j + 3);
      const double angle = dtheta.norm();
      if (angle > 0.0) {
        graph.rotation[j] =
            Eigen::AngleAxisd(angle, dtheta / angle).toRotationMatrix() * graph.rotation[j];
      }
      graph.translation[j] += dt;
      largest = std::max(largest, dt.norm() + angle * 0.05);  // 5 cm lever for the turn
    }
    fit.iterations = it + 1;
    if (largest < s.step_epsilon_m && it >= s.coarse_iterations) break;
  }
  return fit;
}

EmbeddedDeformationFit fit_embedded_deformation(DeformationGraph& graph,
                                                const std::vector<Eigen::Vector3d>& points,
                                                const std::vector<DeformationGraph::Skin>& skins,
                                                const VoxelPlaneMap& map,
                                                const EmbeddedDeformationSettings& s) {
  if (points.size() != skins.size())
    throw std::invalid_argument("embedded deformation: points and skins differ in number");
  if (graph.size() == 0 || points.empty()) return EmbeddedDeformationFit{};
  EmbeddedDeformationSolver solver(graph, skins);
  return solver.fit(graph, points, skins, map, s);
}

}  // namespace bathbench
