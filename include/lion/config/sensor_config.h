#pragma once
/// Sensor sections of the config: imu, lidar, wheel, extrinsics.
#include <array>
#include <string>
#include <vector>

#include "lion/config/field.h"
#include "lion/core/se3.h"

namespace lion {

/// The unit of the accelerometer's readings: kAuto tells m/s^2 from g by the magnitude at
/// rest (LION's initialization: about 1 is g, about 9.8 is m/s^2).
enum class AccelUnit { kAuto, kMetersPerSecond2, kG };
constexpr double kStandardGravity = 9.80665;  ///< [m/s^2] per g (AccelUnit::kG)
constexpr std::array<const char*, 3> enumNames(AccelUnit) { return {"auto", "m/s^2", "g"}; }

/// IMU topic, noise model (continuous-time densities), gravity, rate and saturation.
struct ImuConfig : cfg::Section {
  std::string topic = "/imu/data";
  double accel_noise_density = 0.002;
  double gyro_noise_density = 0.0002;
  double accel_random_walk = 1.0e-4;
  double gyro_random_walk = 1.0e-5;
  double gravity = 9.81;
  double rate = 200.0;
  double accel_saturation = 160.0;
  double gyro_saturation = 34.9;
  AccelUnit accel_unit = AccelUnit::kAuto;

  template <class V>
  void visit(V& v) {
    v("topic", topic, cfg::any(), "ROS topic of the sensor_msgs/Imu messages");
    v("accel_unit", accel_unit, cfg::any(),
      "unit of the accelerometer readings: m/s^2, g (some drivers, e.g. Livox), or auto: told apart by the magnitude "
      "at rest when LION initializes (the gyroscope is always rad/s)");
    v("accel_noise_density", accel_noise_density, cfg::positive(), "accelerometer white noise [m/s^2/sqrt(Hz)]");
    v("gyro_noise_density", gyro_noise_density, cfg::positive(), "gyroscope white noise [rad/s/sqrt(Hz)]");
    v("accel_random_walk", accel_random_walk, cfg::positive(), "accelerometer bias random walk [m/s^3/sqrt(Hz)]");
    v("gyro_random_walk", gyro_random_walk, cfg::positive(), "gyroscope bias random walk [rad/s^2/sqrt(Hz)]");
    v("gravity", gravity, cfg::range(9.7, 9.9), "magnitude of gravity [m/s^2]");
    v("rate", rate, cfg::range(1.0, 10000.0), "nominal sample rate, for gap detection [Hz]");
    v("accel_saturation", accel_saturation, cfg::positive(),
      "a specific-force reading at or above this magnitude is saturated [m/s^2]");
    v("gyro_saturation", gyro_saturation, cfg::positive(), "an angular-rate reading at or above this magnitude is saturated [rad/s]");
  }
  std::string validate() const { return topic.empty() ? "topic must not be empty" : ""; }
};

/// Where the per-point time of a lidar cloud comes from: kAuto picks a field from the
/// decoder's table of known time fields; kNone ignores time fields; the others name the
/// PointCloud2 field to use.
enum class LidarTimeField { kAuto, kTime, kT, kTimestamp, kOffsetTime, kNone };
constexpr std::array<const char*, 6> enumNames(LidarTimeField) {
  return {"auto", "time", "t", "timestamp", "offset_time", "none"};
}

/// Lidar topic, range gate, sweep rate and per-point time.
struct LidarConfig : cfg::Section {
  std::string topic = "/velodyne_points";
  double min_range = 0.5;
  double max_range = 100.0;
  double rate = 10.0;
  LidarTimeField time_field = LidarTimeField::kAuto;
  bool derive_time_from_azimuth = false;

  template <class V>
  void visit(V& v) {
    v("topic", topic, cfg::any(), "ROS topic of the sensor_msgs/PointCloud2 messages");
    v("min_range", min_range, cfg::nonNegative(), "points closer than this are dropped [m]");
    v("max_range", max_range, cfg::positive(), "points farther than this are dropped [m]");
    v("rate", rate, cfg::range(0.1, 1000.0),
      "nominal sweep rate: the sweep of azimuth-derived times, the reach of long-baseline links (lidar gaps are "
      "judged from the period learned from the stream) [Hz]");
    v("time_field", time_field, cfg::any(),
      "per-point time field: auto picks one from the known fields (and logs it), none ignores them");
    v("derive_time_from_azimuth", derive_time_from_azimuth, cfg::any(),
      "without a per-point time field: derive each point's time from its azimuth in a spinning sweep; off: the cloud is used as it is (all points at the stamp: right for clouds the driver or dataset already motion-compensated)");
  }
  std::string validate() const {
    if (topic.empty()) return "topic must not be empty";
    if (max_range <= min_range) return "max_range must be larger than min_range";
    return "";
  }
};

/// A rigid transform as written in YAML: translation [m] and unit quaternion (x, y, z, w).
struct PoseConfig : cfg::Section {
  std::vector<double> translation{0.0, 0.0, 0.0};
  std::vector<double> rotation_xyzw{0.0, 0.0, 0.0, 1.0};

