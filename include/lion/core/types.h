#pragma once
/// Sensor inputs and odometry outputs. Time is double seconds (ROS time as seconds).
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "lion/core/se3.h"

namespace lion {

/// One IMU reading in the body frame B.
struct ImuSample {
  double t = 0.0;                   ///< [s]
  Vec3 acc_B = Vec3::Zero();        ///< specific force [m/s^2]
  Vec3 omega_B = Vec3::Zero();      ///< angular rate [rad/s]
};

/// Wheel odometry of a ground robot: forward speed and yaw rate in the base frame.
struct WheelSample {
  double t = 0.0;                   ///< [s]
  double v_forward = 0.0;           ///< [m/s]
  double yaw_rate = 0.0;            ///< [rad/s]
  double var_v_forward = 0.01;      ///< [(m/s)^2]
  double var_yaw_rate = 0.01;       ///< [(rad/s)^2]
};

/// One lidar return in the lidar frame L.
struct LidarPoint {
  Eigen::Vector3f p_L = Eigen::Vector3f::Zero();  ///< [m]
  float dt = 0.0f;                  ///< time of the point relative to the scan stamp [s]
  float intensity = 0.0f;
  std::uint16_t ring = 0;
};

/// How the per-point times of a scan were obtained.
enum class PointTimeSource : std::uint8_t {
  kMeasured,   ///< from a time field of the cloud
  kNone,       ///< the cloud had no per-point time: all dt are 0
  kAzimuth,    ///< derived from the azimuth of a spinning lidar
};

/// A lidar sweep: stamp plus points with time offsets relative to it.
struct LidarScan {
  double stamp = 0.0;               ///< [s]
  std::vector<LidarPoint> points;
  PointTimeSource time_source = PointTimeSource::kMeasured;
  std::size_t dropped_invalid = 0;  ///< NaN/Inf points removed while decoding
};

/// Health of an odometry source.
enum class HealthState : std::uint8_t { kOk = 0, kWarn = 1, kError = 2, kInitializing = 3 };
const char* toString(HealthState s);

/// One odometry output: gravity-aligned pose of the IMU body B in W.
struct OdometryOutput {
  double t = 0.0;                   ///< [s]
  Pose T_W_B = Pose::Identity();
  Vec3 v_W = Vec3::Zero();          ///< [m/s]
  Vec3 omega_B = Vec3::Zero();      ///< [rad/s]
  Mat6 covariance = Mat6::Identity();  ///< pose covariance, tangent [phi; rho] (right perturbation)
  HealthState health = HealthState::kOk;
};

}  // namespace lion
