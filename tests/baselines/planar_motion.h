#pragma once
// Analytic motion of a ground robot for the WIO tests: the wheel (base) frame O moves along
// a straight line or a circle with arc length s(t) given in closed form; the IMU body B is
// rigidly attached (T_O_B). Exact IMU readings (specific force, angular rate in B) and
// exact wheel readings (forward speed and yaw rate of O) follow from the derivatives.
#include <cmath>
#include <vector>

#include "lion/core/se3.h"
#include "lion/core/types.h"

namespace lion::testing {

/// Arc length: at rest until t_start, then a (1 - cos) speed ramp of duration t_ramp up to
/// v_max, then constant speed with a sinusoidal modulation of amplitude v_mod.
struct SpeedProfile {
  double t_start = 1.0, t_ramp = 4.0, v_max = 1.5, v_mod = 0.3, w_mod = 0.4;

  void eval(double t, double& s, double& v, double& a) const {
    if (t <= t_start) {
      s = v = a = 0.0;
      return;
    }
    const double u = t - t_start;
    if (u <= t_ramp) {
      const double k = M_PI / t_ramp;
      s = 0.5 * v_max * (u - std::sin(k * u) / k);
      v = 0.5 * v_max * (1.0 - std::cos(k * u));
      a = 0.5 * v_max * k * std::sin(k * u);
      return;
    }
    const double c = u - t_ramp;  // modulation starts with zero amplitude and slope 0
    s = 0.5 * v_max * t_ramp + v_max * c + v_mod * (c - std::sin(w_mod * c) / w_mod);
    v = v_max + v_mod * (1.0 - std::cos(w_mod * c));
    a = v_mod * w_mod * std::sin(w_mod * c);
  }
};

struct PlanarMotion {
  SpeedProfile speed;
  double radius = 0.0;                 ///< 0: straight line along x; else circle to the left [m]
  Pose T_O_B = Pose::Identity();       ///< IMU body in the wheel frame
  double gravity = 9.81;

  /// Pose of O in the world, its angular rate and acceleration, at time t.
  void base(double t, Pose& T_W_O, Vec3& v_W, Vec3& a_W, double& yaw_rate, double& yaw_acc) const {
    double s, v, a;
    speed.eval(t, s, v, a);
    const double psi = radius > 0.0 ? s / radius : 0.0;
    yaw_rate = radius > 0.0 ? v / radius : 0.0;
    yaw_acc = radius > 0.0 ? a / radius : 0.0;
    const Vec3 tangent(std::cos(psi), std::sin(psi), 0.0), normal(-std::sin(psi), std::cos(psi), 0.0);
    const Vec3 p = radius > 0.0 ? Vec3(radius * std::sin(psi), radius * (1.0 - std::cos(psi)), 0.0) : Vec3(s, 0, 0);
    T_W_O = makePose(expSO3(Vec3(0, 0, psi)), p);
    v_W = v * tangent;
    a_W = a * tangent + v * yaw_rate * normal;
  }

  Pose T_W_B(double t) const {
    Pose T_W_O;
    Vec3 v, a;
    double w, wd;
    base(t, T_W_O, v, a, w, wd);
    return T_W_O * T_O_B;
  }

  ImuSample imu(double t) const {
    Pose T_W_O;
    Vec3 v, a;
    double w, wd;
    base(t, T_W_O, v, a, w, wd);
    const Vec3 omega_O(0, 0, w), omegadot_O(0, 0, wd);
    const Mat3 R_W_O = T_W_O.linear();
    const Vec3 p_OB = T_O_B.translation();
    const Vec3 a_B_W = a + R_W_O * (omega_O.cross(omega_O.cross(p_OB)) + omegadot_O.cross(p_OB));
    const Mat3 R_W_B = R_W_O * T_O_B.linear();
    ImuSample s;
    s.t = t;
    s.acc_B = R_W_B.transpose() * (a_B_W + Vec3(0, 0, gravity));
    s.omega_B = T_O_B.linear().transpose() * omega_O;
    return s;
  }

  WheelSample wheel(double t) const {
    Pose T_W_O;
    Vec3 v, a;
    double w, wd;
    base(t, T_W_O, v, a, w, wd);
    WheelSample s;
    s.t = t;
    s.v_forward = v.norm();
    s.yaw_rate = w;
    s.var_v_forward = 1e-4;
    s.var_yaw_rate = 1e-4;
    return s;
  }
};

}  // namespace lion::testing
