#include "lion/core/log_limiter.h"
#include "lion/backend/marginalization.h"

#include <spdlog/spdlog.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "lion/backend/pose_manifold.h"

namespace lion {
namespace {
using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

bool contains(const std::vector<double*>& v, const double* p) { return std::find(v.begin(), v.end(), p) != v.end(); }
}  // namespace

bool evaluateTangent(const FactorRef& f, Eigen::VectorXd& residual, std::vector<Eigen::MatrixXd>& jacobians) {
  const int rows = f.cost->num_residuals();
  const std::size_t n = f.blocks.size();
  residual.resize(rows);
  std::vector<RowMat> ambient(n);
  std::vector<double*> jac_ptrs(n);
  for (std::size_t k = 0; k < n; ++k) {
    ambient[k].resize(rows, f.shapes[k].size);
    jac_ptrs[k] = ambient[k].data();
  }
  if (!f.cost->Evaluate(f.blocks.data(), residual.data(), jac_ptrs.data())) return false;
  jacobians.resize(n);
  PoseManifold manifold;
  for (std::size_t k = 0; k < n; ++k) {
    if (f.shapes[k].type == BlockType::kPose) {
      Eigen::Matrix<double, 7, 6, Eigen::RowMajor> P;
      manifold.PlusJacobian(f.blocks[k], P.data());
      jacobians[k] = ambient[k] * P;
    } else {
      jacobians[k] = ambient[k];
    }
  }
  if (f.loss != nullptr) {
    double rho[3];
    f.loss->Evaluate(residual.squaredNorm(), rho);
    const double w = std::sqrt(std::max(rho[1], 0.0));
    residual *= w;
    for (auto& J : jacobians) J *= w;
  }
  return residual.allFinite();
}

namespace {

/// Columns of the linearized system: removed blocks first (in the order given), then the
/// kept blocks in order of first appearance (deterministic for a deterministic factor
/// order). Constant blocks get no columns.
struct ColumnLayout {
  std::vector<double*> order;
  std::vector<BlockShape> shapes;
  std::vector<int> offset;       ///< tangent column of each block; offset.back() = columns()
  std::size_t num_removed = 0;   ///< the first num_removed blocks of order are removed
  int columns() const { return offset.back(); }
  int removedColumns() const { return offset[num_removed]; }
  /// First column of the block, or -1 for a block without columns (constant).
  int column(const double* block) const {
    const auto it = std::find(order.begin(), order.end(), block);
    return it == order.end() ? -1 : offset[it - order.begin()];
  }
};

ColumnLayout columnLayout(const std::vector<FactorRef>& factors, const std::vector<double*>& remove,
                          const std::vector<double*>& constant) {
  ColumnLayout l;
  for (double* p : remove) {
    for (const FactorRef& f : factors) {
      for (std::size_t k = 0; k < f.blocks.size(); ++k) {
        if (f.blocks[k] == p && !contains(l.order, p)) {
          l.order.push_back(p);
          l.shapes.push_back(f.shapes[k]);
        }
      }
    }
  }
  l.num_removed = l.order.size();
  for (const FactorRef& f : factors) {
    for (std::size_t k = 0; k < f.blocks.size(); ++k) {
      double* p = f.blocks[k];
      if (!contains(l.order, p) && !contains(constant, p)) {
        l.order.push_back(p);
        l.shapes.push_back(f.shapes[k]);
      }
    }
  }
  l.offset.assign(l.order.size() + 1, 0);
  for (std::size_t b = 0; b < l.order.size(); ++b) l.offset[b + 1] = l.offset[b] + l.shapes[b].tangentSize();
  return l;
}

/// Gauss-Newton system H dx = -g in the layout's columns.
struct NormalEquations {
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
};

/// H = sum J^T J, g = sum J^T r of the factors at the blocks' current values; a factor that
/// cannot be evaluated is skipped with a warning.
NormalEquations linearize(const std::vector<FactorRef>& factors, const ColumnLayout& layout) {
  const int n = layout.columns();
  NormalEquations e{Eigen::MatrixXd::Zero(n, n), Eigen::VectorXd::Zero(n)};
  Eigen::VectorXd r;
  std::vector<Eigen::MatrixXd> J;
  for (const FactorRef& f : factors) {
    if (!evaluateTangent(f, r, J)) {
      static LogLimiter log(3, 1000.0);
      if (log.allowCounted()) {
        spdlog::warn("marginalize: a factor could not be evaluated; its information is dropped{}", log.suppressedNote());
      }
      continue;
    }
    for (std::size_t a = 0; a < f.blocks.size(); ++a) {
      const int oa = layout.column(f.blocks[a]);
      if (oa < 0) continue;  // constant block
      const int na = static_cast<int>(J[a].cols());
      e.g.segment(oa, na) += J[a].transpose() * r;
      for (std::size_t c = 0; c < f.blocks.size(); ++c) {
        const int oc = layout.column(f.blocks[c]);
        if (oc < 0) continue;
        e.H.block(oa, oc, na, J[c].cols()) += J[a].transpose() * J[c];
      }
    }
  }
  return e;
}

/// The system on the kept columns after eliminating the first m (removed) ones:
///   H* = H_kk - H_km H_mm^+ H_mk,   g* = g_k - H_km H_mm^+ g_m
/// (H_mm^+: pseudo-inverse, eigenvalues at or below the threshold dropped).
NormalEquations schurComplement(const NormalEquations& e, int m, double eigenvalue_threshold) {
  const int k = static_cast<int>(e.g.size()) - m;
  NormalEquations kept{e.H.bottomRightCorner(k, k), e.g.tail(k)};
  if (m > 0) {
    const Eigen::MatrixXd Hmm = 0.5 * (e.H.topLeftCorner(m, m) + e.H.topLeftCorner(m, m).transpose());
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Hmm);
    const Eigen::VectorXd ev = es.eigenvalues();
    Eigen::VectorXd inv = Eigen::VectorXd::Zero(m);
    for (int i = 0; i < m; ++i) inv[i] = ev[i] > eigenvalue_threshold ? 1.0 / ev[i] : 0.0;
    const Eigen::MatrixXd Hmm_inv = es.eigenvectors() * inv.asDiagonal() * es.eigenvectors().transpose();
    const Eigen::MatrixXd Hkm = e.H.bottomLeftCorner(k, m);
    kept.H -= Hkm * Hmm_inv * Hkm.transpose();
    kept.g -= Hkm * Hmm_inv * e.g.head(m);
  }
  return kept;
}

/// The new prior's residual r = S dx + r0 with S^T S = H*, S^T r0 = g*:
/// S = sqrt(Lambda) U^T, r0 = sqrt(Lambda)^-1 U^T g* over the eigenvalues of H* above the
/// threshold (rank = their number; 0: no prior).
struct SquareRootPrior {
  Eigen::MatrixXd S;
  Eigen::VectorXd r0;
  int rank = 0;
};

SquareRootPrior squareRootOf(NormalEquations kept, double eigenvalue_threshold) {
  const int k = static_cast<int>(kept.g.size());
  kept.H = 0.5 * (kept.H + kept.H.transpose()).eval();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(kept.H);
  const Eigen::VectorXd ev = es.eigenvalues();
  std::vector<int> keep;
  for (int i = 0; i < k; ++i) {
    if (ev[i] > eigenvalue_threshold) keep.push_back(i);
  }
  SquareRootPrior p;
  if (keep.empty()) return p;
  p.rank = static_cast<int>(keep.size());
  p.S.resize(p.rank, k);
  p.r0.resize(p.rank);
  for (int i = 0; i < p.rank; ++i) {
    const double lambda = ev[keep[i]];
    const Eigen::VectorXd u = es.eigenvectors().col(keep[i]);
    p.S.row(i) = std::sqrt(lambda) * u.transpose();
    p.r0[i] = u.dot(kept.g) / std::sqrt(lambda);
  }
  return p;
}

}  // namespace

