// Analytic Jacobians of Preintegration::residual() (Forster et al. TRO 2017, App. C), for the
// SO(3) x R^3 pose perturbation documented in preintegration.h.
#include "lion/imu/preintegration.h"

namespace lion {

ImuResidualJacobians Preintegration::residualJacobians(const NavState& i, const ImuBias& bias_i, const NavState& j,
                                                       const ImuBias& /*bias_j*/, const Vec3& g_W) const {
  const Mat3 R_i = i.T_W_B.linear();
  const Mat3 R_j = j.T_W_B.linear();
  const Mat3 R_iT = R_i.transpose();
  const Vec3& p_i = i.T_W_B.translation();
  const Vec3& p_j = j.T_W_B.translation();
  const double T = dt_;

  // rR = Log(E), E = dR(b)^T R_i^T R_j, dR(b) = dR Exp(c), c = dR_dbg (bg_i - bg_lin).
  const Vec3 c = dR_dbg_ * (bias_i.gyro - bias_lin_.gyro);
  const Mat3 E = deltaR(bias_i).transpose() * R_iT * R_j;
  const Vec3 rR = logSO3(E);
  const Mat3 JrInv = rightJacobianInvSO3(rR);

  ImuResidualJacobians J;
  // Rotation residual.
  J.pose_i.block<3, 3>(0, 0) = -JrInv * R_j.transpose() * R_i;
  J.pose_j.block<3, 3>(0, 0) = JrInv;
  J.bias_i.block<3, 3>(0, 3) = -JrInv * E.transpose() * rightJacobianSO3(c) * dR_dbg_;
  // Velocity residual: R_i^T y - dV(b), y = v_j - v_i - g T.
  J.pose_i.block<3, 3>(3, 0) = hat(R_iT * (j.v_W - i.v_W - T * g_W));
  J.v_i.block<3, 3>(3, 0) = -R_iT;
  J.v_j.block<3, 3>(3, 0) = R_iT;
  J.bias_i.block<3, 3>(3, 0) = -dV_dba_;
  J.bias_i.block<3, 3>(3, 3) = -dV_dbg_;
  // Position residual: R_i^T z - dP(b), z = p_j - p_i - v_i T - g T^2 / 2.
  J.pose_i.block<3, 3>(6, 0) = hat(R_iT * (p_j - p_i - T * i.v_W - 0.5 * T * T * g_W));
  J.pose_i.block<3, 3>(6, 3) = -R_iT;
  J.pose_j.block<3, 3>(6, 3) = R_iT;
  J.v_i.block<3, 3>(6, 0) = -T * R_iT;
  J.bias_i.block<3, 3>(6, 0) = -dP_dba_;
  J.bias_i.block<3, 3>(6, 3) = -dP_dbg_;
  // Bias random walk residuals.
  J.bias_i.block<6, 6>(9, 0) = -Eigen::Matrix<double, 6, 6>::Identity();
  J.bias_j.block<6, 6>(9, 0) = Eigen::Matrix<double, 6, 6>::Identity();
  return J;
}

}  // namespace lion
