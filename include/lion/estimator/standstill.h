#pragma once
/// Standstill detection for the zero-velocity update (zero_velocity.enabled,
/// beyond the paper): a keyframe interval in which the robot stands still gets a
/// zero-motion lidar measurement instead of GICP.
#include <deque>

#include "lion/backend/lidar_factor.h"
#include "lion/config/motion_aiding_config.h"
#include "lion/core/types.h"
#include "lion/estimator/imu_buffer.h"

namespace lion {

class StandstillDetector {
 public:
  /// Reads the zero_velocity section; lidar_covariance_scale:
  /// smoother.lidar_covariance_scale, by which the smoother divides every lidar information.
  StandstillDetector(const ZeroVelocityConfig& zero_velocity, double lidar_covariance_scale);

  /// True when enabled and the robot stood still over [a, b]: the previous keyframe's
  /// velocity v_W_prev below zero_velocity.max_speed, at least 3 IMU samples in [a, b], each within
  /// max_gyro_deviation / max_accel_deviation of their mean, and every wheel
  /// sample in [a - 0.05, b + 0.05] below max_wheel_speed and max_wheel_yaw_rate
  /// (none there: standstill unless require_wheels).
  bool standstill(double a, double b, const Vec3& v_W_prev, const ImuBuffer& imu,
                  const std::deque<WheelSample>& wheel) const;
  /// The zero-motion lidar measurement: identity relative pose, information
  /// 1 / zero_velocity.sigma_*^2, pre-multiplied by lidar_covariance_scale.
  LidarMeasurement zeroMotion() const;

 private:
  bool enabled_;
  double max_speed_, max_gyro_deviation_, max_accel_deviation_, max_wheel_speed_, max_wheel_yaw_rate_;
  bool require_wheels_;
  double sigma_translation_, sigma_rotation_, lidar_covariance_scale_;
};

}  // namespace lion
