#pragma once
/// The two IMU stream rules every consumer applies (the estimator's input guard and
/// propagator, the IMU sanity monitor of HeRO, the wheel-inertial odometry), with their
/// thresholds from the imu config section:
///   gap:        an interval between consecutive accepted samples longer than
///               max(0.05 s, 10 / imu.rate) (ten nominal periods, at least 50 ms);
///   saturation: any axis of a reading at or above imu.accel_saturation [m/s^2]
///               (accelerometer) or imu.gyro_saturation [rad/s] (gyroscope).
/// NaN never matches either rule (a NaN interval is no gap, a NaN reading is not
/// saturated): non-finite samples are rejected before, by each consumer's finite test.
#include <algorithm>

#include "lion/config/sensor_config.h"
#include "lion/core/types.h"

namespace lion {

struct ImuGapRule {
  double max_interval = 0.05;  ///< [s]

  /// max(kMinGap, kGapPeriods / imu.rate).
  static ImuGapRule fromConfig(const ImuConfig& imu);
  static constexpr double kGapPeriods = 10.0;  ///< nominal sample periods
  static constexpr double kMinGap = 0.05;      ///< [s]

  /// dt [s] is a gap: dt > max_interval (false for NaN).
  bool isGap(double dt) const { return dt > max_interval; }
};

struct ImuSaturationRule {
  double accel = 160.0;  ///< per-axis |acc_B| at or above is saturated [m/s^2]
  double gyro = 34.9;    ///< per-axis |omega_B| at or above is saturated [rad/s]

  /// imu.accel_saturation and imu.gyro_saturation.
  static ImuSaturationRule fromConfig(const ImuConfig& imu);

  bool accelSaturated(const Vec3& acc_B) const { return (acc_B.array().abs() >= accel).any(); }
  bool gyroSaturated(const Vec3& omega_B) const { return (omega_B.array().abs() >= gyro).any(); }
  bool saturated(const ImuSample& s) const { return accelSaturated(s.acc_B) || gyroSaturated(s.omega_B); }
};

inline ImuGapRule ImuGapRule::fromConfig(const ImuConfig& imu) {
  return ImuGapRule{std::max(kMinGap, kGapPeriods / imu.rate)};
}

inline ImuSaturationRule ImuSaturationRule::fromConfig(const ImuConfig& imu) {
  return ImuSaturationRule{imu.accel_saturation, imu.gyro_saturation};
}

}  // namespace lion
