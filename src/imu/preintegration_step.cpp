#include "lion/imu/preintegration_step.h"

namespace lion {

void preintegrationStep(DeltaState& d, const Vec3& acc, const Vec3& omega, double dt) {
  const Vec3 Rm_a = d.R * (expSO3(0.5 * dt * omega) * acc);
  d.p += d.v * dt + 0.5 * dt * dt * Rm_a;
  d.v += dt * Rm_a;
  d.R = d.R * expSO3(omega * dt);
}

PreintegrationStepTerms preintegrationStepTerms(const Mat3& R, const Vec3& omega, double dt) {
  const Vec3 wdt = omega * dt;
  PreintegrationStepTerms t;
  t.dR_inc = expSO3(wdt);
  t.Jr_inc = rightJacobianSO3(wdt);
  t.dR_half = expSO3(0.5 * wdt);
  t.Jr_half = rightJacobianSO3(0.5 * wdt);
  t.R_mid = R * t.dR_half;
  return t;
}

void propagateStepCovariance(Mat9& P, const PreintegrationStepTerms& t, const Vec3& acc, double dt, double qa,
                             double qg) {
  // A = [E 0 0; X I 0; X dt/2, dt I, I] with E = Exp(w dt)^T, X = -dt Rm hat(a) Exp(w dt/2)^T.
  const Mat3 E = t.dR_inc.transpose();
  const Mat3 Rm_acc_hat = t.R_mid * hat(acc);
  const Mat3 X = -dt * Rm_acc_hat * t.dR_half.transpose();
  const Mat3 XT = X.transpose();
  const double hdt = 0.5 * dt;
  const Mat3 P00 = P.block<3, 3>(0, 0), P01 = P.block<3, 3>(0, 3), P02 = P.block<3, 3>(0, 6);
  const Mat3 P11 = P.block<3, 3>(3, 3), P12 = P.block<3, 3>(3, 6), P22 = P.block<3, 3>(6, 6);
  const Mat3 P10 = P01.transpose(), P20 = P02.transpose(), P21 = P12.transpose();
  // M = A P (block rows).
  const Mat3 XP0 = X * P00, XP1 = X * P01, XP2 = X * P02;
  const Mat3 M00 = E * P00, M01 = E * P01, M02 = E * P02;
  const Mat3 M10 = XP0 + P10, M11 = XP1 + P11, M12 = XP2 + P12;
  const Mat3 M20 = hdt * XP0 + dt * P10 + P20, M21 = hdt * XP1 + dt * P11 + P21, M22 = hdt * XP2 + dt * P12 + P22;
  // N = M A^T (upper blocks).
  const Mat3 M00XT = M00 * XT, M10XT = M10 * XT, M20XT = M20 * XT;
  Mat3 N00 = M00 * E.transpose();
  Mat3 N01 = M00XT + M01;
  Mat3 N02 = hdt * M00XT + dt * M01 + M02;
  Mat3 N11 = M10XT + M11;
  Mat3 N12 = hdt * M10XT + dt * M11 + M12;
  Mat3 N22 = hdt * M20XT + dt * M21 + M22;
  // Accelerometer noise: B_acc = [0; dt Rm; dt^2/2 Rm], Rm Rm^T = I.
  const double dt2 = dt * dt;
  N11.diagonal().array() += qa * dt2;
  N12.diagonal().array() += qa * 0.5 * dt2 * dt;
  N22.diagonal().array() += qa * 0.25 * dt2 * dt2;
  // Gyroscope noise: B_gyro = [U; V; V dt/2], U = dt Jr, V = -dt^2/2 Rm hat(a) Jr(w dt/2).
  const Mat3 U = dt * t.Jr_inc;
  const Mat3 V = (-0.5 * dt2) * Rm_acc_hat * t.Jr_half;
  const Mat3 UVT = qg * U * V.transpose(), VVT = qg * V * V.transpose();
  N00 += qg * U * U.transpose();
  N01 += UVT;
  N02 += hdt * UVT;
  N11 += VVT;
  N12 += hdt * VVT;
  N22 += (hdt * hdt) * VVT;
  P.block<3, 3>(0, 0) = 0.5 * (N00 + N00.transpose());
  P.block<3, 3>(3, 3) = 0.5 * (N11 + N11.transpose());
  P.block<3, 3>(6, 6) = 0.5 * (N22 + N22.transpose());
  P.block<3, 3>(0, 3) = N01;
  P.block<3, 3>(3, 0) = N01.transpose();
  P.block<3, 3>(0, 6) = N02;
  P.block<3, 3>(6, 0) = N02.transpose();
  P.block<3, 3>(3, 6) = N12;
  P.block<3, 3>(6, 3) = N12.transpose();
}

PreintegrationStepJacobians preintegrationStepJacobians(const Mat3& R, const Vec3& acc, const Vec3& omega,
                                                        double dt) {
  PreintegrationStepJacobians J;
  const PreintegrationStepTerms t = preintegrationStepTerms(R, omega, dt);
  J.dR_inc = t.dR_inc;
  J.Jr_inc = t.Jr_inc;
  J.dR_half = t.dR_half;
  J.Jr_half = t.Jr_half;
  J.R_mid = t.R_mid;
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
