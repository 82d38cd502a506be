#pragma once
/// Wheel-inertial odometry (the paper's WIO baseline): an error-state EKF on IMU, wheel
/// forward speed / yaw rate and the non-holonomic constraints of a ground robot.
#include <string>

#include "lion/config/field.h"
#include "lion/config/sensor_config.h"

namespace lion {

struct WioConfig : cfg::Section {
  /// IMU data averaged at the start for gravity (roll, pitch) and, when static, gyro bias [s].
  double init_duration = 0.5;
  /// The start counts as static when the wheel speed stays below this [m/s] and the
  /// angular rate below init_static_gyro [rad/s]; a moving start is logged as a warning.
  double init_static_speed = 0.02;
  double init_static_gyro = 0.05;
  /// Initial standard deviations of the error state.
  double init_sigma_roll_pitch = 0.02;      ///< [rad]
  double init_sigma_yaw = 1.0e-4;           ///< [rad] (yaw 0 defines W)
  double init_sigma_velocity = 0.1;         ///< [m/s]
  double init_sigma_accel_bias = 0.05;      ///< [m/s^2]
  double init_sigma_gyro_bias = 0.005;      ///< [rad/s]
  /// Non-holonomic constraints: lateral and vertical velocity of the wheel frame are zero
  /// with these standard deviations [m/s]; applied at every IMU sample when nhc_at_imu_rate.
  double nhc_sigma_lateral = 0.05;
  double nhc_sigma_vertical = 0.05;
  bool nhc_at_imu_rate = true;
  /// Let the velocity measurements (wheel speed, constraints) correct the heading and the
  /// gyro bias. Off by default: on real skid-steer data (Husky) lateral slip in turns then
  /// drags the heading and the yaw gyro bias; with it off, heading comes from the gyro
  /// (bias from a static start and the wheel yaw rate) and the constraints fix velocity,
  /// roll and pitch.
  bool velocity_updates_heading = false;
  /// Floors on the wheel measurement noise (the message variances are used above them).
  double min_speed_sigma = 0.02;            ///< [m/s]
  double min_yaw_rate_sigma = 0.02;         ///< [rad/s]
  /// The wheel yaw rate corrects the gyro bias at standstill (wheel speed and yaw rate
  /// below init_static_speed / init_static_gyro); also while moving with
  /// wheel_yaw_rate_moving (off: skid-steer yaw slip then drags the heading, measured on
  /// office-slip: 0.35 rad in one 8 m slip patch).
  bool use_wheel_yaw_rate = true;
  bool wheel_yaw_rate_moving = false;
  double wheel_speed_scale = 1.0;           ///< multiplies the wheel forward speed (calibration)
  /// A wheel sample older than the filter time by more than this is dropped [s].
  double max_wheel_delay = 0.2;
  /// Without wheel data for this long the output health is kWarn [s].
  double wheel_timeout = 0.5;
  /// IMU intervals longer than this are a gap: logged, health kWarn; the prediction runs
  /// in steps of at most max_imu_step [s].
  double max_imu_gap = 0.25;
  double max_imu_step = 0.02;
  /// Mahalanobis gate on the wheel speed innovation (chi-square, 1 dof); 0 disables.
  double wheel_gate_chi2 = 0.0;
  /// Wheel (base) frame in the IMU body frame, used when the constructor gets none.
  PoseConfig T_B_wheel;

  template <class V>
  void visit(V& v) {
    v("init_duration", init_duration, cfg::range(0.0, 30.0));
    v("init_static_speed", init_static_speed, cfg::positive());
    v("init_static_gyro", init_static_gyro, cfg::positive());
    v("init_sigma_roll_pitch", init_sigma_roll_pitch, cfg::positive());
    v("init_sigma_yaw", init_sigma_yaw, cfg::positive());
    v("init_sigma_velocity", init_sigma_velocity, cfg::positive());
    v("init_sigma_accel_bias", init_sigma_accel_bias, cfg::positive());
    v("init_sigma_gyro_bias", init_sigma_gyro_bias, cfg::positive());
    v("nhc_sigma_lateral", nhc_sigma_lateral, cfg::positive());
    v("nhc_sigma_vertical", nhc_sigma_vertical, cfg::positive());
    v("nhc_at_imu_rate", nhc_at_imu_rate);
    v("velocity_updates_heading", velocity_updates_heading);
    v("min_speed_sigma", min_speed_sigma, cfg::positive());
    v("min_yaw_rate_sigma", min_yaw_rate_sigma, cfg::positive());
    v("use_wheel_yaw_rate", use_wheel_yaw_rate);
    v("wheel_yaw_rate_moving", wheel_yaw_rate_moving);
    v("wheel_speed_scale", wheel_speed_scale, cfg::range(0.5, 2.0));
    v("max_wheel_delay", max_wheel_delay, cfg::nonNegative());
    v("wheel_timeout", wheel_timeout, cfg::positive());
    v("max_imu_gap", max_imu_gap, cfg::positive());
    v("max_imu_step", max_imu_step, cfg::positive());
    v("wheel_gate_chi2", wheel_gate_chi2, cfg::nonNegative());
    v("T_B_wheel", T_B_wheel);
  }
  std::string validate() const {
    if (max_imu_step > max_imu_gap) return "max_imu_step must not exceed max_imu_gap";
    return "";
  }
};

}  // namespace lion
