#pragma once
/// Sensor sections of the config: imu, lidar, wheel, extrinsics.
#include <string>
#include <vector>

#include "lion/config/field.h"
#include "lion/core/se3.h"

namespace lion {

struct ImuConfig : cfg::Section {
  std::string topic = "/imu/data";
  double accel_noise_density = 0.002;   ///< [m/s^2/sqrt(Hz)]
  double gyro_noise_density = 0.0002;   ///< [rad/s/sqrt(Hz)]
  double accel_random_walk = 1.0e-4;    ///< [m/s^3/sqrt(Hz)]
  double gyro_random_walk = 1.0e-5;     ///< [rad/s^2/sqrt(Hz)]
  double gravity = 9.81;                ///< [m/s^2]
  double rate = 200.0;                  ///< nominal rate [Hz], for gap detection
  double accel_saturation = 160.0;      ///< readings at or above this magnitude are saturated [m/s^2]
  double gyro_saturation = 34.9;        ///< [rad/s]

  template <class V>
  void visit(V& v) {
    v("topic", topic);
    v("accel_noise_density", accel_noise_density, cfg::positive());
    v("gyro_noise_density", gyro_noise_density, cfg::positive());
    v("accel_random_walk", accel_random_walk, cfg::positive());
    v("gyro_random_walk", gyro_random_walk, cfg::positive());
    v("gravity", gravity, cfg::range(9.7, 9.9));
    v("rate", rate, cfg::range(1.0, 10000.0));
    v("accel_saturation", accel_saturation, cfg::positive());
    v("gyro_saturation", gyro_saturation, cfg::positive());
  }
  std::string validate() const { return topic.empty() ? "topic must not be empty" : ""; }
};

struct LidarConfig : cfg::Section {
  std::string topic = "/velodyne_points";
  double min_range = 0.5;               ///< [m]
  double max_range = 100.0;             ///< [m]
  double rate = 10.0;                   ///< nominal sweep rate [Hz]
  /// Per-point time: "auto" picks from the field table (and logs it); otherwise the field
  /// name to use ("time", "t", "timestamp", "offset_time", "none").
  std::string time_field = "auto";
  /// With no per-point time: derive it from the azimuth of a spinning lidar, or leave 0.
  bool derive_time_from_azimuth = true;

  template <class V>
  void visit(V& v) {
    v("topic", topic);
    v("min_range", min_range, cfg::nonNegative());
    v("max_range", max_range, cfg::positive());
    v("rate", rate, cfg::range(0.1, 1000.0));
    v("time_field", time_field, cfg::oneOf({"auto", "time", "t", "timestamp", "offset_time", "none"}));
    v("derive_time_from_azimuth", derive_time_from_azimuth);
  }
  std::string validate() const {
    if (topic.empty()) return "topic must not be empty";
    if (max_range <= min_range) return "max_range must be larger than min_range";
    return "";
  }
};

struct WheelConfig : cfg::Section {
  std::string topic = "/wheel/odom";
  double speed_noise = 0.05;            ///< forward speed std when the message carries none [m/s]
  double yaw_rate_noise = 0.05;         ///< [rad/s]

  template <class V>
  void visit(V& v) {
    v("topic", topic);
    v("speed_noise", speed_noise, cfg::positive());
    v("yaw_rate_noise", yaw_rate_noise, cfg::positive());
  }
};

/// A rigid transform as written in YAML: translation [m] and unit quaternion (x, y, z, w).
struct PoseConfig : cfg::Section {
  std::vector<double> translation{0.0, 0.0, 0.0};
  std::vector<double> rotation_xyzw{0.0, 0.0, 0.0, 1.0};

  template <class V>
  void visit(V& v) {
    v("translation", translation, cfg::ofSize(3));
    v("rotation_xyzw", rotation_xyzw, cfg::ofSize(4));
  }
  std::string validate() const;
  Pose toPose() const;
  static PoseConfig fromPose(const Pose& T);
};

struct ExtrinsicsConfig : cfg::Section {
  PoseConfig T_B_L;                     ///< maps lidar points into the IMU body frame
  /// Estimate T_B_L in the smoother (prior: T_B_L with the sigmas below). Off by default:
  /// started from the true extrinsic, the online estimate wanders (z by ~10 cm over the
  /// long tunnel runs) and costs accuracy (tunnel-b2: 3.30 % online, 0.70 % fixed); turn
  /// it on to calibrate (the `calibration` scenario: y within 1 cm after ~20 s of motion).
  bool estimate_online = false;
  double prior_sigma_translation = 0.2; ///< [m]
  double prior_sigma_rotation = 0.0873; ///< [rad] (5 deg)
  /// With estimate_online: every this many seconds the smoother computes the extrinsic's
  /// marginal covariance (about a Ceres covariance of one pose, ~2 ms), reported in
  /// extrinsics.csv and the run summary: a direction whose sigma stays near its prior has
  /// not been observed by the motion so far [s]; 0: never.
  double covariance_interval = 1.0;

  template <class V>
  void visit(V& v) {
    v("T_B_L", T_B_L);
    v("estimate_online", estimate_online);
    v("prior_sigma_translation", prior_sigma_translation, cfg::positive());
    v("prior_sigma_rotation", prior_sigma_rotation, cfg::positive());
    v("covariance_interval", covariance_interval, cfg::nonNegative());
  }
};

}  // namespace lion
