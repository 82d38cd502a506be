#include "lion/core/log_limiter.h"
#include "lion/imu/preintegration.h"

#include <spdlog/spdlog.h>

#include <cmath>

#include "lion/imu/preintegration_step.h"

namespace lion {
namespace {
constexpr long kOrthonormalizeEvery = 256;  ///< steps between re-orthonormalizations of dR

bool finite(const Vec3& v) { return v.allFinite(); }
}  // namespace

Preintegration::Preintegration(const ImuNoise& noise, const ImuBias& bias_linearization)
    : noise_(noise), bias_lin_(bias_linearization) {}

void Preintegration::reset(const ImuBias& bias_linearization) {
  *this = Preintegration(noise_, bias_linearization);
}

void Preintegration::integrate(const Vec3& acc_B, const Vec3& omega_B, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt) || !finite(acc_B) || !finite(omega_B)) {
    static LogLimiter log(3, 1000.0);
    if (log.allowCounted()) {
      spdlog::warn("Preintegration::integrate: ignoring invalid IMU interval (dt = {} s, finite acc/gyro: {}/{}){}", dt,
                   finite(acc_B), finite(omega_B), log.suppressedNote());
    }
    return;
  }
  const Vec3 a = acc_B - bias_lin_.acc;
  const Vec3 w = omega_B - bias_lin_.gyro;
  const double dt2 = dt * dt;
  const PreintegrationStepTerms J = preintegrationStepTerms(dR_, w, dt);

  // First-order bias Jacobians (Forster App. B, for the mid-step rotation Rm), updated with
  // the quantities before the step. d(Rm a)/d bg = -Rm hat(a) M with
  // M = Exp(w dt/2)^T dR_dbg - Jr(w dt/2) dt/2.
  const Mat3 M = J.dR_half.transpose() * dR_dbg_ - (0.5 * dt) * J.Jr_half;
  const Mat3 Rm_acc_hat_M = J.R_mid * hat(a) * M;
  dP_dba_ += dt * dV_dba_ - 0.5 * dt2 * J.R_mid;
  dP_dbg_ += dt * dV_dbg_ - 0.5 * dt2 * Rm_acc_hat_M;
  dV_dba_ -= dt * J.R_mid;
  dV_dbg_ -= dt * Rm_acc_hat_M;
  dR_dbg_ = J.dR_inc.transpose() * dR_dbg_ - dt * J.Jr_inc;

  // 9x9 covariance with the discrete noise density^2 / dt.
  const double qa = noise_.accel_noise_density * noise_.accel_noise_density / dt;
  const double qg = noise_.gyro_noise_density * noise_.gyro_noise_density / dt;
  Mat9 P = cov_.topLeftCorner<9, 9>();
  propagateStepCovariance(P, J, a, dt, qa, qg);
  cov_.topLeftCorner<9, 9>() = P;

  // The step (preintegrationStep(), with the rotations already at hand).
  const Vec3 Rm_a = J.R_mid * a;
  dP_ += dt * dV_ + 0.5 * dt2 * Rm_a;
  dV_ += dt * Rm_a;
  dR_ = dR_ * J.dR_inc;
  if (++steps_ % kOrthonormalizeEvery == 0) dR_ = Quat(dR_).normalized().toRotationMatrix();

  dt_ += dt;
  // Bias random walk over the whole interval on the bias block (uncorrelated with the deltas).
  cov_.block<3, 3>(9, 9) = (noise_.accel_random_walk * noise_.accel_random_walk * dt_) * Mat3::Identity();
  cov_.block<3, 3>(12, 12) = (noise_.gyro_random_walk * noise_.gyro_random_walk * dt_) * Mat3::Identity();
}

Mat3 Preintegration::deltaR(const ImuBias& bias) const {
  return dR_ * expSO3(dR_dbg_ * (bias.gyro - bias_lin_.gyro));
}

Vec3 Preintegration::deltaV(const ImuBias& bias) const {
  return dV_ + dV_dba_ * (bias.acc - bias_lin_.acc) + dV_dbg_ * (bias.gyro - bias_lin_.gyro);
}

Vec3 Preintegration::deltaP(const ImuBias& bias) const {
  return dP_ + dP_dba_ * (bias.acc - bias_lin_.acc) + dP_dbg_ * (bias.gyro - bias_lin_.gyro);
}

NavState Preintegration::predict(const NavState& start, const ImuBias& bias, const Vec3& g_W) const {
  const Mat3 R_i = start.T_W_B.linear();
  const Vec3& p_i = start.T_W_B.translation();
  NavState end;
  end.t = start.t + dt_;
  end.T_W_B = makePose(R_i * deltaR(bias), p_i + dt_ * start.v_W + 0.5 * dt_ * dt_ * g_W + R_i * deltaP(bias));
  end.v_W = start.v_W + dt_ * g_W + R_i * deltaV(bias);
  return end;
}

Vec15 Preintegration::residual(const NavState& i, const ImuBias& bias_i, const NavState& j, const ImuBias& bias_j,
                               const Vec3& g_W) const {
  const Mat3 R_i = i.T_W_B.linear();
  const Mat3 R_j = j.T_W_B.linear();
  const Vec3& p_i = i.T_W_B.translation();
  const Vec3& p_j = j.T_W_B.translation();
  Vec15 r;
  r.segment<3>(0) = logSO3(deltaR(bias_i).transpose() * R_i.transpose() * R_j);
  r.segment<3>(3) = R_i.transpose() * (j.v_W - i.v_W - dt_ * g_W) - deltaV(bias_i);
  r.segment<3>(6) = R_i.transpose() * (p_j - p_i - dt_ * i.v_W - 0.5 * dt_ * dt_ * g_W) - deltaP(bias_i);
  r.segment<3>(9) = bias_j.acc - bias_i.acc;
  r.segment<3>(12) = bias_j.gyro - bias_i.gyro;
  return r;
}

}  // namespace lion
