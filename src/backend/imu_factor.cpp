#include "lion/core/log_limiter.h"
#include "lion/backend/imu_factor.h"

#include <spdlog/spdlog.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "lion/backend/pose_manifold.h"

namespace lion {
namespace {
using RowMat15x6 = Eigen::Matrix<double, 15, 6, Eigen::RowMajor>;
using RowMat15x9 = Eigen::Matrix<double, 15, 9, Eigen::RowMajor>;

Mat15 sqrtInverse(const Mat15& cov) {
  const Mat15 sym = 0.5 * (cov + cov.transpose());
  Eigen::SelfAdjointEigenSolver<Mat15> es(sym);
  Vec15 ev = es.eigenvalues();
  const double floor = std::max(1e-30, 1e-15 * ev.maxCoeff());
  if (ev.minCoeff() <= floor) {
    static LogLimiter log(3, 1000.0);
    if (log.allowCounted()) {
      spdlog::warn("ImuFactor: pre-integration covariance not positive definite (min eigenvalue {:.3g}); clamped{}",
                   ev.minCoeff(), log.suppressedNote());
    }
  }
  for (int k = 0; k < 15; ++k) ev[k] = 1.0 / std::sqrt(std::max(ev[k], floor));
  // S = diag(1/sqrt(lambda)) U^T satisfies S^T S = cov^-1.
  return ev.asDiagonal() * es.eigenvectors().transpose();
}
}  // namespace

ImuFactor::ImuFactor(const Preintegration& preint, const Vec3& g_W)
    : preint_(preint), g_W_(g_W), sqrt_info_(sqrtInverse(preint.covariance())) {}

bool ImuFactor::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const Pose T_i = paramsToPose(parameters[0]);
  const Pose T_j = paramsToPose(parameters[2]);
  const Eigen::Map<const Eigen::Matrix<double, 9, 1>> sb_i(parameters[1]);
  const Eigen::Map<const Eigen::Matrix<double, 9, 1>> sb_j(parameters[3]);

  NavState x_i, x_j;
  x_i.T_W_B = T_i;
  x_i.v_W = sb_i.segment<3>(0);
  x_j.T_W_B = T_j;
  x_j.v_W = sb_j.segment<3>(0);
  ImuBias b_i, b_j;
  b_i.acc = sb_i.segment<3>(3);
  b_i.gyro = sb_i.segment<3>(6);
  b_j.acc = sb_j.segment<3>(3);
  b_j.gyro = sb_j.segment<3>(6);

  const Vec15 r = preint_.residual(x_i, b_i, x_j, b_j, g_W_);
  Eigen::Map<Vec15> res_map(residuals);
  res_map = sqrt_info_ * r;
  if (jacobians == nullptr) return true;

  // Analytic Jacobians (Forster et al.) for the PoseManifold perturbation, then whitened.
  const ImuResidualJacobians Jr = preint_.residualJacobians(x_i, b_i, x_j, b_j, g_W_);
  if (jacobians[0] != nullptr) {
    const RowMat15x6 Jw = sqrt_info_ * Jr.pose_i;
    poseTangentToAmbient(parameters[0], Jw.data(), 15, jacobians[0]);
  }
  if (jacobians[1] != nullptr) {
    Eigen::Map<RowMat15x9> J_map(jacobians[1]);
    J_map.leftCols<3>() = sqrt_info_ * Jr.v_i;
    J_map.rightCols<6>() = sqrt_info_ * Jr.bias_i;
  }
  if (jacobians[2] != nullptr) {
    const RowMat15x6 Jw = sqrt_info_ * Jr.pose_j;
    poseTangentToAmbient(parameters[2], Jw.data(), 15, jacobians[2]);
  }
  if (jacobians[3] != nullptr) {
    Eigen::Map<RowMat15x9> J_map(jacobians[3]);
    J_map.leftCols<3>() = sqrt_info_ * Jr.v_j;
    J_map.rightCols<6>() = sqrt_info_ * Jr.bias_j;
  }
  return true;
}

}  // namespace lion