MarginalizationResult marginalize(const std::vector<FactorRef>& factors, const std::vector<double*>& remove,
                                  const std::vector<double*>& constant, double eigenvalue_threshold) {
  MarginalizationResult out;
  out.eigenvalue_threshold = eigenvalue_threshold;
  const ColumnLayout layout = columnLayout(factors, remove, constant);
  const int m = layout.removedColumns();
  if (layout.columns() == m) return out;  // nothing stays connected

  const NormalEquations all = linearize(factors, layout);
  const NormalEquations kept = schurComplement(all, m, eigenvalue_threshold);
  SquareRootPrior root = squareRootOf(kept, eigenvalue_threshold);
  if (root.rank == 0) return out;

  std::vector<Eigen::VectorXd> x0;
  for (std::size_t b = layout.num_removed; b < layout.order.size(); ++b) {
    x0.push_back(Eigen::Map<const Eigen::VectorXd>(layout.order[b], layout.shapes[b].size));
    out.kept_blocks.push_back(layout.order[b]);
    out.kept_shapes.push_back(layout.shapes[b]);
  }
  out.rank = root.rank;
  out.prior = std::make_unique<LinearPriorFactor>(out.kept_shapes, std::move(x0), std::move(root.S), std::move(root.r0));
  return out;
}

}  // namespace lion
