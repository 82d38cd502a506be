#pragma once
// An analytic C-infinity trajectory (sinusoidal position and rotation-vector curves) with
// its exact IMU readings: the oracle of the imu tests.
#include <cmath>
#include <vector>

#include "lion/core/so3.h"
#include "lion/core/types.h"
#include "lion/imu/nav_state.h"

namespace lion::test {

struct TrajectoryPoint {
  double t = 0.0;
  Mat3 R_W_B = Mat3::Identity();
  Vec3 p_W = Vec3::Zero();
  Vec3 v_W = Vec3::Zero();
  Vec3 omega_B = Vec3::Zero();  ///< exact angular rate [rad/s]
  Vec3 acc_B = Vec3::Zero();    ///< exact specific force [m/s^2]
};

/// R_W_B(t) = R0 Exp(phi(t)), p_W(t) sinusoidal; g_W = (0, 0, -9.81).
class AnalyticTrajectory {
 public:
  explicit AnalyticTrajectory(double scale = 1.0, const Mat3& R0 = Mat3::Identity()) : s_(scale), R0_(R0) {}

  static Vec3 gravity() { return Vec3(0.0, 0.0, -9.81); }

  TrajectoryPoint at(double t) const {
    const double s = s_;
    const Vec3 phi(s * 0.3 * std::sin(0.7 * t), s * 0.2 * std::sin(1.1 * t + 0.5), s * (0.8 * std::sin(0.4 * t) + 0.1 * t));
    const Vec3 phi_dot(s * 0.21 * std::cos(0.7 * t), s * 0.22 * std::cos(1.1 * t + 0.5), s * (0.32 * std::cos(0.4 * t) + 0.1));
    const Vec3 p(s * 2.0 * std::sin(0.5 * t), s * 1.5 * (std::cos(0.3 * t) - 1.0), s * 0.4 * std::sin(0.9 * t));
    const Vec3 v(s * 1.0 * std::cos(0.5 * t), -s * 0.45 * std::sin(0.3 * t), s * 0.36 * std::cos(0.9 * t));
    const Vec3 a(-s * 0.5 * std::sin(0.5 * t), -s * 0.135 * std::cos(0.3 * t), -s * 0.324 * std::sin(0.9 * t));
    TrajectoryPoint x;
    x.t = t;
    x.R_W_B = R0_ * expSO3(phi);
    x.p_W = p;
    x.v_W = v;
    // R = R0 Exp(phi): R^T dR/dt = hat(Jr(phi) phi_dot).
    x.omega_B = rightJacobianSO3(phi) * phi_dot;
    x.acc_B = x.R_W_B.transpose() * (a - gravity());
    return x;
  }

  NavState state(double t) const {
    const TrajectoryPoint x = at(t);
    NavState n;
    n.t = t;
    n.T_W_B = makePose(x.R_W_B, x.p_W);
    n.v_W = x.v_W;
    return n;
  }

  /// Exact readings at t0, t0 + dt, ... up to t1 inclusive.
  std::vector<ImuSample> samples(double t0, double t1, double dt) const {
    std::vector<ImuSample> out;
    const int n = static_cast<int>(std::lround((t1 - t0) / dt));
    for (int k = 0; k <= n; ++k) {
      const TrajectoryPoint x = at(t0 + k * dt);
      out.push_back(ImuSample{x.t, x.acc_B, x.omega_B});
    }
    return out;
  }

 private:
  double s_;
  Mat3 R0_;
};

}  // namespace lion::test
