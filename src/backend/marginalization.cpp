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

MarginalizationResult marginalize(const std::vector<FactorRef>& factors, const std::vector<double*>& remove,
                                  const std::vector<double*>& constant, double eigenvalue_threshold) {
  MarginalizationResult out;
  out.eigenvalue_threshold = eigenvalue_threshold;

  // Column layout: removed blocks first (in the order given), then kept blocks in order of
  // first appearance (deterministic for a deterministic factor order).
  std::vector<double*> order;
  std::vector<BlockShape> shapes;
  for (double* p : remove) {
    for (const FactorRef& f : factors) {
      for (std::size_t k = 0; k < f.blocks.size(); ++k) {
        if (f.blocks[k] == p && !contains(order, p)) {
          order.push_back(p);
          shapes.push_back(f.shapes[k]);
        }
      }
    }
  }
  const std::size_t num_removed = order.size();
  for (const FactorRef& f : factors) {
    for (std::size_t k = 0; k < f.blocks.size(); ++k) {
      double* p = f.blocks[k];
      if (!contains(order, p) && !contains(constant, p)) {
        order.push_back(p);
        shapes.push_back(f.shapes[k]);
      }
    }
  }
  std::vector<int> offset(order.size() + 1, 0);
  for (std::size_t b = 0; b < order.size(); ++b) offset[b + 1] = offset[b] + shapes[b].tangentSize();
  const int n = offset.back();
  const int m = offset[num_removed];
  if (n == m) return out;  // nothing stays connected

  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd r;
  std::vector<Eigen::MatrixXd> J;
  for (const FactorRef& f : factors) {
    if (!evaluateTangent(f, r, J)) {
      spdlog::warn("marginalize: a factor could not be evaluated; its information is dropped");
      continue;
    }
    for (std::size_t a = 0; a < f.blocks.size(); ++a) {
      const auto ia = std::find(order.begin(), order.end(), f.blocks[a]);
      if (ia == order.end()) continue;  // constant block
      const int oa = offset[ia - order.begin()];
      const int na = static_cast<int>(J[a].cols());
      g.segment(oa, na) += J[a].transpose() * r;
      for (std::size_t c = 0; c < f.blocks.size(); ++c) {
        const auto ic = std::find(order.begin(), order.end(), f.blocks[c]);
        if (ic == order.end()) continue;
        const int oc = offset[ic - order.begin()];
        H.block(oa, oc, na, J[c].cols()) += J[a].transpose() * J[c];
      }
    }
  }

  const int k = n - m;
  Eigen::MatrixXd Hkk = H.bottomRightCorner(k, k);
  Eigen::VectorXd gk = g.tail(k);
  if (m > 0) {
    const Eigen::MatrixXd Hmm = 0.5 * (H.topLeftCorner(m, m) + H.topLeftCorner(m, m).transpose());
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Hmm);
    const Eigen::VectorXd ev = es.eigenvalues();
    Eigen::VectorXd inv = Eigen::VectorXd::Zero(m);
    for (int i = 0; i < m; ++i) inv[i] = ev[i] > eigenvalue_threshold ? 1.0 / ev[i] : 0.0;
    const Eigen::MatrixXd Hmm_inv = es.eigenvectors() * inv.asDiagonal() * es.eigenvectors().transpose();
    const Eigen::MatrixXd Hkm = H.bottomLeftCorner(k, m);
    Hkk -= Hkm * Hmm_inv * Hkm.transpose();
    gk -= Hkm * Hmm_inv * g.head(m);
  }
  Hkk = 0.5 * (Hkk + Hkk.transpose()).eval();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Hkk);
  const Eigen::VectorXd ev = es.eigenvalues();
  std::vector<int> keep;
  for (int i = 0; i < k; ++i) {
    if (ev[i] > eigenvalue_threshold) keep.push_back(i);
  }
  if (keep.empty()) return out;
  const int rank = static_cast<int>(keep.size());
  Eigen::MatrixXd S(rank, k);
  Eigen::VectorXd r0(rank);
  for (int i = 0; i < rank; ++i) {
    const double lambda = ev[keep[i]];
    const Eigen::VectorXd u = es.eigenvectors().col(keep[i]);
    S.row(i) = std::sqrt(lambda) * u.transpose();
    r0[i] = u.dot(gk) / std::sqrt(lambda);
  }

  std::vector<Eigen::VectorXd> x0;
  for (std::size_t b = num_removed; b < order.size(); ++b) {
    x0.push_back(Eigen::Map<const Eigen::VectorXd>(order[b], shapes[b].size));
    out.kept_blocks.push_back(order[b]);
    out.kept_shapes.push_back(shapes[b]);
  }
  out.rank = rank;
  out.prior = std::make_unique<LinearPriorFactor>(out.kept_shapes, std::move(x0), std::move(S), std::move(r0));
  return out;
}

}  // namespace lion
