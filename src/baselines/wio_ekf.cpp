#include "lion/baselines/wio_ekf.h"

#include <Eigen/Cholesky>

namespace lion {

WioEkf::WioEkf(const ImuNoise& noise, const Vec3& g_W, const Pose& T_B_O) : noise_(noise), g_W_(g_W), T_B_O_(T_B_O) {}

void WioEkf::reset(const WioState& state, const Mat15& covariance) {
  x_ = state;
  x_.q_W_B.normalize();
  P_ = covariance;
}

WioEkf::Mat15 WioEkf::transition(const Vec3& acc_B, const Vec3& omega_B, double dt) const {
  const Vec3 a = acc_B - x_.bias.acc;
  const Vec3 w = omega_B - x_.bias.gyro;
  const Mat3 R = R_W_B();
  const Mat3 Ra = R * hat(a);
  Mat15 F = Mat15::Identity();
  F.block<3, 3>(0, 0) = expSO3(w * dt).transpose();
  F.block<3, 3>(0, 12) = -rightJacobianSO3(w * dt) * dt;
  F.block<3, 3>(3, 0) = -Ra * dt;
  F.block<3, 3>(3, 9) = -R * dt;
  F.block<3, 3>(6, 0) = -0.5 * Ra * dt * dt;
  F.block<3, 3>(6, 3) = Mat3::Identity() * dt;
  F.block<3, 3>(6, 9) = -0.5 * R * dt * dt;
  if (heading_locked_) {
    // The velocity measurements pin the velocity to the body axes (heading taken as known),
    // so a heading error turns the true path: dp_true - dp = -R [v_B]x P_up dphi dt.
    const Vec3 up_B = R.transpose() * Vec3::UnitZ();
    F.block<3, 3>(6, 0) += -R * hat(R.transpose() * x_.v_W) * (up_B * up_B.transpose()) * dt;
  }
  return F;
}

void WioEkf::predict(const Vec3& acc_B, const Vec3& omega_B, double dt) {
  const Mat15 F = transition(acc_B, omega_B, dt);
  const Vec3 a = acc_B - x_.bias.acc;
  const Vec3 w = omega_B - x_.bias.gyro;
  const Mat3 R = R_W_B();

  // Noise input: [gyro white, accel white, accel bias walk, gyro bias walk], discrete
  // variances for measurements held over dt.
  Eigen::Matrix<double, kDim, 12> G = Eigen::Matrix<double, kDim, 12>::Zero();
  G.block<3, 3>(0, 0) = rightJacobianSO3(w * dt) * dt;
  G.block<3, 3>(3, 3) = R * dt;
  G.block<3, 3>(6, 3) = 0.5 * R * dt * dt;
  G.block<3, 3>(9, 6) = Mat3::Identity();
  G.block<3, 3>(12, 9) = Mat3::Identity();
  Eigen::Matrix<double, 12, 1> q;
  q << Vec3::Constant(noise_.gyro_noise_density * noise_.gyro_noise_density / dt),
      Vec3::Constant(noise_.accel_noise_density * noise_.accel_noise_density / dt),
      Vec3::Constant(noise_.accel_random_walk * noise_.accel_random_walk * dt),
      Vec3::Constant(noise_.gyro_random_walk * noise_.gyro_random_walk * dt);

  // Nominal state.
  const Vec3 acc_W = R * a + g_W_;
  x_.p_W += x_.v_W * dt + 0.5 * acc_W * dt * dt;
  x_.v_W += acc_W * dt;
  x_.q_W_B = (x_.q_W_B * expQuat(w * dt)).normalized();

  P_ = F * P_ * F.transpose() + G * q.asDiagonal() * G.transpose();
  P_ = 0.5 * (P_ + P_.transpose());
}

Vec3 WioEkf::wheelVelocity(const Vec3& omega_B) const {
  const Vec3 w = omega_B - x_.bias.gyro;
  return T_B_O_.linear().transpose() * (R_W_B().transpose() * x_.v_W + w.cross(T_B_O_.translation()));
}

WioEkf::Mat3x15 WioEkf::wheelVelocityJacobian(const Vec3& /*omega_B*/) const {
  const Mat3 R_O_B = T_B_O_.linear().transpose();
  const Mat3 R = R_W_B();
  Mat3x15 H = Mat3x15::Zero();
  H.block<3, 3>(0, 0) = R_O_B * hat(R.transpose() * x_.v_W);
  H.block<3, 3>(0, 3) = R_O_B * R.transpose();
  H.block<3, 3>(0, 12) = R_O_B * hat(T_B_O_.translation());
  return H;
}

double WioEkf::wheelYawRate(const Vec3& omega_B) const {
  return (T_B_O_.linear().transpose() * (omega_B - x_.bias.gyro)).z();
}

WioEkf::Mat1x15 WioEkf::wheelYawRateJacobian() const {
  Mat1x15 H = Mat1x15::Zero();
  H.block<1, 3>(0, 12) = -T_B_O_.linear().col(2).transpose();
  return H;
}

template <int M>
double WioEkf::update(const Eigen::Matrix<double, M, 1>& r, const Eigen::Matrix<double, M, kDim>& H,
                      const Eigen::Matrix<double, M, M>& Rm, double gate, bool* applied,
                      const Mat15* gain_mask) {
  using MatM = Eigen::Matrix<double, M, M>;
  const Eigen::Matrix<double, kDim, M> PHt = P_ * H.transpose();
  const MatM S = H * PHt + Rm;
  const Eigen::LDLT<MatM> ldlt(S);
  const double mahalanobis = r.dot(ldlt.solve(r));
  if (gate > 0.0 && mahalanobis > gate) {
    if (applied) *applied = false;
    return mahalanobis;
  }
  // With a gain mask, the masked directions are left out of the measurement model (the
  // update treats them as known). Masking the optimal gain instead kept their correlation
  // with the free states: on office-slip the lateral velocity then wandered by +-0.3 m/s
  // under the non-holonomic constraint and ran away in a wheel-slip patch.
  const Eigen::Matrix<double, M, kDim> H_used = gain_mask ? Eigen::Matrix<double, M, kDim>(H * (*gain_mask)) : H;
  const MatM S_used = H_used * P_ * H_used.transpose() + Rm;
  const Eigen::Matrix<double, M, kDim> Kt = Eigen::LDLT<MatM>(S_used).solve(Eigen::Matrix<double, M, kDim>(H_used * P_));
  Eigen::Matrix<double, kDim, M> K = Kt.transpose();
  if (gain_mask) K = (*gain_mask) * K;
  const Mat15 IKH = Mat15::Identity() - K * H_used;
  P_ = IKH * P_ * IKH.transpose() + K * Rm * K.transpose();
  P_ = 0.5 * (P_ + P_.transpose());
  inject(K * r);
  if (applied) *applied = true;
  return mahalanobis;
}

template double WioEkf::update<1>(const Eigen::Matrix<double, 1, 1>&, const Eigen::Matrix<double, 1, kDim>&,
                                  const Eigen::Matrix<double, 1, 1>&, double, bool*, const Mat15*);
template double WioEkf::update<2>(const Eigen::Matrix<double, 2, 1>&, const Eigen::Matrix<double, 2, kDim>&,
                                  const Eigen::Matrix<double, 2, 2>&, double, bool*, const Mat15*);
template double WioEkf::update<3>(const Eigen::Matrix<double, 3, 1>&, const Eigen::Matrix<double, 3, kDim>&,
                                  const Eigen::Matrix<double, 3, 3>&, double, bool*, const Mat15*);

WioEkf::Mat15 WioEkf::headingLockMask(bool lock_gyro_bias) const {
  Mat15 mask = Mat15::Identity();
  const Vec3 up_B = R_W_B().transpose() * Vec3::UnitZ();  // W's z axis in B
  mask.block<3, 3>(0, 0) = Mat3::Identity() - up_B * up_B.transpose();
  if (lock_gyro_bias) mask.block<3, 3>(12, 12).setZero();
  return mask;
}

void WioEkf::inject(const Vec15& dx) {
  x_.q_W_B = (x_.q_W_B * expQuat(dx.segment<3>(0))).normalized();
  x_.v_W += dx.segment<3>(3);
  x_.p_W += dx.segment<3>(6);
  x_.bias.acc += dx.segment<3>(9);
  x_.bias.gyro += dx.segment<3>(12);
}

bool WioEkf::finite() const {
  return x_.q_W_B.coeffs().allFinite() && x_.v_W.allFinite() && x_.p_W.allFinite() && x_.bias.acc.allFinite() &&
         x_.bias.gyro.allFinite() && P_.allFinite();
}

}  // namespace lion
