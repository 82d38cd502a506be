#pragma once
/// IMU pre-integration factor between keyframes i and j (15-dim residual, analytic
/// Jacobians). Parameter blocks: pose_i (7, PoseManifold), speed_bias_i (9), pose_j (7),
/// speed_bias_j (9); speed_bias = [v_W (m/s), b_a (m/s^2), b_g (rad/s)].
///
/// Residual and Jacobians: Preintegration::residual() / residualJacobians() ([rR, rv, rp,
/// rba, rbg], Forster et al.), whitened
/// by the inverse square root of Preintegration::covariance() (bias random walk included):
///   rR = Log(dR(b_g,i)^T R_i^T R_j)
///   rv = R_i^T (v_j - v_i - g dt) - dV(b_i)
///   rp = R_i^T (p_j - p_i - v_i dt - g dt^2 / 2) - dP(b_i)
///   rba = b_a,j - b_a,i, rbg = b_g,j - b_g,i
#include <ceres/sized_cost_function.h>

#include "lion/imu/preintegration.h"

namespace lion {

class ImuFactor final : public ceres::SizedCostFunction<15, 7, 9, 7, 9> {
 public:
  /// Copies the pre-integration; g_W is gravity in W, e.g. (0, 0, -9.81) [m/s^2].
  ImuFactor(const Preintegration& preint, const Vec3& g_W);

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

  const Preintegration& preintegration() const { return preint_; }
  /// Upper-triangular L with L^T L = covariance^-1.
  const Mat15& sqrtInformation() const { return sqrt_info_; }

 private:
  Preintegration preint_;
  Vec3 g_W_;
  Mat15 sqrt_info_;
};

}  // namespace lion
