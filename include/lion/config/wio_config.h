#pragma once
/// Wheel-inertial odometry (the paper's WIO baseline): an error-state EKF on IMU, wheel
/// forward speed / yaw rate and the non-holonomic constraints of a ground robot. The wheel
/// frame and speed scale are in the wheel section (WheelConfig).
#include <string>

#include "lion/config/field.h"

namespace lion {

struct WioConfig : cfg::Section {
  double init_duration = 0.5;
  double init_static_speed = 0.02;
  double init_static_gyro = 0.05;
  double init_sigma_roll_pitch = 0.02;
  double init_sigma_yaw = 1.0e-4;
  double init_sigma_velocity = 0.1;
  double init_sigma_accel_bias = 0.05;
  double init_sigma_gyro_bias = 0.005;
  double nhc_sigma_lateral = 0.05;
  double nhc_sigma_vertical = 0.05;
  bool nhc_at_imu_rate = true;
  bool velocity_updates_heading = false;
  double min_speed_sigma = 0.02;
  double min_yaw_rate_sigma = 0.02;
  bool use_wheel_yaw_rate = true;
  bool wheel_yaw_rate_moving = false;
  double max_wheel_delay = 0.2;
  double wheel_timeout = 0.5;
  double max_imu_step = 0.02;
  double wheel_gate_chi2 = 0.0;

  template <class V>
  void visit(V& v) {
    v("init_duration", init_duration, cfg::range(0.0, 30.0),
      "IMU data averaged at the start for roll, pitch and (static start) gyro bias [s]");
    v("init_static_speed", init_static_speed, cfg::positive(),
      "the start is static when the wheel speed stays below this (and the rate below init_static_gyro) [m/s]");
    v("init_static_gyro", init_static_gyro, cfg::positive(), "angular-rate limit of a static start [rad/s]");
    v("init_sigma_roll_pitch", init_sigma_roll_pitch, cfg::positive(), "initial roll and pitch std [rad]");
    v("init_sigma_yaw", init_sigma_yaw, cfg::positive(), "initial yaw std (yaw 0 defines W) [rad]");
    v("init_sigma_velocity", init_sigma_velocity, cfg::positive(), "initial velocity std [m/s]");
    v("init_sigma_accel_bias", init_sigma_accel_bias, cfg::positive(), "initial accelerometer bias std [m/s^2]");
    v("init_sigma_gyro_bias", init_sigma_gyro_bias, cfg::positive(), "initial gyroscope bias std [rad/s]");
    v("nhc_sigma_lateral", nhc_sigma_lateral, cfg::positive(), "non-holonomic constraint: lateral wheel-frame speed std [m/s]");
    v("nhc_sigma_vertical", nhc_sigma_vertical, cfg::positive(), "non-holonomic constraint: vertical wheel-frame speed std [m/s]");
    v("nhc_at_imu_rate", nhc_at_imu_rate, cfg::any(), "apply the non-holonomic constraints at every IMU sample");
    v("velocity_updates_heading", velocity_updates_heading, cfg::any(),
      "let the velocity measurements correct heading and gyro bias (off: skid-steer slip in turns would drag them)");
    v("min_speed_sigma", min_speed_sigma, cfg::positive(), "floor on the wheel speed noise [m/s]");
    v("min_yaw_rate_sigma", min_yaw_rate_sigma, cfg::positive(), "floor on the wheel yaw rate noise [rad/s]");
    v("use_wheel_yaw_rate", use_wheel_yaw_rate, cfg::any(),
      "the wheel yaw rate corrects the gyro bias at standstill (below init_static_speed / init_static_gyro)");
    v("wheel_yaw_rate_moving", wheel_yaw_rate_moving, cfg::any(),
      "also while moving (skid-steer yaw slip then drags the heading)");
    v("max_wheel_delay", max_wheel_delay, cfg::nonNegative(), "a wheel sample older than the filter time by more is dropped [s]");
    v("wheel_timeout", wheel_timeout, cfg::positive(), "without wheel data for this long the health is WARN [s]");
    v("max_imu_step", max_imu_step, cfg::positive(),
      "the prediction runs in steps of at most this; not above the IMU gap threshold max(0.05 s, 10 / imu.rate) [s]");
    v("wheel_gate_chi2", wheel_gate_chi2, cfg::nonNegative(),
      "Mahalanobis gate on the wheel speed innovation (chi-square, 1 dof); 0: off");
  }
};

}  // namespace lion
