#pragma once
// Analytic test trajectory (closed-form pose, velocity, acceleration, angular rate) and
// exact IMU readings / relative lidar poses derived from it.
#include <cmath>
#include <random>

#include "lion/backend/lidar_factor.h"
#include "lion/imu/preintegration.h"

namespace lion::test {

/// Position: sums of sines plus a drift; attitude: ZYX Euler angles, all smooth and
/// exciting rotation about every axis. The amplitudes scale the motion.
struct AnalyticTrajectory {
  double rot_scale = 1.0;

  // Euler angles (roll, pitch, yaw) and their derivatives.
  double roll(double t) const { return rot_scale * 0.30 * std::sin(0.7 * t); }
  double pitch(double t) const { return rot_scale * 0.25 * std::sin(0.9 * t + 0.3); }
  double yaw(double t) const { return rot_scale * 0.50 * std::sin(0.4 * t) + 0.2 * t; }
  double rollDot(double t) const { return rot_scale * 0.30 * 0.7 * std::cos(0.7 * t); }
  double pitchDot(double t) const { return rot_scale * 0.25 * 0.9 * std::cos(0.9 * t + 0.3); }
  double yawDot(double t) const { return rot_scale * 0.50 * 0.4 * std::cos(0.4 * t) + 0.2; }

  Mat3 R_W_B(double t) const {
    return (Eigen::AngleAxisd(yaw(t), Vec3::UnitZ()) * Eigen::AngleAxisd(pitch(t), Vec3::UnitY()) *
            Eigen::AngleAxisd(roll(t), Vec3::UnitX()))
        .toRotationMatrix();
  }
  Vec3 p_W(double t) const {
    return Vec3(2.0 * std::sin(0.5 * t) + 0.5 * t, 1.5 * std::sin(0.6 * t + 1.0), 0.3 * std::sin(0.8 * t));
  }
  Vec3 v_W(double t) const {
    return Vec3(1.0 * std::cos(0.5 * t) + 0.5, 0.9 * std::cos(0.6 * t + 1.0), 0.24 * std::cos(0.8 * t));
  }
  Vec3 a_W(double t) const {
    return Vec3(-0.5 * std::sin(0.5 * t), -0.54 * std::sin(0.6 * t + 1.0), -0.192 * std::sin(0.8 * t));
  }
  /// Body angular rate of R = Rz(yaw) Ry(pitch) Rx(roll).
  Vec3 omega_B(double t) const {
    const double r = roll(t), p = pitch(t);
    const double rd = rollDot(t), pd = pitchDot(t), yd = yawDot(t);
    return Vec3(rd - yd * std::sin(p), pd * std::cos(r) + yd * std::sin(r) * std::cos(p),
                -pd * std::sin(r) + yd * std::cos(r) * std::cos(p));
  }
  Pose T_W_B(double t) const { return makePose(R_W_B(t), p_W(t)); }
  NavState state(double t) const {
    NavState s;
    s.t = t;
    s.T_W_B = T_W_B(t);
    s.v_W = v_W(t);
    return s;
  }
  /// Specific force in B for gravity g_W.
  Vec3 acc_B(double t, const Vec3& g_W) const { return R_W_B(t).transpose() * (a_W(t) - g_W); }
};

/// IMU sample generator: exact readings at step midpoints plus biases and optional white
/// noise (discrete std = density / sqrt(dt)).
struct ImuSimulator {
  AnalyticTrajectory traj;
  Vec3 g_W = Vec3(0.0, 0.0, -9.81);
  ImuBias true_bias;
  ImuNoise noise;
  bool add_noise = false;
  double dt = 0.001;  ///< [s]
  std::mt19937 rng{42};

  /// Pre-integrates [t0, t1] with linearization bias `bias_lin`.
  Preintegration preintegrate(double t0, double t1, const ImuBias& bias_lin) {
    Preintegration pre(noise, bias_lin);
    std::normal_distribution<double> n(0.0, 1.0);
    const int steps = static_cast<int>(std::lround((t1 - t0) / dt));
    const double h = (t1 - t0) / steps;
    for (int k = 0; k < steps; ++k) {
      const double tm = t0 + (k + 0.5) * h;
      Vec3 acc = traj.acc_B(tm, g_W) + true_bias.acc;
      Vec3 gyr = traj.omega_B(tm) + true_bias.gyro;
      if (add_noise) {
        const double sa = noise.accel_noise_density / std::sqrt(h);
        const double sg = noise.gyro_noise_density / std::sqrt(h);
        acc += sa * Vec3(n(rng), n(rng), n(rng));
        gyr += sg * Vec3(n(rng), n(rng), n(rng));
      }
      pre.integrate(acc, gyr, h);
    }
    return pre;
  }
};

/// Exact T_Li_Lj through T_B_L, optionally perturbed T Exp(xi), xi ~ N(0, diag(sr^2, st^2)).
inline LidarMeasurement relativeLidar(const AnalyticTrajectory& traj, const Pose& T_B_L, double ti, double tj,
                                      double sigma_rot, double sigma_trans, std::mt19937* rng) {
  LidarMeasurement m;
  m.T_Lprev_Lcurr = T_B_L.inverse() * traj.T_W_B(ti).inverse() * traj.T_W_B(tj) * T_B_L;
  if (rng != nullptr) {
    std::normal_distribution<double> n(0.0, 1.0);
    Vec6 xi;
    for (int k = 0; k < 3; ++k) xi[k] = sigma_rot * n(*rng);
    for (int k = 3; k < 6; ++k) xi[k] = sigma_trans * n(*rng);
    m.T_Lprev_Lcurr = m.T_Lprev_Lcurr * expSE3(xi);
  }
  m.information.setZero();
  m.information.diagonal() << Vec3::Constant(1.0 / (sigma_rot * sigma_rot)),
      Vec3::Constant(1.0 / (sigma_trans * sigma_trans));
  return m;
}

}  // namespace lion::test
