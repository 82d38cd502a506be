#pragma once
// Numerical check of a factor's tangent-space Jacobians (the ambient Jacobian times the
// manifold's PlusJacobian, as Ceres uses it) against central differences through Plus.
#include <Eigen/Core>
#include <vector>

#include "lion/backend/marginalization.h"
#include "lion/backend/pose_manifold.h"

namespace lion::test {

/// Max over blocks of |J_analytic - J_numeric|_max / max(1, |J_numeric|_max).
inline double maxJacobianError(const FactorRef& f, double h = 1e-6) {
  Eigen::VectorXd r0;
  std::vector<Eigen::MatrixXd> J;
  if (!evaluateTangent(f, r0, J)) return 1e9;
  const int rows = f.cost->num_residuals();
  PoseManifold manifold;
  double worst = 0.0;
  for (std::size_t b = 0; b < f.blocks.size(); ++b) {
    const int n = f.shapes[b].tangentSize();
    const std::vector<double> saved(f.blocks[b], f.blocks[b] + f.shapes[b].size);
    Eigen::MatrixXd Jn(rows, n);
    for (int d = 0; d < n; ++d) {
      Eigen::VectorXd rp(rows), rm(rows);
      for (int sign : {1, -1}) {
        std::vector<double> delta(n, 0.0);
        delta[d] = sign * h;
        if (f.shapes[b].type == BlockType::kPose) {
          manifold.Plus(saved.data(), delta.data(), f.blocks[b]);
        } else {
          for (int k = 0; k < n; ++k) f.blocks[b][k] = saved[k] + delta[k];
        }
        f.cost->Evaluate(f.blocks.data(), sign > 0 ? rp.data() : rm.data(), nullptr);
      }
      std::copy(saved.begin(), saved.end(), f.blocks[b]);
      Jn.col(d) = (rp - rm) / (2.0 * h);
    }
    const double scale = std::max(1.0, Jn.cwiseAbs().maxCoeff());
    worst = std::max(worst, (J[b] - Jn).cwiseAbs().maxCoeff() / scale);
  }
  return worst;
}

}  // namespace lion::test
