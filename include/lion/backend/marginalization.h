#pragma once
/// Marginalization by Schur complement: the factors touching the blocks to remove are
/// linearized at the current values, H = sum J^T J and g = sum J^T r are formed over the
/// removed (m) and remaining connected (k) blocks, and
///   H* = H_kk - H_km H_mm^+ H_mk,   g* = g_k - H_km H_mm^+ g_m
/// become a LinearPriorFactor r = S dx + r0 with S = sqrt(Lambda) U^T, r0 = sqrt(Lambda)^-1 U^T g*
/// (H* = U Lambda U^T, eigenvalues below a threshold dropped), as in VINS-Mono.
#include <ceres/cost_function.h>
#include <ceres/loss_function.h>

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "lion/backend/linear_prior.h"

namespace lion {

/// A cost function and the parameter blocks it is evaluated on (with their shapes).
struct FactorRef {
  const ceres::CostFunction* cost = nullptr;
  std::vector<double*> blocks;
  std::vector<BlockShape> shapes;
  const ceres::LossFunction* loss = nullptr;  ///< robust kernel, or null
};

/// Residual and tangent-space Jacobians (one per block, rows x tangentSize) of a factor at
/// the blocks' current values. With a robust kernel both are scaled by sqrt(rho'(|r|^2))
/// (iteratively-reweighted form). Returns false when the cost function fails.
bool evaluateTangent(const FactorRef& f, Eigen::VectorXd& residual, std::vector<Eigen::MatrixXd>& jacobians);

struct MarginalizationResult {
  std::unique_ptr<LinearPriorFactor> prior;  ///< null when nothing stays connected
  std::vector<double*> kept_blocks;          ///< the prior's parameter blocks, in order
  std::vector<BlockShape> kept_shapes;
  int rank = 0;                              ///< residual dimension of the prior
  double eigenvalue_threshold = 1e-8;        ///< eigenvalues of H* at or below are dropped
};

/// Marginalizes `remove` out of `factors` (every factor passed is consumed: pass exactly the
/// factors touching the removed blocks). Blocks in `constant` are held fixed (no columns).
MarginalizationResult marginalize(const std::vector<FactorRef>& factors, const std::vector<double*>& remove,
                                  const std::vector<double*>& constant, double eigenvalue_threshold = 1e-8);

}  // namespace lion
