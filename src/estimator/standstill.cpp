#include "lion/estimator/standstill.h"

#include <cmath>

namespace lion {

StandstillDetector::StandstillDetector(const ZeroVelocityConfig& o, double lidar_covariance_scale)
    : enabled_(o.enabled),
      max_speed_(o.max_speed),
      max_gyro_deviation_(o.max_gyro_deviation),
      max_accel_deviation_(o.max_accel_deviation),
      max_wheel_speed_(o.max_wheel_speed),
      max_wheel_yaw_rate_(o.max_wheel_yaw_rate),
      require_wheels_(o.require_wheels),
      sigma_translation_(o.sigma_translation),
      sigma_rotation_(o.sigma_rotation),
      lidar_covariance_scale_(lidar_covariance_scale) {}

bool StandstillDetector::standstill(double a, double b, const Vec3& v_W_prev, const ImuBuffer& imu,
                                    const std::deque<WheelSample>& wheel) const {
  if (!enabled_) return false;
  if (v_W_prev.norm() > max_speed_) return false;
  // IMU: every sample of the interval close to the interval's mean.
  Vec3 w_mean = Vec3::Zero(), a_mean = Vec3::Zero();
  std::size_t n = 0;
  for (const ImuSample& s : imu.samples()) {
    if (s.t < a || s.t > b) continue;
    w_mean += s.omega_B;
    a_mean += s.acc_B;
    ++n;
  }
  if (n < 3) return false;
  w_mean /= static_cast<double>(n);
  a_mean /= static_cast<double>(n);
  for (const ImuSample& s : imu.samples()) {
    if (s.t < a || s.t > b) continue;
    if ((s.omega_B - w_mean).norm() > max_gyro_deviation_) return false;
    if ((s.acc_B - a_mean).norm() > max_accel_deviation_) return false;
  }
  // Wheels, when they cover the interval: all at rest.
  std::size_t nw = 0;
  for (const WheelSample& w : wheel) {
    if (w.t < a - 0.05 || w.t > b + 0.05) continue;
    if (std::abs(w.v_forward) > max_wheel_speed_ || std::abs(w.yaw_rate) > max_wheel_yaw_rate_) return false;
    ++nw;
  }
  if (nw == 0 && require_wheels_) return false;
  return true;
}

LidarMeasurement StandstillDetector::zeroMotion() const {
  LidarMeasurement m;
  m.information.setZero();
  const double k = lidar_covariance_scale_;
  m.information.topLeftCorner<3, 3>() = k * Mat3::Identity() / (sigma_rotation_ * sigma_rotation_);
  m.information.bottomRightCorner<3, 3>() = k * Mat3::Identity() / (sigma_translation_ * sigma_translation_);
  return m;
}

}  // namespace lion