  template <class V>
  void visit(V& v) {
    v("translation", translation, cfg::ofSize(3), "translation [m]");
    v("rotation_xyzw", rotation_xyzw, cfg::ofSize(4), "unit quaternion (x, y, z, w)");
  }
  std::string validate() const;
  Pose toPose() const;
  static PoseConfig fromPose(const Pose& T);
};

/// Wheel odometry: topic, noise when the message carries none, speed scale and the wheel
/// (base) frame. Read by the LION wheel factor and zero-velocity test and by the WIO.
struct WheelConfig : cfg::Section {
  std::string topic = "/wheel/odom";
  double speed_noise = 0.05;
  double yaw_rate_noise = 0.05;
  double speed_scale = 1.0;
  PoseConfig T_B_wheel;

  template <class V>
  void visit(V& v) {
    v("topic", topic, cfg::any(), "ROS topic of the nav_msgs/Odometry wheel messages");
    v("speed_noise", speed_noise, cfg::positive(), "forward speed std when the message carries none [m/s]");
    v("yaw_rate_noise", yaw_rate_noise, cfg::positive(), "yaw rate std when the message carries none [rad/s]");
    v("speed_scale", speed_scale, cfg::range(0.5, 2.0), "multiplies the measured forward speed (calibration)");
    v("T_B_wheel", T_B_wheel, cfg::any(), "the wheel (base) frame in the IMU body frame B");
  }
};

/// The lidar-IMU extrinsic and its optional online estimation in the smoother.
struct ExtrinsicsConfig : cfg::Section {
  PoseConfig T_B_L;
  bool from_tf = true;
  bool estimate_online = false;
  double prior_sigma_translation = 0.2;
  double prior_sigma_rotation = 0.0873;
  double covariance_interval = 1.0;
  // The lidar clock against the IMU's: t_imu = t_lidar_stamp + time_offset.
  bool estimate_time_offset = false;
  double time_offset = 0.0;
  double time_offset_sigma = 0.02;
  double time_offset_apply_sigma = 0.002;
  bool apply_time_offset = true;

  template <class V>
  void visit(V& v) {
    v("T_B_L", T_B_L, cfg::any(), "maps lidar points into the IMU body frame B");
    v("from_tf", from_tf, cfg::any(),
      "take T_B_L from the recording's /tf_static (IMU and lidar frame_id) when the config file does not set "
      "T_B_L; a clash between the two is a warning at the start");
    v("estimate_online", estimate_online, cfg::any(),
      "estimate T_B_L in the smoother with a prior at T_B_L (off: T_B_L is held fixed); for calibration runs");
    v("prior_sigma_translation", prior_sigma_translation, cfg::positive(), "prior std of the online extrinsic's translation [m]");
    v("prior_sigma_rotation", prior_sigma_rotation, cfg::positive(), "prior std of the online extrinsic's rotation [rad]");
    v("covariance_interval", covariance_interval, cfg::nonNegative(),
      "with estimate_online: period of the extrinsic's marginal covariance (extrinsics.csv, run summary); 0: never "
      "[s]");
    v("estimate_time_offset", estimate_time_offset, cfg::any(),
      "estimate the lidar-IMU time offset online from the registrations' rotations against the gyroscope, with a "
      "prior at time_offset; the estimate is applied to the scans once observed (time_offset_apply_sigma) where it "
      "departs from time_offset by more than 3 sigma (off: time_offset is applied as it is)");
    v("time_offset", time_offset, cfg::range(-0.5, 0.5),
      "lidar clock against the IMU's: t_imu = t_lidar_stamp + time_offset; positive when the lidar stamps lead (are "
      "earlier than) the IMU clock, negative when they lag it, e.g. -0.005 for stamps taken 5 ms late on receipt; "
      "every scan stamp is shifted by it (the prior with estimate_time_offset) [s]");
    v("time_offset_sigma", time_offset_sigma, cfg::positive(), "prior std of the estimated time offset [s]");
    v("time_offset_apply_sigma", time_offset_apply_sigma, cfg::positive(),
      "with estimate_time_offset: the estimate's std below which it is observed (after at least 10 s of registered "
      "motion); an observed estimate that departs from time_offset by more than 3 sigma replaces it on the scans [s]");
    v("apply_time_offset", apply_time_offset, cfg::any(),
      "with estimate_time_offset: apply the observed estimate to the scans (false: estimate and report it only)");
  }
};

}  // namespace lion
