#include "lion/imu/preintegration_step.h"

namespace lion {

void preintegrationStep(DeltaState& d, const Vec3& acc, const Vec3& omega, double dt) {
  const Vec3 Rm_a = d.R * (expSO3(0.5 * dt * omega) * acc);
  d.p += d.v * dt + 0.5 * dt * dt * Rm_a;
  d.v += dt * Rm_a;
  d.R = d.R * expSO3(omega * dt);
}

PreintegrationStepJacobians preintegrationStepJacobians(const Mat3& R, const Vec3& acc, const Vec3& omega,
                                                        double dt) {
  PreintegrationStepJacobians J;
  const Vec3 wdt = omega * dt;
  J.dR_inc = expSO3(wdt);
  J.Jr_inc = rightJacobianSO3(wdt);
  J.dR_half = expSO3(0.5 * wdt);
  J.Jr_half = rightJacobianSO3(0.5 * wdt);
  J.R_mid = R * J.dR_half;
  const Mat3 Rm_acc_hat = J.R_mid * hat(acc);
  const double dt2 = dt * dt;
  // A: [dphi, dv, dp] -> [dphi+, dv+, dp+]. R Exp(phi) Exp(w dt/2) = Rm Exp(Exp(w dt/2)^T phi).
  const Mat3 Rm_acc_hat_half_T = Rm_acc_hat * J.dR_half.transpose();
  J.A.block<3, 3>(0, 0) = J.dR_inc.transpose();
  J.A.block<3, 3>(3, 0) = -dt * Rm_acc_hat_half_T;
  J.A.block<3, 3>(6, 0) = -0.5 * dt2 * Rm_acc_hat_half_T;
  J.A.block<3, 3>(6, 3) = dt * Mat3::Identity();
  // B: measurement errors. Exp((w + n) dt/2) ~= Exp(w dt/2) Exp(Jr(w dt/2) n dt/2).
  const Mat3 Rm_acc_hat_Jh = (0.5 * dt) * Rm_acc_hat * J.Jr_half;
  J.B_gyro.block<3, 3>(0, 0) = dt * J.Jr_inc;
  J.B_gyro.block<3, 3>(3, 0) = -dt * Rm_acc_hat_Jh;
  J.B_gyro.block<3, 3>(6, 0) = -0.5 * dt2 * Rm_acc_hat_Jh;
  J.B_acc.block<3, 3>(3, 0) = dt * J.R_mid;
  J.B_acc.block<3, 3>(6, 0) = 0.5 * dt2 * J.R_mid;
  return J;
}

}  // namespace lion
